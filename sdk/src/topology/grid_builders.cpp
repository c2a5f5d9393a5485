#include "morphomap/topology/grid_builders.hpp"

#include <array>
#include <limits>
#include <stdexcept>

#include <tbb/parallel_for.h>

namespace morphomap {

namespace {

constexpr std::uint32_t kUnused = std::numeric_limits<std::uint32_t>::max();

// --- quads -------------------------------------------------------------------------------
// Within a quad, edge e (0 bottom, 1 right, 2 top, 3 left) runs from corner e to corner e+1 and
// holds darts 2e (at corner e) and 2e+1 (at corner e+1).

void check_grid_size(std::size_t cells, std::size_t darts_per_cell) {
  if (cells == 0) throw std::invalid_argument("a grid needs at least one cell in every direction");
  if (cells > (std::numeric_limits<Dart>::max() - 1) / darts_per_cell)
    throw std::length_error("grid of " + std::to_string(cells) + " cells exceeds 2^32 darts");
}

// --- hexahedra ----------------------------------------------------------------------------
// Local corner c = bx + 2 by + 4 bz. Face f is the 4-cycle kHexFace[f]; dart 8f + 2e + s sits at
// corner kHexFace[f][(e + s) % 4] on the edge {kHexFace[f][e], kHexFace[f][e + 1]}.
constexpr std::array<std::array<unsigned, 4>, 6> kHexFace{{
    {0, 4, 6, 2},  // -x
    {1, 3, 7, 5},  // +x
    {0, 1, 5, 4},  // -y
    {2, 6, 7, 3},  // +y
    {0, 2, 3, 1},  // -z
    {4, 5, 7, 6},  // +z
}};

struct HexTemplate {
  std::array<unsigned, 48> corner{};  // local corner of each dart
  std::array<unsigned, 48> alpha2{};  // partner inside the hexahedron
  // alpha3 towards the +x/+y/+z neighbour: for darts of face 2k+1, the dart of the neighbour's
  // face 2k it meets (the reverse pairing follows by symmetry).
  std::array<unsigned, 48> alpha3_up{};
};

HexTemplate make_hex_template() {
  HexTemplate t;
  auto other_end = [](unsigned dart) {
    const unsigned f = dart / 8, e = (dart % 8) / 2, s = dart % 2;
    return kHexFace[f][(e + 1 - s) % 4];
  };
  for (unsigned d = 0; d < 48; ++d) {
    const unsigned f = d / 8, e = (d % 8) / 2, s = d % 2;
    t.corner[d] = kHexFace[f][(e + s) % 4];
  }
  for (unsigned d = 0; d < 48; ++d) {
    for (unsigned o = 0; o < 48; ++o)
      if (o / 8 != d / 8 && t.corner[o] == t.corner[d] && other_end(o) == other_end(d)) t.alpha2[d] = o;
  }
  for (unsigned axis = 0; axis < 3; ++axis) {
    const unsigned bit = 1u << axis;
    for (unsigned d = 8 * (2 * axis + 1); d < 8 * (2 * axis + 2); ++d) {
      // the neighbour's corner is ours minus the axis bit
      for (unsigned o = 8 * (2 * axis); o < 8 * (2 * axis + 1); ++o)
        if (t.corner[o] == (t.corner[d] & ~bit) && other_end(o) == (other_end(d) & ~bit)) t.alpha3_up[d] = o;
    }
  }
  return t;
}

}  // namespace

GMap make_quad_grid(unsigned width, unsigned height) {
  QuadGridOptions o;
  o.width = width;
  o.height = height;
  return make_quad_grid(o);
}

GMap make_quad_grid(const QuadGridOptions& options) {
  const std::size_t W = options.width, H = options.height;
  check_grid_size(W * H, 8);
  GMap map(2);
  map.append_darts(8 * W * H, /*free_darts=*/false);  // every entry is written below
  auto a0 = map.alpha_array_for_building(0);
  auto a1 = map.alpha_array_for_building(1);
  auto a2 = map.alpha_array_for_building(2);
  auto& vertex = map.cell_ids_for_building(kVertex);
  const std::size_t row = W + 1;
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, H), [&](const tbb::blocked_range<std::size_t>& ys) {
    for (std::size_t y = ys.begin(); y != ys.end(); ++y)
      for (std::size_t x = 0; x < W; ++x) {
        const auto q = static_cast<Dart>(y * W + x);
        const Dart base = 8 * q;
        // alpha_0 pairs the two darts of an edge, alpha_1 the two darts at a corner
        for (unsigned e = 0; e < 4; ++e) {
          a0[base + 2 * e] = base + 2 * e + 1;
          a0[base + 2 * e + 1] = base + 2 * e;
          a1[base + 2 * e + 1] = base + 2 * ((e + 1) & 3);
          a1[base + 2 * ((e + 1) & 3)] = base + 2 * e + 1;
        }
        // alpha_2 across each edge to the neighbour's opposite edge (e + 2), reversed; free on the border
        const Dart below = y > 0 ? 8 * (q - static_cast<Dart>(W)) : kNoDart;
        const Dart right = x + 1 < W ? 8 * (q + 1) : kNoDart;
        const Dart above = y + 1 < H ? 8 * (q + static_cast<Dart>(W)) : kNoDart;
        const Dart left = x > 0 ? 8 * (q - 1) : kNoDart;
        a2[base + 0] = below != kNoDart ? below + 5 : base + 0;
        a2[base + 1] = below != kNoDart ? below + 4 : base + 1;
        a2[base + 2] = right != kNoDart ? right + 7 : base + 2;
        a2[base + 3] = right != kNoDart ? right + 6 : base + 3;
        a2[base + 4] = above != kNoDart ? above + 1 : base + 4;
        a2[base + 5] = above != kNoDart ? above + 0 : base + 5;
        a2[base + 6] = left != kNoDart ? left + 3 : base + 6;
        a2[base + 7] = left != kNoDart ? left + 2 : base + 7;
        // dart 2e + s sits at corner (e + s) % 4: corners (x, y), (x+1, y), (x+1, y+1), (x, y+1)
        const auto v0 = static_cast<std::uint32_t>(y * row + x);
        const std::uint32_t c[4] = {v0, v0 + 1, v0 + 1 + static_cast<std::uint32_t>(row), v0 + static_cast<std::uint32_t>(row)};
        for (unsigned k = 0; k < 8; ++k) vertex[base + k] = c[((k >> 1) + (k & 1)) & 3];
      }
  });
  map.adopt_cell_ids(kVertex, row * (H + 1));
  auto position = map.add_attribute<glm::vec3>(kVertex, kPositionAttribute);
  auto& p = position.column().values();
  for (std::size_t j = 0; j <= H; ++j)
    for (std::size_t i = 0; i < row; ++i)
      p[j * row + i] = options.origin + glm::vec3(static_cast<float>(i) * options.cell_size.x,
                                                  static_cast<float>(j) * options.cell_size.y, 0.0f);
  return map;
}

