#pragma once
// A mass-interaction simulator in the CORDIS-ANIMA tradition: point masses (some fixed) joined by
// two-point links, integrated by the explicit finite-difference scheme of CORDIS-ANIMA
//
//   x(n+1) = 2 x(n) - x(n-1) + dt^2 / m * F(n)
//
// where F(n) is gravity plus the forces of the links, computed from x(n) and, for viscosity, from
// the backward velocity (x(n) - x(n-1)) / dt. The output is an AFS: frame 0 is the initial state,
// frame f the state after f * substeps steps of dt = 1 / (frame_rate * substeps).
//
// Link forces (force on mass a; mass b gets the opposite; e = |x_b - x_a| - rest_length, the
// elongation; u the unit vector from a to b; v the backward velocities):
//   spring         k e u
//   damper         z (v_b - v_a)
//   spring_damper  k e u + z (v_b - v_a)
//   nonlinear      curve(e) u + z (v_b - v_a), curve piecewise linear through (elongation, force)
//                  points, extended by its end segments
//   cohesive       as spring_damper (or as nonlinear when it has a curve), until e exceeds
//                  break_elongation: then it is broken, exerts nothing, and stays broken
//   contact        k e u + z (v_b - v_a) while the masses are closer than rest_length (e < 0),
//                  nothing otherwise: a repulsive spring-damper acting only below a distance
// A positive force is a tension (pulls a towards b). Two coincident masses get no elastic force.
//
// A mass is free, fixed (never moves) or driven (moves at its initial velocity whatever the
// forces: a pulled border).
//
// The explicit scheme is stable while dt is well under 2 / omega for the stiffest link
// (omega = sqrt(k (1/m_a + 1/m_b))); the scene is not checked for it.
//
// Each step is data-parallel without per-element allocation and without shared reductions: one
// pass over the links writes each link's force into its own slot, a second pass over the masses
// sums the forces of each mass's links in ascending link order and advances it. The result does not
// depend on the number of threads: two runs give the same bytes.

#include <array>
#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include <glm/vec3.hpp>

#include "morphomap/motion/afs.hpp"

namespace morphomap {

enum class LinkType : std::uint8_t { spring, damper, spring_damper, nonlinear, cohesive, contact };

/// "spring", "damper", "spring_damper", "nonlinear", "cohesive", "contact".
const char* to_string(LinkType type);

struct ForceCurvePoint {
  double elongation = 0.0;  // length units, ascending along a curve
  double force = 0.0;       // newtons, positive in tension
};

struct LinkSpec {
  LinkType type = LinkType::spring;
  std::uint32_t a = 0, b = 0;          // mass indices, a != b
  double stiffness = 0.0;              // N/m: spring, spring_damper, contact, cohesive w/o curve
  double damping = 0.0;                // N s/m: every type but spring
  double rest_length = -1.0;           // < 0: the distance between a and b at the start;
                                       // contact: the distance below which it repels
  double break_elongation = 0.0;       // cohesive: breaks when the elongation exceeds this (> 0)
  std::vector<ForceCurvePoint> curve;  // nonlinear (required, >= 2 points), cohesive (optional)
};

/// The kind of a mass (MassInteractionScene::fixed).
inline constexpr std::uint8_t kMassFree = 0;
inline constexpr std::uint8_t kMassFixed = 1;   // never moves
inline constexpr std::uint8_t kMassDriven = 2;  // moves at its initial velocity, forces ignored

/// How a builder laid out its masses, for whoever pairs the motion with a mesh (the sidecar JSON
/// of `morphomap simulate`). With placement "quad_centres" mass first_mass + y * cells[0] + x sits
/// at the centre of quad (x, y) of a cells[0] x cells[1] grid of spacing x spacing quads whose
/// corner is origin (make_quad_grid's numbering); "voxel_centres" likewise for a hexahedral grid
/// (x fastest, then y, then z); "vertices" puts mass (x, y, z) at origin + (x, y, z) * spacing
/// with cells + 1 masses along each axis.
struct SceneLayout {
  std::string builder;    // "cloth", "lattice", "thick_plate", "deformable_box", "two_tetrahedra"
  std::string name;       // the builder's name (prefix of its groups)
  std::string placement;  // "quad_centres", "voxel_centres", "vertices" or "" (none)
  std::uint32_t first_mass = 0, mass_count = 0;
  std::uint32_t first_link = 0, link_count = 0;
  std::array<std::uint32_t, 3> cells{0, 0, 0};
  double spacing = 0.0;
  glm::dvec3 origin{0.0};
};

/// Masses as structure of arrays, links, and how to run them.
struct MassInteractionScene {
  std::vector<glm::dvec3> positions;
  std::vector<glm::dvec3> velocities;
  std::vector<double> masses;       // kg, > 0
  std::vector<std::uint8_t> fixed;  // kMassFree, kMassFixed or kMassDriven
  std::vector<LinkSpec> links;
  glm::dvec3 gravity{0.0, -9.81, 0.0};
  std::uint32_t frames = 48;
  double frame_rate = 24.0;
  std::uint32_t substeps = 10;
  std::vector<PointGroup> groups;    // carried into the AFS
  std::vector<SceneLayout> layouts;  // one per builder, in order

