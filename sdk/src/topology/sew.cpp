// sew and unsew over whole orbits, and what they do to cells and attributes: an unsew splits
// (new pieces copy every value), a sew merges (values by each column's MergePolicy).
#include <algorithm>
#include <optional>
#include <unordered_map>

#include "dart_name.hpp"
#include "morphomap/topology/gmap.hpp"
#include "morphomap/topology/traversal.hpp"

namespace morphomap {

using detail::dart_name;

OrbitMask GMap::sew_mask(unsigned i) const {
  OrbitMask excluded = alpha_bit(i);
  if (i > 0) excluded |= alpha_bit(i - 1);
  excluded |= alpha_bit(i + 1);
  return all_alphas(dimension_) & ~excluded;
}

std::vector<std::pair<Dart, Dart>> GMap::sew_pairs(unsigned i, Dart d, Dart e,
                                                   std::string* why) const {
  auto fail = [&](std::string reason) {
    if (why)
      *why = "sew(" + std::to_string(i) + ", " + std::to_string(d) + ", " + std::to_string(e) +
             "): " + std::move(reason);
    return std::vector<std::pair<Dart, Dart>>{};
  };
  if (i > dimension_)
    return fail("alpha_" + std::to_string(i) + " does not exist in a " +
                std::to_string(dimension_) + "-map");
  if (!is_alive(d)) return fail(dart_name(d) + " is not a live dart");
  if (!is_alive(e)) return fail(dart_name(e) + " is not a live dart");
  if (d == e)
    return fail("a dart cannot be sewn to itself (a free dart is already its own alpha_" +
                std::to_string(i) + ")");

  const OrbitMask mask = sew_mask(i);
  std::vector<std::pair<Dart, Dart>> pairs{{d, e}};
  // Which darts the matching has reached on either side: while the orbits are small (an edge, a
  // face) a linear search of `pairs`, then two markers and a hash map (taking a marker locks the
  // pool; most sews never need one).
  constexpr std::size_t kLinear = 16;
  std::unordered_map<Dart, Dart> image;
  std::optional<DartMarker> from_d, from_e;
  auto image_of = [&](Dart x) -> Dart {
    if (!from_d) {
      for (const auto& [a, b] : pairs)
        if (a == x) return b;
      return kNoDart;
    }
    const auto it = image.find(x);
    return it == image.end() ? kNoDart : it->second;
  };
  auto reached_from_d = [&](Dart x) {
    return from_d ? from_d->is_marked(x) : image_of(x) != kNoDart;
  };
  auto reached_from_e = [&](Dart y) {
    if (from_e) return from_e->is_marked(y);
    for (const auto& [a, b] : pairs)
      if (b == y) return true;
    return false;
  };
  auto record = [&](Dart a, Dart b) {
    pairs.emplace_back(a, b);
    if (from_d) {
      from_d->mark(a);
      from_e->mark(b);
      image.emplace(a, b);
    } else if (pairs.size() > kLinear) {
      from_d.emplace(*this);
      from_e.emplace(*this);
      for (const auto& [p, q] : pairs) {
        from_d->mark(p);
        from_e->mark(q);
        image.emplace(p, q);
      }
    }
  };
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    const auto [x, y] = pairs[k];
    if (!is_free(i, x))
      return fail(dart_name(x) + " is already sewn by alpha_" + std::to_string(i) + " (to dart " +
                  std::to_string(alpha_[i][x]) + ")");
    if (!is_free(i, y))
      return fail(dart_name(y) + " is already sewn by alpha_" + std::to_string(i) + " (to dart " +
                  std::to_string(alpha_[i][y]) + ")");
    for (unsigned j = 0; j <= dimension_; ++j) {
      if (!(mask & alpha_bit(j))) continue;
      const Dart x2 = alpha_[j][x], y2 = alpha_[j][y];
      // built only when the sew is refused: a successful sew formats nothing
      auto rule = [&, x = x, y = y] {
        return "the orbits are not isomorphic: alpha_" + std::to_string(j) + " of dart " +
               std::to_string(x) + " is " + (x2 == x ? "free" : std::to_string(x2)) +
               " but alpha_" + std::to_string(j) + " of dart " + std::to_string(y) + " is " +
               (y2 == y ? "free" : std::to_string(y2)) + " (alpha_" + std::to_string(i) +
               " alpha_" + std::to_string(j) + " must stay an involution)";
      };
      if ((x2 == x) != (y2 == y)) return fail(rule());
      if (x2 == x) continue;
      if (reached_from_d(x2)) {
        if (image_of(x2) != y2) return fail(rule());
        continue;
      }
      if (reached_from_e(y2)) return fail(rule());
      record(x2, y2);
    }
  }
  // When the two orbits overlap (a cell sewn onto itself) the matching must be an involution.
  for (const auto& [x, y] : pairs) {
    if (x == y)
      return fail(dart_name(x) + " would be sewn to itself through the orbit of dart " +
                  std::to_string(d));
    if (reached_from_d(y) && image_of(y) != x)
      return fail("the orbits of the two darts overlap and " + dart_name(x) + " -> " +
                  std::to_string(y) + " is not matched back; alpha_" + std::to_string(i) +
                  " would not be an involution");
  }
  if (why) why->clear();
  return pairs;
}

