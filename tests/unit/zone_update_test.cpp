// Zones updated locally after tears (ZoneUpdate, Clusters::drop_memberships, the neighbours, the
// vertex table of the zone animators, the owners of core.ZoneBorder) against the same state
// recomputed from scratch, over several tearing frames of a quad grid covered by overlapping
// zones; and the zones and the vertex table the same with one thread and with two.
#include <algorithm>
#include <map>
#include <utility>
#include <vector>

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include "morphomap/clusters/vertex_zones.hpp"
#include "morphomap/clusters/zones.hpp"
#include "morphomap/topology/grid_builders.hpp"

namespace morphomap {
namespace {

constexpr unsigned kSide = 48;   // quads a side
constexpr unsigned kPoints = 6;  // points a side

struct Scene {
  GMap map;
  std::vector<float> coords;
  Clusters zones;
};

Scene make_scene() {
  Scene s{make_quad_grid(kSide, kSide), {}, {}};
  for (unsigned y = 0; y < kPoints; ++y)
    for (unsigned x = 0; x < kPoints; ++x)
      s.coords.insert(s.coords.end(),
                      {(x + 0.5f) * kSide / kPoints, (y + 0.5f) * kSide / kPoints, 0.0f});
  ZoneOptions options;
  options.zone_size = 4 * kSide * kSide / (kPoints * kPoints);
  flood_zones(s.map, FrameView(s.coords.data(), kPoints * kPoints, 3), options, s.zones);
  return s;
}

/// The darts sewing a face whose centre is left of `x` to one right of it, for y in [y0, y1).
std::vector<Dart> cut(GMap& map, float x, float y0, float y1) {
  std::vector<glm::vec3> centre;
  cell_centres(map, 2, centre);
  std::vector<Dart> out;
  for (Dart d = 0; d < map.capacity(); ++d) {
    if (!map.is_alive(d) || map.is_free(2, d)) continue;
    const glm::vec3 a = centre[map.cell_id(2, d)], b = centre[map.cell_id(2, map.alpha(2, d))];
    if (a.x < x && b.x > x && a.y >= y0 && a.y < y1) out.push_back(d);
  }
  return out;
}

/// The tearing frames: a ragged vertical cut in three steps (the last separates the halves),
/// then a horizontal slit on the left.
std::vector<std::vector<Dart>> tear_frames(GMap& map) {
  std::vector<std::vector<Dart>> frames;
  frames.push_back(cut(map, 23.0f, 0.0f, 16.0f));
  frames.push_back(cut(map, 25.0f, 16.0f, 32.0f));
  frames.push_back(cut(map, 23.0f, 32.0f, 48.0f));
  std::vector<Dart> slit;
  std::vector<glm::vec3> centre;
  cell_centres(map, 2, centre);
  for (Dart d = 0; d < map.capacity(); ++d) {
    if (!map.is_alive(d) || map.is_free(2, d)) continue;
    const glm::vec3 a = centre[map.cell_id(2, d)], b = centre[map.cell_id(2, map.alpha(2, d))];
    if (a.y < 20.0f && b.y > 20.0f && a.x < 18.0f) slit.push_back(d);
  }
  frames.push_back(slit);
  return frames;
}

void unsew_all(GMap& map, const std::vector<Dart>& darts) {
  for (const Dart d : darts)
    if (map.is_alive(d) && !map.is_free(2, d)) map.unsew(2, d);
}

void expect_same_zones(const Clusters& local, const Clusters& full) {
  ASSERT_EQ(local.size(), full.size());
  for (std::size_t k = 0; k < local.size(); ++k) {
    const auto a = local.cells(k), b = full.cells(k);
    ASSERT_EQ(std::vector<std::uint32_t>(a.begin(), a.end()),
              std::vector<std::uint32_t>(b.begin(), b.end()))
        << "zone " << k;
    const auto wa = local.cell_weights(k), wb = full.cell_weights(k);
    EXPECT_EQ(std::vector<float>(wa.begin(), wa.end()), std::vector<float>(wb.begin(), wb.end()));
  }
  for (std::uint32_t c = 0; c < full.cell_index_size(); ++c) {
    const auto a = local.clusters_of_cell(c), b = full.clusters_of_cell(c);
    ASSERT_EQ(std::vector<std::uint32_t>(a.begin(), a.end()),
              std::vector<std::uint32_t>(b.begin(), b.end()))
        << "cell " << c;
    const auto wa = local.weights_of_cell(c), wb = full.weights_of_cell(c);
    EXPECT_EQ(std::vector<float>(wa.begin(), wa.end()), std::vector<float>(wb.begin(), wb.end()));
  }
  const auto na = local.neighbours(), nb = full.neighbours();
  EXPECT_EQ(std::vector<ClusterPair>(na.begin(), na.end()),
            std::vector<ClusterPair>(nb.begin(), nb.end()));
}

using VertexTable = std::map<std::uint32_t, std::vector<std::pair<std::uint32_t, float>>>;

VertexTable table_of(const VertexZones& v) {
  VertexTable t;
  for (std::size_t i = 0; i < v.vertex_count(); ++i) {
    auto& row = t[v.vertex(i)];
    EXPECT_TRUE(row.empty()) << "vertex " << v.vertex(i) << " has two entries";
    for (std::size_t j = 0; j < v.clusters(i).size(); ++j)
      row.emplace_back(v.clusters(i)[j], v.weights(i)[j]);
  }
  return t;
}

TEST(ZoneUpdate, EveryTearingFrameGivesTheZonesNeighboursAndVertexTableOfAFullRecomputation) {
  Scene s = make_scene();
  ZoneUpdate update;
  VertexZones vertices;
  vertices.update(s.map, s.zones);
  const auto frames = tear_frames(s.map);
  std::size_t dropped_total = 0;
  for (std::size_t f = 0; f < frames.size(); ++f) {
    SCOPED_TRACE("frame " + std::to_string(f));
    ASSERT_FALSE(frames[f].empty());
    unsew_all(s.map, frames[f]);
    // from scratch: a copy of the map (a journal of its own) and of the clusters, pruned fully
    GMap copy = s.map;
    Clusters full = s.zones;
    full.adopt_split_cells(copy);
    const std::size_t dropped_full = prune_detached_zone_cells(copy, full);
    full.rebuild_neighbours(copy);
    const std::size_t dropped = update.apply(s.map, s.zones);
    EXPECT_EQ(update.last_was_full(), f == 0);  // the first update prunes every zone
    EXPECT_EQ(dropped, dropped_full);
    expect_same_zones(s.zones, full);
    if (f > 0) {
      EXPECT_FALSE(s.zones.last_neighbours_were_full());
      EXPECT_LT(update.walked_zones().size(), s.zones.size());
    }
    EXPECT_TRUE(vertices.update(s.map, s.zones));
    EXPECT_FALSE(vertices.last_update_was_full());  // the zones were dropped in place
    VertexZones scratch;
    scratch.update(copy, full);
    EXPECT_EQ(table_of(vertices), table_of(scratch));
    dropped_total += dropped;
  }
  EXPECT_GT(dropped_total, 0u);  // the cut separated zones
}

TEST(ZoneUpdate, DroppedOwnersAreThoseOfAllOwnersRecomputed) {
  Scene s = make_scene();
  std::vector<glm::vec3> centre;
  cell_centres(s.map, 2, centre);
  ZoneIrregularity noise{0.3, 4.0, 5};
  std::vector<std::uint32_t> owner;
  zone_owners(s.zones, centre, noise, owner);
  ZoneUpdate update;
  update.apply(s.map, s.zones);
  for (const auto& frame : tear_frames(s.map)) {
    const std::uint64_t before = s.zones.membership_revision();
    unsew_all(s.map, frame);
    update.apply(s.map, s.zones);
    const auto dropped = s.zones.dropped_since(before);
    ASSERT_TRUE(dropped.has_value());
    zone_owners_of_cells(s.zones, centre, noise, *dropped, owner);
    std::vector<std::uint32_t> all;
    zone_owners(s.zones, centre, noise, all);
    EXPECT_EQ(owner, all);
  }
}

TEST(ZoneUpdate, OneThreadAndTwoThreadsGiveTheSameZonesAndVertexTable) {
  const auto run = [](int threads) {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
    Scene s = make_scene();
    ZoneUpdate update;
    VertexZones vertices;
    vertices.update(s.map, s.zones);
    for (const auto& frame : tear_frames(s.map)) {
      unsew_all(s.map, frame);
      update.apply(s.map, s.zones);
      vertices.update(s.map, s.zones);
    }
    return std::pair{s.zones, table_of(vertices)};
  };
  const auto one = run(1), two = run(2);
  expect_same_zones(one.first, two.first);
  EXPECT_EQ(one.second, two.second);
}

}  // namespace
}  // namespace morphomap
