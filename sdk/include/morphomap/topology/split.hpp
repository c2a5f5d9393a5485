#pragma once
// Splits that insert cells inside a cell: a face cut by a new edge, a volume cut by a new face.
// Both are written with the kernel's public sew/unsew, so cell ids and attributes stay consistent:
// a split cell gives the new cell a copy of its values (unsew), and the new darts' fresh cells are
// merged into the existing ones with the existing cell given first (sew), so they keep their values
// under the default keep_first policy. Vertex positions are restored explicitly whatever the
// policy, since no new vertex is ever created.

#include <span>

#include "morphomap/topology/cells.hpp"
#include "morphomap/topology/gmap.hpp"

namespace morphomap {

/// What split_face made: the new edge, by its dart alpha_1-linked to d1 (on the side of the face
/// that keeps d1), and the face cut off, by a dart of the piece that does not hold d1.
struct FaceCut {
  Edge edge;
  Face face;
};

/// What split_volume made: the new face, by its dart facing the region that holds loop[0]'s
/// face, and the volume cut off, by a dart of its other side.
struct VolumeCut {
  Face face;
  Volume volume;
};

/// Cuts the face of d1 by a new edge between the vertex of d1 and the vertex of d2 (2-maps and
/// 3-maps). d2 is any dart of the same face at another vertex; the face must be closed (no dart
/// free for alpha_0 or alpha_1). In a 3-map a face sewn along alpha_3 is cut on both sides, so the
/// neighbouring volume sees the same new edge. Adds 4 darts (8 when alpha_3-sewn), one edge and one
/// face; vertices and volumes are unchanged. Returns the new edge and face (FaceCut). Throws
/// TopologyError, touching nothing, when the cut is impossible.
FaceCut split_face(GMap& map, Dart d1, Dart d2);

/// Cuts the volume of a 3-map by a new face bounded by a closed loop of its edges. `loop` holds one
/// dart of the volume on each edge of the loop, in any order; the edges must form one simple cycle
/// that separates the volume's boundary into two regions, and each must lie on two faces of the
/// volume (alpha_2-sewn). Inserts a 2-cell of 2 x 2 k darts (k edges): its two sides are
/// alpha_3-sewn to each other and alpha_2-sewn to the faces of either region, so the volume becomes
/// two. Adds one face and one volume; vertices and edges are unchanged. Returns the new face and
/// volume (VolumeCut). Throws TopologyError, touching nothing, when the loop does not qualify.
VolumeCut split_volume(GMap& map, std::span<const Dart> loop);

}  // namespace morphomap
