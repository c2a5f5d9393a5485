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

// out[k] = first + offset[k]: the shape of every builder entry. Fixed length and no aliasing, so
// the compiler writes it with vector stores.
constexpr std::array<std::uint32_t, 8> kIdentity8{0, 1, 2, 3, 4, 5, 6, 7};

template <unsigned N>
inline void write_offsets(std::uint32_t* __restrict out, std::uint32_t first,
                          const std::uint32_t* __restrict offset) {
  for (unsigned k = 0; k < N; ++k) out[k] = first + offset[k];
}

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
  // Per local dart: its local corner, and its alpha_0, alpha_1, alpha_2 partners inside the
  // hexahedron.
  std::array<Dart, 48> corner{}, alpha0{}, alpha1{}, alpha2{};
  // alpha_3 across the dart's face: the local index of the dart of the neighbour's facing face it
  // meets (faces 2k / 2k+1 look down / up axis k).
  std::array<Dart, 48> alpha3{};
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
    t.alpha0[d] = 8 * f + 2 * e + (1 - s);
    t.alpha1[d] = s == 1 ? 8 * f + 2 * ((e + 1) % 4) : 8 * f + 2 * ((e + 3) % 4) + 1;
  }
  for (unsigned d = 0; d < 48; ++d) {
    for (unsigned o = 0; o < 48; ++o)
      if (o / 8 != d / 8 && t.corner[o] == t.corner[d] && other_end(o) == other_end(d))
        t.alpha2[d] = o;
  }
  for (unsigned axis = 0; axis < 3; ++axis) {
    const unsigned bit = 1u << axis;
    for (unsigned d = 8 * (2 * axis + 1); d < 8 * (2 * axis + 2); ++d) {
      // the neighbour's corner is ours minus the axis bit
      for (unsigned o = 8 * (2 * axis); o < 8 * (2 * axis + 1); ++o)
        if (t.corner[o] == (t.corner[d] & ~bit) && other_end(o) == (other_end(d) & ~bit)) {
          t.alpha3[d] = o;
          t.alpha3[o] = d;
        }
    }
  }
  return t;
}

// The voxels around a grid point are its 8 octants, octant c being the voxel that has the point
// at its local corner c. Darts of two octants are in one vertex orbit only if a chain of shared
// faces (alpha_3) joins them around the point; octants sharing a face differ in one bit. Voxels
// meeting only along an edge or at a corner therefore give the point several vertex orbits. For
// each occupancy mask of the octants: the orbit (0, 1, ...) of each octant, and the orbit count.
struct PointOrbits {
  std::array<std::array<std::uint8_t, 8>, 256> orbit_of_octant{};
  std::array<std::uint8_t, 256> orbits{};
};

