// CGAL's Generalized_map (through Linear_cell_complex_for_generalized_map, which is a
// Generalized_map with a point on every vertex) as an independent oracle for the G-map kernel.
//
// Every test builds the same object twice: with MorphoMap's builders, and in CGAL face by face
// (make_quadrangle / make_hexahedron) glued together by matching positions. The darts of the two
// maps are then paired by geometry only: a dart is the flag (vertex, edge, face, volume), keyed by
// its vertex position, the position of the other end of its edge, and the sums of the positions
// over its face and its volume. That pairing must be an isomorphism (alpha_i commutes with it)
// before and after every operation, and each library must count the same cells, components and
// Euler characteristics, with its own code. Closed formulas are checked where they exist.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <numeric>
#include <random>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <CGAL/Linear_cell_complex_for_generalized_map.h>

#include <glm/vec3.hpp>

#include "morphomap/topology/grid_builders.hpp"
#include "morphomap/topology/traversal.hpp"

namespace morphomap {
namespace {

using IVec = std::array<long long, 3>;
// vertex, other end of the edge, sum over the face (alpha_0, alpha_1), sum over the volume
// (alpha_0, alpha_1, alpha_2; zero in a 2-map)
using Key = std::array<long long, 12>;

IVec operator+(IVec a, const IVec& b) {
  for (int k = 0; k < 3; ++k) a[static_cast<std::size_t>(k)] += b[static_cast<std::size_t>(k)];
  return a;
}
IVec scaled(long long s, IVec a) {
  for (auto& c : a) c *= s;
  return a;
}

Key make_key(const IVec& vertex, const IVec& other, const IVec& face, const IVec& volume) {
  Key k{};
  std::copy(vertex.begin(), vertex.end(), k.begin());
  std::copy(other.begin(), other.end(), k.begin() + 3);
  std::copy(face.begin(), face.end(), k.begin() + 6);
  std::copy(volume.begin(), volume.end(), k.begin() + 9);
  return k;
}

std::string to_string(const std::vector<std::size_t>& v) {
  std::ostringstream s;
  s << "(";
  for (std::size_t k = 0; k < v.size(); ++k) s << (k ? ", " : "") << v[k];
  s << ")";
  return s.str();
}

// Grid formulas: a W x H quad grid, a W x H x D hexahedral box.
std::vector<std::size_t> quad_grid_counts(std::size_t w, std::size_t h) {
  return {(w + 1) * (h + 1), w * (h + 1) + h * (w + 1), w * h, 1};
}
std::vector<std::size_t> hex_box_counts(std::size_t w, std::size_t h, std::size_t d) {
  return {(w + 1) * (h + 1) * (d + 1),
          w * (h + 1) * (d + 1) + (w + 1) * h * (d + 1) + (w + 1) * (h + 1) * d,
          w * h * (d + 1) + w * (h + 1) * d + (w + 1) * h * d, w * h * d, 1};
}
std::vector<std::size_t> sum_counts(const std::vector<std::vector<std::size_t>>& parts) {
  std::vector<std::size_t> total(parts.front().size(), 0);
  for (const auto& p : parts)
    for (std::size_t k = 0; k < total.size(); ++k) total[k] += p[k];
  return total;
}

/// The same N-map in MorphoMap and in CGAL, with the geometric pairing of their darts.
template <unsigned N>
class Twin {
 public:
  using Lcc = CGAL::Linear_cell_complex_for_generalized_map<N, 3>;
  using Handle = typename Lcc::Dart_handle;
  using Point = typename Lcc::Point;

  /// `build` fills the CGAL map; the darts are then paired. Twins do not move: the pairing holds
  /// CGAL handles into this very map.
  template <class Build>
  Twin(GMap map, Build build) : m_(std::move(map)) {
    build(lcc_);
    pairing_ = pair_darts();
  }
  Twin(const Twin&) = delete;
  Twin& operator=(const Twin&) = delete;

  GMap& map() { return m_; }
  Lcc& lcc() { return lcc_; }
  Handle image(Dart d) const { return phi_[d]; }

  const ::testing::AssertionResult& pairing() const { return pairing_; }

  /// Everything the two maps must agree on after any sequence of the same operations.
  ::testing::AssertionResult agree() {
    if (!pairing_) return pairing_;
    return compare(true);
  }
  /// The same without the vertex attributes: after sews that chain three vertices or more into
  /// one, CGAL's attributes become invalid (and MorphoMap leaks an id, see ChainsThreeVertices).
  ::testing::AssertionResult agree_on_topology() {
    if (!pairing_) return pairing_;
    return compare(false);
  }

