// The mass-interaction simulator: conservation, fixed points, the exact discrete free fall,
// breaking cohesive links, determinism, and scene files.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <tbb/global_control.h>
#include <glm/geometric.hpp>

#include "morphomap/motion/mass_interaction.hpp"
#include "morphomap/motion/point_cache.hpp"
#include "morphomap/motion/scene_builders.hpp"
#include "morphomap/motion/scene_json.hpp"

namespace morphomap {
namespace {

TEST(Simulator, UndampedSpringMassConservesEnergy) {
  MassInteractionScene scene;
  scene.gravity = glm::dvec3(0.0);
  scene.frame_rate = 24;
  scene.substeps = 10;
  const double k = 4 * M_PI * M_PI;  // omega = 2 pi: one period per second
  scene.add_mass({0, 0, 0}, 1.0, true);
  scene.add_mass({1.2, 0, 0}, 1.0);
  scene.add_link({LinkType::spring, 0, 1, k, 0.0, 1.0, 0.0, {}});
  MassInteractionSimulator sim(scene);
  const double dt = sim.time_step();
  auto energy = [&](const glm::dvec3& before, const glm::dvec3& now, const glm::dvec3& after) {
    const glm::dvec3 v = (after - before) / (2 * dt);  // central difference: second order
    const double e = glm::length(now) - 1.0;
    return 0.5 * glm::dot(v, v) + 0.5 * k * e * e;
  };
  const double e0 = 0.5 * k * 0.2 * 0.2;
  double worst = 0;
  glm::dvec3 before = sim.positions()[1];
  sim.step();
  for (int n = 0; n < 2400; ++n) {  // 10 periods
    const glm::dvec3 now = sim.positions()[1];
    before = sim.previous_positions()[1];
    sim.step();
    worst = std::max(worst, std::abs(energy(before, now, sim.positions()[1]) - e0) / e0);
  }
  // omega dt = 0.026: the scheme's energy error is of order (omega dt)^2 / 4 = 1.7e-4.
  EXPECT_LT(worst, 1e-3);
  std::printf("spring-mass: worst relative energy error over 10 periods %.2e\n", worst);
}

TEST(Simulator, FreeFallIsTheExactDiscreteSolution) {
  MassInteractionScene scene;
  scene.gravity = {0.0, -9.81, 0.5};
  scene.frames = 49;
  const glm::dvec3 x0(1, 2, 3), v0(0.5, 3, -1);
  scene.add_mass(x0, 2.0, false, v0);
  const auto afs = simulate(scene);
  for (std::uint32_t f = 0; f < afs.frames(); ++f) {
    const double t = f / scene.frame_rate;
    const glm::dvec3 expected = x0 + v0 * t + scene.gravity * (t * t / 2);
    const glm::vec3 got = afs.frame(f)[0];
    for (int c = 0; c < 3; ++c)
      EXPECT_NEAR(got[c], expected[c], 1e-5 * std::max(1.0, std::abs(expected[c]))) << f;
  }
}

TEST(Simulator, FixedMassesNeverMove) {
  MassInteractionScene scene;
  ClothGridOptions cloth;
  cloth.columns = 6;
  cloth.rows = 5;
  add_cloth_grid(scene, cloth);
  const auto afs = simulate(scene);
  const auto* pinned = afs.group("cloth.pinned");
  ASSERT_NE(pinned, nullptr);
  ASSERT_EQ(pinned->points.size(), 6u);
  for (std::uint32_t f = 0; f < afs.frames(); ++f)
    for (const auto p : pinned->points) ASSERT_EQ(afs.frame(f)[p], afs.frame(0)[p]) << f;
  // ... while the rest falls.
  EXPECT_LT(afs.frame(afs.frames() - 1)[0].y, afs.frame(0)[0].y - 0.01f);
}

TEST(Simulator, CohesiveLinkBreaksOnceAndTheTetrahedraSeparate) {
  MassInteractionScene scene;
  scene.gravity = glm::dvec3(0.0);
  TwoTetrahedraOptions o;
  add_two_tetrahedra(scene, o);
  const auto bond = static_cast<std::uint32_t>(scene.links.size() - 1);
  MassInteractionSimulator sim(scene);
  auto centroid_gap = [&] {
    glm::dvec3 a(0.0), b(0.0);
    for (int i = 0; i < 4; ++i) a += sim.positions()[i] / 4.0, b += sim.positions()[4 + i] / 4.0;
    return glm::distance(a, b);
  };
  double gap_at_break = 0;
  std::int64_t broke = -1;
  for (int n = 0; n < 480; ++n) {
    const double e = glm::distance(sim.positions()[0], sim.positions()[4]) - o.gap;
    sim.step();
    if (sim.link_broken(bond) && broke < 0) {
      broke = sim.broken_at_step(bond);
      EXPECT_GT(e, o.break_elongation);  // it broke on the step that found it past the threshold
      gap_at_break = centroid_gap();
    } else if (broke < 0) {
      EXPECT_LE(e, o.break_elongation);
    }
  }
  ASSERT_GE(broke, 0) << "the cohesive link never broke";
  EXPECT_EQ(sim.broken_at_step(bond), broke);  // stays broken, broke once
  EXPECT_EQ(sim.broken_links(), 1u);           // the tetrahedra's own edges hold
  EXPECT_GT(centroid_gap(), gap_at_break + 1.0);
}

TEST(Simulator, TwoRunsGiveTheSameBytesWhateverTheThreads) {
  MassInteractionScene scene;
  ClothGridOptions cloth;
  cloth.columns = 48;
  cloth.rows = 48;
  cloth.break_elongation = 0.02;
  cloth.pin = ClothPin::top_corners;
  add_cloth_grid(scene, cloth);
  scene.frames = 12;
  const auto a = simulate(scene);
  const auto b = simulate(scene);
  AnimationFunctionsSet c;
  {
    tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
    c = simulate(scene);
  }
  ASSERT_EQ(a.data().size(), b.data().size());
  EXPECT_EQ(std::memcmp(a.data().data(), b.data().data(), a.data().size_bytes()), 0);
  EXPECT_EQ(std::memcmp(a.data().data(), c.data().data(), a.data().size_bytes()), 0);
}

TEST(Simulator, LatticeHoldsItsShape) {
  MassInteractionScene scene;
  scene.gravity = glm::dvec3(0.0);
  LatticeOptions lattice;
  lattice.nx = lattice.ny = lattice.nz = 3;
  add_lattice(scene, lattice);
  EXPECT_EQ(scene.mass_count(), 27u);
  // 3 axes x 18 + 6 face-diagonal pairs x 3 planes ... counted directly: every pair at distance
  // spacing, spacing sqrt 2 or spacing sqrt 3.
  std::size_t pairs = 0;
  for (std::uint32_t i = 0; i < 27; ++i)
    for (std::uint32_t j = i + 1; j < 27; ++j)
      if (glm::distance(scene.positions[i], scene.positions[j]) < 0.1 * std::sqrt(3.0) + 1e-9)
        ++pairs;
  EXPECT_EQ(scene.links.size(), pairs);
  scene.velocities[0] = {0.1, 0, 0};
  const auto afs = simulate(scene);
  const auto last = afs.frame(afs.frames() - 1);
  EXPECT_NEAR(glm::distance(last[0], last[26]), 0.2 * std::sqrt(3.0), 0.02);
}

TEST(SceneJson, ReadsBuildersMassesLinksAndNamesTheCulprit) {
  const auto scene = parse_scene(R"({
    "morphomap_scene": 1, "frames": 10, "frame_rate": 30, "substeps": 4, "gravity": [0, 0, -1],
    "builders": [{"type": "two_tetrahedra", "gap": 0.4}],
    "masses": [{"position": [5, 0, 0], "mass": 2, "fixed": true}, {"position": [6, 0, 0]}],
    "links": [{"type": "nonlinear", "masses": [8, 9], "curve": [[-1, -1], [0, 0], [1, 3]]}],
    "groups": {"pair": [8, 9]}
  })");
  EXPECT_EQ(scene.mass_count(), 10u);
  EXPECT_EQ(scene.links.size(), 14u);
  EXPECT_EQ(scene.frames, 10u);
  EXPECT_TRUE(scene.fixed[8]);
  EXPECT_EQ(simulate(scene).frames(), 10u);

