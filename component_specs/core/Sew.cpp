#include "Sew.generated.hpp"

#include "morphomap/clusters/prune.hpp"

namespace morphomap_pack_core {

class Sew final : public SewBase {
 public:
  // The members are scratch buffers, refilled by every run.
  static constexpr Persistence persistence_kind = Persistence::stateless;

 private:
  void execute(const Params& param, const Inlets& in, Outlets& out) override;

  std::vector<morphomap::Dart> pairs_;   // d0 e0 d1 e1 ...: the batch, in order
  std::vector<morphomap::Dart> sewn_e_;  // per pair sewn: its e
  std::vector<std::uint32_t> e_cell_;    // per pair sewn: e's cell of the clusters' dimension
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
  sewn_e_.clear();
  e_cell_.clear();
  for (std::size_t p = 0; p < pairs_.size(); p += 2) {
    const Dart d = pairs_[p], e = pairs_[p + 1];
    const std::uint32_t e_cell = follow && gmap().is_alive(e) ? gmap().cell_id(cd, e) : 0;
    std::string why;
    if (!gmap().try_sew(i, d, e, &why)) {
      if (out.refused++ == 0) out.first_refusal = why;
      continue;
    }
    out.sewn.push_back(d);
    sewn_e_.push_back(e);
    e_cell_.push_back(e_cell);
  }
  if (out.sewn.empty()) return;
  if (follow) {
    // a cell merged away (e's cell, now carrying d's id) passes its clusters to the cell it merged
    // into; cells sewn without merging (faces sewn along alpha_2) keep their own
    joins_.clear();
    for (std::size_t s = 0; s < sewn_e_.size(); ++s) {
      const std::uint32_t now = gmap().cell_id(cd, sewn_e_[s]);
      if (now != e_cell_[s]) joins_.emplace_back(now, e_cell_[s]);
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
