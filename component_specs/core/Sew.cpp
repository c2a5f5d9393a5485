#include "Sew.generated.hpp"

#include <unordered_map>

#include "morphomap/clusters/prune.hpp"

namespace morphomap_pack_core {

class Sew final : public SewBase {
 public:
  // The members are scratch buffers, refilled by every run.
  static constexpr Persistence persistence_kind = Persistence::stateless;

 private:
  void execute(const Params& param, const Inlets& in, Outlets& out) override;

  std::vector<morphomap::Dart> pairs_;                      // d0 e0 d1 e1 ...: the batch, in order
  std::vector<morphomap::CellMerge> merges_;                // of the clusters' dimension, in order
  std::unordered_map<std::uint32_t, std::uint32_t> final_;  // merged-away cell -> where it ended
  std::vector<std::pair<std::uint32_t, std::uint32_t>>
      joins_;  // (surviving cell, merged-away cell)
  std::vector<std::uint8_t> reported_;
};

void Sew::execute(const Params& param, const Inlets& in, Outlets& out) {
  const auto i = static_cast<unsigned>(param.alpha);
  const auto k = static_cast<unsigned>(param.created_dimension);
  if (i > gmap().dimension() || k > gmap().dimension())
    throw ComponentError("alpha " + std::to_string(i) + " and created_dimension " +
                         std::to_string(k) + " must be at most the map's dimension, " +
                         std::to_string(gmap().dimension()));
  const bool skip = param.on_refused == OnRefused::skip;
  out.created.dimension = k;
  out.created.darts.clear();
  out.sewn.clear();
  out.refused = 0;
  out.first_refusal.clear();
  pairs_.assign(in.darts.begin(), in.darts.end());
  if (pairs_.size() % 2)
    throw ComponentError("the darts inlet holds " + std::to_string(pairs_.size()) +
                         " darts: expected pairs (d, e), an even count");
  for (const auto& [d, e] : param.pairs) {  // at least 0 (the spec's min); a dart of the map?
    for (const auto dart : {d, e})
      if (dart >= static_cast<std::int64_t>(kNoDart))
        throw ComponentError("pairs: " + std::to_string(dart) + " is not a dart index");
    pairs_.push_back(static_cast<Dart>(d));
    pairs_.push_back(static_cast<Dart>(e));
  }
  if (pairs_.empty()) return;
  // error mode refuses the whole batch before touching the map: a copy takes the sews first, since
  // one sew can make a later one impossible (a dart sewn twice)
  if (!skip) {
    GMap trial = gmap();
    for (std::size_t p = 0; p < pairs_.size(); p += 2) {
      std::string why;
      if (!trial.try_sew(i, pairs_[p], pairs_[p + 1], &why))
        throw ComponentError("pair " + std::to_string(p / 2) + ": " + why +
                             " (on_refused=skip sews the others)");
    }
  }
  // the clusters follow the cells their sews merge (alpha_i with i at most their cell dimension)
  const bool follow = !clusters().empty() && clusters().cell_dimension() <= gmap().dimension() &&
                      gmap().has_cell_ids(clusters().cell_dimension());
  const unsigned cd = follow ? clusters().cell_dimension() : 0;
  merges_.clear();
  for (std::size_t p = 0; p < pairs_.size(); p += 2) {
    const Dart d = pairs_[p], e = pairs_[p + 1];
    std::string why;
    if (!gmap().try_sew(i, d, e, &why)) {
      if (out.refused++ == 0) out.first_refusal = why;
      continue;
    }
    out.sewn.push_back(d);
    if (follow)
      for (const CellMerge& m : gmap().last_merges())
        if (m.dimension == cd) merges_.push_back(m);
  }
  if (out.sewn.empty()) return;
  if (follow && !merges_.empty()) {
    // a cell merged away passes its clusters to the cell it ended in after the whole batch (a
    // later sew may merge that one further); cells sewn without merging keep their own
    joins_.clear();
    final_.clear();
    for (auto m = merges_.rbegin(); m != merges_.rend(); ++m) {
      const auto later = final_.find(m->kept);
      const std::uint32_t end = later == final_.end() ? m->kept : later->second;
      final_[m->gone] = end;
      joins_.emplace_back(end, m->gone);
    }
    clusters().inherit(joins_);
    prune_dead_cells(clusters(), gmap());
  }
  gmap().enable_cell_ids(k);
  reported_.assign(gmap().cell_id_capacity(k), 0);
  for (const Dart d : out.sewn) {
    const std::uint32_t c = gmap().cell_id(k, d);
    if (reported_[c]) continue;
    reported_[c] = 1;
    out.created.darts.push_back(d);
  }
}

}  // namespace morphomap_pack_core

MORPHOMAP_COMPONENT(morphomap_pack_core::Sew)
