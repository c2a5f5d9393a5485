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
// A positive force is a tension (pulls a towards b). Two coincident masses get no elastic force.
//
// The explicit scheme is stable while dt is well under 2 / omega for the stiffest link
// (omega = sqrt(k (1/m_a + 1/m_b))); the scene is not checked for it.
//
// Each step is data-parallel without per-element allocation and without shared reductions: one
// pass over the links writes each link's force into its own slot, a second pass over the masses
// sums the forces of each mass's links in ascending link order and advances it. The result does not
// depend on the number of threads: two runs give the same bytes.

#include <cstdint>
#include <optional>
#include <span>
#include <utility>
#include <vector>

#include <glm/vec3.hpp>

#include "morphomap/motion/afs.hpp"

namespace morphomap {

enum class LinkType : std::uint8_t { spring, damper, spring_damper, nonlinear, cohesive };

/// "spring", "damper", "spring_damper", "nonlinear", "cohesive".
const char* to_string(LinkType type);

struct ForceCurvePoint {
  double elongation = 0.0;  // length units, ascending along a curve
  double force = 0.0;       // newtons, positive in tension
};

struct LinkSpec {
  LinkType type = LinkType::spring;
  std::uint32_t a = 0, b = 0;          // mass indices, a != b
  double stiffness = 0.0;              // N/m: spring, spring_damper, cohesive without a curve
  double damping = 0.0;                // N s/m: every type but spring
  double rest_length = -1.0;           // < 0: the distance between a and b at the start
  double break_elongation = 0.0;       // cohesive: breaks when the elongation exceeds this (> 0)
  std::vector<ForceCurvePoint> curve;  // nonlinear (required, >= 2 points), cohesive (optional)
};

/// Masses as structure of arrays, links, and how to run them.
struct MassInteractionScene {
  std::vector<glm::dvec3> positions;
  std::vector<glm::dvec3> velocities;
  std::vector<double> masses;       // kg, > 0
  std::vector<std::uint8_t> fixed;  // non-zero: the mass never moves
  std::vector<LinkSpec> links;
  glm::dvec3 gravity{0.0, -9.81, 0.0};
  std::uint32_t frames = 48;
  double frame_rate = 24.0;
  std::uint32_t substeps = 10;
  std::vector<PointGroup> groups;  // carried into the AFS

  std::uint32_t mass_count() const { return static_cast<std::uint32_t>(positions.size()); }
  std::uint32_t add_mass(const glm::dvec3& position, double mass, bool is_fixed = false,
                         const glm::dvec3& velocity = glm::dvec3(0.0));
  void add_link(LinkSpec link) { links.push_back(std::move(link)); }

  /// Throws std::invalid_argument naming the first bad mass, link or setting (`/links/3: ...`,
  /// as a JSON pointer into the scene's JSON form).
  void validate() const;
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

 private:
  void link_forces(bool may_break);
  void integrate();

  double dt_;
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
  std::vector<glm::dvec3> force_;  // on a; b gets the opposite
};

/// Run the scene for `frames` frames (scene.frames when empty) into an AFS of dimension 3.
AnimationFunctionsSet simulate(const MassInteractionScene& scene,
                               std::optional<std::uint32_t> frames = std::nullopt);

}  // namespace morphomap
