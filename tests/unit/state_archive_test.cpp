// The checkpoint archive (component/state_archive.hpp) and the clusters in it: what is written
// reads back equal, and a truncated archive is refused with the byte offset, never read past.
#include <deque>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "morphomap/clusters/clusters_archive.hpp"
#include "morphomap/component/ports.hpp"
#include "morphomap/topology/grid_builders.hpp"

namespace morphomap {
namespace {

TEST(StateArchive, ValuesReadBackInOrder) {
  StateWriter w;
  w.write(std::int64_t{-7});
  w.write(true);
  w.write(glm::vec3(1.5f, -2.0f, 3.25f));
  w.write(std::string("lips"));
  w.write(std::vector<std::uint32_t>{4, 5, 6});
  w.write(std::deque<std::int64_t>{9, 8});
  w.write(std::vector<std::string>{"a", "", "bc"});
  w.write(PointPairs{{1, 2}, {3, 4}});
  StateReader r(w.bytes());
  EXPECT_EQ(r.read<std::int64_t>(), -7);
  EXPECT_TRUE(r.read<bool>());
  EXPECT_EQ(r.read<glm::vec3>(), glm::vec3(1.5f, -2.0f, 3.25f));
  EXPECT_EQ(r.read<std::string>(), "lips");
  EXPECT_EQ(r.read<std::vector<std::uint32_t>>(), (std::vector<std::uint32_t>{4, 5, 6}));
  EXPECT_EQ(r.read<std::deque<std::int64_t>>(), (std::deque<std::int64_t>{9, 8}));
  EXPECT_EQ(r.read<std::vector<std::string>>(), (std::vector<std::string>{"a", "", "bc"}));
  EXPECT_EQ(r.read<PointPairs>(), (PointPairs{{1, 2}, {3, 4}}));
  EXPECT_TRUE(r.at_end());
}

TEST(StateArchive, EveryTruncationIsRefusedWithItsOffset) {
  StateWriter w;
  w.write(std::vector<double>{1.0, 2.0, 3.0});
  w.write(std::string("tail"));
  for (std::size_t cut = 0; cut < w.bytes().size(); ++cut) {
    StateReader r(std::string_view(w.bytes()).substr(0, cut), "cut");
    try {
      r.read<std::vector<double>>();
      r.read<std::string>();
      FAIL() << "a cut at " << cut << " read through";
    } catch (const SerializationError& e) {
      EXPECT_LE(e.offset(), cut);
      EXPECT_THAT(e.what(), ::testing::HasSubstr("cut: "));
    }
  }
}

TEST(ClustersArchive, MembershipsWeightsNeighboursAndRevisionComeBack) {
  GMap map = make_quad_grid(3, 2);
  Clusters c;
  // two clusters of three faces each, the left and right halves, with weights
  c.assign(2, {0, 2, 4}, {0, 1, 2, 3}, {0, 3, 6}, {0, 1, 3, 2, 4, 5});
  c.set_cell_weights({1.0f, 0.5f, 0.25f, 1.0f, 2.0f, 0.75f});
  c.bind(map);
  c.rebuild_neighbours(map);
  StateWriter w;
  ClustersArchive::save(c, w);
  Clusters back;
  StateReader r(w.bytes());
  ClustersArchive::load(back, r);
  EXPECT_TRUE(r.at_end());
  ASSERT_EQ(back.size(), c.size());
  EXPECT_EQ(back.revision(), c.revision());
  EXPECT_EQ(back.cell_dimension(), 2u);
  for (std::size_t k = 0; k < c.size(); ++k) {
    EXPECT_TRUE(std::ranges::equal(back.points(k), c.points(k)));
    EXPECT_TRUE(std::ranges::equal(back.cells(k), c.cells(k)));
    EXPECT_TRUE(std::ranges::equal(back.cell_weights(k), c.cell_weights(k)));
  }
  EXPECT_TRUE(std::ranges::equal(back.neighbours(), c.neighbours()));
  // the inverse indices are rebuilt, not saved
  for (std::uint32_t cell = 0; cell < 6; ++cell)
    EXPECT_TRUE(std::ranges::equal(back.clusters_of_cell(cell), c.clusters_of_cell(cell))) << cell;
}

TEST(ClustersArchive, ClustersWithoutWeightsComeBackWithout) {
  // the empty weight list is the flag: an unweighted clustering must not come back with weights
  // of 1 (cell_weight() answers 1 for members either way, has_cell_weights() tells them apart)
  Clusters c;
  c.assign(2, {0, 1, 2}, {0, 1}, {0, 2, 4}, {0, 1, 2, 3});
  StateWriter w;
  ClustersArchive::save(c, w);
  Clusters back;
  back.assign(2, {0, 1}, {0}, {0, 1}, {0});
  back.set_cell_weights({3.0f});  // a stale weighted state the load must replace
  StateReader r(w.bytes());
  ClustersArchive::load(back, r);
  EXPECT_TRUE(r.at_end());
  EXPECT_FALSE(back.has_cell_weights());
  EXPECT_EQ(back.size(), 2u);
}

TEST(ClustersArchive, WeightsOfAnotherCountAreRefused) {
  Clusters c;
  c.assign(2, {0, 1}, {0}, {0, 2}, {0, 1});
  c.set_cell_weights({0.5f, 0.25f});
  StateWriter w;
  ClustersArchive::save(c, w);
  const std::string bytes = w.bytes();
  // rewrite with one weight only: same fields, weights of the wrong count
  StateWriter bad;
  bad.write(2u);
  bad.write(c.revision());
  bad.write(std::vector<std::uint32_t>{0, 1});
  bad.write(std::vector<std::uint32_t>{0});
  bad.write(std::vector<std::uint32_t>{0, 2});
  bad.write(std::vector<std::uint32_t>{0, 1});
  bad.write(std::vector<ClusterPair>{});
  bad.write(std::vector<float>{0.5f});
  Clusters back;
  StateReader r(bad.bytes(), "bad");
  EXPECT_THROW(ClustersArchive::load(back, r), SerializationError);
  // and the well-formed one loads
  StateReader good(bytes);
  EXPECT_NO_THROW(ClustersArchive::load(back, good));
  EXPECT_TRUE(back.has_cell_weights());
}

TEST(ClustersArchive, InconsistentOffsetsAreRefused) {
  StateWriter w;
  w.write(2u);
  w.write(std::uint64_t{1});
  w.write(std::vector<std::uint32_t>{0, 5});  // five points promised
  w.write(std::vector<std::uint32_t>{0});     // one given
  w.write(std::vector<std::uint32_t>{0, 0});
  w.write(std::vector<std::uint32_t>{});
  w.write(std::vector<ClusterPair>{});
  w.write(std::vector<float>{});
  Clusters c;
  StateReader r(w.bytes(), "bad");
  EXPECT_THROW(ClustersArchive::load(c, r), SerializationError);
}

}  // namespace
}  // namespace morphomap
