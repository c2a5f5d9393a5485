#include "RigidPerCluster.generated.hpp"

#include "morphomap/geometry/rigid_fit.hpp"

namespace morphomap_pack_core {

class RigidPerCluster final : public RigidPerClusterBase {
 public:
  // The per-cluster motions and the stamps are scratch, refilled by every run.
  static constexpr Persistence persistence_kind = Persistence::stateless;

 private:
  void execute(const Params& param, const Inlets& in, Outlets& out) override;

  // per cluster, this frame: the rotation's three columns, then the translation, read flat by the
  // vertex loop
  std::vector<glm::dvec3> motion_of_cluster_;
  std::vector<std::uint32_t> cluster_stamp_;  // per cluster: the vertex that last counted it
  std::vector<std::uint32_t> cell_stamp_;     // per cell id: the vertex that last visited it
};

void RigidPerCluster::execute(const Params& param, const Inlets& /*in*/, Outlets& /*out*/) {
  const AnimationFrames at =
      animation_frames(gmap(), clusters(), motion(), frame(), param.rest_frame);
  const unsigned d = clusters().cell_dimension();
  const FrameView& now = at.now;
  const FrameView& then = at.rest;
  const std::uint32_t n = now.size();
  // One solid motion per cluster: Horn's fit of its points from the rest frame to this one.
  motion_of_cluster_.resize(4 * clusters().size());
  for (std::size_t k = 0; k < clusters().size(); ++k) {
    RigidFit fit;
    for (const std::uint32_t p : clusters().points(k))
      if (p < n) fit.add(glm::dvec3(then[p]), glm::dvec3(now[p]));
    const RigidTransform t = fit.solve();
    for (int c = 0; c < 3; ++c) motion_of_cluster_[4 * k + c] = t.rotation[c];
    motion_of_cluster_[4 * k + 3] = t.translation;
  }
  // Each vertex: the mean of the rest position moved by every distinct cluster around it.
  cluster_stamp_.assign(clusters().size(), ~std::uint32_t{0});
  cell_stamp_.assign(gmap().cell_id_capacity(d), ~std::uint32_t{0});
  const std::span<glm::vec3> p_out = at.position;
  const std::span<const glm::vec3> p_rest = at.rest_position;
  foreach_cell(gmap(), kVertex, [&](Dart v) {
    const std::uint32_t vc = gmap().cell_id(kVertex, v);
    const glm::dvec3 r(p_rest[vc]);
    glm::dvec3 sum(0.0);
    std::uint32_t count = 0;
    foreach_dart_of_cell(gmap(), kVertex, v, [&](Dart x) {
      const std::uint32_t c = gmap().cell_id(d, x);
      if (cell_stamp_[c] == vc) return;
      cell_stamp_[c] = vc;
      for (const std::uint32_t k : clusters().clusters_of_cell(c)) {
        if (cluster_stamp_[k] == vc || clusters().points(k).empty()) continue;
        cluster_stamp_[k] = vc;
        const glm::dvec3* m = &motion_of_cluster_[4 * std::size_t{k}];
        sum += m[0] * r.x + m[1] * r.y + m[2] * r.z + m[3];
        ++count;
      }
    });
    p_out[vc] = glm::vec3(count ? sum / static_cast<double>(count) : r);
  });
}

}  // namespace morphomap_pack_core

MORPHOMAP_COMPONENT(morphomap_pack_core::RigidPerCluster)