PointOrbits make_point_orbits() {
  PointOrbits t;
  for (unsigned mask = 0; mask < 256; ++mask) {
    std::array<int, 8> label;
    label.fill(-1);
    int next = 0;
    for (unsigned seed = 0; seed < 8; ++seed) {
      if (!(mask >> seed & 1u) || label[seed] >= 0) continue;
      // flood the face-connected octants from seed
      std::array<unsigned, 8> stack{};
      unsigned top = 0;
      stack[top++] = seed;
      label[seed] = next;
      while (top > 0) {
        const unsigned c = stack[--top];
        for (unsigned bit = 1; bit < 8; bit <<= 1) {
          const unsigned o = c ^ bit;
          if ((mask >> o & 1u) && label[o] < 0) label[o] = next, stack[top++] = o;
        }
      }
      ++next;
    }
    for (unsigned c = 0; c < 8; ++c)
      t.orbit_of_octant[mask][c] = static_cast<std::uint8_t>(label[c] < 0 ? 0 : label[c]);
    t.orbits[mask] = static_cast<std::uint8_t>(next);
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
  const std::size_t row = W + 1;
  if ((H + 1) * row > std::numeric_limits<std::uint32_t>::max())
    throw std::length_error("quad grid: too many vertices for 32-bit cell ids");
  GMap map(2);
  map.append_darts(8 * W * H, /*free_darts=*/false);  // every entry is written below
  Dart* const a0 = map.alpha_array_for_building(0).data();
  Dart* const a1 = map.alpha_array_for_building(1).data();
  Dart* const a2 = map.alpha_array_for_building(2).data();
  std::uint32_t* const vertex = map.cell_ids_for_building(kVertex).data();
  // ids and the position column exist before the loop, so that one pass writes everything
  map.adopt_cell_ids(kVertex, row * (H + 1));
  auto position = map.add_attribute<glm::vec3>(kVertex, kPositionAttribute);
  glm::vec3* const p = position.column().values().data();

  // Every entry of a quad is its first dart (or first vertex) plus a constant: written as
  // fixed-length loops the compiler turns into vector stores. Dart 2e + s sits at corner
  // (e + s) % 4 of the corners (x, y), (x+1, y), (x+1, y+1), (x, y+1).
  static constexpr std::array<Dart, 8> kAlpha0{1, 0, 3, 2, 5, 4, 7, 6};
  static constexpr std::array<Dart, 8> kAlpha1{7, 2, 1, 4, 3, 6, 5, 0};
  const auto w8 = static_cast<Dart>(8 * W), r = static_cast<std::uint32_t>(row);
  // alpha_2 across each edge to the neighbour's opposite edge (e + 2), reversed (unsigned
  // wrap-around: base + offset is the neighbour's dart)
  const std::array<Dart, 8> alpha2_offset{5 - w8, 4 - w8, 15,          14,
                                          w8 + 1, w8,     Dart(0) - 5, Dart(0) - 6};
  const std::array<std::uint32_t, 8> vertex_offset{0, 1, 1, 1 + r, 1 + r, r, r, 0};
  const glm::vec3 origin = options.origin, step = options.cell_size;

  auto write_rows = [&](std::size_t y_begin, std::size_t y_end) {
    for (std::size_t y = y_begin; y != y_end; ++y) {
      for (std::size_t x = 0; x < W; ++x) {
        const auto base = static_cast<Dart>(8 * (y * W + x));
        const auto v0 = static_cast<std::uint32_t>(y * row + x);
        write_offsets<8>(a0 + base, base, kAlpha0.data());
        write_offsets<8>(a1 + base, base, kAlpha1.data());
        write_offsets<8>(a2 + base, base, alpha2_offset.data());
        write_offsets<8>(vertex + base, v0, vertex_offset.data());
      }
      // the border: free for alpha_2
      const auto first = static_cast<Dart>(8 * y * W),
                 last = static_cast<Dart>(8 * (y * W + W - 1));
      a2[first + 6] = first + 6;
      a2[first + 7] = first + 7;
      a2[last + 2] = last + 2;
      a2[last + 3] = last + 3;
      if (y == 0 || y + 1 == H)
        for (Dart b = first; b <= last; b += 8) {
          if (y == 0) a2[b] = b, a2[b + 1] = b + 1;
          if (y + 1 == H) a2[b + 4] = b + 4, a2[b + 5] = b + 5;
        }
      // vertex row y (and the top row with the last quad row)
      for (std::size_t j = y; j <= (y + 1 == H ? H : y); ++j)
        for (std::size_t i = 0; i < row; ++i)
          p[j * row + i] = origin + glm::vec3(static_cast<float>(i) * step.x,
                                              static_cast<float>(j) * step.y, 0.0f);
    }
  };
  // Each row writes only its own darts and vertices: the result does not depend on the split.
  tbb::parallel_for(
      tbb::blocked_range<std::size_t>(0, H, 16),
      [&](const tbb::blocked_range<std::size_t>& ys) { write_rows(ys.begin(), ys.end()); });
  return map;
}

GMap make_hex_grid(unsigned width, unsigned height, unsigned depth) {
  HexGridOptions o;
  o.width = width;
  o.height = height;
  o.depth = depth;
  return make_hex_grid(o);
}

namespace {

void check_hex_grid_options(const HexGridOptions& options) {
  const std::size_t W = options.width, H = options.height, D = options.depth;
  const std::size_t voxels = W * H * D;
  check_grid_size(voxels, 48);
  if (!options.occupied.empty() && options.occupied.size() != voxels)
    throw std::invalid_argument("hex grid: " + std::to_string(options.occupied.size()) +
                                " occupancy flags for " + std::to_string(voxels) + " voxels");
  if ((W + 1) * (H + 1) * (D + 1) > std::numeric_limits<std::uint32_t>::max())
    throw std::length_error("hex grid: too many vertices for 32-bit cell ids");
}

/// The hexahedron number of each occupied voxel and the first vertex number of each used grid
/// point (its vertex orbits, see PointOrbits, take consecutive numbers in grid point order). With
/// every voxel occupied both are the identity and no table is made.
struct HexNumbering {
  bool all = true;
  std::vector<std::uint32_t> hex_of, vertex_of;
  std::vector<std::uint8_t> octants_of;  // per grid point: which of its octants are occupied
  std::uint32_t hexes = 0, vertices = 0;

  std::uint32_t hex_at(std::size_t v) const {
    return all ? static_cast<std::uint32_t>(v) : hex_of[v];
  }
};

HexNumbering number_hex_grid(const HexGridOptions& options, const PointOrbits& point_orbits) {
  const std::size_t W = options.width, H = options.height, D = options.depth;
  const std::size_t voxels = W * H * D;
  const std::size_t VX = W + 1, VY = H + 1, points = VX * VY * (D + 1);
  HexNumbering n;
  n.all = options.occupied.empty();
  if (n.all) {
    n.hexes = static_cast<std::uint32_t>(voxels);
    n.vertices = static_cast<std::uint32_t>(points);
    return n;
  }
  n.hex_of.assign(voxels, kUnused);
  n.vertex_of.assign(points, kUnused);
  n.octants_of.assign(points, 0);
  for (std::size_t v = 0; v < voxels; ++v) {
    if (!options.occupied[v]) continue;
    n.hex_of[v] = n.hexes++;
    const std::size_t x = v % W, y = (v / W) % H, z = v / (W * H);
    for (unsigned c = 0; c < 8; ++c) {
      const std::size_t g = (x + (c & 1)) + VX * ((y + ((c >> 1) & 1)) + VY * (z + ((c >> 2) & 1)));
      n.octants_of[g] = static_cast<std::uint8_t>(n.octants_of[g] | (1u << c));
    }
  }
  if (n.hexes == 0) throw std::invalid_argument("hex grid: no voxel is occupied");
  std::size_t orbits = 0;
  for (std::size_t g = 0; g < points; ++g) {
    if (n.octants_of[g] == 0) continue;
    n.vertex_of[g] = static_cast<std::uint32_t>(orbits);
    orbits += point_orbits.orbits[n.octants_of[g]];
    if (orbits >= kUnused)
      throw std::length_error("hex grid: too many vertices for 32-bit cell ids");
  }
  n.vertices = static_cast<std::uint32_t>(orbits);
  return n;
}

/// The grid point offset of the corner of each local dart.
std::array<std::uint32_t, 48> dart_corner_offsets(const HexTemplate& t, std::size_t VX,
                                                  std::size_t VY) {
  std::array<std::uint32_t, 8> corner_offset{};
  for (unsigned c = 0; c < 8; ++c)
    corner_offset[c] =
        static_cast<std::uint32_t>((c & 1) + VX * (((c >> 1) & 1) + VY * ((c >> 2) & 1)));
  std::array<std::uint32_t, 48> dart_corner_offset{};
  for (unsigned d = 0; d < 48; ++d) dart_corner_offset[d] = corner_offset[t.corner[d]];
  return dart_corner_offset;
}

/// Writes a voxel's hexahedron or a grid point's vertices straight into the map's arrays.
struct HexGridWriter {
  const HexGridOptions& options;
  const HexNumbering& numbering;
  const PointOrbits& point_orbits;
  const HexTemplate& t;
  std::size_t VX, VY;
  std::array<std::size_t, 3> extent, stride;
  std::array<std::uint32_t, 48> dart_corner_offset;
  Dart *a0, *a1, *a2, *a3;
  std::uint32_t* vertex;
  glm::vec3* p;

  /// Every entry is its hexahedron's first dart plus a template constant (fixed-length loops:
  /// vector stores); alpha_3 per face, to the neighbour or free.
  void write_voxel(std::size_t v, std::size_t x, std::size_t y, std::size_t z) const {
    const std::uint32_t h = numbering.hex_at(v);
    if (h == kUnused) return;
    const auto base = static_cast<Dart>(48 * static_cast<std::size_t>(h));
    write_offsets<48>(a0 + base, base, t.alpha0.data());
    write_offsets<48>(a1 + base, base, t.alpha1.data());
    write_offsets<48>(a2 + base, base, t.alpha2.data());
    const std::size_t xyz[3] = {x, y, z};
    for (unsigned f = 0; f < 6; ++f) {
      const unsigned axis = f / 2;
      const bool up = f % 2 == 1;
      std::uint32_t neighbour = kUnused;
      if (up ? xyz[axis] + 1 < extent[axis] : xyz[axis] > 0)
        neighbour = numbering.hex_at(up ? v + stride[axis] : v - stride[axis]);
      Dart* const out = a3 + base + 8 * f;
      if (neighbour == kUnused) {
        write_offsets<8>(out, base + 8 * f, kIdentity8.data());
      } else {
        const auto nbase = static_cast<Dart>(48 * static_cast<std::size_t>(neighbour));
        write_offsets<8>(out, nbase, t.alpha3.data() + 8 * f);
      }
    }
    const auto g0 = static_cast<std::uint32_t>(x + VX * (y + VY * z));
    if (numbering.all) {
      write_offsets<48>(vertex + base, g0, dart_corner_offset.data());
    } else {
      for (unsigned d = 0; d < 48; ++d) {
        const std::uint32_t g = g0 + dart_corner_offset[d];
        vertex[base + d] = numbering.vertex_of[g] +
                           point_orbits.orbit_of_octant[numbering.octants_of[g]][t.corner[d]];
      }
    }
  }

  /// Every vertex orbit at the point gets a copy of its position.
  void write_point(std::size_t g, std::size_t i, std::size_t j, std::size_t k) const {
    const std::uint32_t id = numbering.all ? static_cast<std::uint32_t>(g) : numbering.vertex_of[g];
    if (id == kUnused) return;
    const glm::vec3 at = options.origin + glm::vec3(static_cast<float>(i), static_cast<float>(j),
                                                    static_cast<float>(k)) *
                                              options.cell_size;
    const unsigned orbits = numbering.all ? 1u : point_orbits.orbits[numbering.octants_of[g]];
    for (unsigned o = 0; o < orbits; ++o) p[id + o] = at;
  }
};

}  // namespace

GMap make_hex_grid(const HexGridOptions& options) {
  check_hex_grid_options(options);
  const std::size_t W = options.width, H = options.height, D = options.depth;
  const std::size_t VX = W + 1, VY = H + 1;
  static const PointOrbits point_orbits = make_point_orbits();
  const HexNumbering numbering = number_hex_grid(options, point_orbits);

  static const HexTemplate t = make_hex_template();
  GMap map(3);
  map.append_darts(48 * static_cast<std::size_t>(numbering.hexes),
                   /*free_darts=*/false);  // all written below
  HexGridWriter w{options,
                  numbering,
                  point_orbits,
                  t,
                  VX,
                  VY,
                  {W, H, D},
                  {1, W, W * H},
                  dart_corner_offsets(t, VX, VY),
                  map.alpha_array_for_building(0).data(),
                  map.alpha_array_for_building(1).data(),
                  map.alpha_array_for_building(2).data(),
                  map.alpha_array_for_building(3).data(),
                  map.cell_ids_for_building(kVertex).data(),
                  nullptr};
  map.adopt_cell_ids(kVertex, numbering.vertices);
  auto position = map.add_attribute<glm::vec3>(kVertex, kPositionAttribute);
  w.p = position.column().values().data();

  // Rows of voxels (y, z): each writes only its own hexahedra's darts and its own grid points
  // (row (y, z); the last rows of a layer or of the block also the points above), so the result
  // does not depend on the split.
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, D * H),
                    [&](const tbb::blocked_range<std::size_t>& r) {
                      for (std::size_t zy = r.begin(); zy != r.end(); ++zy) {
                        const std::size_t z = zy / H, y = zy % H;
                        for (std::size_t x = 0; x < W; ++x) w.write_voxel(zy * W + x, x, y, z);
                        // grid points of row (y, z); the last row of a layer also writes y = H, the
                        // last layer z = D
                        for (std::size_t k = z; k <= (z + 1 == D ? D : z); ++k)
                          for (std::size_t j = y; j <= (y + 1 == H ? H : y); ++j)
                            for (std::size_t i = 0; i < VX; ++i)
                              w.write_point(i + VX * (j + VY * k), i, j, k);
                      }
                    });
  return map;
}

}  // namespace morphomap
