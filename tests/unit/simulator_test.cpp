// The mass-interaction simulator: conservation, fixed points, the exact discrete free fall,
// breaking cohesive links, determinism, and scene files.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <tbb/global_control.h>
#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>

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
  // RFC 6901: '~' is written ~0 and '/' ~1 inside a token
  EXPECT_EQ(pointer_of(R"({"builders": [{"type": "cloth", "a/b~c": 3}]})"), "/builders/0/a~1b~0c");
  EXPECT_EQ(pointer_of(R"({"masses": [{"position": [0,0,0]}], "groups": {"x/y": 7}})"),
            "/groups/x~1y");
  EXPECT_EQ(pointer_of("{"), "");
}

// Two free masses joined by a spring: e'' = -k (1/m1 + 1/m2) e, period 2 pi / omega.
TEST(Simulator, TwoMassSpringHasTheAnalyticPeriod) {
  MassInteractionScene scene;
  scene.gravity = glm::dvec3(0.0);
  scene.frame_rate = 24;
  scene.substeps = 10;
  const double m1 = 1.0, m2 = 3.0, k = 30.0;
  scene.add_mass({0, 0, 0}, m1);
  scene.add_mass({1.1, 0, 0}, m2);
  scene.add_link({LinkType::spring, 0, 1, k, 0.0, 1.0, 0.0, {}});
  const double period = 2 * M_PI / std::sqrt(k * (1 / m1 + 1 / m2));
  MassInteractionSimulator sim(scene);
  auto elongation = [&] { return glm::distance(sim.positions()[0], sim.positions()[1]) - 1.0; };
  std::vector<double> crossings;  // e from + to -, linearly interpolated
  double e = elongation();
  while (crossings.size() < 11) {
    const double t = sim.time();
    sim.step();
    const double next = elongation();
    if (e > 0 && next <= 0) crossings.push_back(t + sim.time_step() * e / (e - next));
    e = next;
    ASSERT_LT(sim.time(), 100 * period);
  }
  const double measured = (crossings.back() - crossings.front()) / 10;
  EXPECT_NEAR(measured, period, 0.005 * period);
  std::printf("two-mass spring: period %.6f s, analytic %.6f s (%.2e relative)\n", measured, period,
              std::abs(measured - period) / period);
}

TEST(Simulator, EnergyStaysWithinOnePercentOverTenThousandSteps) {
  MassInteractionScene scene;
  scene.gravity = glm::dvec3(0.0);
  const double m[3] = {1.0, 2.0, 0.5}, k = 20.0;
  scene.add_mass({0, 0, 0}, m[0], false, {0, 0.3, 0});
  scene.add_mass({1.2, 0, 0}, m[1]);
  scene.add_mass({2.0, 0.5, 0}, m[2], false, {0, 0, 0.4});
  scene.add_link({LinkType::spring, 0, 1, k, 0.0, 1.0, 0.0, {}});
  scene.add_link({LinkType::spring, 1, 2, 2 * k, 0.0, 1.0, 0.0, {}});
  MassInteractionSimulator sim(scene);
  const double dt = sim.time_step();  // omega_max dt ~ 0.05: stable
  auto energy = [&](std::span<const glm::dvec3> before, std::span<const glm::dvec3> now,
                    std::span<const glm::dvec3> after) {
    double total = 0;
    for (int i = 0; i < 3; ++i) {
      const glm::dvec3 v = (after[i] - before[i]) / (2 * dt);
      total += 0.5 * m[i] * glm::dot(v, v);
    }
    const double e01 = glm::distance(now[0], now[1]) - 1.0,
                 e12 = glm::distance(now[1], now[2]) - 1.0;
    return total + 0.5 * k * e01 * e01 + 0.5 * 2 * k * e12 * e12;
  };
  std::vector<glm::dvec3> before(3), now(3);
  auto copy = [](std::span<const glm::dvec3> from, std::vector<glm::dvec3>& to) {
    to.assign(from.begin(), from.end());
  };
  copy(sim.previous_positions(), before);
  copy(sim.positions(), now);
  sim.step();
  const double e0 = energy(before, now, sim.positions());
  double worst = 0;
  for (int n = 0; n < 10000; ++n) {
    copy(sim.previous_positions(), before);
    copy(sim.positions(), now);
    sim.step();
    worst = std::max(worst, std::abs(energy(before, now, sim.positions()) - e0) / e0);
  }
  EXPECT_LT(worst, 0.01);
  std::printf("3 masses, 10000 steps: worst relative energy drift %.2e\n", worst);
}

