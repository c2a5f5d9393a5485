// examples/imaginary_box (the paper's Figure 18, issue 26) end to end: the two boxes the
// metamorphosis makes part, measured on the exported frames with a union-find of our own, and
// each keeps the lattice's motion, measured against the same run without the parting. The cut
// itself (sheets, pieces on each side of the plane) is checked in fracture_test.cpp.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "core_components_support.hpp"
#include "morphomap/geometry/mesh_import.hpp"
#include "morphomap/host/engine.hpp"
#include "morphomap/host/model.hpp"

namespace morphomap::host {
namespace {

namespace fs = std::filesystem;

const fs::path kBoxModel = fs::path(MORPHOMAP_TEST_EXAMPLES_DIR) / "imaginary_box" / "model.json";

/// One exported frame of a run: its vertices and, per vertex, its connected piece (vertices
/// joined by faces: the renderer's notion of a piece, computed here with a union-find of our own).
struct ExportedPieces {
  std::vector<glm::dvec3> vertices;
  std::vector<std::uint32_t> piece;  // per vertex
  std::uint32_t count = 0;
};

ExportedPieces exported_pieces(const fs::path& file) {
  const PolygonSoup soup = read_polygon_soup(file);
  ExportedPieces out;
  std::vector<std::uint32_t> parent(soup.positions.size());
  for (std::uint32_t v = 0; v < parent.size(); ++v) parent[v] = v;
  const auto root = [&](std::uint32_t v) {
    while (parent[v] != v) v = parent[v] = parent[parent[v]];
    return v;
  };
  for (std::size_t f = 0; f < soup.face_count(); ++f)
    for (const std::uint32_t v : soup.face(f)) parent[root(v)] = root(soup.face(f)[0]);
  std::map<std::uint32_t, std::uint32_t> number;
  for (std::uint32_t v = 0; v < parent.size(); ++v) {
    out.vertices.emplace_back(soup.positions[v]);
    out.piece.push_back(number.emplace(root(v), out.count).first->second);
    out.count = static_cast<std::uint32_t>(number.size());
  }
  return out;
}

/// Runs an example's model to its end with `overrides`, exporting into a fresh directory.
fs::path run_to_end(const fs::path& model_file, const std::string& name,
                    const ParamOverrides& overrides) {
  const fs::path out = test::temp_dir(name);
  const Model model =
      load_model(model_file, test::core_packs(), overrides);  // the engine refers to it
  Engine engine(model, RunOptions(out));
  engine.run();
  return out;
}

/// Per piece of `parted`'s frame, the length of the one translation that carries `joined`'s
/// vertices (the same run without the parting) onto it; fails the test when a piece's vertices
/// are not moved alike (by more than `tolerance`).
std::vector<double> piece_shifts(const fs::path& parted, const fs::path& joined, int frame,
                                 double tolerance) {
  char file[32];
  std::snprintf(file, sizeof file, "box_%04d.obj", frame);
  const ExportedPieces a = exported_pieces(parted / file), b = exported_pieces(joined / file);
  EXPECT_EQ(a.vertices.size(), b.vertices.size()) << "frame " << frame;
  std::vector<glm::dvec3> shift(a.count, glm::dvec3(0.0));
  std::vector<bool> seen(a.count, false);
  double spread = 0.0;
  for (std::size_t v = 0; v < std::min(a.vertices.size(), b.vertices.size()); ++v) {
    const glm::dvec3 d = a.vertices[v] - b.vertices[v];
    if (!seen[a.piece[v]]) shift[a.piece[v]] = d;
    seen[a.piece[v]] = true;
    spread = std::max(spread, glm::distance(d, shift[a.piece[v]]));
  }
  EXPECT_LT(spread, tolerance) << "frame " << frame << ": a piece's vertices moved apart";
  std::vector<double> lengths;
  for (const auto& d : shift) lengths.push_back(glm::length(d));
  return lengths;
}

// The issue-26 measure of Figure 18: at the last frame the two boxes are apart by at least 1 % of
// the scene's diagonal (closest vertices of different pieces), and each keeps the lattice's motion:
// against the same run without the parting (part.distance 0), every vertex of a piece is moved by
// one and the same translation, which only grows, from zero before the metamorphosis.
TEST(ImaginaryBox, TheTwoBoxesPartAndEachKeepsTheLatticeMotion) {
  const fs::path model = kBoxModel;
  const fs::path parted = run_to_end(model, "imaginary_box_parted", {});
  const fs::path joined = run_to_end(model, "imaginary_box_joined", {{"part.distance", "0"}});
  const ExportedPieces last = exported_pieces(parted / "box_0035.obj");
  ASSERT_EQ(last.count, 2u);
  glm::dvec3 lo(1e30), hi(-1e30);
  for (const auto& p : last.vertices) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  double gap = 1e30;
  for (std::size_t a = 0; a < last.vertices.size(); ++a)
    for (std::size_t b = a + 1; b < last.vertices.size(); ++b)
      if (last.piece[a] != last.piece[b])
        gap = std::min(gap, glm::distance(last.vertices[a], last.vertices[b]));
  const double diagonal = glm::distance(lo, hi);
  std::cout << "imaginary_box: closest vertices of the two boxes " << gap << " apart, "
            << 100.0 * gap / diagonal << " % of the diagonal " << diagonal << "\n";
  EXPECT_GE(gap / diagonal, 0.01);

  std::vector<double> previous(2, 0.0);
  for (int frame = 0; frame <= 35; ++frame) {
    const std::vector<double> shift = piece_shifts(parted, joined, frame, 1e-5 * diagonal);
    for (std::size_t k = 0; k < shift.size() && k < 2; ++k) {
      if (frame <= 12) {
        EXPECT_LT(shift[k], 1e-6) << "frame " << frame << ": parted too early";
      }
      EXPECT_GE(shift[k], previous[k] - 1e-6) << "frame " << frame << ": the parting went back";
      previous[k] = shift[k];
    }
  }
  // 18 frames from 12: by 35 the smoothstep is done and each box is the full 0.06 away
  EXPECT_NEAR(previous[0], 0.06, 1e-5);
  EXPECT_NEAR(previous[1], 0.06, 1e-5);
}

// An explicit from_frame starts the parting there, not at the metamorphosis, along the smoothstep
// of its documentation: 0.06 * s^2 (3 - 2 s), s = (frame - 20) / 18.
TEST(ImaginaryBox, AnExplicitStartFrameEasesThePartingFromThere) {
  const fs::path model = kBoxModel;
  const fs::path parted = run_to_end(model, "imaginary_box_from_20", {{"part.from_frame", "20"}});
  const fs::path joined = run_to_end(model, "imaginary_box_still", {{"part.distance", "0"}});
  for (const int frame : {12, 16, 20, 26, 35}) {
    const double s = std::clamp((frame - 20) / 18.0, 0.0, 1.0);
    const std::vector<double> shift = piece_shifts(parted, joined, frame, 1e-5);
    ASSERT_EQ(shift.size(), 2u) << "frame " << frame;
    for (const double length : shift)
      EXPECT_NEAR(length, 0.06 * s * s * (3.0 - 2.0 * s), 1e-5) << "frame " << frame;
  }
}

}  // namespace
}  // namespace morphomap::host
