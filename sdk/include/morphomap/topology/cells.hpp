#pragma once
// Cells that carry their dimension in their type, where it is fixed (after CGoGN's Vertex, Edge,
// Face, Volume): a handle on one dart of the cell, and the traversals of traversal.hpp in that
// form, so a loop says what it walks and a face cannot be passed where a vertex is meant:
//
//   foreach_cell<Face>(map, [&](Face f) { ... foreach_incident<Vertex>(map, f, ...); });
//
// Where the dimension is a run-time value (a parameter, a Cells port), AnyCell and the
// traversal.hpp functions taking `unsigned dim` are the same walks.

#include <cstdint>

#include "morphomap/topology/gmap.hpp"
#include "morphomap/topology/traversal.hpp"

namespace morphomap {

template <unsigned Dim>
struct Cell {
  static constexpr unsigned dimension = Dim;
  Dart dart = kNoDart;
  friend bool operator==(const Cell&, const Cell&) = default;
};
using Vertex = Cell<kVertex>;
using Edge = Cell<kEdge>;
using Face = Cell<kFace>;
using Volume = Cell<kVolume>;

/// A cell whose dimension is known at run time only.
struct AnyCell {
  unsigned dimension = 0;
  Dart dart = kNoDart;
  template <unsigned Dim>
  AnyCell(Cell<Dim> c) : dimension(Dim), dart(c.dart) {}  // NOLINT: every typed cell is one
  AnyCell(unsigned dim, Dart d) : dimension(dim), dart(d) {}
  friend bool operator==(const AnyCell&, const AnyCell&) = default;
};

/// Calls f(C) with every C-cell of the map, each by its smallest dart, in dart order.
template <class C, class F>
void foreach_cell(const GMap& m, F&& f) {
  foreach_cell(m, C::dimension, [&](Dart d) { return detail::call_continue(f, C{d}); });
}

/// Calls f(Dart) on every dart of the cell.
template <unsigned Dim, class F>
void foreach_dart_of(const GMap& m, Cell<Dim> c, F&& f) {
  foreach_dart_of_cell(m, Dim, c.dart, std::forward<F>(f));
}

/// Calls f(To) with each To-cell incident to `c` (the vertices of a face, the faces around a
/// vertex), each once.
template <class To, unsigned Dim, class F>
void foreach_incident(const GMap& m, Cell<Dim> c, F&& f) {
  foreach_incident_cell(m, Dim, c.dart, To::dimension,
                        [&](Dart d) { return detail::call_continue(f, To{d}); });
}

template <class C>
std::size_t count(const GMap& m) {
  return count_cells(m, C::dimension);
}

/// The cell's id in its dimension (the dimension must be numbered).
template <unsigned Dim>
std::uint32_t cell_id(const GMap& m, Cell<Dim> c) {
  return m.cell_id(Dim, c.dart);
}

template <unsigned Dim>
bool same_cell(const GMap& m, Cell<Dim> a, Cell<Dim> b) {
  return same_orbit(m, a.dart, b.dart, cell_mask(m.dimension(), Dim));
}

}  // namespace morphomap