// Two masses pulled apart; the cohesive link breaks at the first frame whose state is past the
// threshold, is logged once, and stays broken when a plain spring brings the masses back.
TEST(Simulator, CohesiveBreakIsLoggedAtTheFirstFramePastTheThresholdAndNeverReforms) {
  for (const std::uint32_t substeps : {1u, 4u}) {
    MassInteractionScene scene;
    scene.gravity = glm::dvec3(0.0);
    scene.frame_rate = 100;
    scene.substeps = substeps;
    scene.frames = 400 / substeps;
    scene.add_mass({0, 0, 0}, 1.0, true);
    scene.add_mass({1, 0, 0}, 1.0, false, {1.0, 0, 0});
    const double threshold = 0.05;
    scene.add_link({LinkType::cohesive, 0, 1, 5.0, 0.0, 1.0, threshold, {}});
    scene.add_link({LinkType::spring, 0, 1, 100.0, 0.0, 1.0, 0.0, {}});  // amplitude 0.1
    // The reference: step by step, the first state whose elongation exceeds the threshold.
    MassInteractionSimulator sim(scene);
    std::int64_t first_past = -1;
    bool came_back = false;
    for (std::uint64_t n = 0; n < 400; ++n) {
      const double e = glm::distance(sim.positions()[0], sim.positions()[1]) - 1.0;
      if (first_past < 0 && e > threshold) first_past = static_cast<std::int64_t>(n);
      if (first_past >= 0 && e < 0) came_back = true;
      sim.step();
      ASSERT_EQ(sim.link_broken(0), first_past >= 0) << n;  // breaks then, never re-forms
    }
    ASSERT_GE(first_past, 1);
    EXPECT_TRUE(came_back);
    const auto run = run_simulation(scene);
    ASSERT_EQ(run.breaks.size(), 1u) << substeps;
    const auto& b = run.breaks[0];
    EXPECT_EQ(b.link, 0u);
    EXPECT_EQ(b.step, static_cast<std::uint64_t>(first_past));
    EXPECT_EQ(b.frame, (first_past + substeps - 1) / substeps);
    EXPECT_GT(b.elongation, threshold);
    if (substeps == 1) {
      // The frame of the log is the first frame of the cache past the threshold.
      std::uint32_t f = 0;
      while (glm::distance(run.motion.frame(f)[0], run.motion.frame(f)[1]) - 1.0f <= threshold) ++f;
      EXPECT_EQ(b.frame, f);
    }
  }
}

TEST(Simulator, ContactRepelsOnlyBelowItsDistance) {
  MassInteractionScene scene;
  scene.gravity = {0, -9.81, 0};
  scene.frames = 96;
  scene.add_mass({0, 0, 0}, 1.0, true);  // the floor
  scene.add_mass({0, 1, 0}, 0.1);
  LinkSpec contact;
  contact.type = LinkType::contact;
  contact.a = 0;
  contact.b = 1;
  contact.stiffness = 2000;
  contact.damping = 0.5;
  contact.rest_length = 0.5;
  scene.add_link(contact);
  const auto afs = simulate(scene);
  float lowest = 1;
  for (std::uint32_t f = 0; f < afs.frames(); ++f) {
    const float y = afs.frame(f)[1].y;
    lowest = std::min(lowest, y);
    const double t = f / scene.frame_rate;
    if (1 - 9.81 * t * t / 2 > 0.5 + 1e-3) {  // before it touches: an exact free fall
      EXPECT_NEAR(y, 1 - 9.81 * t * t / 2, 1e-5) << f;
    }
  }
  EXPECT_GT(lowest, 0.4f);  // the contact held it above the floor
  EXPECT_LT(lowest, 0.5f);
  EXPECT_GT(afs.frame(afs.frames() - 1)[1].y, 0.4f);
}

