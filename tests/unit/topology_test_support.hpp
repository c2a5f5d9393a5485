#pragma once
// Reference implementations for the G-map kernel tests, written independently of the kernel's
// traversal code: union-find over darts for orbits and cells, a snapshot of the whole map state
// for "nothing changed" checks, and helpers to build polygons and hexahedra through the public
// add_dart/sew API (so that cell ids and attributes are kept by the kernel, not rebuilt).

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <map>
#include <numeric>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "morphomap/topology/gmap.hpp"
#include "morphomap/topology/traversal.hpp"

namespace morphomap::test {

/// Union-find whose root is always the smallest dart of its set.
class MinDsu {
 public:
  explicit MinDsu(std::size_t n) : parent_(n) {
    std::iota(parent_.begin(), parent_.end(), Dart{0});
  }
  Dart find(Dart x) {
    while (parent_[x] != x) {
      parent_[x] = parent_[parent_[x]];
      x = parent_[x];
    }
    return x;
  }
  void unite(Dart a, Dart b) {
    a = find(a);
    b = find(b);
    if (a == b) return;
    if (a < b) {
      parent_[b] = a;
    } else {
      parent_[a] = b;
    }
  }

 private:
  std::vector<Dart> parent_;
};

/// The involutions of a map as plain arrays (alive[d] false for deleted darts).
struct AlphaModel {
  unsigned n = 0;
  std::vector<std::vector<Dart>> alpha;  // alpha[i][d]
  std::vector<bool> alive;

  std::size_t size() const { return alive.size(); }
  std::size_t live_count() const {
    return static_cast<std::size_t>(std::count(alive.begin(), alive.end(), true));
  }
};

inline AlphaModel read_alphas(const GMap& m) {
  AlphaModel a;
  a.n = m.dimension();
  a.alpha.assign(a.n + 1, std::vector<Dart>(m.capacity()));
  a.alive.assign(m.capacity(), false);
  for (Dart d = 0; d < m.capacity(); ++d) {
    a.alive[d] = m.is_alive(d);
    if (!a.alive[d]) continue;
    for (unsigned i = 0; i <= a.n; ++i) a.alpha[i][d] = m.alpha(i, d);
  }
  return a;
}

/// For every live dart, the smallest dart of its orbit over `mask` (kNoDart for deleted darts).
inline std::vector<Dart> orbit_labels(const AlphaModel& a, OrbitMask mask) {
  MinDsu dsu(a.size());
  for (Dart d = 0; d < a.size(); ++d) {
    if (!a.alive[d]) continue;
    for (unsigned i = 0; i <= a.n; ++i)
      if (mask & alpha_bit(i)) dsu.unite(d, a.alpha[i][d]);
  }
  std::vector<Dart> label(a.size(), kNoDart);
  for (Dart d = 0; d < a.size(); ++d)
    if (a.alive[d]) label[d] = dsu.find(d);
  return label;
}

inline std::size_t count_labels(const AlphaModel& a, const std::vector<Dart>& label) {
  std::size_t n = 0;
  for (Dart d = 0; d < a.size(); ++d)
    if (a.alive[d] && label[d] == d) ++n;
  return n;
}

inline std::vector<Dart> cell_labels(const AlphaModel& a, unsigned dim) {
  return orbit_labels(a, cell_mask(a.n, dim));
}

/// Sorted darts of the orbit of d over mask, by the reference.
inline std::vector<Dart> ref_orbit(const AlphaModel& a, Dart d, OrbitMask mask) {
  const auto label = orbit_labels(a, mask);
  std::vector<Dart> out;
  for (Dart x = 0; x < a.size(); ++x)
    if (a.alive[x] && label[x] == label[d]) out.push_back(x);
  return out;
}

/// First violation of the G-map rules found by the reference, or empty: every alpha_i maps live
/// darts to live darts and is an involution, and alpha_i alpha_j is an involution for j >= i + 2
/// (checked as (alpha_i alpha_j)^2 = identity, not as the kernel's commutation test).
inline std::string ref_gmap_violation(const AlphaModel& a) {
  for (Dart d = 0; d < a.size(); ++d) {
    if (!a.alive[d]) continue;
    for (unsigned i = 0; i <= a.n; ++i) {
      const Dart e = a.alpha[i][d];
      if (e >= a.size() || !a.alive[e])
        return "alpha_" + std::to_string(i) + "(" + std::to_string(d) + ") is not live";
      if (a.alpha[i][e] != d)
        return "alpha_" + std::to_string(i) + " not an involution at " + std::to_string(d);
    }
    for (unsigned i = 0; i <= a.n; ++i)
      for (unsigned j = i + 2; j <= a.n; ++j) {
        Dart x = d;
        for (int k = 0; k < 2; ++k) x = a.alpha[i][a.alpha[j][x]];
        if (x != d)
          return "alpha_" + std::to_string(i) + " alpha_" + std::to_string(j) +
                 " is not an involution at dart " + std::to_string(d);
      }
  }
  return {};
}

/// The involutions a sew/unsew(i, ...) acts over, computed independently of GMap::sew_mask.
inline OrbitMask ref_sew_mask(unsigned n, unsigned i) {
  OrbitMask m = 0;
  for (unsigned j = 0; j <= n; ++j)
    if (j + 1 < i || j > i + 1) m |= alpha_bit(j);
  return m;
}

/// The pairs sew(i, d, e) must link, or nothing when the sew is impossible (reference BFS).
inline std::optional<std::vector<std::pair<Dart, Dart>>> ref_sew_pairs(const AlphaModel& a,
                                                                       unsigned i, Dart d, Dart e) {
  if (i > a.n) return std::nullopt;
  if (d >= a.size() || e >= a.size() || !a.alive[d] || !a.alive[e] || d == e) return std::nullopt;
  const OrbitMask mask = ref_sew_mask(a.n, i);
  std::map<Dart, Dart> phi, inverse;
  std::vector<std::pair<Dart, Dart>> pairs;
  std::vector<Dart> queue{d};
  phi[d] = e;
  inverse[e] = d;
  for (std::size_t k = 0; k < queue.size(); ++k) {
    const Dart x = queue[k];
    const Dart y = phi[x];
    if (a.alpha[i][x] != x || a.alpha[i][y] != y) return std::nullopt;
    pairs.emplace_back(x, y);
    for (unsigned j = 0; j <= a.n; ++j) {
      if (!(mask & alpha_bit(j))) continue;
      const Dart x2 = a.alpha[j][x], y2 = a.alpha[j][y];
      if ((x2 == x) != (y2 == y)) return std::nullopt;
      auto it = phi.find(x2);
      if (it != phi.end()) {
        if (it->second != y2) return std::nullopt;
        continue;
      }
      if (inverse.count(y2)) return std::nullopt;
      phi[x2] = y2;
      inverse[y2] = x2;
      queue.push_back(x2);
    }
  }
  for (const auto& [x, y] : pairs) {
    if (x == y) return std::nullopt;
    auto it = phi.find(y);
    if (it != phi.end() && it->second != x) return std::nullopt;
  }
  return pairs;
}

/// Equal live darts with equal involutions (deleted darts' slots are not compared).
inline bool operator==(const AlphaModel& a, const AlphaModel& b) {
  if (a.n != b.n || a.alive != b.alive) return false;
  for (unsigned i = 0; i <= a.n; ++i)
    for (Dart d = 0; d < a.size(); ++d)
      if (a.alive[d] && a.alpha[i][d] != b.alpha[i][d]) return false;
  return true;
}

/// Everything observable about a map: involutions of live darts, cell ids of numbered
/// dimensions, id counts, and a caller-provided dump of attribute values.
struct Snapshot {
  std::size_t capacity = 0, darts = 0;
  AlphaModel alphas;
  std::vector<std::vector<std::uint32_t>> ids;  // ids[dim][dart], empty when not numbered
  std::vector<std::size_t> id_count, id_capacity;
  std::string values;