std::optional<std::string> GMap::why_not_sewable(unsigned i, Dart d, Dart e) const {
  std::string why;
  if (sew_pairs(i, d, e, &why).empty()) return why;
  return std::nullopt;
}

bool GMap::try_sew(unsigned i, Dart d, Dart e, std::string* why) {
  std::string reason;
  const auto pairs = sew_pairs(i, d, e, &reason);
  if (pairs.empty()) {
    if (why) *why = std::move(reason);
    return false;
  }
  for (const auto& [x, y] : pairs) {
    raw_link(i, x, y);
    record({x, y, static_cast<std::uint8_t>(i), true});
  }
  last_splits_.clear();
  last_merges_.clear();
  merge_cells_after_sew(i, pairs);
  ++events_.sews;
  return true;
}

std::span<const CellMerge> GMap::sew(unsigned i, Dart d, Dart e) {
  std::string why;
  if (!try_sew(i, d, e, &why)) throw TopologyError(why);
  return last_merges_;
}

std::span<const CellSplit> GMap::unsew(unsigned i, Dart d) {
  if (i > dimension_)
    throw TopologyError("unsew(" + std::to_string(i) + ", " + std::to_string(d) + "): alpha_" +
                        std::to_string(i) + " does not exist in a " + std::to_string(dimension_) +
                        "-map");
  if (!is_alive(d))
    throw TopologyError("unsew(" + std::to_string(i) + ", " + std::to_string(d) +
                        "): " + dart_name(d) + " is not a live dart");
  if (is_free(i, d))
    throw TopologyError("unsew(" + std::to_string(i) + ", " + std::to_string(d) +
                        "): " + dart_name(d) + " is free for alpha_" + std::to_string(i) +
                        ", there is nothing to unsew");
  // scratch kept by the map: a frame that tears thousands of links allocates nothing per link
  auto& orbit = scratch_orbit_;
  orbit.clear();
  foreach_dart_of_orbit(*this, d, sew_mask(i), [&](Dart x) { orbit.push_back(x); });
  auto& pairs = scratch_link_pairs_;
  pairs.clear();
  for (const Dart x : orbit) {
    const Dart y = alpha_[i][x];
    if (y == x) continue;  // already unlinked as the partner of an earlier dart
    pairs.emplace_back(x, y);
    raw_unlink(i, x);
    record({x, y, static_cast<std::uint8_t>(i), false});
  }
  last_splits_.clear();
  last_merges_.clear();
  split_cells_after_unsew(i, pairs);
  ++events_.unsews;
  return last_splits_;
}