TEST(SceneBuilders, ClothQuadCentresPinnedPulledAndFrailty) {
  MassInteractionScene scene;
  scene.gravity = glm::dvec3(0.0);
  scene.frames = 60;
  ClothGridOptions o;
  o.columns = 10;
  o.rows = 6;
  o.spacing = 0.1;
  o.origin = {1, 2, 0};
  o.pin = ClothPin::none;
  o.pinned_borders = kBorderLeft;
  o.pulled_borders = kBorderRight;
  o.pull_velocity = {0.2, 0, 0};
  o.frailty.enabled = true;
  o.frailty.axis = 0;
  o.frailty.at = 0.5;
  o.frailty.break_elongation = 0.005;
  add_cloth_grid(scene, o);
  ASSERT_EQ(scene.mass_count(), 60u);
  // Mass (c, r) at the centre of quad (c, r).
  EXPECT_NEAR(scene.positions[2 * 10 + 3].x, 1 + 0.35, 1e-12);
  EXPECT_NEAR(scene.positions[2 * 10 + 3].y, 2 + 0.25, 1e-12);
  // Structural 2 (10 * 6) - 10 - 6, shear 2 * 9 * 5.
  EXPECT_EQ(scene.links.size(), 2u * 60 - 16 + 90);
  ASSERT_EQ(scene.layouts.size(), 1u);
  EXPECT_EQ(scene.layouts[0].placement, "quad_centres");
  EXPECT_EQ(scene.layouts[0].cells[0], 10u);
  EXPECT_EQ(scene.layouts[0].cells[1], 6u);
  // The band at x = 1.5 lies between columns 4 and 5: 6 horizontal + 2 * 5 shear links.
  std::size_t frail = 0;
  for (const auto& l : scene.links)
    if (l.type == LinkType::cohesive) {
      ++frail;
      EXPECT_EQ(l.break_elongation, 0.005);
      EXPECT_LT(std::min(scene.positions[l.a].x, scene.positions[l.b].x), 1.5);
      EXPECT_GT(std::max(scene.positions[l.a].x, scene.positions[l.b].x), 1.5);
    }
  EXPECT_EQ(frail, 16u);
  const auto run = run_simulation(scene);
  const auto* pinned = run.motion.group("cloth.pinned");
  const auto* pulled = run.motion.group("cloth.pulled");
  ASSERT_TRUE(pinned && pulled && run.motion.group("cloth.frailty"));
  EXPECT_EQ(pinned->points.size(), 6u);
  EXPECT_EQ(pulled->points.size(), 6u);
  const auto last = run.motion.frames() - 1;
  const float t = static_cast<float>(last / scene.frame_rate);
  for (const auto p : pulled->points)
    EXPECT_NEAR(run.motion.frame(last)[p].x, run.motion.frame(0)[p].x + 0.2f * t, 1e-4);
  for (const auto p : pinned->points) EXPECT_EQ(run.motion.frame(last)[p], run.motion.frame(0)[p]);
  // Pulled apart, it tears in the band, and only there.
  ASSERT_FALSE(run.breaks.empty());
  for (const auto& b : run.breaks) EXPECT_EQ(scene.links[b.link].type, LinkType::cohesive);
}

