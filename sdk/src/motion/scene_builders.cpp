#include "morphomap/motion/scene_builders.hpp"

#include <algorithm>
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
  if (o.frailty.enabled && (o.frailty.axis < 0 || o.frailty.axis > 1))
    throw std::invalid_argument("cloth grid '" + o.name + "': the frailty axis is x (0) or y (1)");
  const std::uint32_t first = scene.mass_count();
  const std::uint32_t first_link = static_cast<std::uint32_t>(scene.links.size());
  const bool centres = o.placement == ClothPlacement::quad_centres;
  const double offset = centres ? 0.5 : 0.0;
  std::uint8_t pinned_borders = o.pinned_borders;
  if (o.pin == ClothPin::top_row) pinned_borders |= kBorderTop;
  PointGroup pinned{o.name + ".pinned", {}}, pulled{o.name + ".pulled", {}};
  for (std::uint32_t r = 0; r < o.rows; ++r)
    for (std::uint32_t c = 0; c < o.columns; ++c) {
      const std::uint8_t borders =
          (c == 0 ? kBorderLeft : 0) | (c + 1 == o.columns ? kBorderRight : 0) |
          (r == 0 ? kBorderBottom : 0) | (r + 1 == o.rows ? kBorderTop : 0);
      const bool corner = (borders & kBorderTop) && (borders & (kBorderLeft | kBorderRight));
      const bool pull = (borders & o.pulled_borders) != 0;
      const bool pin =
          !pull && ((borders & pinned_borders) != 0 || (o.pin == ClothPin::top_corners && corner));
      const glm::dvec3 x = o.origin + glm::dvec3(c + offset, r + offset, 0) * o.spacing;
      if (pull) {
        pulled.points.push_back(scene.add_driven_mass(x, o.mass, o.pull_velocity));
      } else {
        const auto m = scene.add_mass(x, o.mass, pin);
        if (pin) pinned.points.push_back(m);
      }
    }
  const auto at = [&](std::uint32_t c, std::uint32_t r) { return first + r * o.columns + c; };
  // The frailty band, along its axis.
  const auto& band = o.frailty;
  const double extent = (centres ? (band.axis == 0 ? o.columns : o.rows)
                                 : (band.axis == 0 ? o.columns - 1 : o.rows - 1)) *
                        o.spacing;
  const double centre = o.origin[band.axis] + band.at * extent;
  const double lo = centre - band.width / 2, hi = centre + band.width / 2;
  std::vector<std::uint32_t> frail;
  const auto add = [&](std::uint32_t p, std::uint32_t q, double stiffness) {
    if (band.enabled) {
      const double cp = scene.positions[p][band.axis], cq = scene.positions[q][band.axis];
      if (cp != cq && std::max(cp, cq) > lo && std::min(cp, cq) < hi) {
        LinkSpec spec;
        spec.type = LinkType::cohesive;
        spec.a = p;
        spec.b = q;
        spec.stiffness = stiffness * band.stiffness_scale;
        spec.damping = o.damping;
        spec.break_elongation = band.break_elongation;
        scene.add_link(std::move(spec));
        frail.push_back(p);
        frail.push_back(q);
        return;
      }
    }
    link(scene, p, q, stiffness, o.damping, o.break_elongation);
  };
  for (std::uint32_t r = 0; r < o.rows; ++r)
    for (std::uint32_t c = 0; c < o.columns; ++c) {
      if (c + 1 < o.columns) add(at(c, r), at(c + 1, r), o.stiffness);
      if (r + 1 < o.rows) add(at(c, r), at(c, r + 1), o.stiffness);
      if (c + 1 < o.columns && r + 1 < o.rows) {
        add(at(c, r), at(c + 1, r + 1), o.shear_stiffness);
        add(at(c + 1, r), at(c, r + 1), o.shear_stiffness);
      }
    }
  scene.groups.push_back(range_group(o.name, first, o.columns * o.rows));
  if (!pinned.points.empty()) scene.groups.push_back(std::move(pinned));
  if (!pulled.points.empty()) scene.groups.push_back(std::move(pulled));
  if (!frail.empty()) {
    std::sort(frail.begin(), frail.end());
    frail.erase(std::unique(frail.begin(), frail.end()), frail.end());
    scene.groups.push_back(PointGroup{o.name + ".frailty", std::move(frail)});
  }
  SceneLayout layout;
  layout.builder = "cloth";
  layout.name = o.name;
  layout.placement = centres ? "quad_centres" : "vertices";
  layout.first_mass = first;
  layout.mass_count = o.columns * o.rows;
  layout.first_link = first_link;
  layout.link_count = static_cast<std::uint32_t>(scene.links.size()) - first_link;
  layout.cells = {centres ? o.columns : o.columns - 1, centres ? o.rows : o.rows - 1, 0};
  layout.spacing = o.spacing;
  layout.origin = o.origin;
  scene.layouts.push_back(std::move(layout));
  return first;
}

