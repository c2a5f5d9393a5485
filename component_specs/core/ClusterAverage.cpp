#include "ClusterAverage.generated.hpp"

#include "morphomap/clusters/cluster_average.hpp"

namespace morphomap_pack_core {

class ClusterAverage final : public ClusterAverageBase {
 public:
  // The cache is rebuilt by a fresh instance from the same map, to the same positions.
  static constexpr Persistence persistence_kind = Persistence::stateless;

 private:
  void execute(const Params& param, const Inlets& in, Outlets& out) override;

  // the points each vertex cell follows, updated where the topology changed
  ClusterAverageCache cache_;
};

void ClusterAverage::execute(const Params& param, const Inlets& /*in*/, Outlets& /*out*/) {
  const AnimationFrames at =
      animation_frames(gmap(), clusters(), motion(), frame(), param.rest_frame);
  const std::span<glm::vec3> p_out = at.position;
  const std::span<const glm::vec3> p_rest = at.rest_position;
  if (p_rest.size() != p_out.size())
    throw ComponentError("vertex attribute 'rest_position' has " + std::to_string(p_rest.size()) +
                         " values for " + std::to_string(p_out.size()) +
                         " positions; it must follow the vertex cells");
  try {
    cluster_average_positions(gmap(), clusters(), at.now, at.rest, p_rest, p_out, cache_);
  } catch (const std::invalid_argument& e) {
    throw ComponentError(e.what());
  }
}

}  // namespace morphomap_pack_core

MORPHOMAP_COMPONENT(morphomap_pack_core::ClusterAverage)
