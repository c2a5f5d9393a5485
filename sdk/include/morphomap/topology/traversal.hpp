#pragma once
// Orbit and cell traversal as free functions over a map, taking lambdas (CGoGN style):
//
//   foreach_cell(m, kVertex, [&](Dart v) { ... });          // one dart per vertex
//   foreach_dart_of_orbit(m, d, cell_mask(2, kFace), f);     // every dart of d's face
//
// A callback may return void, or bool where false stops the traversal. The dart handed out for a
// cell is the smallest index of its orbit, so iteration order is deterministic.

#include <cstddef>
#include <cstdint>
#include <type_traits>
#include <vector>

#include "morphomap/topology/gmap.hpp"

namespace morphomap {

namespace detail {
template <class F, class T>
bool call_continue(F& f, T d) {  // a dart, or a typed cell (cells.hpp)
  if constexpr (std::is_same_v<std::invoke_result_t<F&, T>, bool>) {
    return f(d);
  } else {
    f(d);
    return true;
  }
}

/// Set bits of a mask (a handful at most; no popcount instruction is assumed on this target).
inline unsigned mask_bits(OrbitMask mask) {
  unsigned n = 0;
  for (; mask; mask &= mask - 1) ++n;
  return n;
}

/// Orbits of at most two involutions are paths or cycles: walk them without marks, alternating
/// alpha_a and alpha_b from d until back at d (a cycle) or at a free dart (a path: then walk the
/// other way from d). Returns false if f asked to stop.
template <class F>
bool walk_two(const GMap& m, Dart d, unsigned a, unsigned b, F& f) {
  if (!call_continue(f, d)) return false;
  const Dart* A = m.alpha_array(a).data();
  const Dart* B = m.alpha_array(b).data();
  Dart cur = d;
  for (;;) {
    Dart nxt = A[cur];
    if (nxt == cur) break;  // a path: walk the other way from d
    if (nxt == d) return true;
    if (!call_continue(f, nxt)) return false;
    cur = nxt;
    nxt = B[cur];
    if (nxt == cur) break;
    if (nxt == d) return true;  // a cycle, closed
    if (!call_continue(f, nxt)) return false;
    cur = nxt;
  }
  cur = d;
  for (;;) {
    Dart nxt = B[cur];
    if (nxt == cur) return true;
    if (!call_continue(f, nxt)) return false;
    cur = nxt;
    nxt = A[cur];
    if (nxt == cur) return true;
    if (!call_continue(f, nxt)) return false;
    cur = nxt;
  }
}

template <class F>
bool walk_one(const GMap& m, Dart d, unsigned a, F& f) {
  if (!call_continue(f, d)) return false;
  const Dart e = m.alpha(a, d);
  return e == d || call_continue(f, e);
}

/// General orbit: depth-first with the given marker (the orbit's darts stay marked).
template <class F>
bool walk_marked(const GMap& m, Dart d, OrbitMask mask, DartMarker& marker, F&& f) {
  auto& stack = marker.scratch_stack();
  const std::size_t base = stack.size();
  marker.mark(d);
  stack.push_back(d);
  const unsigned n = m.dimension();
  while (stack.size() > base) {
    const Dart x = stack.back();
    stack.pop_back();
    if (!call_continue(f, x)) {
      stack.resize(base);
      return false;
    }
    for (unsigned i = 0; i <= n; ++i) {
      if (!(mask & alpha_bit(i))) continue;
      const Dart y = m.alpha(i, x);
      if (!marker.is_marked(y)) {
        marker.mark(y);
        stack.push_back(y);
      }
    }
  }
  return true;
}

inline unsigned lowest_bit(OrbitMask mask) {
  return static_cast<unsigned>(__builtin_ctz(mask));
}
}  // namespace detail

/// Calls f on every dart of the orbit of d over the involutions in `mask`.
template <class F>
void foreach_dart_of_orbit(const GMap& m, Dart d, OrbitMask mask, F&& f) {
  mask &= all_alphas(m.dimension());
  const unsigned bits = detail::mask_bits(mask);
  if (bits == 0) {
    detail::call_continue(f, d);
  } else if (bits == 1) {
    detail::walk_one(m, d, detail::lowest_bit(mask), f);
  } else if (bits == 2) {
    const unsigned a = detail::lowest_bit(mask);
    detail::walk_two(m, d, a, detail::lowest_bit(mask & ~alpha_bit(a)), f);
  } else {
    DartMarker marker(m);
    detail::walk_marked(m, d, mask, marker, f);
  }
}

/// Calls f on every dart of the cell of dimension `dim` that contains d (dim n+1: component).
template <class F>
void foreach_dart_of_cell(const GMap& m, unsigned dim, Dart d, F&& f) {
  foreach_dart_of_orbit(m, d, cell_mask(m.dimension(), dim), std::forward<F>(f));
}

/// Number of darts in the orbit of d over `mask`.
inline std::size_t orbit_size(const GMap& m, Dart d, OrbitMask mask) {
  std::size_t n = 0;
  foreach_dart_of_orbit(m, d, mask, [&](Dart) { ++n; });
  return n;
}

/// True when e lies in the orbit of d over `mask`.
inline bool same_orbit(const GMap& m, Dart d, Dart e, OrbitMask mask) {
  bool found = false;
  foreach_dart_of_orbit(m, d, mask, [&](Dart x) { return !(found = (x == e)); });
  return found;
}

/// Calls f on every live dart, in index order.
template <class F>
void foreach_dart(const GMap& m, F&& f) {
  const std::size_t n = m.capacity();
  for (Dart d = 0; d < n; ++d)
    if (m.is_alive(d) && !detail::call_continue(f, d)) return;
}

/// Calls f on one dart (the smallest) of every orbit over `mask`.
template <class F>
void foreach_orbit(const GMap& m, OrbitMask mask, F&& f) {
  mask &= all_alphas(m.dimension());
  DartMarker visited(m, DartMarker::kWholeMap);
  const std::size_t n = m.capacity();
  const unsigned bits = detail::mask_bits(mask);
  const unsigned a = bits ? detail::lowest_bit(mask) : 0;
  const unsigned b = bits > 1 ? detail::lowest_bit(mask & ~alpha_bit(a)) : 0;
  // the marker covers every dart below n (f must not add darts, as alpha0 below assumes too):
  // set and test its bits without its bounds checks
  std::uint64_t* const words = visited.words();
  auto mark = [words](Dart x) { words[x >> 6] |= std::uint64_t{1} << (x & 63); };
  const Dart* alpha0 = m.alpha_array(0).data();  // a deleted dart has alpha_0 == kNoDart
  for (Dart d = 0; d < n; ++d) {
    if (alpha0[d] == kNoDart || ((words[d >> 6] >> (d & 63)) & 1)) continue;
    if (!detail::call_continue(f, d)) return;
    if (bits == 2) {
      detail::walk_two(m, d, a, b, mark);  // vertices, edges and faces of a 2-map
    } else if (bits == 1) {
      detail::walk_one(m, d, a, mark);
    } else if (bits == 0) {
      mark(d);
    } else {
      detail::walk_marked(m, d, mask, visited, mark);
    }
  }
}

/// Calls f on one dart (the smallest) of every cell of dimension `dim` (n+1: components).
template <class F>
void foreach_cell(const GMap& m, unsigned dim, F&& f) {
  foreach_orbit(m, cell_mask(m.dimension(), dim), std::forward<F>(f));
}

inline std::size_t count_orbits(const GMap& m, OrbitMask mask) {
  std::size_t n = 0;
  foreach_orbit(m, mask, [&](Dart) { ++n; });
  return n;
}

/// Number of cells of dimension `dim` (n+1: connected components).
inline std::size_t count_cells(const GMap& m, unsigned dim) {
  return count_orbits(m, cell_mask(m.dimension(), dim));
}

/// Calls f on one dart of each cell of dimension `to_dim` incident to the `from_dim`-cell of d
/// (the faces around a vertex, the vertices of a volume, ...). Each incident cell once.
template <class F>
void foreach_incident_cell(const GMap& m, unsigned from_dim, Dart d, unsigned to_dim, F&& f) {
  const unsigned n = m.dimension();
  const OrbitMask to_mask = cell_mask(n, to_dim);
  DartMarker seen(m);  // darts of incident cells already reported
  DartMarker inner(m);
  foreach_dart_of_orbit(m, d, cell_mask(n, from_dim), [&](Dart x) {
    if (seen.is_marked(x)) return true;
    if (!detail::call_continue(f, x)) return false;
    // mark the part of x's to_dim-cell that lies in the from-cell is not enough: mark it whole
    inner.clear();
    detail::walk_marked(m, x, to_mask, inner, [&](Dart y) { seen.mark(y); });
    return true;
  });
}

/// Calls f on one dart of each cell of dimension `dim` that shares a cell of dimension
/// `through_dim` with the cell of d (vertices through edges, faces through edges or vertices,
/// volumes through faces), the cell of d itself excluded. Each adjacent cell once.
template <class F>
void foreach_adjacent_cell(const GMap& m, unsigned dim, Dart d, unsigned through_dim, F&& f) {
  const unsigned n = m.dimension();
  const OrbitMask own = cell_mask(n, dim);
  DartMarker self(m);
  DartMarker seen(m);
  DartMarker inner(m);
  detail::walk_marked(m, d, own, self, [](Dart) {});
  foreach_incident_cell(m, dim, d, through_dim, [&](Dart t) {
    bool go_on = true;
    foreach_incident_cell(m, through_dim, t, dim, [&](Dart c) {
      if (self.is_marked(c) || seen.is_marked(c)) return true;
      inner.clear();
      detail::walk_marked(m, c, own, inner, [&](Dart y) { seen.mark(y); });
      return go_on = detail::call_continue(f, c);
    });
    return go_on;
  });
}

/// Calls f on every dart free for alpha_i (i defaults to n: the boundary of the object).
template <class F>
void foreach_boundary_dart(const GMap& m, F&& f, int i = -1) {
  const unsigned a = i < 0 ? m.dimension() : static_cast<unsigned>(i);
  foreach_dart(m, [&](Dart d) { return !m.is_free(a, d) || detail::call_continue(f, d); });
}

/// Per connected component: one dart of it, its number of cells of each dimension 0..n, and its
/// Euler characteristic sum_k (-1)^k c_k.
struct ComponentEuler {
  Dart dart = kNoDart;
  std::vector<std::size_t> cells;  // cells[k] = number of k-cells
  long long characteristic = 0;
};
std::vector<ComponentEuler> euler_characteristics(const GMap& m);

/// Cells of every dimension 0..n+1 (the last is the number of connected components).
std::vector<std::size_t> cell_counts(const GMap& m);

}  // namespace morphomap
