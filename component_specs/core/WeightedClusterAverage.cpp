#include "WeightedClusterAverage.generated.hpp"

#include "morphomap/clusters/vertex_zones.hpp"

namespace morphomap_pack_core {

class WeightedClusterAverage final : public WeightedClusterAverageBase {
 public:
  // The vertex table is a cache of the map and the clusters (rebuilt when either changes), the
  // displacements scratch; the rest positions live in the map.
  static constexpr Persistence persistence_kind = Persistence::stateless;

 private:
  void execute(const Params& param, const Inlets& in, Outlets& out) override;

  morphomap::VertexZones zones_;
  std::vector<glm::dvec3> point_displacement_, cluster_displacement_;
};

void WeightedClusterAverage::execute(const Params& param, const Inlets& /*in*/, Outlets& /*out*/) {
  const AnimationFrames at =
      animation_frames(gmap(), clusters(), motion(), frame(), param.rest_frame);
  zones_.update(gmap(), clusters());
  point_displacements(at.now, at.rest, point_displacement_);
  blend_cluster_average(zones_, clusters(), point_displacement_, at.rest_position, at.position,
                        cluster_displacement_);
}

}  // namespace morphomap_pack_core

MORPHOMAP_COMPONENT(morphomap_pack_core::WeightedClusterAverage)
