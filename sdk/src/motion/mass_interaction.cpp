// The CORDIS-ANIMA scheme over structure-of-arrays masses and links (see mass_interaction.hpp).
#include "morphomap/motion/mass_interaction.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <glm/geometric.hpp>

namespace morphomap {

namespace {

constexpr std::size_t kGrain = 2048;  // elements per task: a step of a small scene stays serial

[[noreturn]] void bad(const std::string& where, const std::string& what) {
  throw std::invalid_argument("scene: " + where + ": " + what);
}

bool finite(const glm::dvec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

// Piecewise linear through the points, extended by the first and last segments.
double curve_force(const ForceCurvePoint* c, std::size_t n, double e) {
  std::size_t i = 1;
  while (i + 1 < n && e > c[i].elongation) ++i;
  const auto& p = c[i - 1];
  const auto& q = c[i];
  return p.force + (q.force - p.force) * (e - p.elongation) / (q.elongation - p.elongation);
}

template <class F>
void parallel(std::size_t n, F&& body) {
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, kGrain),
                    [&](const tbb::blocked_range<std::size_t>& r) {
                      for (std::size_t i = r.begin(); i != r.end(); ++i) body(i);
                    });
}

}  // namespace

const char* to_string(LinkType type) {
  switch (type) {
    case LinkType::spring:
      return "spring";
    case LinkType::damper:
      return "damper";
    case LinkType::spring_damper:
      return "spring_damper";
    case LinkType::nonlinear:
      return "nonlinear";
    case LinkType::cohesive:
      return "cohesive";
    case LinkType::contact:
      return "contact";
  }
  return "?";
}

std::uint32_t MassInteractionScene::add_mass(const glm::dvec3& position, double mass, bool is_fixed,
                                             const glm::dvec3& velocity) {
  positions.push_back(position);
  velocities.push_back(velocity);
  masses.push_back(mass);
  fixed.push_back(is_fixed ? 1 : 0);
  return static_cast<std::uint32_t>(positions.size() - 1);
}

std::uint32_t MassInteractionScene::add_driven_mass(const glm::dvec3& position, double mass,
                                                    const glm::dvec3& velocity) {
  const auto m = add_mass(position, mass, false, velocity);
  fixed[m] = kMassDriven;
  return m;
}

void MassInteractionScene::validate() const {
  const std::size_t n = positions.size();
  if (velocities.size() != n || masses.size() != n || fixed.size() != n)
    bad("/masses", "positions, velocities, masses and fixed flags must have one entry per mass");
  if (frames == 0) bad("/frames", "expected at least 1 frame");
  if (!(std::isfinite(frame_rate) && frame_rate > 0.0))
    bad("/frame_rate", "expected a positive number of frames per second");
  if (substeps == 0) bad("/substeps", "expected at least 1 step per frame");
  if (!finite(gravity)) bad("/gravity", "expected three finite numbers");
  for (std::size_t m = 0; m < n; ++m) {
    const std::string at = "/masses/" + std::to_string(m);
    if (!finite(positions[m])) bad(at + "/position", "expected three finite numbers");
    if (!finite(velocities[m])) bad(at + "/velocity", "expected three finite numbers");
    if (!(std::isfinite(masses[m]) && masses[m] > 0.0))
      bad(at + "/mass", "expected a positive finite mass, not " + std::to_string(masses[m]));
    if (fixed[m] > kMassDriven) bad(at + "/fixed", "expected free, fixed or driven");
  }
  for (std::size_t l = 0; l < links.size(); ++l) {
    const auto& k = links[l];
    const std::string at = "/links/" + std::to_string(l);
    if (k.a >= n || k.b >= n)
      bad(at + "/masses", "mass " + std::to_string(std::max(k.a, k.b)) + " does not exist (" +
                              std::to_string(n) + " masses)");
    if (k.a == k.b) bad(at + "/masses", "a link joins two different masses");
    for (const auto& [name, v] : {std::pair{"stiffness", k.stiffness}, {"damping", k.damping}})
      if (!(std::isfinite(v) && v >= 0.0)) bad(at + "/" + name, "expected a finite number >= 0");
    if (!std::isfinite(k.rest_length)) bad(at + "/rest_length", "expected a finite number");
    const bool needs_curve = k.type == LinkType::nonlinear;
    if (needs_curve && k.curve.size() < 2)
      bad(at + "/curve", "a nonlinear link needs at least 2 (elongation, force) points");
    if (k.curve.size() == 1) bad(at + "/curve", "a curve needs at least 2 points");
    for (std::size_t i = 0; i < k.curve.size(); ++i) {
      if (!std::isfinite(k.curve[i].elongation) || !std::isfinite(k.curve[i].force))
        bad(at + "/curve/" + std::to_string(i), "expected two finite numbers");
      if (i > 0 && !(k.curve[i].elongation > k.curve[i - 1].elongation))
        bad(at + "/curve/" + std::to_string(i), "elongations must increase along the curve");
    }
    if (k.type == LinkType::cohesive &&
        !(std::isfinite(k.break_elongation) && k.break_elongation > 0.0))
      bad(at + "/break_elongation", "a cohesive link needs a positive break elongation");
  }
  for (std::size_t g = 0; g < groups.size(); ++g)
    for (const auto p : groups[g].points)
      if (p >= n) bad("/groups/" + groups[g].name, "mass " + std::to_string(p) + " does not exist");
}

