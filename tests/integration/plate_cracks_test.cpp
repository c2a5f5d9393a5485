// examples/plate_cracks (the paper's Figures 11-13, issues 8 and 26) end to end: the cracks
// counted on the map's rest shape (how many, on how many lattice planes) and, on the last exported
// frame alone, how far apart the pieces end (piece_gap.hpp).
#include <cstddef>
#include <filesystem>
#include <functional>
#include <iostream>
#include <set>
#include <string>
#include <utility>

#include <gtest/gtest.h>
#include <glm/common.hpp>
#include <glm/vec3.hpp>

#include "core_components_support.hpp"
#include "morphomap/geometry/mesh_import.hpp"
#include "morphomap/host/engine.hpp"
#include "morphomap/host/model.hpp"
#include "morphomap/topology/traversal.hpp"
#include "piece_gap.hpp"

namespace morphomap::host {
namespace {

namespace fs = std::filesystem;

const fs::path kPlateExamples = fs::path(MORPHOMAP_TEST_EXAMPLES_DIR) / "plate_cracks";

/// Runs one of the plate's models to its end, exporting into a fresh folder (returned), checking
/// the map after every frame and handing the engine to `each_frame`.
fs::path run_plate_checked(const std::string& model_file, const std::string& name,
                           const std::function<void(Engine&, long long)>& each_frame) {
  const fs::path out = test::temp_dir("plate_" + name);
  const Model model = load_model(kPlateExamples / model_file, test::core_packs());
  test::run_validating_each_frame(model, out, name, each_frame);
  return out;
}

/// The cracks of a plate at the end of a run, measured on the rest shape: a crack face is a face
/// free for alpha_3 that lies inside the plate's rest box (not on its outer boundary), counted once
/// per unsewn pair; it lies in a lattice plane (its normal axis and rest coordinate). A crack that
/// wanders steps from plane to plane, so the number of distinct planes holding crack faces measures
/// how many and how crooked the cracks are together: fewer planes, fewer or straighter cracks
/// (docs/design/0011-fracture-3d.md).
struct Cracks {
  std::size_t faces = 0;
  std::size_t planes = 0;
  std::size_t across = 0;  // faces whose normal is x: across the span, the way a bent plate breaks
  double faces_per_plane() const {
    return planes ? static_cast<double>(faces) / static_cast<double>(planes) : 0.0;
  }
};

Cracks measure_cracks(GMap& m, glm::dvec3 box, double cell) {
  auto rest = m.attribute<glm::vec3>(kVertex, "rest_position");
  std::size_t free_faces = 0, across_faces = 0;
  std::set<std::pair<int, long>> planes;
  foreach_cell(m, kFace, [&](Dart f) {
    if (!m.is_free(3, f)) return;
    glm::dvec3 lo(1e30), hi(-1e30);
    foreach_dart_of_cell(m, kFace, f, [&](Dart x) {
      lo = glm::min(lo, glm::dvec3(rest[x]));
      hi = glm::max(hi, glm::dvec3(rest[x]));
    });
    for (int axis = 0; axis < 3; ++axis) {
      if (hi[axis] - lo[axis] > 1e-6 * cell) continue;  // the face's normal axis
      const double c = lo[axis];
      if (c < 0.5 * cell || c > box[axis] - 0.5 * cell) return;  // the plate's own boundary
      ++free_faces;
      if (axis == 0) ++across_faces;
      planes.insert({axis, std::lround(c / cell)});
      return;
    }
  });
  return {free_faces / 2, planes.size(), across_faces / 2};
}

Cracks run_plate(const std::string& model, const std::string& name) {
  Cracks cracks;
  const long long last = 35;
  run_plate_checked(model, name, [&](Engine& engine, long long frame) {
    if (frame == last) cracks = measure_cracks(*engine.state().gmap, {1.6, 0.8, 0.2}, 0.1);
  });
  return cracks;
}

TEST(PlateCracks, ThresholdSeriesGivesStrictlyOrderedCracks) {
  // Figure 13: the same model and motion, only the sensing threshold changes
  const Cracks brittle = run_plate("brittle.model.json", "plate_brittle");
  const Cracks medium = run_plate("model.json", "plate_medium");
  const Cracks tough = run_plate("tough.model.json", "plate_tough");
  EXPECT_GT(brittle.faces, medium.faces);
  EXPECT_GT(medium.faces, tough.faces);
  EXPECT_GT(tough.faces, 0u) << "even the toughest run cracks";
}

TEST(PlateCracks, HardMaterialCracksLessAndStraighterThanSoft) {
  const Cracks soft = run_plate("model.json", "plate_soft");
  const Cracks hard = run_plate("hard.model.json", "plate_hard");
  std::cout << "soft: " << soft.faces << " faces on " << soft.planes
            << " planes; hard: " << hard.faces << " faces on " << hard.planes
            << " planes; across: " << soft.across << ", " << hard.across << "\n";
  EXPECT_GT(hard.faces, 0u);
  EXPECT_LT(hard.faces, soft.faces);
  EXPECT_LT(hard.planes, soft.planes);
  // the hard plate's cracks run through their planes (clean pieces); the soft plate's wander
  // from plane to plane, a few faces in each (ragged)
  EXPECT_GT(hard.faces_per_plane(), 1.5 * soft.faces_per_plane());
}

/// The pieces of a plate's last exported frame (plate_0035.obj), measured on the file.
morphomap::test::PieceGap plate_gap(const std::string& model, const std::string& name) {
  const fs::path out = run_plate_checked(model, name, [](Engine&, long long) {});
  return morphomap::test::two_largest_pieces_gap(read_polygon_soup(out / "plate_0035.obj"));
}

TEST(PlateCracks, CracksOpenThePiecesMoveApart) {
  // The lattice's links break (scene.json: break_elongation), so the masses on either side of a
  // crack move apart and the pieces that follow them separate: the crack is seen, not only drawn.
  const morphomap::test::PieceGap hard = plate_gap("hard.model.json", "gap_hard");
  const morphomap::test::PieceGap soft = plate_gap("model.json", "gap_soft");
  std::cout << "hard: " << hard.pieces << " pieces, the two largest " << 100 * hard.relative()
            << " % of the diagonal apart; soft: " << soft.pieces << " pieces, "
            << 100 * soft.relative() << " %\n";
  EXPECT_GE(hard.pieces, 2u);
  EXPECT_GE(hard.relative(), 0.005);
  EXPECT_GE(soft.relative(), 0.005);
}

}  // namespace
}  // namespace morphomap::host