  std::uint32_t mass_count() const { return static_cast<std::uint32_t>(positions.size()); }
  std::uint32_t add_mass(const glm::dvec3& position, double mass, bool is_fixed = false,
                         const glm::dvec3& velocity = glm::dvec3(0.0));
  /// A mass that moves at `velocity` from `position`, whatever the forces on it.
  std::uint32_t add_driven_mass(const glm::dvec3& position, double mass,
                                const glm::dvec3& velocity);
  void add_link(LinkSpec link) { links.push_back(std::move(link)); }

  /// Throws std::invalid_argument naming the first bad mass, link or setting (`/links/3: ...`,
  /// as a JSON pointer into the scene's JSON form).
  void validate() const;
};

/// A cohesive link that broke: during `step` (0-based), because the elongation of state x(step)
/// exceeded its threshold. `frame` is the first output frame that shows it broken,
/// ceil(step / substeps): with one step per frame, the frame whose elongation passed the threshold.
struct LinkBreak {
  std::uint32_t link = 0;
  std::uint32_t a = 0, b = 0;
  std::uint64_t step = 0;
  std::uint32_t frame = 0;
  double time = 0.0;        // step * dt, seconds
  double elongation = 0.0;  // the elongation that broke it
};

class MassInteractionSimulator {
 public:
  /// Validates the scene (see MassInteractionScene::validate).
  explicit MassInteractionSimulator(const MassInteractionScene& scene);

  /// Advance one step of time_step().
  void step();
  double time_step() const { return dt_; }
  std::uint64_t steps() const { return steps_; }
  double time() const { return static_cast<double>(steps_) * dt_; }

  /// x(n) and x(n-1), one per mass.
  std::span<const glm::dvec3> positions() const { return x_; }
  std::span<const glm::dvec3> previous_positions() const { return x_prev_; }

  bool link_broken(std::uint32_t link) const { return broken_[link] != 0; }
  /// The step during which the link broke, or -1.
  std::int64_t broken_at_step(std::uint32_t link) const { return broken_at_[link]; }
  std::uint32_t broken_links() const;
  /// Every break so far, by step, then by link.
  const std::vector<LinkBreak>& breaks() const { return breaks_; }

 private:
  void link_forces(bool may_break);
  void integrate();
  void log_breaks();

  double dt_;
  std::uint32_t substeps_;
  std::uint64_t steps_ = 0;
  glm::dvec3 gravity_;
  // masses
  std::vector<glm::dvec3> x_, x_prev_, x_next_;
  std::vector<double> inverse_mass_;
  std::vector<std::uint8_t> fixed_;
  std::vector<std::uint32_t> incident_begin_;  // mass m's links: incident_[begin[m] .. begin[m+1])
  std::vector<std::uint32_t> incident_;        // link index * 2 + (1 if the mass is b)
  // links
  std::vector<LinkType> type_;
  std::vector<std::uint32_t> a_, b_;
  std::vector<double> stiffness_, damping_, rest_, break_;
  std::vector<std::uint32_t> curve_begin_;  // link l's curve: curve_[begin[l] .. begin[l+1])
  std::vector<ForceCurvePoint> curve_;
  std::vector<std::uint8_t> broken_;
  std::vector<std::int64_t> broken_at_;
  std::vector<LinkBreak> breaks_;
  std::atomic<bool> any_break_{false};  // set by the link pass when a link broke this step
  std::vector<glm::dvec3> force_;       // on a; b gets the opposite
};

/// Run the scene for `frames` frames (scene.frames when empty) into an AFS of dimension 3.
AnimationFunctionsSet simulate(const MassInteractionScene& scene,
                               std::optional<std::uint32_t> frames = std::nullopt);

struct SimulationOptions {
  std::optional<std::uint32_t> frames;  // scene.frames when empty
  /// Called after each frame is recorded with (frame, frame count); may be empty.
  std::function<void(std::uint32_t, std::uint32_t)> on_frame;
};

struct SimulationResult {
  AnimationFunctionsSet motion;
  std::vector<LinkBreak> breaks;  // every break, in order
  std::uint64_t steps = 0;
};

/// simulate() with progress and the break log.
SimulationResult run_simulation(const MassInteractionScene& scene,
                                const SimulationOptions& options = {});

}  // namespace morphomap
