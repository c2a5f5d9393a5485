#include <gtest/gtest.h>

#include "morphomap/topology/grid_builders.hpp"
#include "morphomap/topology/traversal.hpp"

namespace morphomap {
namespace {

TEST(GMap, NewDartsAreFreeFixedPoints) {
  GMap m(2);
  const Dart d = m.add_dart();
  for (unsigned i = 0; i <= 2; ++i) EXPECT_TRUE(m.is_free(i, d));
  EXPECT_TRUE(m.is_valid());
  EXPECT_EQ(count_cells(m, kVertex), 1u);
}

}  // namespace
}  // namespace morphomap