  /// Pairs the darts by their geometric keys; fails unless the keys are unique and the same.
  ::testing::AssertionResult pair_darts() {
    std::map<Key, Handle> cgal_keys;
    for (auto it = lcc_.darts().begin(); it != lcc_.darts().end(); ++it)
      if (!cgal_keys.emplace(cgal_key(it), it).second)
        return ::testing::AssertionFailure() << "two CGAL darts share a geometric key";
    if (cgal_keys.size() != m_.dart_count())
      return ::testing::AssertionFailure()
             << "CGAL has " << cgal_keys.size() << " darts, MorphoMap " << m_.dart_count();
    phi_.assign(m_.capacity(), Handle{});
    keys_.clear();
    bool ok = true;
    std::string why;
    foreach_dart(m_, [&](Dart d) {
      const Key k = morphomap_key(d);
      if (!keys_.emplace(k, d).second) {
        why = "MorphoMap darts share a geometric key (dart " + std::to_string(d) + ")";
        return ok = false;
      }
      const auto found = cgal_keys.find(k);
      if (found == cgal_keys.end()) {
        why = "MorphoMap dart " + std::to_string(d) + " has no geometric twin in CGAL";
        return ok = false;
      }
      phi_[d] = found->second;
      return true;
    });
    if (!ok) return ::testing::AssertionFailure() << why;
    return ::testing::AssertionSuccess();
  }

  /// The MorphoMap dart with this key (found by the pairing); fails the test when there is none.
  Dart dart(const IVec& vertex, const IVec& other, const IVec& face,
            const IVec& volume = {}) const {
    const auto it = keys_.find(make_key(vertex, other, face, volume));
    if (it == keys_.end()) {
      ADD_FAILURE() << "no dart at vertex (" << vertex[0] << ", " << vertex[1] << ", " << vertex[2]
                    << ") towards (" << other[0] << ", " << other[1] << ", " << other[2] << ")";
      return kNoDart;
    }
    return it->second;
  }

  /// unsew(i, d) in both maps.
  void unsew(unsigned i, Dart d) {
    m_.unsew(i, d);
    cgal_unsew<0>(i, phi_[d]);
  }

  /// Whether sew(i, d, e) is possible, asked to both libraries; they must agree. Both sew when
  /// they can. Returns whether the sew happened.
  bool sew(unsigned i, Dart d, Dart e) {
    bool sewable = false;
    const auto agreed = same_sewability(i, d, e, &sewable);
    EXPECT_TRUE(agreed);
    if (!agreed || !sewable) return false;
    m_.sew(i, d, e);
    cgal_sew<0>(i, phi_[d], phi_[e]);
    return true;
  }

  /// Asks both libraries whether sew(i, d, e) is possible, without sewing.
  ::testing::AssertionResult same_sewability(unsigned i, Dart d, Dart e, bool* sewable = nullptr) {
    const auto why = m_.why_not_sewable(i, d, e);
    const bool theirs = cgal_is_sewable<0>(i, phi_[d], phi_[e]);
    if (sewable) *sewable = !why;
    if (!why == theirs) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure()
           << "sew(" << i << ", " << d << ", " << e << "): MorphoMap says "
           << (why ? *why : "possible") << ", CGAL says " << (theirs ? "possible" : "impossible");
  }

  /// Everything the two maps must agree on after any sequence of the same operations.
  ::testing::AssertionResult compare(bool attributes) {
    const Validity v = m_.validate();
    if (!v)
      return ::testing::AssertionFailure() << "MorphoMap invalid (" << v.rule << "): " << v.message;
    if (attributes && !lcc_.is_valid()) return ::testing::AssertionFailure() << "CGAL map invalid";
    if (m_.dart_count() != lcc_.number_of_darts())
      return ::testing::AssertionFailure() << "dart counts differ: MorphoMap " << m_.dart_count()
                                           << ", CGAL " << lcc_.number_of_darts();
    // the pairing is an isomorphism: phi(alpha_i(d)) == alpha_i(phi(d))
    for (Dart d = 0; d < m_.capacity(); ++d) {
      if (!m_.is_alive(d)) continue;
      for (unsigned i = 0; i <= N; ++i)
        if (phi_[m_.alpha(i, d)] != lcc_.alpha(phi_[d], static_cast<int>(i)))
          return ::testing::AssertionFailure()
                 << "alpha_" << i << " differs at dart " << d << ": MorphoMap gives dart "
                 << m_.alpha(i, d) << (m_.is_free(i, d) ? " (free)" : "") << ", CGAL "
                 << (lcc_.alpha(phi_[d], static_cast<int>(i)) == phi_[d] ? "leaves it free"
                                                                         : "links it elsewhere");
    }
    // cell counts, each library with its own code
    const auto ours = cell_counts(m_);
    const auto theirs_u = lcc_.count_all_cells();
    const std::vector<std::size_t> theirs(theirs_u.begin(), theirs_u.end());
    if (ours != theirs)
      return ::testing::AssertionFailure() << "cell counts (0.." << N + 1 << ") differ: MorphoMap "
                                           << to_string(ours) << ", CGAL " << to_string(theirs);
    // per connected component: cells and Euler characteristic
    const auto components = euler_characteristics(m_);
    if (components.size() != ours[N + 1])
      return ::testing::AssertionFailure()
             << components.size() << " Euler records for " << ours[N + 1] << " components";
    for (const auto& c : components) {
      const auto cgal_cells = cgal_component_cells(phi_[c.dart]);
      long long chi = 0;
      for (unsigned k = 0; k <= N; ++k)
        chi += (k % 2 ? -1 : 1) * static_cast<long long>(cgal_cells[k]);
      if (cgal_cells != c.cells || chi != c.characteristic)
        return ::testing::AssertionFailure()
               << "component of dart " << c.dart << ": MorphoMap cells " << to_string(c.cells)
               << " chi " << c.characteristic << ", CGAL cells " << to_string(cgal_cells) << " chi "
               << chi;
    }
    if (!attributes) return ::testing::AssertionSuccess();
    // one vertex attribute per vertex on both sides, and the same position on every dart
    if (m_.cell_id_count(kVertex) != ours[0])
      return ::testing::AssertionFailure() << "MorphoMap holds " << m_.cell_id_count(kVertex)
                                           << " vertex ids for " << ours[0] << " vertices";
    if (lcc_.number_of_vertex_attributes() != ours[0])
      return ::testing::AssertionFailure() << "CGAL holds " << lcc_.number_of_vertex_attributes()
                                           << " vertex attributes for " << ours[0] << " vertices";
    auto position = m_.template attribute<glm::vec3>(kVertex, kPositionAttribute);
    for (Dart d = 0; d < m_.capacity(); ++d)
      if (m_.is_alive(d) && to_ivec(position[d]) != to_ivec(lcc_.point(phi_[d])))
        return ::testing::AssertionFailure() << "dart " << d << " has different positions";
    return ::testing::AssertionSuccess();
  }

