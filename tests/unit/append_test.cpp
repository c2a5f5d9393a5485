// append_map: two maps in one, counts adding up, positions kept, each copy its own component.
#include <gtest/gtest.h>

#include <glm/vec3.hpp>

#include "morphomap/topology/append.hpp"
#include "morphomap/topology/grid_builders.hpp"
#include "morphomap/topology/traversal.hpp"

namespace morphomap {
namespace {

TEST(AppendMap, CellCountsAddUpAndPositionsAreKept) {
  GMap a = make_hex_grid(2, 1, 1);
  HexGridOptions far;
  far.width = far.height = far.depth = 2;
  far.origin = glm::vec3(10.0f, 0.0f, 0.0f);
  const GMap b = make_hex_grid(far);
  const auto ca = cell_counts(a), cb = cell_counts(b);
  const std::size_t darts = a.dart_count() + b.dart_count();
  append_map(a, b);
  ASSERT_TRUE(a.is_valid()) << a.validate().message;
  EXPECT_EQ(a.dart_count(), darts);
  const auto c = cell_counts(a);
  for (std::size_t k = 0; k < c.size(); ++k) EXPECT_EQ(c[k], ca[k] + cb[k]) << "dimension " << k;
  // the first map's vertices stay in x <= 2, the copy's in x >= 10, and every position survives
  auto position = a.attribute<glm::vec3>(kVertex, kPositionAttribute);
  std::size_t near = 0, away = 0;
  foreach_cell(a, kVertex, [&](Dart v) {
    const glm::vec3 p = position[v];
    if (p.x <= 2.0f) ++near;
    if (p.x >= 10.0f) ++away;
  });
  EXPECT_EQ(near, ca[kVertex]);
  EXPECT_EQ(away, cb[kVertex]);
}

TEST(AppendMap, RefusesAnotherDimension) {
  GMap a = make_hex_grid(1, 1, 1);
  EXPECT_THROW(append_map(a, make_quad_grid(1, 1)), std::invalid_argument);
}

}  // namespace
}  // namespace morphomap