TEST(SceneBuilders, ThickPlateHasTwoMaterialsAndTheBoxIsPressed) {
  MassInteractionScene scene;
  ThickPlateOptions plate;
  plate.nx = 6;
  plate.ny = 4;
  plate.nz = 2;
  plate.hard_begin = {0, 0, 0};
  plate.hard_end = {3, 4, 2};
  plate.pinned_faces = kFaceXMin | kFaceXMax;
  add_thick_plate(scene, plate);
  EXPECT_EQ(scene.mass_count(), 48u);
  EXPECT_NEAR(scene.positions[0].x, 0.05, 1e-12);  // voxel centres
  std::size_t hard = 0, soft = 0;
  for (const auto& l : scene.links) {
    const bool both = scene.positions[l.a].x < 0.3 && scene.positions[l.b].x < 0.3;
    EXPECT_EQ(l.stiffness, both ? plate.hard.stiffness : plate.soft.stiffness);
    (both ? hard : soft)++;
  }
  EXPECT_GT(hard, 0u);
  EXPECT_GT(soft, 0u);
  const auto groups = [&](const std::string& name) {
    for (const auto& g : scene.groups)
      if (g.name == name) return g.points.size();
    return std::size_t{0};
  };
  EXPECT_EQ(groups("plate.hard"), 24u);
  EXPECT_EQ(groups("plate.soft"), 24u);
  EXPECT_EQ(groups("plate.pinned"), 16u);

  DeformableBoxOptions box;
  box.origin = {2, 0, 0};
  const auto first = add_deformable_box(scene, box);
  EXPECT_EQ(first, 48u);
  EXPECT_EQ(groups("box.top"), 16u);
  EXPECT_EQ(scene.layouts.size(), 2u);
  scene.frames = 24;
  const auto afs = simulate(scene);
  for (const auto& g : afs.groups()) {
    if (g.name == "box.top") {
      for (const auto p : g.points)  // driven at press_velocity for 23 frames
        EXPECT_NEAR(afs.frame(23)[p].y, afs.frame(0)[p].y - 0.05f * 23 / 24, 1e-4);
    }
    if (g.name == "box.bottom" || g.name == "plate.pinned") {
      for (const auto p : g.points) EXPECT_EQ(afs.frame(23)[p], afs.frame(0)[p]);
    }
  }
}

TEST(SceneJson, NewBuildersContactAndTheirCulprits) {
  const auto scene = parse_scene(R"({
    "frames": 4,
    "builders": [
      {"type": "cloth", "columns": 4, "rows": 3, "pin": ["left", "bottom"], "pull": ["right"],
       "pull_velocity": [0.1, 0, 0], "frailty": {"axis": "y", "at": 0.5, "break_elongation": 0.01}},
      {"type": "thick_plate", "size": [3, 2, 2], "hard": {"stiffness": 900},
       "hard_region": [[0, 0, 0], [1, 2, 2]], "pin": ["z-"]},
      {"type": "deformable_box", "size": [2, 3, 2], "press_velocity": [0, 0, 0]}
    ],
    "masses": [{"position": [9, 0, 0], "driven": true, "velocity": [1, 0, 0]}],
    "links": [{"type": "contact", "masses": [0, 36], "stiffness": 10, "rest_length": 0.5}]
  })");
  EXPECT_EQ(scene.mass_count(), 12u + 12u + 12u + 1u);
  EXPECT_EQ(scene.fixed[36], kMassDriven);
  EXPECT_EQ(scene.links.back().type, LinkType::contact);
  EXPECT_EQ(scene.layouts.size(), 3u);
  EXPECT_EQ(scene.fixed[3], kMassDriven);  // the bottom-right corner: pulled wins
  EXPECT_EQ(scene.fixed[1], kMassFixed);   // bottom border
  EXPECT_EQ(simulate(scene).frames(), 4u);

  auto pointer_of = [](const char* text) {
    try {
      parse_scene(text, "bad.json");
    } catch (const SceneError& e) {
      return e.pointer();
    }
    return std::string("accepted");
  };
  EXPECT_EQ(pointer_of(R"({"builders": [{"type": "cloth", "pull": ["up"]}]})"),
            "/builders/0/pull/0");
  EXPECT_EQ(pointer_of(R"({"builders": [{"type": "cloth", "frailty": {"axis": "z"}}]})"),
            "/builders/0/frailty/axis");
  EXPECT_EQ(pointer_of(R"({"builders": [{"type": "cloth", "frailty": {"at": 2}}]})"),
            "/builders/0/frailty/at");
  EXPECT_EQ(pointer_of(R"({"builders": [{"type": "thick_plate", "hard_region": [1, 2]}]})"),
            "/builders/0/hard_region");
  EXPECT_EQ(pointer_of(R"({"builders": [{"type": "thick_plate", "soft": {"stifness": 1}}]})"),
            "/builders/0/soft/stifness");
  EXPECT_EQ(pointer_of(R"({"builders": [{"type": "thick_plate", "pin": ["w"]}]})"),
            "/builders/0/pin/0");
  EXPECT_EQ(pointer_of(R"({"builders": [{"type": "deformable_box", "size": [1, 2, 2]}]})"),
            "/builders/0/size/0");
  EXPECT_EQ(pointer_of(R"({"builders": [{"type": "sphere"}]})"), "/builders/0/type");
  EXPECT_EQ(pointer_of(R"({"masses": [{"position": [0,0,0], "fixed": true, "driven": true}]})"),
            "/masses/0/driven");
}

