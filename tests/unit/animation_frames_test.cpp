// The common start of the cluster animators and the pair sensors (component/animation_frames.hpp)
// and the candidate pairs they derive from the clusters (clusters/candidate_pairs.hpp).
#include <algorithm>
#include <string>

#include <gtest/gtest.h>

#include "morphomap/clusters/candidate_pairs.hpp"
#include "morphomap/component/animation_frames.hpp"
#include "morphomap/topology/grid_builders.hpp"

namespace morphomap {
namespace {

/// Two points over three frames; point p is at (f, p, 0) at frame f, so a view tells its frame.
AnimationFunctionsSet three_frames() {
  MotionInfo info;
  info.points = 2;
  info.frames = 3;
  AnimationFunctionsSet afs(info);
  for (std::uint32_t f = 0; f < 3; ++f)
    for (std::uint32_t p = 0; p < 2; ++p)
      afs.set_point(f, p, glm::vec3(static_cast<float>(f), static_cast<float>(p), 0.0f));
  return afs;
}

std::string message_of(const auto& call) {
  try {
    call();
  } catch (const ComponentError& e) {
    return e.what();
  }
  return "(nothing thrown)";
}

TEST(RestAndCurrentFrames, MinusOneIsTheRunsFirstFrameAndEachViewIsItsFrame) {
  const AnimationFunctionsSet afs = three_frames();
  FrameClock clock;
  clock.first = 1;
  clock.current = 2;
  const RestAndCurrentFrames at = rest_and_current_frames(afs, clock, -1);
  EXPECT_EQ(at.rest[0].x, 1.0f);  // the run's first frame
  EXPECT_EQ(at.now[0].x, 2.0f);
  EXPECT_EQ(rest_and_current_frames(afs, clock, 0).rest[0].x, 0.0f);
}

TEST(RestAndCurrentFrames, AFrameOutsideTheMotionIsRefusedNamingBothFrames) {
  const AnimationFunctionsSet afs = three_frames();
  FrameClock clock;
  clock.current = 3;
  EXPECT_EQ(message_of([&] { rest_and_current_frames(afs, clock, 0); }),
            "frames 0 (rest) and 3 must be in the motion (3 frames)");
  clock.current = 1;
  EXPECT_EQ(message_of([&] { rest_and_current_frames(afs, clock, 7); }),
            "frames 7 (rest) and 1 must be in the motion (3 frames)");
}

TEST(ClusteringParams, DefaultsAreTheMapsDimensionAndTheRunsFirstFrame) {
  const GMap map = make_quad_grid(2, 1);
  EXPECT_EQ(clustered_cell_dimension(map, -1), 2u);
  EXPECT_EQ(clustered_cell_dimension(map, 1), 1u);
  EXPECT_EQ(message_of([&] { clustered_cell_dimension(map, 0); }),
            "dimension 0 is not a cell dimension of this 2-map (1..2)");
  EXPECT_EQ(message_of([&] { clustered_cell_dimension(map, 3); }),
            "dimension 3 is not a cell dimension of this 2-map (1..2)");
  const AnimationFunctionsSet afs = three_frames();
  FrameClock clock;
  clock.first = 1;
  EXPECT_EQ(clustering_frame(afs, clock, -1), 1);
  EXPECT_EQ(clustering_frame(afs, clock, 2), 2);
  EXPECT_EQ(message_of([&] { clustering_frame(afs, clock, 3); }),
            "frame 3 is not in the motion (3 frames)");
}

TEST(CheckPairInMotion, APairPastTheLastPointIsRefusedByName) {
  EXPECT_NO_THROW(check_pair_in_motion({0, 1}, 2));
  EXPECT_EQ(message_of([] {
              check_pair_in_motion({1, 2}, 2);
            }),
            "pair (1, 2) names a point past the 2 points of the motion");
  EXPECT_EQ(message_of([] {
              check_pair_in_motion({5, 0}, 2);
            }),
            "pair (5, 0) names a point past the 2 points of the motion");
}

TEST(AnimationFrames, WithoutClustersItSaysWhichLineMakesThem) {
  const AnimationFunctionsSet afs = three_frames();
  GMap map = make_quad_grid(2, 1);
  const Clusters none;
  EXPECT_EQ(message_of([&] { animation_frames(map, none, afs, FrameClock{}, -1); }),
            "there are no clusters: run a global clusterer in initial_clustering");
  EXPECT_FALSE(map.has_attribute(kVertex, "rest_position"));  // nothing half-done
}

TEST(AnimationFrames, RestPositionsAreTakenOnceAndThenKept) {
  const AnimationFunctionsSet afs = three_frames();
  GMap map = make_quad_grid(2, 1);
  Clusters clusters;
  clusters.assign(2, {0, 1}, {0}, {0, 1}, {0});
  const std::vector<glm::vec3> initial =
      map.attribute<glm::vec3>(kVertex, kPositionAttribute).column().values();
  AnimationFrames at = animation_frames(map, clusters, afs, FrameClock{}, -1);
  ASSERT_EQ(at.position.size(), initial.size());
  EXPECT_TRUE(std::ranges::equal(at.rest_position, initial));
  // an animator moves the vertices; the next frame's rest positions are still the first ones
  for (glm::vec3& p : at.position) p += glm::vec3(1.0f);
  at = animation_frames(map, clusters, afs, FrameClock{}, -1);
  EXPECT_TRUE(std::ranges::equal(at.rest_position, initial));
  EXPECT_FALSE(std::ranges::equal(at.position, initial));
}

TEST(ClusterCandidatePairs, GivenPairsWinAndTheDerivedOnesFollowTheRevision) {
  Clusters clusters;
  // clusters {point 0; face 0} and {point 1; face 1} of a 2 x 1 grid: neighbours through the edge
  GMap map = make_quad_grid(2, 1);
  clusters.assign(2, {0, 1, 2}, {0, 1}, {0, 1, 2}, {0, 1});
  clusters.bind(map);
  clusters.rebuild_neighbours(map);
  ClusterCandidatePairs candidates;
  const PointPairs given{{3, 4}};
  EXPECT_EQ(candidates.choose(clusters, given), given);
  EXPECT_EQ(candidates.choose(clusters, {}), (PointPairs{{0, 1}}));
  // new clusters with no neighbours: a new revision, so the pairs are derived again
  clusters.assign(2, {0, 1, 2}, {0, 1}, {0, 1, 2}, {0, 1});
  EXPECT_TRUE(candidates.choose(clusters, {}).empty());
}

}  // namespace
}  // namespace morphomap
