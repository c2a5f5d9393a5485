#pragma once
// Builders that add ready-made structures to a mass-interaction scene. Each appends masses (its
// first mass gets the index scene.mass_count() had before the call) and links, adds its point
// groups, and returns the index of its first mass.

#include <array>
#include <cstdint>
#include <string>

#include <glm/vec3.hpp>

#include "morphomap/motion/mass_interaction.hpp"

namespace morphomap {

enum class ClothPin : std::uint8_t { none, top_row, top_corners };
enum class ClothPlacement : std::uint8_t { quad_centres, vertices };

/// Borders of a cloth, as bits (left: smallest x, bottom: smallest y).
inline constexpr std::uint8_t kBorderLeft = 1, kBorderRight = 2, kBorderBottom = 4, kBorderTop = 8;

/// A weak band across a cloth: the links that cross it become cohesive links with their own,
/// lower, break threshold (the cloth tears there first). The band is perpendicular to `axis`
/// (0: x, a vertical band; 1: y) and covers the coordinates within width / 2 of
/// origin[axis] + at * extent (extent: the cloth's size along the axis, at in [0, 1]). A link is
/// in the band when it is not parallel to it and its span along the axis overlaps the band's
/// open interval; with width 0, when its two masses lie strictly on either side of the centre line.
struct FrailtyBand {
  bool enabled = false;
  int axis = 0;
  double at = 0.5;
  double width = 0.0;
  double break_elongation = 0.01;
  double stiffness_scale = 1.0;  // the band's links' stiffness, relative to the cloth's
};

/// A columns x rows grid of masses in the plane z = origin.z, mass (c, r) with index
/// first + r * columns + c. With placement quad_centres (the default) mass (c, r) sits at the
/// centre of quad (c, r) of a columns x rows grid of spacing-sized quads whose corner is origin, in
/// make_quad_grid's quad order; with placement vertices it sits at origin + (c, r, 0) * spacing.
/// Structural links join horizontal and vertical neighbours, shear links both diagonals of each
/// square of four masses. With break_elongation > 0 every link is cohesive (the cloth can tear).
/// Pinned masses (`pin` and pinned_borders) are fixed; masses on pulled_borders are driven at
/// pull_velocity (a pulled border wins over a pinned one at a shared corner). Groups:
/// "<name>", "<name>.pinned", "<name>.pulled", "<name>.frailty" (the masses of the band's links),
/// each only when not empty.
struct ClothGridOptions {
  std::uint32_t columns = 2, rows = 2;  // >= 2 each
  double spacing = 0.1;
  glm::dvec3 origin{0.0};
  double mass = 0.01;  // per mass
  double stiffness = 50.0;
  double shear_stiffness = 10.0;
  double damping = 0.005;
  double break_elongation = 0.0;
  ClothPlacement placement = ClothPlacement::quad_centres;
  ClothPin pin = ClothPin::top_row;  // top = the row of highest y (r = rows - 1)
  std::uint8_t pinned_borders = 0;   // kBorder* bits, besides `pin`
  std::uint8_t pulled_borders = 0;   // kBorder* bits
  glm::dvec3 pull_velocity{0.0};
  FrailtyBand frailty;
  std::string name = "cloth";
};
std::uint32_t add_cloth_grid(MassInteractionScene& scene, const ClothGridOptions& options);

/// An nx x ny x nz lattice of masses, index first + (k ny + j) nx + i for the mass at
/// origin + (i, j, k) * spacing; spring_damper links (cohesive with break_elongation > 0) join
/// the 6 axis neighbours and, with diagonals, the 12 face diagonals and 4 body diagonals of
/// each cell, so the lattice holds its shape. Group "<name>".
struct LatticeOptions {
  std::uint32_t nx = 2, ny = 2, nz = 2;  // >= 1 each
  double spacing = 0.1;
  glm::dvec3 origin{0.0};
  double mass = 0.01;
  double stiffness = 100.0;
  double damping = 0.01;
  bool diagonals = true;
  double break_elongation = 0.0;
  std::string name = "lattice";
};
std::uint32_t add_lattice(MassInteractionScene& scene, const LatticeOptions& options);

/// The parameters of a lattice's links in one region.
struct LinkMaterial {
  double stiffness = 100.0;
  double damping = 0.01;
  double break_elongation = 0.0;  // > 0: cohesive links that break past it
};

/// Faces of a lattice, as bits.
inline constexpr std::uint8_t kFaceXMin = 1, kFaceXMax = 2, kFaceYMin = 4, kFaceYMax = 8,
                              kFaceZMin = 16, kFaceZMax = 32;

/// A thick plate: an nx x ny x nz lattice with one mass at the centre of each voxel of a grid of
/// spacing-sized voxels whose corner is origin (make_hex_grid's voxel order: index
/// first + (k ny + j) nx + i), linked as add_lattice does, with two materials: a link whose two
/// masses lie in the half-open index box [hard_begin, hard_end) is hard, every other link soft.
/// Masses on pinned_faces are fixed; the others start at `velocity`. Groups "<name>",
/// "<name>.hard", "<name>.soft", "<name>.pinned" (when not empty).
struct ThickPlateOptions {
  std::uint32_t nx = 8, ny = 8, nz = 2;  // >= 1 each
  double spacing = 0.1;
  glm::dvec3 origin{0.0};
  double mass = 0.01;
  LinkMaterial soft{50.0, 0.01, 0.0};
  LinkMaterial hard{500.0, 0.02, 0.0};
  std::array<std::uint32_t, 3> hard_begin{0, 0, 0}, hard_end{0, 0, 0};  // empty: all soft
  bool diagonals = true;
  std::uint8_t pinned_faces = 0;  // kFace* bits
  glm::dvec3 velocity{0.0};
  std::string name = "plate";
};
std::uint32_t add_thick_plate(MassInteractionScene& scene, const ThickPlateOptions& options);

/// Material flaws: the break elongation of every cohesive link in links[first_link, first_link +
/// count) is scaled by a factor drawn uniformly from [1 - spread, 1 + spread] (spread in [0, 1)),
/// from a hash of (seed, link index), so a scene gives the same links on every run and machine.
/// A uniform lattice breaks along straight lattice planes; flaws make its cracks wander, as a
/// real material's do. Other links are left alone.
void scatter_break_elongations(MassInteractionScene& scene, std::uint32_t first_link,
                               std::uint32_t count, double spread, std::uint64_t seed);

/// A deformable box: an n x n x n lattice (voxel centres, as add_thick_plate) of one material;
/// with fix_bottom the bottom layer (smallest y) is fixed, and with a non-zero press_velocity the
/// top layer is driven at it (press it down to squash the box). Groups "<name>",
/// "<name>.bottom", "<name>.top".
struct DeformableBoxOptions {
  std::uint32_t nx = 4, ny = 4, nz = 4;  // >= 2 each
  double spacing = 0.1;
  glm::dvec3 origin{0.0};
  double mass = 0.01;
  LinkMaterial material{200.0, 0.05, 0.0};
  bool diagonals = true;
  bool fix_bottom = true;
  glm::dvec3 press_velocity{0.0, -0.05, 0.0};
  glm::dvec3 velocity{0.0};  // of the free masses
  std::string name = "box";
};
std::uint32_t add_deformable_box(MassInteractionScene& scene, const DeformableBoxOptions& options);

/// Two regular tetrahedra of 4 masses (6 spring_damper edges each) whose apexes face each other
/// along x, gap apart, joined apex to apex by one cohesive link; they start moving apart at
/// `speed` each, so the link stretches, breaks past break_elongation and the two separate.
/// Masses first..first+3 form "<name>.a" (apex first), first+4..first+7 "<name>.b"; the cohesive
/// link is the last link added.
struct TwoTetrahedraOptions {
  glm::dvec3 center{0.0};
  double edge = 1.0;
  double gap = 0.5;
  double mass = 0.1;
  double stiffness = 200.0;
  double damping = 0.05;
  double cohesive_stiffness = 5.0;  // weak enough for `speed` to break it
  double cohesive_damping = 0.0;
  double break_elongation = 0.25;
  double speed = 1.0;
  std::string name = "tetrahedra";
};
std::uint32_t add_two_tetrahedra(MassInteractionScene& scene, const TwoTetrahedraOptions& options);

}  // namespace morphomap
