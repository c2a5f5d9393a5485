#include "morphomap/topology/cell_changes.hpp"

#include <algorithm>
#include <cstdint>
#include <utility>

#include "morphomap/topology/traversal.hpp"

namespace morphomap {

void cells_of_splits(const GMap& map, unsigned dim, std::span<const CellSplit> splits,
                     SplitPieces pieces, std::vector<Dart>& out) {
  // (id, when, dart): a later split of a piece moves darts out of it, so each id's newest record
  // names a dart it still holds (unless the piece was removed since)
  struct Sighting {
    std::uint32_t id;
    std::uint32_t when;
    Dart dart;
    bool split_off;
  };
  std::vector<Sighting> seen;
  seen.reserve(2 * splits.size());
  std::uint32_t when = 0;
  for (const CellSplit& s : splits) {
    if (s.dimension != dim) continue;
    seen.push_back({s.from, when, s.from_dart, false});
    seen.push_back({s.id, when, s.dart, true});
    ++when;
  }
  std::sort(seen.begin(), seen.end(), [](const Sighting& a, const Sighting& b) {
    return a.id != b.id ? a.id < b.id : a.when < b.when;
  });
  const std::size_t first_new = out.size();
  for (std::size_t k = 0; k < seen.size();) {
    std::size_t end = k;
    bool split_off = false;
    while (end < seen.size() && seen[end].id == seen[k].id) split_off |= seen[end++].split_off;
    const Sighting& newest = seen[end - 1];
    k = end;
    if (pieces == SplitPieces::split_off && !split_off) continue;
    if (!map.is_alive(newest.dart) || map.cell_id(dim, newest.dart) != newest.id) continue;
    Dart smallest = newest.dart;
    foreach_dart_of_cell(map, dim, newest.dart, [&](Dart x) { smallest = std::min(smallest, x); });
    out.push_back(smallest);
  }
  std::sort(out.begin() + static_cast<std::ptrdiff_t>(first_new), out.end());
}

}  // namespace morphomap