void GMap::split_cells_after_unsew(unsigned i, const std::vector<std::pair<Dart, Dart>>& pairs) {
  std::optional<DartMarker> seen;  // one for every dimension, cleared in between
  auto& kept = scratch_kept_;      // old ids already claimed by one piece
  for (unsigned j = 0; j <= dimension_; ++j) {
    if (j == i || !levels_[j]->numbered) continue;
    Level& l = *levels_[j];
    const OrbitMask mask = cell_mask(dimension_, j);
    // a cell of at most two involutions is a path or a cycle, walked without a stack; the marks
    // only say which ends were walked already
    const bool path_or_cycle = detail::mask_bits(mask) <= 2;
    if (seen)
      seen->clear();
    else
      seen.emplace(*this);
    kept.clear();
    auto visit = [&](Dart z) {
      if (seen->is_marked(z)) return;
      const std::uint32_t old = l.cell_of[z];
      std::uint32_t id = old;
      const auto claimed =
          std::find_if(kept.begin(), kept.end(), [old](const auto& k) { return k.first == old; });
      if (claimed == kept.end()) {
        kept.emplace_back(old, z);
      } else {
        id = new_cell_id(j);
        for (auto& c : l.columns) c->copy(old, id);
        last_splits_.push_back({j, old, id, claimed->second, z});
      }
      if (path_or_cycle)
        foreach_dart_of_orbit(*this, z, mask, [&](Dart x) {
          seen->mark(x);
          l.cell_of[x] = id;
        });
      else
        detail::walk_marked(*this, z, mask, *seen, [&](Dart x) { l.cell_of[x] = id; });
    };
    for (const auto& [x, y] : pairs) {
      visit(x);
      visit(y);
    }
  }
}

void GMap::merge_cells_after_sew(unsigned i, const std::vector<std::pair<Dart, Dart>>& pairs) {
  // A pair whose first dart lies in a merged cell already walked is skipped. The ids tell: the
  // walk relabels its whole cell with the id `first` of the cell it started from, and a dart not
  // walked yet still has the id of its cell before the sew, which is `first` only if that cell was
  // part of the walked one. So a short list of those ids replaces a marker while the sew is small.
  constexpr std::size_t kFewPairs = 32;
  const bool few = pairs.size() <= kFewPairs;
  std::vector<std::uint32_t> others, walked;
  std::optional<DartMarker>
      marker;  // walks orbits of more than two involutions; reused per dimension
  for (unsigned j = 0; j <= dimension_; ++j) {
    if (j == i || !levels_[j]->numbered) continue;
    Level& l = *levels_[j];
    const OrbitMask mask = cell_mask(dimension_, j);
    const unsigned bits = detail::mask_bits(mask);
    const bool unmarked_walk = few && bits <= 2;
    if (!unmarked_walk) {
      if (marker)
        marker->clear();
      else
        marker.emplace(*this);
    }
    walked.clear();
    for (const auto& [x, y] : pairs) {
      const std::uint32_t first = l.cell_of[x], second = l.cell_of[y];
      if (unmarked_walk ? std::find(walked.begin(), walked.end(), first) != walked.end()
                        : marker->is_marked(x))
        continue;
      // All pairs are linked already: x's orbit is the whole merged cell, whatever it joined.
      others.clear();
      auto relabel = [&](Dart z) {
        const std::uint32_t id = l.cell_of[z];
        if (id != first && id != second &&
            std::find(others.begin(), others.end(), id) == others.end())
          others.push_back(id);
        l.cell_of[z] = first;
      };
      if (unmarked_walk) {
        walked.push_back(first);
        foreach_dart_of_orbit(*this, x, mask, relabel);
      } else {
        detail::walk_marked(*this, x, mask, *marker, relabel);
      }
      if (second == first && others.empty()) continue;
      for (auto& c : l.columns) c->merge_all(first, second, others);
      if (second != first) {
        free_cell_id(j, second);
        last_merges_.push_back({j, first, second, x});
      }
      for (const auto id : others) {
        free_cell_id(j, id);
        last_merges_.push_back({j, first, id, x});
      }
    }
  }
}

}  // namespace morphomap