  bool operator==(const Snapshot&) const = default;
};

inline Snapshot snapshot(const GMap& m, std::string values = {}) {
  Snapshot s;
  s.capacity = m.capacity();
  s.darts = m.dart_count();
  s.alphas = read_alphas(m);
  for (unsigned dim = 0; dim <= m.dimension(); ++dim) {
    std::vector<std::uint32_t> ids;
    if (m.has_cell_ids(dim))
      for (Dart d = 0; d < m.capacity(); ++d) ids.push_back(m.is_alive(d) ? m.cell_id(dim, d) : 0u);
    s.ids.push_back(std::move(ids));
    s.id_count.push_back(m.cell_id_count(dim));
    s.id_capacity.push_back(m.cell_id_capacity(dim));
  }
  s.values = std::move(values);
  return s;
}

/// A connected piece to insert: its involutions on darts [0, size) (from any valid map).
struct Template {
  unsigned n = 0;
  std::vector<std::vector<Dart>> alpha;
  std::size_t size() const { return alpha.empty() ? 0 : alpha[0].size(); }
};

inline Template template_of(const GMap& m) {
  Template t;
  t.n = m.dimension();
  t.alpha.assign(t.n + 1, std::vector<Dart>(m.capacity()));
  for (unsigned i = 0; i <= t.n; ++i)
    for (Dart d = 0; d < m.capacity(); ++d) t.alpha[i][d] = m.alpha(i, d);
  return t;
}

/// A closed polygon (k edges, 2k darts) as a cell of an n-map; for n == 1 optionally open.
inline Template polygon_template(unsigned n, unsigned k, bool closed = true) {
  Template t;
  t.n = n;
  t.alpha.assign(n + 1, std::vector<Dart>(2 * k));
  for (unsigned i = 0; i <= n; ++i)
    for (Dart d = 0; d < 2 * k; ++d) t.alpha[i][d] = d;
  for (Dart s = 0; s < k; ++s) {
    t.alpha[0][2 * s] = 2 * s + 1;
    t.alpha[0][2 * s + 1] = 2 * s;
    if (closed || s + 1 < k) {
      const Dart a = 2 * s + 1, b = (2 * s + 2) % (2 * k);
      t.alpha[1][a] = b;
      t.alpha[1][b] = a;
    }
  }
  return t;
}

/// Inserts a copy of t with add_dart and sew (alpha_0 first, then alpha_1, ...), so the kernel
/// maintains cell ids and attribute columns itself. Returns the new darts, in template order.
inline std::vector<Dart> insert_template(GMap& m, const Template& t) {
  std::vector<Dart> darts(t.size());
  for (auto& d : darts) d = m.add_dart();
  for (unsigned i = 0; i <= t.n; ++i)
    for (Dart x = 0; x < t.size(); ++x) {
      const Dart y = t.alpha[i][x];
      if (y <= x || !m.is_free(i, darts[x])) continue;
      m.sew(i, darts[x], darts[y]);
    }
  return darts;
}

}  // namespace morphomap::test
