#include "morphomap/clusters/zones.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include "morphomap/clusters/nearest_cell.hpp"
#include "morphomap/topology/gmap.hpp"
#include "morphomap/topology/traversal.hpp"

namespace morphomap {

namespace {

std::uint64_t mix(std::uint64_t x) {  // splitmix64's finaliser
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

/// The zone owning `cell`: the largest weight plus noise, its zones visited ascending so that a tie
/// keeps the lowest; kNoCell for a cell in no zone.
std::uint32_t owner_of_cell(const Clusters& clusters, std::span<const glm::vec3> centres,
                            const ZoneIrregularity& irregularity, std::uint32_t c) {
  const bool noisy = irregularity.amplitude > 0.0 && c < centres.size();
  const auto of = clusters.clusters_of_cell(c);
  const auto w = clusters.weights_of_cell(c);
  double best = -std::numeric_limits<double>::infinity();
  std::uint32_t owner = kNoCell;
  for (std::size_t j = 0; j < of.size(); ++j) {
    double v = w.empty() ? 1.0 : w[j];
    if (noisy)
      v += irregularity.amplitude *
           value_noise(glm::dvec3(centres[c]) / irregularity.scale, irregularity.seed, of[j]);
    if (v > best) {
      best = v;
      owner = of[j];
    }
  }
  return owner;
}

/// What one zone's flood needs, reused from zone to zone on the same thread.
struct FloodScratch {
  std::vector<std::uint32_t> stamp;  // per cell id: 1 + the zone that queued it
  std::vector<std::pair<float, std::uint32_t>> heap;
};

}  // namespace

void flood_zones(GMap& map, const FrameView& points, const ZoneOptions& options,
                 Clusters& clusters) {
  const unsigned dim = options.dimension;
  if (dim == 0 || dim > map.dimension())
    throw std::invalid_argument(
        "zones: dimension " + std::to_string(dim) + " is not a cell dimension of this " +
        std::to_string(map.dimension()) + "-map (1.." + std::to_string(map.dimension()) + ")");
  if (options.zone_size == 0) throw std::invalid_argument("zones: zone_size must be at least 1");
  // the cells a border tear reports are numbered now, before the neighbours are: numbering them
  // at the first tear would start a new epoch of the journal, and every cache would recompute
  map.enable_cell_ids(dim - 1);
  std::vector<glm::vec3> centre;
  std::vector<std::uint32_t> adj_offsets, adj;
  cell_centres(map, dim, centre);
  cell_adjacency(map, dim, adj_offsets, adj);
  const std::size_t cells = centre.size();
  std::vector<std::uint8_t> live(cells, 0);
  for (Dart x = 0; x < map.capacity(); ++x)
    if (map.is_alive(x)) live[map.cell_id(dim, x)] = 1;
  std::vector<std::uint32_t> seed;
  nearest_centres(centre, live, points, seed);

  const std::uint32_t n = points.size();
  std::vector<std::vector<std::pair<std::uint32_t, float>>> zone(n);  // (cell, key), then weight
  std::vector<float> radius_of(n, 0.0f);  // the key of the first cell left out, or 0
  tbb::enumerable_thread_specific<FloodScratch> scratch;
  const bool geometric = options.falloff == ZoneFalloff::geometric;
  tbb::parallel_for(
      tbb::blocked_range<std::uint32_t>(0, n, 16), [&](const tbb::blocked_range<std::uint32_t>& r) {
        FloodScratch& s = scratch.local();
        if (s.stamp.size() != cells) s.stamp.assign(cells, 0);
        const auto greater = [](const auto& a, const auto& b) { return a > b; };  // min-heap
        for (std::uint32_t p = r.begin(); p != r.end(); ++p) {
          if (seed[p] == kNoCell) continue;
          const glm::vec3 q = points[p];
          const auto key_of = [&](std::uint32_t c, float parent_key) {
            if (!geometric) return parent_key + 1.0f;
            const glm::vec3 e = centre[c] - q;
            return std::sqrt(e.x * e.x + e.y * e.y + e.z * e.z);
          };
          auto& mine = zone[p];
          auto& heap = s.heap;
          heap.clear();
          const std::uint32_t mark = p + 1;
          heap.emplace_back(geometric ? key_of(seed[p], 0.0f) : 0.0f, seed[p]);
          s.stamp[seed[p]] = mark;
          float last_key = 0.0f;
          while (!heap.empty()) {
            std::pop_heap(heap.begin(), heap.end(), greater);
            const auto [key, c] = heap.back();
            if (mine.size() >= options.zone_size && key > last_key) {
              radius_of[p] = key;
              break;
            }
            heap.pop_back();
            mine.emplace_back(c, key);
            last_key = key;
            for (std::uint32_t j = adj_offsets[c]; j < adj_offsets[c + 1]; ++j) {
              const std::uint32_t m = adj[j];
              if (s.stamp[m] == mark) continue;
              s.stamp[m] = mark;
              heap.emplace_back(key_of(m, key), m);
              std::push_heap(heap.begin(), heap.end(), greater);
            }
          }
          // the stamps of this zone are left behind: the next zone's mark differs
        }
      });

  // cover: a cell no zone reached (far from every point) joins, breadth first, the zone of the
  // covered cell that reaches it first (cells in ascending order, then ring by ring)
  std::vector<std::uint32_t> zone_of(cells, kNoCell);
  std::vector<float> key_of(cells, 0.0f);
  for (std::uint32_t p = 0; p < n; ++p)
    for (const auto& [c, key] : zone[p])
      if (zone_of[c] == kNoCell) {
        zone_of[c] = p;
        key_of[c] = key;
      }
  std::vector<std::uint32_t> queue;
  for (std::uint32_t c = 0; c < cells; ++c)
    if (zone_of[c] != kNoCell) queue.push_back(c);
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const std::uint32_t c = queue[head];
    for (std::uint32_t j = adj_offsets[c]; j < adj_offsets[c + 1]; ++j) {
      const std::uint32_t m = adj[j];
      if (zone_of[m] != kNoCell || !live[m]) continue;
      const std::uint32_t p = zone_of[c];
      zone_of[m] = p;
      const glm::vec3 e = centre[m] - points[p];
      key_of[m] = geometric ? std::sqrt(e.x * e.x + e.y * e.y + e.z * e.z) : key_of[c] + 1.0f;
      zone[p].emplace_back(m, key_of[m]);
      queue.push_back(m);
    }
  }
  tbb::parallel_for(tbb::blocked_range<std::uint32_t>(0, n, 64),
                    [&](const tbb::blocked_range<std::uint32_t>& r) {
                      for (std::uint32_t p = r.begin(); p != r.end(); ++p) {
                        auto& mine = zone[p];
                        float top = 0.0f;
                        for (const auto& member : mine) top = std::max(top, member.second);
                        float radius = std::max(radius_of[p], 1.25f * top);
                        if (radius_of[p] > top) radius = radius_of[p];
                        if (!(radius > 0.0f)) radius = 1.0f;
                        for (auto& member : mine) {
                          const double t = member.second / radius;
                          const double w = (1.0 - t * t) * (1.0 - t * t);
                          member.second = static_cast<float>(std::max(w, 1e-12));
                        }
                        std::sort(mine.begin(), mine.end());
                      }
                    });

