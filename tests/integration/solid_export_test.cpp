// The exported surface of a voxel solid at frame 0 lies on its source (issue 26): dragon_break run
// by the real engine, its first OBJ frame read back and measured with CGAL's AABB tree against the
// source mesh (95th percentile of vertices and face centres <= 1 % of the source's diagonal, every
// vertex <= 3 %), on the committed bumpy sphere and on the dragon when it is cached.
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "../unit/dragon_mesh.hpp"
#include "../unit/surface_oracle.hpp"
#include "morphomap/geometry/mesh_import.hpp"
#include "morphomap/host/engine.hpp"
#include "morphomap/host/model.hpp"
#include "morphomap/host/pack_registry.hpp"

namespace morphomap::host {
namespace {

namespace fs = std::filesystem;

/// dragon_break's first frame with `mesh` as its input at `resolution`: the OBJ it exported.
PolygonSoup first_frame(const fs::path& mesh, unsigned resolution, const std::string& name) {
  PackRegistry packs;
  packs.add_directory(MORPHOMAP_TEST_PACK_DIR);
  const fs::path out = fs::temp_directory_path() /
                       ("morphomap_solid_export_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(out);
  const Model model =
      load_model(fs::path(MORPHOMAP_TEST_EXAMPLES_DIR) / "dragon_break" / "model.json", packs,
                 {{"dragon.resolution", std::to_string(resolution)}}, {{"mesh", mesh}});
  Engine engine(model, RunOptions(out));
  engine.initialise();
  EXPECT_TRUE(engine.step());
  PolygonSoup frame = read_polygon_soup(out / "dragon_break_0000.obj");
  fs::remove_all(out);
  return frame;
}

void expect_exported_on_source(const fs::path& mesh, unsigned resolution) {
  PolygonSoup source = read_polygon_soup(mesh);
  const oracle::SurfaceDistance distance(source);
  const PolygonSoup frame = first_frame(mesh, resolution, mesh.stem().string());
  ASSERT_GT(frame.face_count(), 0u);
  std::vector<double> vertices, all;
  for (const glm::vec3& p : frame.positions) vertices.push_back(distance(glm::dvec3(p)));
  all = vertices;
  for (std::size_t f = 0; f < frame.face_count(); ++f) {
    glm::dvec3 centre(0.0);
    for (const std::uint32_t v : frame.face(f)) centre += glm::dvec3(frame.positions[v]);
    all.push_back(distance(centre / static_cast<double>(frame.face(f).size())));
  }
  const double p95 = oracle::percentile(all, 0.95) / distance.diagonal();
  const double worst = *std::max_element(vertices.begin(), vertices.end()) / distance.diagonal();
  std::cout << mesh.filename().string() << " at " << resolution << ", exported frame 0: p95 "
            << 100.0 * p95 << " %, max vertex " << 100.0 * worst << " % of the diagonal\n";
  EXPECT_LE(p95, 0.01);
  EXPECT_LE(worst, 0.03);
}

TEST(SolidExport, BumpySphereFrameZeroLiesOnItsSource) {
  expect_exported_on_source(fs::path(MORPHOMAP_TEST_MESH_DIR) / "bumpy_sphere.obj", 32);
}

TEST(SolidExport, DragonFrameZeroLiesOnItsSource) {
  MORPHOMAP_REQUIRE_DRAGON(mesh);
  for (const unsigned r : {32u, 64u}) expect_exported_on_source(mesh, r);
}

}  // namespace
}  // namespace morphomap::host