  std::vector<long long> characteristics() {
    std::vector<long long> out;
    for (const auto& c : euler_characteristics(m_)) out.push_back(c.characteristic);
    std::sort(out.begin(), out.end());
    return out;
  }

 private:
  static IVec to_ivec(const glm::vec3& p) {
    return {std::lround(p.x), std::lround(p.y), std::lround(p.z)};
  }
  static IVec to_ivec(const Point& p) {
    return {std::lround(CGAL::to_double(p.x())), std::lround(CGAL::to_double(p.y())),
            std::lround(CGAL::to_double(p.z()))};
  }

  Key morphomap_key(Dart d) {
    auto position = m_.template attribute<glm::vec3>(kVertex, kPositionAttribute);
    IVec face{}, volume{};
    foreach_dart_of_orbit(m_, d, alpha_bit(0) | alpha_bit(1),
                          [&](Dart x) { face = face + to_ivec(position[x]); });
    if constexpr (N >= 3)
      foreach_dart_of_orbit(m_, d, alpha_bit(0) | alpha_bit(1) | alpha_bit(2),
                            [&](Dart x) { volume = volume + to_ivec(position[x]); });
    return make_key(to_ivec(position[d]), to_ivec(position[m_.alpha(0, d)]), face, volume);
  }

  Key cgal_key(Handle h) {
    IVec face{}, volume{};
    for (auto x = lcc_.template darts_of_orbit<0, 1>(h).begin(); x.cont(); ++x)
      face = face + to_ivec(lcc_.point(x));
    if constexpr (N >= 3)
      for (auto x = lcc_.template darts_of_orbit<0, 1, 2>(h).begin(); x.cont(); ++x)
        volume = volume + to_ivec(lcc_.point(x));
    return make_key(to_ivec(lcc_.point(h)), to_ivec(lcc_.point(lcc_.template alpha<0>(h))), face,
                    volume);
  }

  std::vector<std::size_t> cgal_component_cells(Handle h) {
    const auto mark = lcc_.get_new_mark();
    for (auto x = lcc_.template darts_of_cell<N + 1>(h).begin(); x.cont(); ++x) lcc_.mark(x, mark);
    std::vector<unsigned> dims(N + 1);
    std::iota(dims.begin(), dims.end(), 0u);
    const auto counts = lcc_.count_marked_cells(mark, dims);
    lcc_.unmark_all(mark);
    lcc_.free_mark(mark);
    return std::vector<std::size_t>(counts.begin(), counts.begin() + N + 1);
  }

  // CGAL takes the involution as a template argument.
  template <unsigned I>
  void cgal_unsew(unsigned i, Handle h) {
    if constexpr (I <= N) {
      if (i == I) {
        lcc_.template unsew<I>(h);
      } else {
        cgal_unsew<I + 1>(i, h);
      }
    }
  }
  template <unsigned I>
  void cgal_sew(unsigned i, Handle a, Handle b) {
    if constexpr (I <= N) {
      if (i == I) {
        lcc_.template sew<I>(a, b);
      } else {
        cgal_sew<I + 1>(i, a, b);
      }
    }
  }
  template <unsigned I>
  bool cgal_is_sewable(unsigned i, Handle a, Handle b) {
    if constexpr (I <= N) {
      if (i == I) return lcc_.template is_sewable<I>(a, b);
      return cgal_is_sewable<I + 1>(i, a, b);
    }
    return false;
  }

