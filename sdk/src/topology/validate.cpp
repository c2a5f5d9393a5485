// validate(): quick whole-array checks first, the rule-by-rule search only when they fail.
#include <algorithm>
#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "morphomap/topology/gmap.hpp"
#include "morphomap/topology/traversal.hpp"

namespace morphomap {

// validate() first runs checks that cost a few passes over the arrays and no marks; only when
// one of them fails does it run the rule-by-rule search below, which names the first broken rule
// and its dart. The fast checks accept only maps the search accepts:
// - involutions and commutations: the same per-dart tests, in one pass;
// - cell ids: every dart has the id of its alpha_j neighbours (j != dim), so each orbit carries one
//   id; an id's first orbit (in dart order) holds every dart with that id, so no two orbits share
//   it; every id is used or free, never both.
bool GMap::passes_fast_checks() const {
  const std::size_t cap = capacity();
  const unsigned n = dimension_;
  for (unsigned i = 0; i <= n; ++i)
    if (alpha_[i].size() != cap) return false;
  std::vector<const Dart*> a(n + 1);
  for (unsigned i = 0; i <= n; ++i) a[i] = alpha_[i].data();
  const Dart* const a0 = a[0];
  for (std::size_t d = 0; d < cap; ++d) {
    if (a0[d] == kNoDart) continue;
    for (unsigned i = 0; i <= n; ++i) {
      const Dart e = a[i][d];
      if (e >= cap || a0[e] == kNoDart || a[i][e] != d) return false;
    }
    for (unsigned i = 0; i + 2 <= n; ++i)
      for (unsigned j = i + 2; j <= n; ++j)
        if (a[i][a[j][d]] != a[j][a[i][d]]) return false;
  }
  for (unsigned dim = 0; dim <= n; ++dim) {
    const Level& l = *levels_[dim];
    if (!l.numbered) continue;
    if (l.cell_of.size() < cap) return false;
    for (const auto& c : l.columns)
      if (c->size() < l.id_capacity) return false;
    const std::uint32_t* const id = l.cell_of.data();
    const OrbitMask mask = cell_mask(n, dim);
    // per id: how many darts carry it, then whether its first orbit has been walked
    std::vector<std::uint32_t> darts_with(l.id_capacity, 0);
    for (std::size_t d = 0; d < cap; ++d) {
      if (a0[d] == kNoDart) continue;
      const std::uint32_t c = id[d];
      if (c >= l.id_capacity) return false;
      for (unsigned j = 0; j <= n; ++j)
        if ((mask & alpha_bit(j)) && id[a[j][d]] != c) return false;
      ++darts_with[c];
    }
    for (const auto f : l.free_ids)
      if (f >= l.id_capacity || darts_with[f] != 0) return false;
    std::size_t used = 0;
    for (const auto count : darts_with) used += count != 0;
    if (used + l.free_ids.size() != l.id_capacity) return false;  // a leaked or twice-freed id
    std::vector<std::uint8_t> walked(l.id_capacity, 0);
    const unsigned bits = detail::mask_bits(mask);
    std::unique_ptr<DartMarker> marker;
    if (bits > 2) marker = std::make_unique<DartMarker>(*this, DartMarker::kWholeMap);
    for (std::size_t d = 0; d < cap; ++d) {
      if (a0[d] == kNoDart || walked[id[d]]) continue;
      walked[id[d]] = 1;
      std::uint32_t size = 0;
      auto count = [&](Dart) { ++size; };
      const auto x = static_cast<Dart>(d);
      if (bits == 2) {
        const unsigned lo = detail::lowest_bit(mask);
        detail::walk_two(*this, x, lo, detail::lowest_bit(mask & ~alpha_bit(lo)), count);
      } else if (bits > 2) {
        detail::walk_marked(*this, x, mask, *marker, count);
      } else {
        foreach_dart_of_orbit(*this, x, mask, count);
      }
      if (size != darts_with[id[d]]) return false;
    }
  }
  return true;
}

Validity GMap::validate() const {
  if (passes_fast_checks()) return {};
  return find_first_broken_rule();
}

Validity GMap::find_first_broken_rule() const {
  auto broken = [](std::string rule, Dart d, std::string message) {
    return Validity{false, std::move(rule), d, std::move(message)};
  };
  const std::size_t cap = capacity();
  const unsigned n = dimension_;
  for (unsigned i = 0; i <= n; ++i)
    if (alpha_[i].size() != cap)
      return broken("storage", kNoDart,
                    "alpha_" + std::to_string(i) + " has " + std::to_string(alpha_[i].size()) +
                        " entries, alpha_0 has " + std::to_string(cap));
  for (Dart d = 0; d < cap; ++d) {
    if (!is_alive(d)) continue;
    for (unsigned i = 0; i <= n; ++i) {
      const Dart e = alpha_[i][d];
      if (e >= cap || !is_alive(e))
        return broken("range", d,
                      "alpha_" + std::to_string(i) + "(" + std::to_string(d) +
                          ") = " + std::to_string(e) + " is not a live dart");
      if (alpha_[i][e] != d)
        return broken("involution", d,
                      "alpha_" + std::to_string(i) + " is not an involution: alpha_" +
                          std::to_string(i) + "(" + std::to_string(d) + ") = " + std::to_string(e) +
                          " but alpha_" + std::to_string(i) + "(" + std::to_string(e) +
                          ") = " + std::to_string(alpha_[i][e]));
    }
  }
  for (Dart d = 0; d < cap; ++d) {
    if (!is_alive(d)) continue;
    for (unsigned i = 0; i + 2 <= n; ++i)
      for (unsigned j = i + 2; j <= n; ++j)
        if (alpha_[i][alpha_[j][d]] != alpha_[j][alpha_[i][d]])
          return broken("commutation", d,
                        "alpha_" + std::to_string(i) + " alpha_" + std::to_string(j) +
                            " is not an involution at dart " + std::to_string(d) + ": alpha_" +
                            std::to_string(i) + "(alpha_" + std::to_string(j) +
                            "(d)) = " + std::to_string(alpha_[i][alpha_[j][d]]) + " but alpha_" +
                            std::to_string(j) + "(alpha_" + std::to_string(i) +
                            "(d)) = " + std::to_string(alpha_[j][alpha_[i][d]]));
  }
  for (unsigned dim = 0; dim <= n; ++dim) {
    const Level& l = *levels_[dim];
    if (!l.numbered) continue;
    const std::string cells = std::to_string(dim) + "-cell";
    if (l.cell_of.size() < cap)
      return broken("cell-id", kNoDart,
                    cells + " ids cover " + std::to_string(l.cell_of.size()) + " darts of " +
                        std::to_string(cap));
    std::vector<std::uint8_t> used(l.id_capacity, 0);
    for (const auto id : l.free_ids)
      if (id < used.size()) used[id] = 2;  // free
    Validity result;
    const OrbitMask mask = cell_mask(n, dim);
    foreach_orbit(*this, mask, [&](Dart d) {
      const std::uint32_t id = l.cell_of[d];
      if (id >= l.id_capacity) {
        result =
            broken("cell-id", d, "dart " + std::to_string(d) + " has no valid " + cells + " id");
        return false;
      }
      if (used[id] != 0) {
        result = broken(
            "cell-id", d,
            cells + " id " + std::to_string(id) + " of dart " + std::to_string(d) +
                (used[id] == 2 ? " is in the free list" : " is shared with another " + cells));
        return false;
      }
      used[id] = 1;
      foreach_dart_of_orbit(*this, d, mask, [&](Dart x) {
        if (l.cell_of[x] == id) return true;
        result = broken("cell-id", x,
                        "dart " + std::to_string(x) + " has " + cells + " id " +
                            std::to_string(l.cell_of[x]) + " but its " + cells + " (dart " +
                            std::to_string(d) + ") has id " + std::to_string(id));
        return false;
      });
      return result.ok;
    });
    if (!result.ok) return result;
    const std::size_t in_use =
        static_cast<std::size_t>(std::count(used.begin(), used.end(), std::uint8_t{0}));
    if (in_use != 0)
      return broken("cell-count", kNoDart,
                    std::to_string(in_use) + " " + cells + " ids are neither free nor used by a " +
                        cells + " (ids leaked by an operation)");
    for (const auto& c : l.columns)
      if (c->size() < l.id_capacity)
        return broken("attribute", kNoDart,
                      "attribute '" + c->name() + "' has " + std::to_string(c->size()) +
                          " values for " + std::to_string(l.id_capacity) + " " + cells + " ids");
  }
  return {};
}

}  // namespace morphomap
