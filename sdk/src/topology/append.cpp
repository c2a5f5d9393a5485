#include "morphomap/topology/append.hpp"

#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <glm/vec3.hpp>

#include "morphomap/topology/grid_builders.hpp"

namespace morphomap {

namespace {

/// Per dart: its vertex position (zero where the map has none or the dart is dead).
std::vector<glm::vec3> positions_per_dart(GMap& map) {
  std::vector<glm::vec3> out(map.capacity(), glm::vec3(0.0f));
  if (!map.has_attribute(kVertex, kPositionAttribute)) return out;
  auto position = map.attribute<glm::vec3>(kVertex, kPositionAttribute);
  for (Dart d = 0; d < map.capacity(); ++d)
    if (map.is_alive(d)) out[d] = position[d];
  return out;
}

/// The appended darts [base, base + copy's capacity) get their materials, renamed into `into`'s.
void append_materials(GMap& into, GMap& copy, Dart base) {
  if (!copy.has_attribute(kDartLevel, kMaterialAttribute)) return;
  if (!into.has_attribute(kDartLevel, kMaterialAttribute))
    into.add_attribute<std::uint32_t>(kDartLevel, kMaterialAttribute);
  std::vector<std::uint32_t> renamed{0};
  for (const auto& name : copy.material_names()) renamed.push_back(into.material_value(name));
  auto from = copy.attribute<std::uint32_t>(kDartLevel, kMaterialAttribute);
  auto to = into.attribute<std::uint32_t>(kDartLevel, kMaterialAttribute);
  for (Dart d = 0; d < copy.capacity(); ++d)
    to[base + d] = from[d] < renamed.size() ? renamed[from[d]] : 0;
}

}  // namespace

void append_map(GMap& into, const GMap& from) {
  if (into.dimension() != from.dimension())
    throw std::invalid_argument("append_map: cannot append a " + std::to_string(from.dimension()) +
                                "-map to a " + std::to_string(into.dimension()) + "-map");
  GMap copy = from;
  copy.compact();
  std::vector<glm::vec3> position = positions_per_dart(into);
  const std::vector<glm::vec3> copied = positions_per_dart(copy);
  const auto count = copy.capacity();
  if (count == 0) return;
  const Dart base = into.append_darts(count);
  for (unsigned i = 0; i <= into.dimension(); ++i)
    for (Dart d = 0; d < count; ++d) into.link(i, base + d, base + copy.alpha(i, d));
  if (!into.has_attribute(kVertex, kPositionAttribute))
    into.add_attribute<glm::vec3>(kVertex, kPositionAttribute);
  into.rebuild_cell_ids();
  position.resize(into.capacity());
  for (Dart d = 0; d < count; ++d) position[base + d] = copied[d];
  auto column = into.attribute<glm::vec3>(kVertex, kPositionAttribute);
  for (Dart d = 0; d < into.capacity(); ++d)
    if (into.is_alive(d)) column[d] = position[d];
  append_materials(into, copy, base);
}

}  // namespace morphomap
