// Cracks and fractures of 3D objects (issue 8) end to end: the examples' models through the real
// engine, checked with oracles that do not use the components under test: the tetrahedra's own
// frames (Gram-Schmidt on three of their masses) for rigid motion, the simulator's break log for
// the moment of the break, and orbit traversals for the topology.
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>

#include "../unit/dragon_mesh.hpp"
#include "core_components_support.hpp"
#include "morphomap/geometry/palette.hpp"
#include "morphomap/geometry/polygon_soup.hpp"
#include "morphomap/host/engine.hpp"
#include "morphomap/host/model.hpp"
#include "morphomap/host/pack_registry.hpp"
#include "morphomap/motion/mass_interaction.hpp"
#include "morphomap/motion/scene_json.hpp"
#include "morphomap/topology/grid_builders.hpp"
#include "morphomap/topology/traversal.hpp"

namespace morphomap::host {
namespace {

namespace fs = std::filesystem;

const fs::path kExamples = MORPHOMAP_TEST_EXAMPLES_DIR;

fs::path temp_dir(const std::string& name) {
  const auto dir = fs::temp_directory_path() /
                   ("morphomap_fracture_test_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

const PackRegistry& packs() {
  static const PackRegistry registry = [] {
    PackRegistry r;
    r.add_directory(MORPHOMAP_TEST_PACK_DIR);
    return r;
  }();
  return registry;
}

/// Loads an example's model and runs it frame by frame, checking the map after every frame and
/// handing the engine to `each_frame`.
void run_checked(const fs::path& model_file, const std::string& name,
                 const ParamOverrides& overrides,
                 const std::function<void(Engine&, long long)>& each_frame,
                 const InputOverrides& inputs = {}) {
  const Model model = load_model(model_file, packs(), overrides, inputs);
  test::run_validating_each_frame(model, temp_dir(name), name, each_frame);
}

/// The motion of a tetrahedron of masses first..first+3 from frame `rest` to frame `now`: x ->
/// rotation (x - rest_origin) + now_origin; `rotation` is a general linear map for an affine one.
struct TetrahedronMotion {
  glm::dmat3 rotation{1.0};
  glm::dvec3 rest_origin{0.0}, now_origin{0.0};
  glm::dvec3 operator()(const glm::dvec3& x) const {
    return rotation * (x - rest_origin) + now_origin;
  }
};

/// The rigid one, from an orthonormal frame on the apex and two base masses (exact when the
/// tetrahedron is rigid).
glm::dmat3 orthonormal_frame(const FrameView& f, std::uint32_t first) {
  const glm::dvec3 p0(f[first]), p1(f[first + 1]), p2(f[first + 2]);
  const glm::dvec3 e1 = glm::normalize(p1 - p0);
  const glm::dvec3 v = p2 - p0;
  const glm::dvec3 e2 = glm::normalize(v - glm::dot(v, e1) * e1);
  return glm::dmat3(e1, e2, glm::cross(e1, e2));
}

/// The affine map that carries the four masses first..first+3 from frame `rest` to frame `now`
/// (four points in general position determine it): the motion of a deformable tetrahedron.
TetrahedronMotion affine_tetrahedron_motion(const MotionSource& motion, std::uint32_t first,
                                            std::uint32_t rest, std::uint32_t now) {
  const FrameView a = motion.frame(rest), b = motion.frame(now);
  const auto edges = [first](const FrameView& f) {
    const glm::dvec3 p0(f[first]);
    return glm::dmat3(glm::dvec3(f[first + 1]) - p0, glm::dvec3(f[first + 2]) - p0,
                      glm::dvec3(f[first + 3]) - p0);
  };
  TetrahedronMotion m;
  m.rotation = edges(b) * glm::inverse(edges(a));
  m.rest_origin = glm::dvec3(a[first]);
  m.now_origin = glm::dvec3(b[first]);
  return m;
}

TetrahedronMotion tetrahedron_motion(const MotionSource& motion, std::uint32_t first,
                                     std::uint32_t rest, std::uint32_t now) {
  const FrameView a = motion.frame(rest), b = motion.frame(now);
  TetrahedronMotion m;
  m.rotation = orthonormal_frame(b, first) * glm::transpose(orthonormal_frame(a, first));
  m.rest_origin = glm::dvec3(a[first]);
  m.now_origin = glm::dvec3(b[first]);
  return m;
}

/// Per connected component: its vertices' rest and current positions.
struct Piece {
  std::vector<glm::dvec3> rest, now;
  glm::dvec3 rest_centre() const {
    glm::dvec3 c(0.0);
    for (const auto& p : rest) c += p;
    return c / static_cast<double>(rest.size());
  }
  glm::dvec3 now_centre() const {
    glm::dvec3 c(0.0);
    for (const auto& p : now) c += p;
    return c / static_cast<double>(now.size());
  }
};

std::vector<Piece> pieces(GMap& m) {
  auto position = m.attribute<glm::vec3>(kVertex, kPositionAttribute);
  auto rest = m.attribute<glm::vec3>(kVertex, "rest_position");
  std::vector<Piece> out;
  foreach_cell(m, m.dimension() + 1, [&](Dart c) {
    Piece piece;
    foreach_incident_cell(m, m.dimension() + 1, c, kVertex, [&](Dart v) {
      piece.rest.emplace_back(rest[v]);
      piece.now.emplace_back(position[v]);
    });
    out.push_back(std::move(piece));
  });
  return out;
}

std::uint32_t break_frame(const fs::path& scene) {
  const SimulationResult result = run_simulation(load_scene(scene));
  EXPECT_EQ(result.breaks.size(), 1u) << "the scene's cohesive link breaks once";
  return result.breaks.empty() ? 0 : result.breaks.front().frame;
}

// --- bar_torus_cone ------------------------------------------------------------------------------

TEST(BarTorusCone, BarBreaksInTwoAndEveryPieceFollowsItsDeformableTetrahedron) {
  const fs::path dir = kExamples / "bar_torus_cone";
  const std::uint32_t broke = break_frame(dir / "scene.json");
  ASSERT_GT(broke, 2u);
  std::size_t components_before = 0, components_after = 0;
  double worst = 0.0, travelled = 0.0;
  run_checked(dir / "model.json", "bar_torus_cone", {}, [&](Engine& engine, long long frame) {
    GMap& m = *engine.state().gmap;
    const std::size_t components = count_cells(m, 4);
    if (frame == 0) components_before = components;
    components_after = components;
    if (frame < static_cast<long long>(broke) + 3) return;
    // after the crack every piece moves as its tetrahedron, which deforms (scene.json: soft
    // edges), so as the affine map of its four masses: a, masses 0..3, on the side x < 0
    const MotionSource& motion = *engine.state().motion;
    const auto f = static_cast<std::uint32_t>(frame);
    const TetrahedronMotion a = affine_tetrahedron_motion(motion, 0, 0, f),
                            b = affine_tetrahedron_motion(motion, 4, 0, f);
    for (const Piece& piece : pieces(m)) {
      const TetrahedronMotion& follow = piece.rest_centre().x < 0.0 ? a : b;
      for (std::size_t i = 0; i < piece.rest.size(); ++i) {
        worst = std::max(worst, glm::distance(follow(piece.rest[i]), piece.now[i]));
        travelled = std::max(travelled, glm::distance(piece.rest[i], piece.now[i]));
      }
    }
  });
  // three objects at first; the bar in two at the end
  EXPECT_EQ(components_before, 3u);
  EXPECT_EQ(components_after, 4u);
  // vertices travel half a metre and more; the rigid prediction holds to a centimetre
  EXPECT_GT(travelled, 0.5);
  EXPECT_LT(worst, 0.01) << "largest distance to the tetrahedron's affine motion";
}

/// How far the middle of the bar (rest |x| < 0.1; it spans x in [-1.5, 1.5]) is from the line
/// through its two ends (rest |x| > 1.4), relative to its length: 0 for a straight bar.
double bar_bend(GMap& m) {
  auto position = m.attribute<glm::vec3>(kVertex, kPositionAttribute);
  auto rest = m.attribute<glm::vec3>(kVertex, "rest_position");
  glm::dvec3 sum[3] = {glm::dvec3(0.0), glm::dvec3(0.0), glm::dvec3(0.0)};
  double count[3] = {0, 0, 0};
  foreach_cell(m, kVertex, [&](Dart v) {
    const double x = rest[v].x;
    if (std::abs(x) > 1.5 + 1e-4) return;  // the torus or the cone
    const int part = x < -1.4 ? 0 : x > 1.4 ? 2 : std::abs(x) < 0.1 ? 1 : -1;
    if (part < 0) return;
    sum[part] += glm::dvec3(position[v]);
    count[part] += 1;
  });
  const glm::dvec3 left = sum[0] / count[0], middle = sum[1] / count[1], right = sum[2] / count[2];
  const glm::dvec3 axis = glm::normalize(right - left);
  const glm::dvec3 off = (middle - left) - glm::dot(middle - left, axis) * axis;
  return glm::length(off) / 3.0;
}

TEST(BarTorusCone, TheBarBendsBeforeItCracks) {
  const fs::path dir = kExamples / "bar_torus_cone";
  const std::uint32_t broke = break_frame(dir / "scene.json");
  double rest_bend = -1.0, bent = 0.0;
  long long cracked_at = -1;
  run_checked(dir / "model.json", "bar_bends", {}, [&](Engine& engine, long long frame) {
    GMap& m = *engine.state().gmap;
    if (rest_bend < 0) rest_bend = bar_bend(m);
    if (cracked_at < 0 && count_cells(m, 4) > 3) cracked_at = frame;
    if (cracked_at < 0) bent = std::max(bent, bar_bend(m));
  });
  std::cout << "the bar bends by " << 100 * bent << " % of its length before it cracks at frame "
            << cracked_at << " (the link broke at frame " << broke << ")\n";
  EXPECT_LT(rest_bend, 1e-4);
  ASSERT_GT(cracked_at, 0) << "the bar cracks";
  EXPECT_GE(cracked_at, 8) << "late enough for the bend to show";
  EXPECT_GT(bent, 0.02) << "the whole bar follows both tetrahedra while they are linked";
}

/// The largest change of a distance between two vertices of a piece, relative to its rest size.
double largest_strain(const Piece& piece) {
  double change = 0.0, size = 0.0;
  for (std::size_t i = 0; i < piece.rest.size(); ++i)
    for (std::size_t j = i + 1; j < piece.rest.size(); ++j) {
      const double rest = glm::distance(piece.rest[i], piece.rest[j]);
      size = std::max(size, rest);
      change = std::max(change, std::abs(glm::distance(piece.now[i], piece.now[j]) - rest));
    }
  return size > 0.0 ? change / size : 0.0;
}

TEST(BarTorusCone, TorusAndConeMoveAsSolidsHeldBeforeTheBreakAndFreeAfter) {
  const fs::path dir = kExamples / "bar_torus_cone";
  const std::uint32_t broke = break_frame(dir / "scene.json");
  // the elastic range: the cohesive link's break elongation (scene.json), the most the two
  // tetrahedra, hence the two objects they carry, can move apart while it holds
  const double elastic = 0.3;
  double rest_distance = -1.0, held = 0.0, at_break = 0.0, last = 0.0, strain = 0.0;
  run_checked(dir / "model.json", "torus_cone", {}, [&](Engine& engine, long long frame) {
    GMap& m = *engine.state().gmap;
    const auto all = pieces(m);
    // the torus: the piece whose rest centre is furthest towards -x; the cone: towards +x
    const auto by_x = [](const Piece& p, const Piece& q) {
      return p.rest_centre().x < q.rest_centre().x;
    };
    const Piece& torus = *std::min_element(all.begin(), all.end(), by_x);
    const Piece& cone = *std::max_element(all.begin(), all.end(), by_x);
    const double d = glm::distance(torus.now_centre(), cone.now_centre());
    strain = std::max({strain, largest_strain(torus), largest_strain(cone)});
    if (rest_distance < 0) rest_distance = glm::distance(torus.rest_centre(), cone.rest_centre());
    if (frame <= static_cast<long long>(broke)) held = std::max(held, std::abs(d - rest_distance));
    if (frame == static_cast<long long>(broke)) at_break = d;
    last = d;
  });
  EXPECT_LT(strain, 0.01) << "the torus and the cone move as solids";
  EXPECT_LE(held, elastic + 0.01);
  EXPECT_GT(held, 0.05) << "the objects do move apart while held";
  // free after the break: each turns and drifts with its own tetrahedron (scene.json: they spin
  // about z, which swings them inwards as they drift apart)
  EXPECT_GT(std::abs(last - at_break), held)
      << "free after the break: the distance changes more than the link ever let it while held";
}

// --- core.RigidPerCluster
// --------------------------------------------------------------------------

TEST(RigidPerCluster, RigidMotionMovesEveryVertexByThatMotion) {
  // A 4 x 3 x 2 block of hexahedra and two groups of 4 points, each group carried by its own known
  // rotation and translation; every vertex of each group's zone must follow its group exactly.
  const fs::path dir = temp_dir("rigid_model");
  {
    std::ofstream model(dir / "model.json");
    model << R"({"morphomap": 1, "packs": ["core"], "frames": {"first": 0, "last": 5},
      "components": {
        "grid": {"type": "core.HexGrid", "params": {"width": 4, "height": 3, "depth": 2, "cell_size": 0.5}},
        "cluster": {"type": "core.GroupFlood", "params": {"groups": ["left", "right"]}},
        "animate": {"type": "core.RigidPerCluster"}},
      "lines": {"initial_geometry": ["grid"], "initial_clustering": ["cluster"], "animation": ["animate"]}})";
  }
  MotionInfo info;
  info.points = 8;
  info.frames = 6;
  auto afs = std::make_shared<AnimationFunctionsSet>(info);
  const std::vector<glm::dvec3> rest{{0.2, 0.3, 0.2}, {0.8, 0.3, 0.2}, {0.2, 1.2, 0.3},
                                     {0.3, 0.4, 0.9}, {1.2, 0.3, 0.2}, {1.8, 0.3, 0.2},
                                     {1.8, 1.2, 0.3}, {1.7, 0.4, 0.9}};
  auto motion_of = [](std::uint32_t group, std::uint32_t f) {
    const double t = 0.2 * f;
    TetrahedronMotion m;
    const glm::dvec3 axis =
        glm::normalize(group == 0 ? glm::dvec3(1, 2, 3) : glm::dvec3(-2, 0.5, 1));
    // Rodrigues' formula, written out: a rotation by angle t (left) or -1.5 t (right) about axis
    const double angle = group == 0 ? t : -1.5 * t, c = std::cos(angle), s = std::sin(angle);
    const glm::dmat3 k(0, axis.z, -axis.y, -axis.z, 0, axis.x, axis.y, -axis.x, 0);
    m.rotation = glm::dmat3(1.0) + s * k + (1 - c) * (k * k);
    m.now_origin = group == 0 ? glm::dvec3(t, -0.5 * t, 0.3 * t) : glm::dvec3(-0.2 * t, t, 2 * t);
    return m;
  };
  for (std::uint32_t f = 0; f < info.frames; ++f)
    for (std::uint32_t p = 0; p < 8; ++p)
      afs->set_point(f, p, glm::vec3(motion_of(p / 4, f)(rest[p])));
  afs->set_group({"left", {0, 1, 2, 3}});
  afs->set_group({"right", {4, 5, 6, 7}});
  Model model = load_model(dir / "model.json", packs());
  model.motion = afs;
  RunOptions options(dir);
  Engine engine(model, options);
  engine.initialise();
  double worst = 0.0, moved = 0.0;
  std::size_t checked = 0;
  while (engine.step()) {
    const auto f = static_cast<std::uint32_t>(engine.records().back().frame);
    GMap& m = *engine.state().gmap;
    Clusters& clusters = engine.state().clusters;
    auto position = m.attribute<glm::vec3>(kVertex, kPositionAttribute);
    auto rest_position = m.attribute<glm::vec3>(kVertex, "rest_position");
    foreach_cell(m, kVertex, [&](Dart v) {
      // the clusters around the vertex, from the volumes that hold it
      std::set<std::uint32_t> around;
      foreach_incident_cell(m, kVertex, v, kVolume, [&](Dart c) {
        for (const auto k : clusters.clusters_of_cell(m.cell_id(kVolume, c))) around.insert(k);
      });
      if (around.size() != 1) return;  // a vertex between both zones takes their mean
      const glm::dvec3 expected = motion_of(*around.begin(), f)(glm::dvec3(rest_position[v]));
      worst = std::max(worst, glm::distance(expected, glm::dvec3(position[v])));
      moved = std::max(moved, glm::distance(glm::dvec3(rest_position[v]), glm::dvec3(position[v])));
      ++checked;
    });
  }
  EXPECT_GT(checked, 100u);
  EXPECT_GT(moved, 1.0);
  EXPECT_LT(worst, 1e-5);
}

// --- imaginary_box
// ---------------------------------------------------------------------------------

/// Faces whose rest vertices do not lie in one axis-aligned plane: the diagonal sheets, which no
/// face of a hexahedral grid is.
std::size_t oblique_faces(GMap& m) {
  auto rest = m.has_attribute(kVertex, "rest_position")
                  ? m.attribute<glm::vec3>(kVertex, "rest_position")
                  : m.attribute<glm::vec3>(kVertex, kPositionAttribute);
  std::size_t n = 0;
  foreach_cell(m, kFace, [&](Dart f) {
    glm::dvec3 lo(1e30), hi(-1e30);
    foreach_dart_of_cell(m, kFace, f, [&](Dart x) {
      lo = glm::min(lo, glm::dvec3(rest[x]));
      hi = glm::max(hi, glm::dvec3(rest[x]));
    });
    const glm::dvec3 extent = hi - lo;
    if (std::min({extent.x, extent.y, extent.z}) > 1e-6) ++n;
  });
  return n;
}

TEST(ImaginaryBox, BoxBecomesTwoPiecesWithNewInternalSheets) {
  std::size_t oblique_at_start = 1, oblique_at_end = 0, components_at_start = 0,
              components_at_end = 0;
  std::vector<Piece> last;
  run_checked(kExamples / "imaginary_box" / "model.json", "imaginary_box", {},
              [&](Engine& engine, long long frame) {
                GMap& m = *engine.state().gmap;
                if (frame == 0) {
                  oblique_at_start = oblique_faces(m);
                  components_at_start = count_cells(m, 4);
                }
                oblique_at_end = oblique_faces(m);
                components_at_end = count_cells(m, 4);
                last = pieces(m);
              });
  EXPECT_EQ(oblique_at_start, 0u);
  EXPECT_EQ(components_at_start, 1u);
  // 4 x 4 hexahedra have their centre on the plane y = z; each gains one sheet, whose two sides
  // are separate faces once unsewn
  EXPECT_EQ(oblique_at_end, 2u * 16u);
  ASSERT_EQ(components_at_end, 2u);
  // each piece lies on one side of the plane y = z (rest shape)
  int sides[2] = {0, 0};
  for (std::size_t k = 0; k < 2; ++k)
    for (const auto& p : last[k].rest) {
      const int side = p.y > p.z + 1e-6 ? 1 : (p.y < p.z - 1e-6 ? -1 : 0);
      if (side == 0) continue;
      EXPECT_TRUE(sides[k] == 0 || sides[k] == side) << "piece " << k << " crosses the cut";
      sides[k] = side;
    }
  EXPECT_EQ(sides[0] * sides[1], -1);
}

// --- the Stanford dragon (dragon_break, dragon_rifts)
// ----------------------------------------------

#define REQUIRE_DRAGON(mesh) MORPHOMAP_REQUIRE_DRAGON(mesh)

// The models ship at 64 voxels along the dragon (a recognisable dragon for the gallery); checked
// frame by frame here at 32, which is as valid a map and four times faster.
const ParamOverrides kCoarseDragon{{"dragon.resolution", "32"}};

TEST(DragonBreak, DragonBreaksInTwoAndEachHalfFollowsItsTetrahedron) {
  REQUIRE_DRAGON(mesh);
  const fs::path dir = kExamples / "dragon_break";
  const std::uint32_t broke = break_frame(dir / "scene.json");
  ASSERT_GT(broke, 2u);
  constexpr double kCentreX = -0.0059;  // make_scene.py: the tetrahedra meet there
  std::size_t components_before = 0, components_after = 0, smallest_piece = 0;
  double worst = 0.0, travelled = 0.0;
  run_checked(dir / "model.json", "dragon_break", kCoarseDragon,
              [&](Engine& engine, long long frame) {
                GMap& m = *engine.state().gmap;
                const std::size_t components = count_cells(m, 4);
                if (frame == 0) components_before = components;
                components_after = components;
                if (frame < static_cast<long long>(broke) + 3) return;
                const MotionSource& motion = *engine.state().motion;
                const auto f = static_cast<std::uint32_t>(frame);
                const TetrahedronMotion a = tetrahedron_motion(motion, 0, 0, f),
                                        b = tetrahedron_motion(motion, 4, 0, f);
                smallest_piece = ~std::size_t{0};
                for (const Piece& piece : pieces(m)) {
                  smallest_piece = std::min(smallest_piece, piece.rest.size());
                  const TetrahedronMotion& follow = piece.rest_centre().x < kCentreX ? a : b;
                  for (std::size_t i = 0; i < piece.rest.size(); ++i) {
                    worst = std::max(worst, glm::distance(follow(piece.rest[i]), piece.now[i]));
                    travelled = std::max(travelled, glm::distance(piece.rest[i], piece.now[i]));
                  }
                }
              },
              {{"mesh", mesh}});
  std::cout << "dragon_break: worst " << worst << ", travelled " << travelled << ", smaller piece "
            << smallest_piece << " vertices\n";
  EXPECT_EQ(components_before, 1u) << "the voxelized dragon is one piece";
  EXPECT_EQ(components_after, 2u);
  EXPECT_GT(smallest_piece, 100u) << "both halves are real pieces, not a chip";
  // bar_torus_cone's motion scaled by 0.068: vertices travel over 3 cm (half the dragon's
  // height), while the rigid prediction holds to a twentieth of a voxel (6.4 mm)
  EXPECT_GT(travelled, 0.03);
  EXPECT_LT(worst, 3e-4) << "largest distance to the tetrahedron's rigid motion";
}

TEST(DragonRifts, RiftsOpenInsideTheDragonAndEveryFrameIsValid) {
  REQUIRE_DRAGON(mesh);
  std::set<Dart> boundary_at_rest;
  std::set<std::uint32_t> zones_on_surface;  // the palette colours of the surface at rest
  std::size_t inner_free_faces = 0, faces = 0, zones = 0;
  run_checked(kExamples / "dragon_rifts" / "model.json", "dragon_rifts", kCoarseDragon,
              [&](Engine& engine, long long frame) {
                GMap& m = *engine.state().gmap;
                if (frame == 0) {
                  zones = engine.state().clusters.size();
                  auto color = m.attribute<glm::vec3>(kFace, kColorAttribute);
                  foreach_cell(m, kFace, [&](Dart f) {
                    if (!m.is_free(3, f)) return;
                    foreach_dart_of_cell(m, kFace, f, [&](Dart d) { boundary_at_rest.insert(d); });
                    for (std::uint32_t k = 0; k < zones; ++k)
                      if (color[f] == palette_color(k)) zones_on_surface.insert(k);
                  });
                  faces = count_cells(m, kFace);
                  ASSERT_FALSE(boundary_at_rest.empty());
                  return;
                }
                inner_free_faces = 0;
                // a face free for alpha_3 now but sewn at frame 0 is one lip of a rift
                foreach_cell(m, kFace, [&](Dart f) {
                  if (m.is_free(3, f) && !boundary_at_rest.contains(f)) ++inner_free_faces;
                });
              },
              {{"mesh", mesh}});
  std::cout << "dragon_rifts: " << inner_free_faces << " rift lips of " << faces << " faces\n";
  // Figure 14: the surface shows each of the 8 zones in its colour (core.ClusterColors, by owner)
  EXPECT_EQ(zones, 8u);
  EXPECT_EQ(zones_on_surface.size(), zones) << "zones coloured on the surface at rest";
  EXPECT_GT(inner_free_faces, 0u) << "the stretched pairs open rifts";
  EXPECT_EQ(inner_free_faces % 2, 0u) << "each rift face has two lips";
  EXPECT_LT(inner_free_faces, faces / 4) << "rifts, not a shredded dragon";
}

}  // namespace
}  // namespace morphomap::host