TEST(SceneBuilders, FlawsScatterTheBreakElongationsOfCohesiveLinksOnly) {
  const char* text = R"({"builders": [
      {"type": "thick_plate", "size": [6, 4, 2], "soft": {"break_elongation": 0.01},
       "hard": {"stiffness": 900}, "hard_region": [[0, 0, 0], [2, 4, 2]],
       "flaws": {"spread": 0.4, "seed": 3}}]})";
  const auto scene = parse_scene(text);
  double lo = 1.0, hi = 0.0;
  std::size_t cohesive = 0;
  for (const auto& l : scene.links) {
    if (l.type != LinkType::cohesive) {
      EXPECT_EQ(l.break_elongation, 0.0) << "a hard link (no break elongation) stays unbreakable";
      continue;
    }
    ++cohesive;
    lo = std::min(lo, l.break_elongation / 0.01);
    hi = std::max(hi, l.break_elongation / 0.01);
  }
  ASSERT_GT(cohesive, 100u);
  // within [1 - spread, 1 + spread], and spread over most of it
  EXPECT_GE(lo, 0.6);
  EXPECT_LE(hi, 1.4);
  EXPECT_LT(lo, 0.7);
  EXPECT_GT(hi, 1.3);
  // the same scene, the same links; another seed, other links
  const auto again = parse_scene(text);
  for (std::size_t i = 0; i < scene.links.size(); ++i)
    EXPECT_EQ(again.links[i].break_elongation, scene.links[i].break_elongation);
  std::string other = text;
  other.replace(other.find("\"seed\": 3"), 9, "\"seed\": 4");
  const auto reseeded = parse_scene(other);
  std::size_t differ = 0;
  for (std::size_t i = 0; i < scene.links.size(); ++i)
    differ += reseeded.links[i].break_elongation != scene.links[i].break_elongation;
  EXPECT_GT(differ, cohesive / 2);
  try {
    parse_scene(R"({"builders": [{"type": "thick_plate", "flaws": {"spread": 1.5}}]})", "bad.json");
    ADD_FAILURE() << "a spread of 1.5 is accepted";
  } catch (const SceneError& e) {
    EXPECT_EQ(e.pointer(), "/builders/0/flaws/spread");
  }
}

TEST(SceneJson, SidecarNamesGroupsLayoutAndBreaks) {
  MassInteractionScene scene;
  scene.gravity = glm::dvec3(0.0);
  TwoTetrahedraOptions o;
  add_two_tetrahedra(scene, o);
  ClothGridOptions cloth;
  cloth.columns = 3;
  cloth.rows = 2;
  add_cloth_grid(scene, cloth);
  const auto run = run_simulation(scene);
  ASSERT_EQ(run.breaks.size(), 1u);
  const auto j = nlohmann::json::parse(simulation_sidecar(scene, run, "out.pc2"));
  EXPECT_EQ(j["cache"], "out.pc2");
  EXPECT_EQ(j["masses"], scene.mass_count());
  EXPECT_EQ(j["groups"]["tetrahedra.b"], (std::vector<int>{4, 5, 6, 7}));
  EXPECT_EQ(j["groups"]["cloth.pinned"], (std::vector<int>{11, 12, 13}));
  ASSERT_EQ(j["layout"].size(), 2u);
  EXPECT_EQ(j["layout"][1]["placement"], "quad_centres");
  EXPECT_EQ(j["layout"][1]["first_mass"], 8);
  EXPECT_EQ(j["layout"][1]["cells"], (std::vector<int>{3, 2, 0}));
  EXPECT_EQ(j["breaks"][0]["link"], run.breaks[0].link);
  EXPECT_EQ(j["breaks"][0]["frame"], run.breaks[0].frame);
  EXPECT_EQ(j["breaks"][0]["masses"], (std::vector<int>{0, 4}));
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