namespace {

// nx x ny x nz masses at origin + (i, j, k) * spacing, linked to their 6 (or, with diagonals, 26)
// neighbours; material(p, q) gives each link's parameters.
template <class Material>
void lattice_links(MassInteractionScene& scene, std::uint32_t first, std::uint32_t nx,
                   std::uint32_t ny, std::uint32_t nz, bool diagonals, Material&& material) {
  const auto at = [&](std::uint32_t i, std::uint32_t j, std::uint32_t k) {
    return first + (k * ny + j) * nx + i;
  };
  // Every offset to a neighbour with a larger index, each pair once.
  for (std::uint32_t k = 0; k < nz; ++k)
    for (std::uint32_t j = 0; j < ny; ++j)
      for (std::uint32_t i = 0; i < nx; ++i)
        for (int dk = 0; dk <= 1; ++dk)
          for (int dj = -1; dj <= 1; ++dj)
            for (int di = -1; di <= 1; ++di) {
              // Keep one of each +/- pair: the offset must be lexicographically positive.
              if (dk == 0 && (dj < 0 || (dj == 0 && di <= 0))) continue;
              const int order = std::abs(di) + std::abs(dj) + dk;
              if (order > 1 && !diagonals) continue;
              const long ii = long{i} + di, jj = long{j} + dj, kk = long{k} + dk;
              if (ii < 0 || jj < 0 || ii >= nx || jj >= ny || kk >= nz) continue;
              const std::uint32_t p = at(i, j, k);
              const std::uint32_t q =
                  at(static_cast<std::uint32_t>(ii), static_cast<std::uint32_t>(jj),
                     static_cast<std::uint32_t>(kk));
              const LinkMaterial m = material(p - first, q - first);
              link(scene, p, q, m.stiffness, m.damping, m.break_elongation);
            }
}

SceneLayout lattice_layout(const char* builder, const std::string& name, const char* placement,
                           const MassInteractionScene& scene, std::uint32_t first,
                           std::uint32_t first_link, std::array<std::uint32_t, 3> cells,
                           double spacing, const glm::dvec3& origin) {
  SceneLayout layout;
  layout.builder = builder;
  layout.name = name;
  layout.placement = placement;
  layout.first_mass = first;
  layout.mass_count = scene.mass_count() - first;
  layout.first_link = first_link;
  layout.link_count = static_cast<std::uint32_t>(scene.links.size()) - first_link;
  layout.cells = cells;
  layout.spacing = spacing;
  layout.origin = origin;
  return layout;
}

}  // namespace

std::uint32_t add_lattice(MassInteractionScene& scene, const LatticeOptions& o) {
  if (o.nx < 1 || o.ny < 1 || o.nz < 1)
    throw std::invalid_argument("lattice '" + o.name + "': needs at least 1 mass along each axis");
  const std::uint32_t first = scene.mass_count();
  const auto first_link = static_cast<std::uint32_t>(scene.links.size());
  for (std::uint32_t k = 0; k < o.nz; ++k)
    for (std::uint32_t j = 0; j < o.ny; ++j)
      for (std::uint32_t i = 0; i < o.nx; ++i)
        scene.add_mass(o.origin + glm::dvec3(i, j, k) * o.spacing, o.mass);
  const LinkMaterial material{o.stiffness, o.damping, o.break_elongation};
  lattice_links(scene, first, o.nx, o.ny, o.nz, o.diagonals,
                [&](std::uint32_t, std::uint32_t) { return material; });
  scene.groups.push_back(range_group(o.name, first, o.nx * o.ny * o.nz));
  scene.layouts.push_back(lattice_layout("lattice", o.name, "vertices", scene, first, first_link,
                                         {o.nx - 1, o.ny - 1, o.nz - 1}, o.spacing, o.origin));
  return first;
}