  std::vector<std::uint32_t> point_offsets(n + 1), point_list(n), cell_offsets(n + 1, 0), cell_list;
  std::vector<float> weights;
  for (std::uint32_t p = 0; p < n; ++p) {
    point_offsets[p + 1] = p + 1;
    point_list[p] = p;
    for (const auto& [c, w] : zone[p]) {
      cell_list.push_back(c);
      weights.push_back(w);
    }
    cell_offsets[p + 1] = static_cast<std::uint32_t>(cell_list.size());
  }
  clusters.assign(dim, std::move(point_offsets), std::move(point_list), std::move(cell_offsets),
                  std::move(cell_list));
  clusters.set_cell_weights(std::move(weights));
  clusters.bind(map);
  clusters.rebuild_neighbours(map);
}

std::size_t prune_detached_zone_cells(GMap& map, Clusters& clusters) {
  if (clusters.empty()) return 0;
  const unsigned dim = clusters.cell_dimension();
  std::vector<std::uint32_t> adj_offsets, adj;
  cell_adjacency(map, dim, adj_offsets, adj);
  const std::size_t cells = adj_offsets.size() - 1;
  const std::size_t zones = clusters.size();
  std::vector<std::vector<std::uint8_t>> keep(zones);  // per zone, per member: reached
  struct Scratch {
    std::vector<std::uint32_t> in_zone, reached;  // per cell id: 1 + zone
    std::vector<std::uint32_t> queue;
  };
  tbb::enumerable_thread_specific<Scratch> scratch;
  tbb::parallel_for(
      tbb::blocked_range<std::size_t>(0, zones, 16), [&](const tbb::blocked_range<std::size_t>& r) {
        Scratch& s = scratch.local();
        if (s.in_zone.size() != cells) {
          s.in_zone.assign(cells, 0);
          s.reached.assign(cells, 0);
        }
        for (std::size_t k = r.begin(); k != r.end(); ++k) {
          const auto mine = clusters.cells(k);
          const auto w = clusters.cell_weights(k);
          keep[k].assign(mine.size(), 0);
          if (mine.empty()) continue;
          const auto mark = static_cast<std::uint32_t>(k + 1);
          std::size_t seed = 0;
          for (std::size_t i = 0; i < mine.size(); ++i) {
            if (mine[i] < cells) s.in_zone[mine[i]] = mark;
            if (!w.empty() && (w[i] > w[seed] || (w[i] == w[seed] && mine[i] < mine[seed])))
              seed = i;
            if (w.empty() && mine[i] < mine[seed]) seed = i;
          }
          s.queue.clear();
          if (mine[seed] < cells) {
            s.queue.push_back(mine[seed]);
            s.reached[mine[seed]] = mark;
          }
          for (std::size_t head = 0; head < s.queue.size(); ++head) {
            const std::uint32_t c = s.queue[head];
            for (std::uint32_t j = adj_offsets[c]; j < adj_offsets[c + 1]; ++j) {
              const std::uint32_t m = adj[j];
              if (s.in_zone[m] != mark || s.reached[m] == mark) continue;
              s.reached[m] = mark;
              s.queue.push_back(m);
            }
          }
          for (std::size_t i = 0; i < mine.size(); ++i)
            keep[k][i] = mine[i] < cells && s.reached[mine[i]] == mark;
        }
      });
  std::size_t dropped = 0;
  for (const auto& k : keep) dropped += static_cast<std::size_t>(std::count(k.begin(), k.end(), 0));
  if (dropped == 0) return 0;
  const bool weighted = clusters.has_cell_weights();
  std::vector<std::uint32_t> point_offsets(zones + 1, 0), point_list, cell_offsets(zones + 1, 0),
      cell_list;
  std::vector<float> weights;
  for (std::size_t k = 0; k < zones; ++k) {
    const auto pts = clusters.points(k);
    point_list.insert(point_list.end(), pts.begin(), pts.end());
    point_offsets[k + 1] = static_cast<std::uint32_t>(point_list.size());
    const auto mine = clusters.cells(k);
    const auto w = clusters.cell_weights(k);
    for (std::size_t i = 0; i < mine.size(); ++i) {
      if (!keep[k][i]) continue;
      cell_list.push_back(mine[i]);
      if (weighted) weights.push_back(w[i]);
    }
    cell_offsets[k + 1] = static_cast<std::uint32_t>(cell_list.size());
  }
  clusters.assign(dim, std::move(point_offsets), std::move(point_list), std::move(cell_offsets),
                  std::move(cell_list));
  if (weighted) clusters.set_cell_weights(std::move(weights));
  return dropped;
}

double value_noise(const glm::dvec3& x, std::uint64_t seed, std::uint64_t salt) {
  const double fx = std::floor(x.x), fy = std::floor(x.y), fz = std::floor(x.z);
  const auto ix = static_cast<std::int64_t>(fx), iy = static_cast<std::int64_t>(fy),
             iz = static_cast<std::int64_t>(fz);
  const auto smooth = [](double t) { return t * t * (3.0 - 2.0 * t); };
  const double tx = smooth(x.x - fx), ty = smooth(x.y - fy), tz = smooth(x.z - fz);
  const std::uint64_t base = mix(seed ^ mix(salt));
  const auto lattice = [&](std::int64_t i, std::int64_t j, std::int64_t k) {
    const std::uint64_t h = mix(base ^ mix(static_cast<std::uint64_t>(i) * 0x8da6b343u ^
                                           static_cast<std::uint64_t>(j) * 0xd8163841u ^
                                           static_cast<std::uint64_t>(k) * 0xcb1ab31fu));
    return static_cast<double>(h >> 11) * (2.0 / 9007199254740992.0) - 1.0;  // [-1, 1)
  };
  double v = 0.0;
  for (int c = 0; c < 8; ++c) {
    const int bx = c & 1, by = (c >> 1) & 1, bz = (c >> 2) & 1;
    const double w = (bx ? tx : 1.0 - tx) * (by ? ty : 1.0 - ty) * (bz ? tz : 1.0 - tz);
    v += w * lattice(ix + bx, iy + by, iz + bz);
  }
  return v;
}

void zone_owners(const Clusters& clusters, std::span<const glm::vec3> centres,
                 const ZoneIrregularity& irregularity, std::vector<std::uint32_t>& owner) {
  const std::size_t cells = clusters.cell_index_size();
  owner.assign(cells, kNoCell);
  if (irregularity.amplitude > 0.0 && !(irregularity.scale > 0.0))
    throw std::invalid_argument("zones: the irregularity scale must be > 0");
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, cells, 4096),
                    [&](const tbb::blocked_range<std::size_t>& r) {
                      for (std::size_t c = r.begin(); c != r.end(); ++c)
                        owner[c] = owner_of_cell(clusters, centres, irregularity,
                                                 static_cast<std::uint32_t>(c));
                    });
}

}  // namespace morphomap

namespace morphomap {

void zone_owners_of_cells(const Clusters& clusters, std::span<const glm::vec3> centres,
                          const ZoneIrregularity& irregularity,
                          std::span<const ClusterCell> changed, std::vector<std::uint32_t>& owner) {
  for (const ClusterCell& m : changed)
    if (m.cell < owner.size())
      owner[m.cell] = owner_of_cell(clusters, centres, irregularity, m.cell);
}

}  // namespace morphomap
