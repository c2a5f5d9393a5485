// @helpers
#include <limits>

// @members
std::vector<glm::vec3> centre_;

// @process
const unsigned dim =
    param.dimension < 0 ? gmap.dimension() : static_cast<unsigned>(param.dimension);
if (dim > gmap.dimension() || dim == 0)
  throw ComponentError("dimension " + std::to_string(dim) + " is not a cell dimension of this " +
                       std::to_string(gmap.dimension()) + "-map (1.." +
                       std::to_string(gmap.dimension()) + ")");
const long long f = param.frame < 0 ? frame.first : param.frame;
if (f < 0 || f >= static_cast<long long>(motion.frames()))
  throw ComponentError("frame " + std::to_string(f) + " is not in the motion (" +
                       std::to_string(motion.frames()) + " frames)");
const FrameView points = motion.frame(static_cast<std::uint32_t>(f));
if (points.empty()) throw ComponentError("the motion has no points");
cell_centres(gmap, dim, centre_);
const std::uint32_t n = points.size();
// per point: the cells that chose it (counting sort into CSR)
std::vector<std::uint32_t> choice;
std::vector<std::uint32_t> count(std::size_t{n} + 1, 0);
std::vector<std::uint32_t> cells_in_order;
foreach_cell(gmap, dim, [&](Dart x) {
  const std::uint32_t c = gmap.cell_id(dim, x);
  float best = std::numeric_limits<float>::infinity();
  std::uint32_t nearest = 0;
  for (std::uint32_t p = 0; p < n; ++p) {
    const glm::vec3 e = points[p] - centre_[c];
    const float d2 = e.x * e.x + e.y * e.y + e.z * e.z;
    if (d2 < best) {
      best = d2;
      nearest = p;
    }
  }
  cells_in_order.push_back(c);
  choice.push_back(nearest);
  ++count[nearest + 1];
});
std::vector<std::uint32_t> point_offsets{0}, point_list, cell_offsets{0},
    cell_list(cells_in_order.size());
std::vector<std::uint32_t> start(n, 0);
std::uint32_t running = 0;
for (std::uint32_t p = 0; p < n; ++p) {
  start[p] = running;
  running += count[p + 1];
  if (count[p + 1] == 0) continue;
  point_list.push_back(p);
  point_offsets.push_back(static_cast<std::uint32_t>(point_list.size()));
  cell_offsets.push_back(running);
}
for (std::size_t i = 0; i < cells_in_order.size(); ++i)
  cell_list[start[choice[i]]++] = cells_in_order[i];
clusters.assign(dim, std::move(point_offsets), std::move(point_list), std::move(cell_offsets),
                std::move(cell_list));
clusters.bind(gmap);
clusters.rebuild_neighbours(gmap);
neighbour_point_pairs(clusters, out.neighbour_pairs);

// @stateless
// centre_ is scratch, refilled by every run.
