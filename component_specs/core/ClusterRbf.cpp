#include "ClusterRbf.generated.hpp"

#include "morphomap/clusters/local_rbf.hpp"
#include "morphomap/clusters/vertex_zones.hpp"

namespace morphomap_pack_core {

class ClusterRbf final : public ClusterRbfBase {
 public:
  // The vertex table and the factorised systems are caches of the map, the clusters and the rest
  // frame (rebuilt when they change), the displacements scratch.
  static constexpr Persistence persistence_kind = Persistence::stateless;

 private:
  void execute(const Params& param, const Inlets& in, Outlets& out) override;

  morphomap::VertexZones zones_;
  morphomap::LocalRbfs rbfs_;
  std::vector<glm::dvec3> point_displacement_;
};

void ClusterRbf::execute(const Params& param, const Inlets& /*in*/, Outlets& /*out*/) {
  const AnimationFrames at =
      animation_frames(gmap(), clusters(), motion(), frame(), param.rest_frame);
  zones_.update(gmap(), clusters());
  rbfs_.fit(clusters(), at.rest, static_cast<std::uint32_t>(param.nearest));
  point_displacements(at.now, at.rest, point_displacement_);
  rbfs_.solve(point_displacement_);
  rbfs_.blend(zones_, at.rest_position, at.position);
}

}  // namespace morphomap_pack_core

MORPHOMAP_COMPONENT(morphomap_pack_core::ClusterRbf)