  GMap m_;
  Lcc lcc_;
  ::testing::AssertionResult pairing_ = ::testing::AssertionFailure() << "not paired";
  std::vector<Handle> phi_;  // MorphoMap dart -> CGAL dart
  std::map<Key, Dart> keys_;
};

using Twin2 = Twin<2>;
using Twin3 = Twin<3>;

// --- CGAL builders: cells made one by one, glued where the geometry says so ------------------

template <class Lcc>
IVec point_ivec(Lcc& lcc, typename Lcc::Dart_handle h) {
  const auto& p = lcc.point(h);
  return {std::lround(p.x()), std::lround(p.y()), std::lround(p.z())};
}

void cgal_quad_grid(Twin2::Lcc& lcc, unsigned w, unsigned h) {
  using P = Twin2::Point;
  for (unsigned y = 0; y < h; ++y)
    for (unsigned x = 0; x < w; ++x)
      lcc.make_quadrangle(P(x, y, 0), P(x + 1, y, 0), P(x + 1, y + 1, 0), P(x, y + 1, 0));
  // an inner edge has, at each of its ends, one dart in each of its two faces
  std::map<std::pair<IVec, IVec>, std::vector<Twin2::Handle>> by_edge;
  for (auto it = lcc.darts().begin(); it != lcc.darts().end(); ++it)
    by_edge[{point_ivec(lcc, it), point_ivec(lcc, lcc.alpha<0>(it))}].push_back(it);
  for (auto& [edge, darts] : by_edge) {
    EXPECT_LE(darts.size(), 2u);
    if (darts.size() == 2 && lcc.is_free<2>(darts[0]) && lcc.is_free<2>(darts[1]))
      lcc.sew<2>(darts[0], darts[1]);
  }
}

void cgal_hex_grid(Twin3::Lcc& lcc, unsigned w, unsigned h, unsigned d,
                   const std::vector<std::uint8_t>& occupied) {
  using P = Twin3::Point;
  for (unsigned z = 0; z < d; ++z)
    for (unsigned y = 0; y < h; ++y)
      for (unsigned x = 0; x < w; ++x) {
        if (!occupied.empty() && !occupied[(z * h + y) * w + x]) continue;
        // CGAL's order: p0 p1 p2 p3 one face, then p4 p5 p6 p7 above p3 p0 p1 p2
        lcc.make_hexahedron(P(x, y, z), P(x + 1, y, z), P(x + 1, y + 1, z), P(x, y + 1, z),
                            P(x, y + 1, z + 1), P(x, y, z + 1), P(x + 1, y, z + 1),
                            P(x + 1, y + 1, z + 1));
      }
  // an inner face has, for each (vertex, edge) flag, one dart in each of its two hexahedra
  std::map<std::array<IVec, 3>, std::vector<Twin3::Handle>> by_flag;
  for (auto it = lcc.darts().begin(); it != lcc.darts().end(); ++it) {
    IVec face{};
    for (auto x = lcc.darts_of_orbit<0, 1>(it).begin(); x.cont(); ++x)
      face = face + point_ivec(lcc, x);
    by_flag[{point_ivec(lcc, it), point_ivec(lcc, lcc.alpha<0>(it)), face}].push_back(it);
  }
  for (auto& [flag, darts] : by_flag) {
    EXPECT_LE(darts.size(), 2u);
    if (darts.size() == 2 && lcc.is_free<3>(darts[0]) && lcc.is_free<3>(darts[1]))
      lcc.sew<3>(darts[0], darts[1]);
  }
}

Twin2 quad_twin(unsigned w, unsigned h) {
  return Twin2(make_quad_grid(w, h), [&](Twin2::Lcc& lcc) { cgal_quad_grid(lcc, w, h); });
}

Twin3 hex_twin(unsigned w, unsigned h, unsigned d, std::vector<std::uint8_t> occupied = {}) {
  HexGridOptions o;
  o.width = w;
  o.height = h;
  o.depth = d;
  o.occupied = occupied;
  return Twin3(make_hex_grid(o), [&](Twin3::Lcc& lcc) { cgal_hex_grid(lcc, w, h, d, occupied); });
}

// --- looking darts up by geometry -----------------------------------------------------------

IVec iv(long long x, long long y, long long z = 0) {
  return {x, y, z};
}

/// The dart of quad (x, y) at corner p on the edge towards q (p, q corners of that quad).
Dart quad_dart(const Twin2& t, long long x, long long y, IVec p, IVec q) {
  // face sum: every corner twice
  return t.dart(p, q, iv(2 * (4 * x + 2), 2 * (4 * y + 2)));
}
/// The dart of quad (x, y) on its edge e (0 bottom, 1 right, 2 top, 3 left), at the edge's
/// first corner counter-clockwise.
Dart quad_edge(const Twin2& t, long long x, long long y, int e) {
  const std::array<IVec, 4> c{iv(x, y), iv(x + 1, y), iv(x + 1, y + 1), iv(x, y + 1)};
  const auto k = static_cast<std::size_t>(e);
  return quad_dart(t, x, y, c[k], c[(k + 1) % 4]);
}

IVec unit(int axis) {
  IVec u{};
  u[static_cast<std::size_t>(axis)] = 1;
  return u;
}

/// A dart of hexahedron v on its face normal to `axis`, on the low or the high side.
Dart hex_face(const Twin3& t, IVec v, int axis, bool high) {
  const IVec b = unit((axis + 1) % 3), c = unit((axis + 2) % 3);
  const IVec p = high ? v + unit(axis) : v;
  const IVec face = scaled(2, scaled(4, p) + scaled(2, b) + scaled(2, c));  // corners twice
  const IVec volume = scaled(48, v) + iv(24, 24, 24);                       // corners 6 times
  return t.dart(p, p + b, face, volume);
}

// --- 2-maps ----------------------------------------------------------------------------------

constexpr unsigned kW = 12, kH = 9;

TEST(CgalOracle2, QuadGridsAreIsomorphicAndFollowTheFormulas) {
  for (auto [w, h] : {std::pair{1u, 1u}, {2u, 5u}, {kW, kH}}) {
    Twin2 t = quad_twin(w, h);
    ASSERT_TRUE(t.agree());
    EXPECT_EQ(cell_counts(t.map()), quad_grid_counts(w, h));
    EXPECT_EQ(t.characteristics(), std::vector<long long>{1});
  }
}

TEST(CgalOracle2, TearingAFullLineOfEdgesSplitsTheGridAndSewingRestoresIt) {
  Twin2 t = quad_twin(kW, kH);
  const unsigned row = 4;  // the line y = 4, between quad rows 3 and 4
  const auto base = quad_grid_counts(kW, kH);
  std::vector<std::pair<Dart, Dart>> torn;
  for (unsigned x = 0; x < kW; ++x) {
    const Dart d = quad_edge(t, x, row, 0);
    torn.emplace_back(d, t.map().alpha(2, d));
    t.unsew(2, d);
    ASSERT_TRUE(t.agree()) << "after tearing " << x + 1 << " edges";
    // a cut from the border: every vertex on it splits except the far end, until it reaches
    // the other border and the grid falls in two
    const std::size_t cut = x + 1;
    const auto counts = cell_counts(t.map());
    if (cut < kW) {
      EXPECT_EQ(counts, (std::vector<std::size_t>{base[0] + cut, base[1] + cut, base[2], 1}));
    } else {
      EXPECT_EQ(counts, sum_counts({quad_grid_counts(kW, row), quad_grid_counts(kW, kH - row)}));
      EXPECT_EQ(t.characteristics(), (std::vector<long long>{1, 1}));
    }
  }
  for (std::size_t k = 0; k < torn.size(); ++k) {
    ASSERT_TRUE(t.sew(2, torn[k].first, torn[k].second));
    ASSERT_TRUE(t.agree()) << "after sewing back " << k + 1 << " edges";
  }
  EXPECT_EQ(cell_counts(t.map()), base);
}

TEST(CgalOracle2, AnInteriorSlitMakesAHole) {
  Twin2 t = quad_twin(kW, kH);
  const auto base = quad_grid_counts(kW, kH);
  const unsigned column = 5;  // the line x = 5, edges from y = 2 to y = 7
  for (unsigned y = 2; y < 7; ++y) {
    t.unsew(2, quad_edge(t, column, y, 3));
    ASSERT_TRUE(t.agree()) << "after slitting up to y = " << y + 1;
    // an interior slit of L edges duplicates its L - 1 inner vertices and opens a hole
    const std::size_t l = y - 1;
    EXPECT_EQ(cell_counts(t.map()),
              (std::vector<std::size_t>{base[0] + l - 1, base[1] + l, base[2], 1}));
    EXPECT_EQ(t.characteristics(), std::vector<long long>{0});
  }
}

TEST(CgalOracle2, TwoCrossingCutsMakeFourRectangles) {
  Twin2 t = quad_twin(kW, kH);
  const unsigned a = 3, b = 7;  // cut along y = 3 and x = 7
  for (unsigned x = 0; x < kW; ++x) t.unsew(2, quad_edge(t, x, a, 0));
  ASSERT_TRUE(t.agree());
  for (unsigned y = 0; y < kH; ++y) {
    t.unsew(2, quad_edge(t, b, y, 3));
    ASSERT_TRUE(t.agree()) << "after the vertical cut reaches y = " << y + 1;
  }
  EXPECT_EQ(cell_counts(t.map()),
            sum_counts({quad_grid_counts(b, a), quad_grid_counts(kW - b, a),
                        quad_grid_counts(b, kH - a), quad_grid_counts(kW - b, kH - a)}));
  EXPECT_EQ(t.characteristics(), (std::vector<long long>{1, 1, 1, 1}));
}

// Gluing the borders (sews between darts with different positions; both libraries keep the
// position of the first dart's vertex).
void glue_left_to_right(Twin2& t, bool flip) {
  for (unsigned y = 0; y < kH; ++y) {
    // left edge of quad (0, y), at corner (0, y), onto the right edge of quad (W-1, y')
    const Dart d = quad_dart(t, 0, y, iv(0, y), iv(0, y + 1));
    const long long y2 = flip ? kH - 1 - y : y;
    const Dart e = flip ? quad_dart(t, kW - 1, y2, iv(kW, y2 + 1), iv(kW, y2))
                        : quad_dart(t, kW - 1, y2, iv(kW, y2), iv(kW, y2 + 1));
    ASSERT_TRUE(t.sew(2, d, e)) << "row " << y;
  }
}
void glue_bottom_to_top(Twin2& t, bool flip) {
  for (unsigned x = 0; x < kW; ++x) {
    const Dart d = quad_dart(t, x, 0, iv(x, 0), iv(x + 1, 0));
    const long long x2 = flip ? kW - 1 - x : x;
    const Dart e = flip ? quad_dart(t, x2, kH - 1, iv(x2 + 1, kH), iv(x2, kH))
                        : quad_dart(t, x2, kH - 1, iv(x2, kH), iv(x2 + 1, kH));
    ASSERT_TRUE(t.sew(2, d, e)) << "column " << x;
  }
}

TEST(CgalOracle2, GluingBordersMakesCylinderTorusMoebiusKleinAndProjectivePlane) {
  const std::size_t w = kW, h = kH;
  {
    Twin2 t = quad_twin(kW, kH);
    glue_left_to_right(t, false);
    ASSERT_TRUE(t.agree()) << "cylinder";
    EXPECT_EQ(cell_counts(t.map()),
              (std::vector<std::size_t>{w * (h + 1), w * (h + 1) + w * h, w * h, 1}));
    EXPECT_EQ(t.characteristics(), std::vector<long long>{0});
    glue_bottom_to_top(t, false);
    ASSERT_TRUE(t.agree()) << "torus";
    EXPECT_EQ(cell_counts(t.map()), (std::vector<std::size_t>{w * h, 2 * w * h, w * h, 1}));
    EXPECT_EQ(t.characteristics(), std::vector<long long>{0});
  }
  {
    Twin2 t = quad_twin(kW, kH);
    glue_left_to_right(t, true);
    ASSERT_TRUE(t.agree()) << "Moebius band";
    EXPECT_EQ(cell_counts(t.map()),
              (std::vector<std::size_t>{w * (h + 1), w * (h + 1) + w * h, w * h, 1}));
    EXPECT_EQ(t.characteristics(), std::vector<long long>{0});
    glue_bottom_to_top(t, false);
    ASSERT_TRUE(t.agree()) << "Klein bottle";
    EXPECT_EQ(cell_counts(t.map()), (std::vector<std::size_t>{w * h, 2 * w * h, w * h, 1}));
    EXPECT_EQ(t.characteristics(), std::vector<long long>{0});
  }
  {
    Twin2 t = quad_twin(kW, kH);
    glue_left_to_right(t, true);
    glue_bottom_to_top(t, true);
    ASSERT_TRUE(t.agree()) << "projective plane";
    EXPECT_EQ(cell_counts(t.map()), (std::vector<std::size_t>{w * h + 1, 2 * w * h, w * h, 1}));
    EXPECT_EQ(t.characteristics(), std::vector<long long>{1});
  }
}

// A sew whose two pairs chain three vertices into one: the bottom edge of a single quad, taken
// at (1, 0), onto its left edge taken at (0, 0). Pair one merges (1, 0) with (0, 0), pair two
// (0, 0) with (0, 1): V 4 -> 2, E 4 -> 3, chi 1 -> 0, and one vertex attribute per vertex, as
// in CGAL. (The first kernel leaked the id of the third vertex here; this oracle found it.)
TEST(CgalOracle2, ASewThatChainsThreeVerticesMergesThemIntoOne) {
  Twin2 t = quad_twin(1, 1);
  const Dart d = quad_dart(t, 0, 0, iv(1, 0), iv(0, 0));
  const Dart e = quad_dart(t, 0, 0, iv(0, 0), iv(0, 1));
  ASSERT_TRUE(t.sew(2, d, e));
  EXPECT_TRUE(t.agree());
  EXPECT_EQ(cell_counts(t.map()), (std::vector<std::size_t>{2, 3, 1, 1}));
  EXPECT_EQ(t.map().cell_id_count(kVertex), 2u);
}

struct RandomRun {
  unsigned probes_sewable = 0, probes_refused = 0;
};

/// Random unsews of alpha_i (i in `alphas`) and sews back of what was unsewn, fixed seed.
template <unsigned N>
RandomRun random_unsews_and_sews(Twin<N>& t, std::vector<unsigned> alphas, unsigned steps,
                                 unsigned seed) {
  std::mt19937 rng(seed);
  auto pick = [&](std::size_t n) { return static_cast<std::size_t>(rng() % n); };
  struct Torn {
    unsigned i;
    Dart d, e;
  };
  std::vector<Torn> torn;
  unsigned unsews = 0, sews = 0;
  RandomRun run;
  for (unsigned step = 0; step < steps; ++step) {
    GMap& m = t.map();
    if (torn.empty() || pick(100) < 60) {
      const unsigned i = alphas[pick(alphas.size())];
      std::vector<Dart> linked;
      foreach_dart(m, [&](Dart d) {
        if (!m.is_free(i, d)) linked.push_back(d);
      });
      if (linked.empty()) continue;
      const Dart d = linked[pick(linked.size())];
      torn.push_back({i, d, m.alpha(i, d)});
      t.unsew(i, d);
      ++unsews;
    } else {
      const std::size_t k = pick(torn.size());
      const Torn s = torn[k];
      torn.erase(torn.begin() + static_cast<std::ptrdiff_t>(k));
      if (!m.is_free(s.i, s.d) || !m.is_free(s.i, s.e)) continue;  // sewn back with another
      // CGAL refuses to sew a cell onto itself (two darts of one orbit); MorphoMap allows it
      // when the pairing is an involution. Only compare where both define the answer.
      if (same_orbit(m, s.d, s.e, m.sew_mask(s.i))) continue;
      if (t.sew(s.i, s.d, s.e)) ++sews;
    }
    EXPECT_TRUE(t.agree()) << "step " << step << " (seed " << seed << ")";
    if (::testing::Test::HasFailure()) return run;
    // Probe: would both libraries accept sewing two random darts free for alpha_i? (Not done:
    // only what was unsewn is sewn back.) Darts of one orbit are skipped, as above.
    const unsigned i = alphas[pick(alphas.size())];
    std::vector<Dart> free_darts;
    foreach_dart(m, [&](Dart d) {
      if (m.is_free(i, d)) free_darts.push_back(d);
    });
    for (int probe = 0; probe < 4 && free_darts.size() > 1; ++probe) {
      const Dart d = free_darts[pick(free_darts.size())], e = free_darts[pick(free_darts.size())];
      if (d == e || same_orbit(m, d, e, m.sew_mask(i))) continue;
      bool sewable = false;
      EXPECT_TRUE(t.same_sewability(i, d, e, &sewable)) << "step " << step;
      if (::testing::Test::HasFailure()) return run;
      ++(sewable ? run.probes_sewable : run.probes_refused);
    }
  }
  EXPECT_GT(run.probes_sewable, 0u);
  EXPECT_GT(unsews, steps / 4);
  EXPECT_GT(sews, steps / 10);
  return run;
}

/// Random unsews, and random sews of any two darts free for alpha_i that both libraries accept
/// (fixed seed). Such sews may chain several vertices into one, so only the topology is compared.
template <unsigned N>
void random_arbitrary_sews(Twin<N>& t, std::vector<unsigned> alphas, unsigned steps,
                           unsigned seed) {
  std::mt19937 rng(seed);
  auto pick = [&](std::size_t n) { return static_cast<std::size_t>(rng() % n); };
  unsigned sews = 0, unsews = 0;
  for (unsigned step = 0; step < steps; ++step) {
    GMap& m = t.map();
    const unsigned i = alphas[pick(alphas.size())];
    const bool sewing = pick(100) < 50;
    std::vector<Dart> candidates;
    foreach_dart(m, [&](Dart d) {
      if (m.is_free(i, d) == sewing) candidates.push_back(d);
    });
    if (candidates.size() < 2) continue;
    const Dart d = candidates[pick(candidates.size())];
    if (sewing) {
      const Dart e = candidates[pick(candidates.size())];
      if (d == e || same_orbit(m, d, e, m.sew_mask(i))) continue;  // see random_unsews_and_sews
      if (t.sew(i, d, e)) ++sews;
    } else {
      t.unsew(i, d);
      ++unsews;
    }
    EXPECT_TRUE(t.agree_on_topology()) << "step " << step << " (seed " << seed << ")";
    if (::testing::Test::HasFailure()) return;
  }
  EXPECT_GT(sews, steps / 10);
  EXPECT_GT(unsews, steps / 10);
}

TEST(CgalOracle2, RandomArbitrarySewsKeepTheSameTopology) {
  for (unsigned seed = 1; seed <= 6; ++seed) {
    Twin2 t = quad_twin(4, 3);
    random_arbitrary_sews(t, {2}, 150, seed);
    Twin2 u = quad_twin(4, 3);
    random_arbitrary_sews(u, {0, 1, 2}, 150, 100 + seed);
  }
}

TEST(CgalOracle2, RandomAlpha2UnsewsAndSewsWithAFixedSeed) {
  Twin2 t = quad_twin(kW, kH);
  random_unsews_and_sews(t, {2}, 300, 20240601u);
}

TEST(CgalOracle2, RandomUnsewsAndSewsOfEveryAlphaWithAFixedSeed) {
  Twin2 t = quad_twin(kW, kH);
  // unsewing alpha_0 and alpha_1 makes orbits that no longer match: some probes must be refused
  EXPECT_GT(random_unsews_and_sews(t, {0, 1, 2}, 300, 7u).probes_refused, 0u);
}

// --- 3-maps ----------------------------------------------------------------------------------

constexpr unsigned kX = 5, kY = 4, kZ = 3;

TEST(CgalOracle3, HexGridsAreIsomorphicAndFollowTheFormulas) {
  for (auto [w, h, d] : {std::tuple{1u, 1u, 1u}, {3u, 1u, 2u}, {kX, kY, kZ}}) {
    Twin3 t = hex_twin(w, h, d);
    ASSERT_TRUE(t.agree());
    EXPECT_EQ(cell_counts(t.map()), hex_box_counts(w, h, d));
    EXPECT_EQ(t.characteristics(), std::vector<long long>{1});
  }
}

TEST(CgalOracle3, UnsewingAPlaneOfFacesSplitsTheBlockAndSewingRestoresIt) {
  Twin3 t = hex_twin(kX, kY, kZ);
  const long long z = 1;  // the plane between hexahedron layers 0 and 1
  std::vector<std::pair<Dart, Dart>> torn;
  for (long long y = 0; y < kY; ++y)
    for (long long x = 0; x < kX; ++x) {
      const Dart d = hex_face(t, iv(x, y, z), 2, false);
      torn.emplace_back(d, t.map().alpha(3, d));
      t.unsew(3, d);
      ASSERT_TRUE(t.agree()) << "after unsewing face (" << x << ", " << y << ")";
    }
  EXPECT_EQ(cell_counts(t.map()),
            sum_counts({hex_box_counts(kX, kY, z), hex_box_counts(kX, kY, kZ - z)}));
  EXPECT_EQ(t.characteristics(), (std::vector<long long>{1, 1}));
  for (const auto& [d, e] : torn) {
    ASSERT_TRUE(t.sew(3, d, e));
    ASSERT_TRUE(t.agree());
  }
  EXPECT_EQ(cell_counts(t.map()), hex_box_counts(kX, kY, kZ));
}

TEST(CgalOracle3, UnsewingOnePlanePerAxisMakesEightBoxes) {
  Twin3 t = hex_twin(kX, kY, kZ);
  const std::array<long long, 3> cut{2, 1, 2};  // x = 2, y = 1, z = 2
  const std::array<long long, 3> size{kX, kY, kZ};
  for (int axis = 0; axis < 3; ++axis) {
    const int b = (axis + 1) % 3, c = (axis + 2) % 3;
    for (long long i = 0; i < size[static_cast<std::size_t>(b)]; ++i)
      for (long long j = 0; j < size[static_cast<std::size_t>(c)]; ++j) {
        IVec v{};
        v[static_cast<std::size_t>(axis)] = cut[static_cast<std::size_t>(axis)];
        v[static_cast<std::size_t>(b)] = i;
        v[static_cast<std::size_t>(c)] = j;
        const Dart d = hex_face(t, v, axis, false);
        if (!t.map().is_free(3, d)) t.unsew(3, d);
      }
    ASSERT_TRUE(t.agree()) << "after the cut normal to axis " << axis;
  }
  std::vector<std::vector<std::size_t>> boxes;
  for (auto w : {cut[0], kX - cut[0]})
    for (auto h : {cut[1], kY - cut[1]})
      for (auto d : {cut[2], kZ - cut[2]})
        boxes.push_back(hex_box_counts(static_cast<std::size_t>(w), static_cast<std::size_t>(h),
                                       static_cast<std::size_t>(d)));
  EXPECT_EQ(cell_counts(t.map()), sum_counts(boxes));
  EXPECT_EQ(t.characteristics(), std::vector<long long>(8, 1));
}

TEST(CgalOracle3, RandomFaceUnsewsAndSewsWithAFixedSeed) {
  Twin3 t = hex_twin(kX, kY, kZ);
  random_unsews_and_sews(t, {3}, 200, 1234567u);
}

TEST(CgalOracle3, RandomUnsewsAndSewsOfEveryAlphaWithAFixedSeed) {
  Twin3 t = hex_twin(4, 3, 2);
  EXPECT_GT(random_unsews_and_sews(t, {0, 1, 2, 3}, 200, 99u).probes_refused, 0u);
}

TEST(CgalOracle3, RandomArbitrarySewsKeepTheSameTopology) {
  for (unsigned seed = 1; seed <= 3; ++seed) {
    Twin3 t = hex_twin(3, 2, 2);
    random_arbitrary_sews(t, {3}, 120, seed);
    Twin3 u = hex_twin(3, 2, 2);
    random_arbitrary_sews(u, {0, 1, 2, 3}, 120, 100 + seed);
  }
}

TEST(CgalOracle3, ARingOfHexahedraIsASolidTorusUntilItIsCut) {
  // 4 x 4 x 2 voxels without the central 2 x 2 column: a thick ring, chi = 0
  const unsigned w = 4, h = 4, d = 2;
  std::vector<std::uint8_t> occupied(w * h * d, 1);
  for (unsigned z = 0; z < d; ++z)
    for (unsigned y = 1; y < 3; ++y)
      for (unsigned x = 1; x < 3; ++x) occupied[(z * h + y) * w + x] = 0;
  Twin3 t = hex_twin(w, h, d, occupied);
  ASSERT_TRUE(t.agree());
  EXPECT_EQ(t.characteristics(), std::vector<long long>{0});
  EXPECT_EQ(cell_counts(t.map())[3], 24u);
  // cut the ring once (the faces x = 1 between voxels x = 0 and x = 1, y = 0): a bent bar, a ball
  for (long long z = 0; z < d; ++z) t.unsew(3, hex_face(t, iv(1, 0, z), 0, false));
  ASSERT_TRUE(t.agree());
  EXPECT_EQ(t.characteristics(), std::vector<long long>{1});
  // a second cut on the other side: two bars
  for (long long z = 0; z < d; ++z) t.unsew(3, hex_face(t, iv(1, 3, z), 0, false));
  ASSERT_TRUE(t.agree());
  EXPECT_EQ(t.characteristics(), (std::vector<long long>{1, 1}));
}

}  // namespace
}  // namespace morphomap
