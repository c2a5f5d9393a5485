#include "UpdateClusters.generated.hpp"

namespace morphomap_pack_core {

class UpdateClusters final : public UpdateClustersBase {
 public:
  void save_state(StateWriter& archive) const override;
  void load_state(StateReader& archive) override;

 private:
  void execute(const Params& param, const Inlets& in, Outlets& out) override;

  bool first_ = true;
};

void UpdateClusters::execute(const Params& /*param*/, const Inlets& in, Outlets& out) {
  out.dropped = 0;
  const bool changed = !in.created.darts.empty();
  if (!changed && !first_) return;
  first_ = false;
  if (changed && !clusters().empty()) {
    clusters().adopt_split_cells(gmap());
    clusters().rebuild_neighbours(gmap());
  }
  // the pairs left are as many as the candidates: not rebuilt for a run where nothing reads them
  if (!context().outlet_required("candidates_left") && !context().outlet_required("dropped"))
    return;
  const std::size_t before = out.candidates_left.size();
  out.candidates_left.clear();
  if (in.candidates.empty()) {
    neighbour_point_pairs(clusters(), out.candidates_left);
  } else {
    for (const PointPair& p : in.candidates) {
      bool near = false;
      for (const std::uint32_t a : clusters().clusters_of_point(p.a)) {
        for (const std::uint32_t b : clusters().clusters_of_point(p.b))
          if (a != b && clusters().are_neighbours(a, b)) {
            near = true;
            break;
          }
        if (near) break;
      }
      if (near) out.candidates_left.push_back(p);
    }
  }
  out.dropped = static_cast<std::int64_t>(
      before > out.candidates_left.size() ? before - out.candidates_left.size() : 0);
}

void UpdateClusters::save_state(StateWriter& archive) const {
  archive.write(first_);
}

void UpdateClusters::load_state(StateReader& archive) {
  archive.read(first_);
}

}  // namespace morphomap_pack_core

MORPHOMAP_COMPONENT(morphomap_pack_core::UpdateClusters)
