#include "morphomap/motion/scene_builders.hpp"

#include <cmath>
#include <numeric>
#include <stdexcept>

namespace morphomap {

namespace {

void link(MassInteractionScene& scene, std::uint32_t a, std::uint32_t b, double stiffness,
          double damping, double break_elongation) {
  LinkSpec spec;
  spec.type = break_elongation > 0.0 ? LinkType::cohesive : LinkType::spring_damper;
  spec.a = a;
  spec.b = b;
  spec.stiffness = stiffness;
  spec.damping = damping;
  spec.break_elongation = break_elongation;
  scene.add_link(std::move(spec));
}

PointGroup range_group(std::string name, std::uint32_t first, std::uint32_t count) {
  PointGroup g{std::move(name), std::vector<std::uint32_t>(count)};
  std::iota(g.points.begin(), g.points.end(), first);
  return g;
}

}  // namespace

std::uint32_t add_cloth_grid(MassInteractionScene& scene, const ClothGridOptions& o) {
  if (o.columns < 2 || o.rows < 2)
    throw std::invalid_argument("cloth grid '" + o.name + "': needs at least 2 x 2 masses, not " +
                                std::to_string(o.columns) + " x " + std::to_string(o.rows));
  const std::uint32_t first = scene.mass_count();
  PointGroup pinned{o.name + ".pinned", {}};
  for (std::uint32_t r = 0; r < o.rows; ++r)
    for (std::uint32_t c = 0; c < o.columns; ++c) {
      const bool top = r + 1 == o.rows;
      const bool pin = (o.pin == ClothPin::top_row && top) ||
                       (o.pin == ClothPin::top_corners && top && (c == 0 || c + 1 == o.columns));
      const auto m = scene.add_mass(o.origin + glm::dvec3(c, r, 0) * o.spacing, o.mass, pin);
      if (pin) pinned.points.push_back(m);
    }
  const auto at = [&](std::uint32_t c, std::uint32_t r) { return first + r * o.columns + c; };
  for (std::uint32_t r = 0; r < o.rows; ++r)
    for (std::uint32_t c = 0; c < o.columns; ++c) {
      if (c + 1 < o.columns)
        link(scene, at(c, r), at(c + 1, r), o.stiffness, o.damping, o.break_elongation);
      if (r + 1 < o.rows)
        link(scene, at(c, r), at(c, r + 1), o.stiffness, o.damping, o.break_elongation);
      if (c + 1 < o.columns && r + 1 < o.rows) {
        link(scene, at(c, r), at(c + 1, r + 1), o.shear_stiffness, o.damping, o.break_elongation);
        link(scene, at(c + 1, r), at(c, r + 1), o.shear_stiffness, o.damping, o.break_elongation);
      }
    }
  scene.groups.push_back(range_group(o.name, first, o.columns * o.rows));
  if (!pinned.points.empty()) scene.groups.push_back(std::move(pinned));
  return first;
}

std::uint32_t add_lattice(MassInteractionScene& scene, const LatticeOptions& o) {
  if (o.nx < 1 || o.ny < 1 || o.nz < 1)
    throw std::invalid_argument("lattice '" + o.name + "': needs at least 1 mass along each axis");
  const std::uint32_t first = scene.mass_count();
  for (std::uint32_t k = 0; k < o.nz; ++k)
    for (std::uint32_t j = 0; j < o.ny; ++j)
      for (std::uint32_t i = 0; i < o.nx; ++i)
        scene.add_mass(o.origin + glm::dvec3(i, j, k) * o.spacing, o.mass);
  const auto at = [&](std::uint32_t i, std::uint32_t j, std::uint32_t k) {
    return first + (k * o.ny + j) * o.nx + i;
  };
  // Every offset to a neighbour with a larger index, each pair once.
  for (std::uint32_t k = 0; k < o.nz; ++k)
    for (std::uint32_t j = 0; j < o.ny; ++j)
      for (std::uint32_t i = 0; i < o.nx; ++i)
        for (int dk = 0; dk <= 1; ++dk)
          for (int dj = -1; dj <= 1; ++dj)
            for (int di = -1; di <= 1; ++di) {
              // Keep one of each +/- pair: the offset must be lexicographically positive.
              if (dk == 0 && (dj < 0 || (dj == 0 && di <= 0))) continue;
              const int order = std::abs(di) + std::abs(dj) + dk;
              if (order > 1 && !o.diagonals) continue;
              const long ii = long{i} + di, jj = long{j} + dj, kk = long{k} + dk;
              if (ii < 0 || jj < 0 || ii >= o.nx || jj >= o.ny || kk >= o.nz) continue;
              link(scene, at(i, j, k),
                   at(static_cast<std::uint32_t>(ii), static_cast<std::uint32_t>(jj),
                      static_cast<std::uint32_t>(kk)),
                   o.stiffness, o.damping, o.break_elongation);
            }
  scene.groups.push_back(range_group(o.name, first, o.nx * o.ny * o.nz));
  return first;
}

std::uint32_t add_two_tetrahedra(MassInteractionScene& scene, const TwoTetrahedraOptions& o) {
  if (!(o.edge > 0.0 && o.gap > 0.0))
    throw std::invalid_argument("two tetrahedra '" + o.name + "': edge and gap must be positive");
  const std::uint32_t first = scene.mass_count();
  // A regular tetrahedron with its apex on the x axis: the base triangle lies height h behind it,
  // on a circle of radius edge / sqrt(3).
  const double h = o.edge * std::sqrt(2.0 / 3.0);
  const double radius = o.edge / std::sqrt(3.0);
  const double pi = std::acos(-1.0);
  for (const double side : {-1.0, 1.0}) {
    const glm::dvec3 apex = o.center + glm::dvec3(side * o.gap / 2, 0, 0);
    const glm::dvec3 velocity(side * o.speed, 0, 0);
    const auto base = scene.add_mass(apex, o.mass, false, velocity);
    for (int i = 0; i < 3; ++i) {
      const double angle = 2 * pi * i / 3;
      scene.add_mass(
          apex + glm::dvec3(side * h, radius * std::cos(angle), radius * std::sin(angle)), o.mass,
          false, velocity);
    }
    for (std::uint32_t p = 0; p < 4; ++p)
      for (std::uint32_t q = p + 1; q < 4; ++q)
        link(scene, base + p, base + q, o.stiffness, o.damping, 0.0);
  }
  scene.groups.push_back(range_group(o.name + ".a", first, 4));
  scene.groups.push_back(range_group(o.name + ".b", first + 4, 4));
  LinkSpec bond;
  bond.type = LinkType::cohesive;
  bond.a = first;
  bond.b = first + 4;
  bond.stiffness = o.cohesive_stiffness;
  bond.damping = o.cohesive_damping;
  bond.break_elongation = o.break_elongation;
  scene.add_link(std::move(bond));
  return first;
}

}  // namespace morphomap