std::uint32_t add_thick_plate(MassInteractionScene& scene, const ThickPlateOptions& o) {
  if (o.nx < 1 || o.ny < 1 || o.nz < 1)
    throw std::invalid_argument("thick plate '" + o.name +
                                "': needs at least 1 mass along each axis");
  const std::uint32_t first = scene.mass_count();
  const auto first_link = static_cast<std::uint32_t>(scene.links.size());
  const std::uint32_t n[3] = {o.nx, o.ny, o.nz};
  std::vector<std::uint8_t> hard(std::size_t{o.nx} * o.ny * o.nz, 0);
  PointGroup hard_group{o.name + ".hard", {}}, soft_group{o.name + ".soft", {}},
      pinned{o.name + ".pinned", {}};
  for (std::uint32_t k = 0; k < o.nz; ++k)
    for (std::uint32_t j = 0; j < o.ny; ++j)
      for (std::uint32_t i = 0; i < o.nx; ++i) {
        const std::uint32_t ijk[3] = {i, j, k};
        bool in_hard = true, pin = false;
        for (int a = 0; a < 3; ++a) {
          in_hard = in_hard && ijk[a] >= o.hard_begin[a] && ijk[a] < o.hard_end[a];
          pin = pin || (ijk[a] == 0 && (o.pinned_faces & (1u << (2 * a)))) ||
                (ijk[a] + 1 == n[a] && (o.pinned_faces & (2u << (2 * a))));
        }
        const auto m = scene.add_mass(o.origin + (glm::dvec3(i, j, k) + 0.5) * o.spacing, o.mass,
                                      pin, pin ? glm::dvec3(0.0) : o.velocity);
        hard[m - first] = in_hard ? 1 : 0;
        (in_hard ? hard_group : soft_group).points.push_back(m);
        if (pin) pinned.points.push_back(m);
      }
  lattice_links(scene, first, o.nx, o.ny, o.nz, o.diagonals, [&](std::uint32_t p, std::uint32_t q) {
    return hard[p] && hard[q] ? o.hard : o.soft;
  });
  scene.groups.push_back(range_group(o.name, first, o.nx * o.ny * o.nz));
  for (auto* g : {&hard_group, &soft_group, &pinned})
    if (!g->points.empty()) scene.groups.push_back(std::move(*g));
  scene.layouts.push_back(lattice_layout("thick_plate", o.name, "voxel_centres", scene, first,
                                         first_link, {o.nx, o.ny, o.nz}, o.spacing, o.origin));
  return first;
}

namespace {

/// SplitMix64 of x: a well-mixed 64-bit hash, the same on every platform.
std::uint64_t mix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

}  // namespace

void scatter_break_elongations(MassInteractionScene& scene, std::uint32_t first_link,
                               std::uint32_t count, double spread, std::uint64_t seed) {
  if (!(spread >= 0.0 && spread < 1.0))
    throw std::invalid_argument("flaw spread " + std::to_string(spread) +
                                ": expected a number in [0, 1)");
  if (std::size_t{first_link} + count > scene.links.size())
    throw std::invalid_argument("flaws: links " + std::to_string(first_link) + " + " +
                                std::to_string(count) + " are past the scene's " +
                                std::to_string(scene.links.size()));
  for (std::uint32_t l = first_link; l < first_link + count; ++l) {
    LinkSpec& link = scene.links[l];
    if (link.type != LinkType::cohesive) continue;
    const double u =
        static_cast<double>(mix64(mix64(seed) ^ l) >> 11) * 0x1.0p-53;  // uniform in [0, 1)
    link.break_elongation *= 1.0 + spread * (2.0 * u - 1.0);
  }
}

std::uint32_t add_deformable_box(MassInteractionScene& scene, const DeformableBoxOptions& o) {
  if (o.nx < 2 || o.ny < 2 || o.nz < 2)
    throw std::invalid_argument("deformable box '" + o.name +
                                "': needs at least 2 masses along each axis");
  const std::uint32_t first = scene.mass_count();
  const auto first_link = static_cast<std::uint32_t>(scene.links.size());
  const bool press = o.press_velocity != glm::dvec3(0.0);
  PointGroup bottom{o.name + ".bottom", {}}, top{o.name + ".top", {}};
  for (std::uint32_t k = 0; k < o.nz; ++k)
    for (std::uint32_t j = 0; j < o.ny; ++j)
      for (std::uint32_t i = 0; i < o.nx; ++i) {
        const glm::dvec3 x = o.origin + (glm::dvec3(i, j, k) + 0.5) * o.spacing;
        std::uint32_t m;
        if (j == 0 && o.fix_bottom)
          m = scene.add_mass(x, o.mass, true);
        else if (j + 1 == o.ny && press)
          m = scene.add_driven_mass(x, o.mass, o.press_velocity);
        else
          m = scene.add_mass(x, o.mass, false, o.velocity);
        if (j == 0) bottom.points.push_back(m);
        if (j + 1 == o.ny) top.points.push_back(m);
      }
  lattice_links(scene, first, o.nx, o.ny, o.nz, o.diagonals,
                [&](std::uint32_t, std::uint32_t) { return o.material; });
  scene.groups.push_back(range_group(o.name, first, o.nx * o.ny * o.nz));
  scene.groups.push_back(std::move(bottom));
  scene.groups.push_back(std::move(top));
  scene.layouts.push_back(lattice_layout("deformable_box", o.name, "voxel_centres", scene, first,
                                         first_link, {o.nx, o.ny, o.nz}, o.spacing, o.origin));
  return first;
}

std::uint32_t add_two_tetrahedra(MassInteractionScene& scene, const TwoTetrahedraOptions& o) {
  if (!(o.edge > 0.0 && o.gap > 0.0))
    throw std::invalid_argument("two tetrahedra '" + o.name + "': edge and gap must be positive");
  const std::uint32_t first = scene.mass_count();
  const auto first_link = static_cast<std::uint32_t>(scene.links.size());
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
  scene.layouts.push_back(lattice_layout("two_tetrahedra", o.name, "", scene, first, first_link,
                                         {0, 0, 0}, o.edge, o.center));
  return first;
}

}  // namespace morphomap
