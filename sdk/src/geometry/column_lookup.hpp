#pragma once
// Internal: read-only typed access to a column of a const map (GMap::attribute needs a mutable
// map).

#include <string>

#include <glm/vec3.hpp>

#include "morphomap/topology/gmap.hpp"
#include "morphomap/topology/grid_builders.hpp"

namespace morphomap::geometry_detail {

/// The column `name` on `dim` when it exists with value type T, otherwise nullptr.
template <class T>
const AttributeColumn<T>* find_typed_column(const GMap& map, unsigned dim,
                                            const std::string& name) {
  for (const AttributeColumnBase* c : map.columns(dim))
    if (c->name() == name && c->type_name() == attribute_type_name<T>())
      return static_cast<const AttributeColumn<T>*>(c);
  return nullptr;
}

/// The vertex positions, or an exception (of type E) naming what needed them.
template <class E>
const AttributeColumn<glm::vec3>& require_positions(const GMap& map, const std::string& who) {
  const auto* column = find_typed_column<glm::vec3>(map, kVertex, kPositionAttribute);
  if (!column)
    throw E(who + ": the map has no vec3 attribute '" + kPositionAttribute + "' on vertices");
  return *column;
}

}  // namespace morphomap::geometry_detail
