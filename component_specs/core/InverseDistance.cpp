#include "InverseDistance.generated.hpp"

#include "morphomap/clusters/vertex_zones.hpp"

namespace morphomap_pack_core {

class InverseDistance final : public InverseDistanceBase {
 public:
  // The vertex table is a cache of the map and the clusters (rebuilt when either changes), the
  // displacements scratch; the rest positions live in the map.
  static constexpr Persistence persistence_kind = Persistence::stateless;

 private:
  void execute(const Params& param, const Inlets& in, Outlets& out) override;

  morphomap::VertexZones zones_;
  std::vector<glm::dvec3> point_displacement_;
};

void InverseDistance::execute(const Params& param, const Inlets& /*in*/, Outlets& /*out*/) {
  const AnimationFrames at =
      animation_frames(gmap(), clusters(), motion(), frame(), param.rest_frame);
  zones_.update(gmap(), clusters());
  point_displacements(at.now, at.rest, point_displacement_);
  blend_inverse_distance(zones_, clusters(), point_displacement_, at.rest, param.power,
                         at.rest_position, at.position);
}

}  // namespace morphomap_pack_core

MORPHOMAP_COMPONENT(morphomap_pack_core::InverseDistance)