MassInteractionSimulator::MassInteractionSimulator(const MassInteractionScene& scene)
    : dt_(1.0 / (scene.frame_rate * scene.substeps)),
      substeps_(scene.substeps),
      gravity_(scene.gravity) {
  scene.validate();
  const std::size_t n = scene.positions.size();
  const std::size_t links = scene.links.size();
  x_ = scene.positions;
  x_prev_.resize(n);
  x_next_.resize(n);
  inverse_mass_.resize(n);
  fixed_ = scene.fixed;
  for (std::size_t m = 0; m < n; ++m) inverse_mass_[m] = 1.0 / scene.masses[m];

  type_.resize(links);
  a_.resize(links);
  b_.resize(links);
  stiffness_.resize(links);
  damping_.resize(links);
  rest_.resize(links);
  break_.resize(links);
  curve_begin_.assign(links + 1, 0);
  broken_.assign(links, 0);
  broken_at_.assign(links, -1);
  force_.assign(links, glm::dvec3(0.0));
  std::vector<std::uint32_t> degree(n + 1, 0);
  for (std::size_t l = 0; l < links; ++l) {
    const auto& k = scene.links[l];
    type_[l] = k.type;
    a_[l] = k.a;
    b_[l] = k.b;
    stiffness_[l] = k.type == LinkType::damper ? 0.0 : k.stiffness;
    damping_[l] = k.type == LinkType::spring ? 0.0 : k.damping;
    rest_[l] = k.rest_length >= 0.0 ? k.rest_length
                                    : glm::distance(scene.positions[k.a], scene.positions[k.b]);
    break_[l] = k.break_elongation;
    if (k.type == LinkType::nonlinear || k.type == LinkType::cohesive)
      curve_.insert(curve_.end(), k.curve.begin(), k.curve.end());
    curve_begin_[l + 1] = static_cast<std::uint32_t>(curve_.size());
    ++degree[k.a + 1];
    ++degree[k.b + 1];
  }
  // Incidence lists by a counting sort over ascending links: the order of every mass's sum is
  // fixed.
  for (std::size_t m = 0; m < n; ++m) degree[m + 1] += degree[m];
  incident_begin_ = degree;
  incident_.resize(2 * links);
  for (std::size_t l = 0; l < links; ++l) {
    incident_[degree[a_[l]]++] = static_cast<std::uint32_t>(2 * l);
    incident_[degree[b_[l]]++] = static_cast<std::uint32_t>(2 * l + 1);
  }

  // x(-1) = x0 - v0 dt + a0 dt^2 / 2, with a0 the acceleration at t = 0 (dampers see v0): the
  // scheme is then second-order from the first step, and exact for a free fall.
  // A driven mass has no acceleration: x(-1) = x0 - v0 dt, and the scheme moves it at v0.
  for (std::size_t m = 0; m < n; ++m)
    x_prev_[m] = fixed_[m] == kMassFixed ? x_[m] : x_[m] - scene.velocities[m] * dt_;
  link_forces(/*may_break=*/false);
  integrate();  // x_next = 2 x0 - x(-1) + a0 dt^2 = x0 + v0 dt + a0 dt^2
  for (std::size_t m = 0; m < n; ++m) {
    if (fixed_[m] != kMassFree) continue;
    const glm::dvec3 half_a_dt2 = 0.5 * (x_next_[m] - x_[m] - (x_[m] - x_prev_[m]));
    x_prev_[m] = x_[m] - scene.velocities[m] * dt_ + half_a_dt2;
  }
}

