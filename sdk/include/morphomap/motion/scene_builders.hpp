#pragma once
// Builders that add ready-made structures to a mass-interaction scene. Each appends masses (its
// first mass gets the index scene.mass_count() had before the call) and links, adds its point
// groups, and returns the index of its first mass.

#include <cstdint>
#include <string>

#include <glm/vec3.hpp>

#include "morphomap/motion/mass_interaction.hpp"

namespace morphomap {

enum class ClothPin : std::uint8_t { none, top_row, top_corners };

/// A columns x rows grid of masses in the plane z = origin.z; mass (c, r) is at
/// origin + (c, r, 0) * spacing with index first + r * columns + c (the vertex order of a quad grid
/// of (columns - 1) x (rows - 1) quads). Structural links join horizontal and vertical neighbours,
/// shear links both diagonals of each quad. With break_elongation > 0 every link is cohesive (the
/// cloth can tear). Pinned masses are fixed and form the group "<name>.pinned".
struct ClothGridOptions {
  std::uint32_t columns = 2, rows = 2;  // >= 2 each
  double spacing = 0.1;
  glm::dvec3 origin{0.0};
  double mass = 0.01;  // per mass
  double stiffness = 50.0;
  double shear_stiffness = 10.0;
  double damping = 0.005;
  double break_elongation = 0.0;
  ClothPin pin = ClothPin::top_row;  // top = the row of highest y (r = rows - 1)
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