  auto pointer_of = [](const char* text) {
    try {
      parse_scene(text, "bad.json");
    } catch (const SceneError& e) {
      EXPECT_NE(std::string(e.what()).find("bad.json: " + e.pointer()), std::string::npos)
          << e.what();
      return e.pointer();
    }
    return std::string("accepted");
  };
  EXPECT_EQ(pointer_of(R"({"masses": [{"position": [0,0,0]}, {"position": [1,0,0]}],
                           "links": [{"type": "spring", "masses": [0, 1], "stiffness": "x"}]})"),
            "/links/0/stiffness");
  EXPECT_EQ(pointer_of(R"({"builders": [{"type": "cloth"}], "masses": [{"position": [0,0,0]}],
                           "links": [{"type": "spring", "masses": [0, 99]}]})"),
            "/links/0/masses");
  EXPECT_EQ(pointer_of(R"({"builders": [{"type": "cloth", "colums": 3}]})"), "/builders/0/colums");
  EXPECT_EQ(pointer_of(R"({"masses": [{"position": [0,0]}]})"), "/masses/0/position");
  EXPECT_EQ(pointer_of(R"({"masses": [{"position": [0,0,0], "mass": -1}]})"), "/masses/0/mass");
  EXPECT_EQ(pointer_of(R"({"masses": [{"position": [0,0,0]}, {"position": [1,0,0]}],
                           "links": [{"type": "cohesive", "masses": [0, 1]}]})"),
            "/links/0/break_elongation");
  EXPECT_EQ(pointer_of("{"), "");
}

TEST(Simulator, ClothStepsPerSecond) {
  MassInteractionScene scene;
  ClothGridOptions cloth;
  cloth.columns = 64;
  cloth.rows = 64;
  add_cloth_grid(scene, cloth);
  MassInteractionSimulator sim(scene);
  const auto start = std::chrono::steady_clock::now();
  const int steps = 500;
  for (int i = 0; i < steps; ++i) sim.step();
  const std::chrono::duration<double> took = std::chrono::steady_clock::now() - start;
  std::printf("64 x 64 cloth (%u masses, %zu links): %.0f steps/s\n", scene.mass_count(),
              scene.links.size(), steps / took.count());
  for (const auto& x : sim.positions()) ASSERT_TRUE(std::isfinite(x.y));
}

}  // namespace
}  // namespace morphomap