void MassInteractionSimulator::link_forces(bool may_break) {
  const double inv_dt = 1.0 / dt_;
  const std::int64_t step = static_cast<std::int64_t>(steps_);
  parallel(type_.size(), [&](std::size_t l) {
    if (broken_[l]) {
      force_[l] = glm::dvec3(0.0);
      return;
    }
    const auto a = a_[l], b = b_[l];
    const glm::dvec3 d = x_[b] - x_[a];
    const double length = std::sqrt(glm::dot(d, d));
    const double e = length - rest_[l];
    if (type_[l] == LinkType::cohesive && e > break_[l]) {
      if (may_break) {
        broken_[l] = 1;
        broken_at_[l] = step;
        force_[l] = glm::dvec3(0.0);
        any_break_.store(true, std::memory_order_relaxed);
        return;
      }
    }
    if (type_[l] == LinkType::contact && !(e < 0.0)) {
      force_[l] = glm::dvec3(0.0);
      return;
    }
    glm::dvec3 f(0.0);
    if (length > 0.0) {
      const std::uint32_t c0 = curve_begin_[l], c1 = curve_begin_[l + 1];
      const double tension =
          c1 > c0 ? curve_force(curve_.data() + c0, c1 - c0, e) : stiffness_[l] * e;
      f = d * (tension / length);
    }
    if (damping_[l] != 0.0) {
      const glm::dvec3 relative = (x_[b] - x_prev_[b]) - (x_[a] - x_prev_[a]);
      f += relative * (damping_[l] * inv_dt);
    }
    force_[l] = f;
  });
}

void MassInteractionSimulator::integrate() {
  const double dt2 = dt_ * dt_;
  parallel(x_.size(), [&](std::size_t m) {
    if (fixed_[m] == kMassFixed) {
      x_next_[m] = x_[m];
      return;
    }
    if (fixed_[m] == kMassDriven) {
      x_next_[m] = 2.0 * x_[m] - x_prev_[m];
      return;
    }
    glm::dvec3 f = gravity_ / inverse_mass_[m];
    for (std::uint32_t i = incident_begin_[m]; i < incident_begin_[m + 1]; ++i) {
      const std::uint32_t entry = incident_[i];
      const glm::dvec3& lf = force_[entry >> 1];
      if (entry & 1u)
        f -= lf;
      else
        f += lf;
    }
    x_next_[m] = 2.0 * x_[m] - x_prev_[m] + f * (inverse_mass_[m] * dt2);
  });
}

void MassInteractionSimulator::log_breaks() {
  // Rare: only on a step where some link broke, in ascending link order (deterministic).
  any_break_.store(false, std::memory_order_relaxed);
  const auto step = static_cast<std::int64_t>(steps_);
  for (std::size_t l = 0; l < broken_at_.size(); ++l) {
    if (broken_at_[l] != step) continue;
    LinkBreak b;
    b.link = static_cast<std::uint32_t>(l);
    b.a = a_[l];
    b.b = b_[l];
    b.step = steps_;
    b.frame = static_cast<std::uint32_t>((steps_ + substeps_ - 1) / substeps_);
    b.time = static_cast<double>(steps_) * dt_;
    b.elongation = glm::distance(x_[b.a], x_[b.b]) - rest_[l];
    breaks_.push_back(b);
  }
}

void MassInteractionSimulator::step() {
  link_forces(/*may_break=*/true);
  if (any_break_.load(std::memory_order_relaxed)) log_breaks();
  integrate();
  // Rotate the three position buffers: no copy, no allocation.
  std::swap(x_prev_, x_);
  std::swap(x_, x_next_);
  ++steps_;
}

std::uint32_t MassInteractionSimulator::broken_links() const {
  return static_cast<std::uint32_t>(std::count(broken_.begin(), broken_.end(), std::uint8_t{1}));
}

AnimationFunctionsSet simulate(const MassInteractionScene& scene,
                               std::optional<std::uint32_t> frames) {
  SimulationOptions options;
  options.frames = frames;
  return run_simulation(scene, options).motion;
}

SimulationResult run_simulation(const MassInteractionScene& scene,
                                const SimulationOptions& options) {
  MassInteractionSimulator simulator(scene);
  MotionInfo info;
  info.points = scene.mass_count();
  info.frames = options.frames.value_or(scene.frames);
  info.dimension = 3;
  info.frame_rate = scene.frame_rate;
  info.start_time = 0.0;
  AnimationFunctionsSet afs(info);
  for (const auto& g : scene.groups) afs.set_group(g);
  for (std::uint32_t f = 0; f < info.frames; ++f) {
    if (f > 0)
      for (std::uint32_t s = 0; s < scene.substeps; ++s) simulator.step();
    auto out = afs.mutable_frame(f);
    const auto x = simulator.positions();
    for (std::size_t m = 0; m < x.size(); ++m)
      for (int c = 0; c < 3; ++c)
        out[m * 3 + static_cast<std::size_t>(c)] = static_cast<float>(x[m][c]);
    if (options.on_frame) options.on_frame(f, info.frames);
  }
  SimulationResult result{std::move(afs), simulator.breaks(), simulator.steps()};
  return result;
}

}  // namespace morphomap