GMap make_hex_grid(unsigned width, unsigned height, unsigned depth) {
  HexGridOptions o;
  o.width = width;
  o.height = height;
  o.depth = depth;
  return make_hex_grid(o);
}

GMap make_hex_grid(const HexGridOptions& options) {
  const std::size_t W = options.width, H = options.height, D = options.depth;
  const std::size_t voxels = W * H * D;
  check_grid_size(voxels, 48);
  if (!options.occupied.empty() && options.occupied.size() != voxels)
    throw std::invalid_argument("hex grid: " + std::to_string(options.occupied.size()) +
                                " occupancy flags for " + std::to_string(voxels) + " voxels");
  const bool all = options.occupied.empty();
  auto occupied = [&](std::size_t v) { return all || options.occupied[v] != 0; };

  // hexahedron number of each occupied voxel, vertex number of each used grid point
  std::vector<std::uint32_t> hex_of(voxels, kUnused);
  const std::size_t VX = W + 1, VY = H + 1;
  std::vector<std::uint32_t> vertex_of(VX * VY * (D + 1), kUnused);
  std::uint32_t hexes = 0, vertices = 0;
  for (std::size_t v = 0; v < voxels; ++v) {
    if (!occupied(v)) continue;
    hex_of[v] = hexes++;
    const std::size_t x = v % W, y = (v / W) % H, z = v / (W * H);
    for (unsigned c = 0; c < 8; ++c) {
      const std::size_t g = (x + (c & 1)) + VX * ((y + ((c >> 1) & 1)) + VY * (z + ((c >> 2) & 1)));
      if (vertex_of[g] == kUnused) vertex_of[g] = vertices++;
    }
  }
  if (hexes == 0) throw std::invalid_argument("hex grid: no voxel is occupied");

  static const HexTemplate t = make_hex_template();
  GMap map(3);
  map.append_darts(48 * static_cast<std::size_t>(hexes), /*free_darts=*/false);  // all written below
  std::array<std::span<Dart>, 4> a{map.alpha_array_for_building(0), map.alpha_array_for_building(1),
                                   map.alpha_array_for_building(2), map.alpha_array_for_building(3)};
  auto& vertex = map.cell_ids_for_building(kVertex);
  const std::array<std::size_t, 3> extent{W, H, D};
  const std::array<std::size_t, 3> stride{1, W, W * H};
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, voxels), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t v = r.begin(); v != r.end(); ++v) {
      if (hex_of[v] == kUnused) continue;
      const std::size_t xyz[3] = {v % W, (v / W) % H, v / (W * H)};
      const auto base = static_cast<Dart>(48 * static_cast<std::size_t>(hex_of[v]));
      for (unsigned d = 0; d < 48; ++d) {
        const unsigned f = d / 8, e = (d % 8) / 2, s = d % 2;
        a[0][base + d] = base + 8 * f + 2 * e + (1 - s);
        a[1][base + d] = s == 1 ? base + 8 * f + 2 * ((e + 1) % 4) : base + 8 * f + 2 * ((e + 3) % 4) + 1;
        a[2][base + d] = base + t.alpha2[d];
        // alpha_3 across face f: faces 2k / 2k+1 look down / up axis k
        const unsigned axis = f / 2;
        const bool up = f % 2 == 1;
        Dart partner = base + d;
        if (up ? xyz[axis] + 1 < extent[axis] : xyz[axis] > 0) {
          const std::size_t nv = up ? v + stride[axis] : v - stride[axis];
          if (hex_of[nv] != kUnused) {
            const auto nbase = static_cast<Dart>(48 * static_cast<std::size_t>(hex_of[nv]));
            if (up) {
              partner = nbase + t.alpha3_up[d];
            } else {
              // the neighbour's up-face dart whose alpha3_up is d
              for (unsigned o = 8 * (f + 1); o < 8 * (f + 2); ++o)
                if (t.alpha3_up[o] == d) partner = nbase + o;
            }
          }
        }
        a[3][base + d] = partner;
        const unsigned c = t.corner[d];
        vertex[base + d] = vertex_of[(xyz[0] + (c & 1)) + VX * ((xyz[1] + ((c >> 1) & 1)) + VY * (xyz[2] + ((c >> 2) & 1)))];
      }
    }
  });
  map.adopt_cell_ids(kVertex, vertices);
  auto position = map.add_attribute<glm::vec3>(kVertex, kPositionAttribute);
  auto& p = position.column().values();
  for (std::size_t g = 0; g < vertex_of.size(); ++g) {
    if (vertex_of[g] == kUnused) continue;
    const std::size_t i = g % VX, j = (g / VX) % VY, k = g / (VX * VY);
    p[vertex_of[g]] = options.origin + glm::vec3(static_cast<float>(i), static_cast<float>(j),
                                                 static_cast<float>(k)) * options.cell_size;
  }
  return map;
}

}  // namespace morphomap
