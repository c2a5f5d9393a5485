// The core pack's builders, clusterers, selectors and modifiers (issue 7), each loaded from a
// small model through the real pack registry and engine; the assertions are invariants (G-map
// validity, cell counts derived below, Euler characteristics, brute-force oracles).
#include <unistd.h>

#include <fstream>
#include <memory>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <glm/common.hpp>

#include "core_components_support.hpp"
#include "morphomap/topology/grid_builders.hpp"
#include "morphomap/topology/traversal.hpp"

namespace morphomap::host {
namespace {

using test::build_map;
using test::BuiltMap;
using test::temp_dir;
using ::testing::HasSubstr;

// V - E + F (- C in a 3-map) over the whole map, from the cell counts.
long long euler(const GMap& map) {
  long long chi = 0;
  for (unsigned k = 0; k <= map.dimension(); ++k)
    chi += (k % 2 ? -1 : 1) * static_cast<long long>(count_cells(map, k));
  return chi;
}

std::size_t free_darts(const GMap& map, unsigned i) {
  std::size_t n = 0;
  foreach_dart(map, [&](Dart d) {
    if (map.is_free(i, d)) ++n;
  });
  return n;
}

constexpr const char* kCubeObj =
    "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
    "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n";

// --- HexGrid ---------------------------------------------------------------------------------

// A W x H x D grid of unit cubes has a lattice of (W+1)(H+1)(D+1) points. Edges run along one
// axis between consecutive points: W(H+1)(D+1) along x, and likewise along y and z. Faces are
// orthogonal to one axis, sitting between two consecutive lines of the other two: (W+1)HD
// orthogonal to x, W(H+1)D to y, WH(D+1) to z. Volumes: WHD. In a 3-map a face shared by two
// hexahedra is one face (orbit <a0, a1, a3>), so these are exactly the map's cell counts, and
// V - E + F - C = 1 (a ball).
TEST(HexGrid, HasTheLatticeCellCounts) {
  const std::size_t w = 3, h = 4, d = 2;
  const BuiltMap built = build_map("hexgrid", R"({ "type": "core.HexGrid",
      "params": { "width": 3, "height": 4, "depth": 2, "cell_size": 0.5, "origin": [1, 2, 3] } })");
  const GMap& map = built.map();
  ASSERT_TRUE(map.is_valid()) << map.validate().message;
  ASSERT_EQ(map.dimension(), 3u);
  EXPECT_EQ(count_cells(map, 0), (w + 1) * (h + 1) * (d + 1));
  EXPECT_EQ(count_cells(map, 1),
            w * (h + 1) * (d + 1) + (w + 1) * h * (d + 1) + (w + 1) * (h + 1) * d);
  EXPECT_EQ(count_cells(map, 2), (w + 1) * h * d + w * (h + 1) * d + w * h * (d + 1));
  EXPECT_EQ(count_cells(map, 3), w * h * d);
  EXPECT_EQ(count_cells(map, 4), 1u);
  EXPECT_EQ(euler(map), 1);
  // the boundary: the box's surface, 2(WH + HD + WD) quads of 8 alpha_3-free darts each
  EXPECT_EQ(free_darts(map, 3), 8 * 2 * (w * h + h * d + w * d));
  // positions span origin .. origin + cell_size * (W, H, D)
  auto position = const_cast<GMap&>(map).attribute<glm::vec3>(kVertex, kPositionAttribute);
  glm::vec3 lo(1e9f), hi(-1e9f);
  foreach_dart(map, [&](Dart x) {
    lo = glm::min(lo, position[x]);
    hi = glm::max(hi, position[x]);
  });
  EXPECT_EQ(lo, glm::vec3(1, 2, 3));
  EXPECT_EQ(hi, glm::vec3(1 + 1.5f, 2 + 2.0f, 3 + 1.0f));
}

// --- MeshFile --------------------------------------------------------------------------------

TEST(MeshFile, ReadsACubeAsAClosedSurface) {
  const BuiltMap built =
      build_map("meshfile", R"({ "type": "core.MeshFile" })", {{"mesh", {"cube.obj", kCubeObj}}});
  const GMap& map = built.map();
  ASSERT_TRUE(map.is_valid()) << map.validate().message;
  ASSERT_EQ(map.dimension(), 2u);
  EXPECT_EQ(count_cells(map, 0), 8u);
  EXPECT_EQ(count_cells(map, 1), 12u);
  EXPECT_EQ(count_cells(map, 2), 6u);
  EXPECT_EQ(count_cells(map, 3), 1u);  // one connected component
  EXPECT_EQ(euler(map), 2);
  EXPECT_EQ(free_darts(map, 2), 0u);  // closed: every edge on two faces
}

TEST(MeshFile, ReadsTheInputItIsTold) {
  const BuiltMap built =
      build_map("meshfile_input", R"({ "type": "core.MeshFile",
      "params": { "input": "other" } })",
                {{"other", {"cube.off", "OFF\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n"}}});
  EXPECT_EQ(count_cells(built.map(), 2), 1u);
  EXPECT_EQ(free_darts(built.map(), 2), 8u);  // one open quad: all its darts are boundary
}

TEST(MeshFile, RefusesANonManifoldEdgeNamingIt) {
  // three triangles on the edge (1, 2): no 2-map has an edge with three faces
  const std::string fin =
      "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 -1 0\nv 0 0 1\nf 1 2 3\nf 2 1 4\nf 1 2 5\n";
  try {
    build_map("meshfile_nonmanifold", R"({ "type": "core.MeshFile" })",
              {{"mesh", {"fin.obj", fin}}});
    FAIL() << "a non-manifold edge should be refused";
  } catch (const std::exception& e) {
    EXPECT_THAT(e.what(), HasSubstr("fin.obj"));
    EXPECT_THAT(e.what(), HasSubstr("non-manifold edge"));
  }
}

TEST(MeshFile, AMissingInputSaysHowToGiveIt) {
  try {
    build_map("meshfile_missing", R"({ "type": "core.MeshFile" })");
    FAIL();
  } catch (const std::exception& e) {
    EXPECT_THAT(e.what(), HasSubstr("no input 'mesh'"));
  }
}

// --- VoxelizedMesh -----------------------------------------------------------------------------

// A closed 2 x 1 x 1 box with `resolution` voxels along its longest side (x) has cubic voxels of
// edge 2 / r, so r x r/2 x r/2 of them tile it exactly, every centre strictly inside.
TEST(VoxelizedMesh, FillsABoxWithTheVoxelsOfItsResolution) {
  const std::string box =
      "v 0 0 0\nv 2 0 0\nv 2 1 0\nv 0 1 0\nv 0 0 1\nv 2 0 1\nv 2 1 1\nv 0 1 1\n"
      "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n";
  for (const std::size_t r : {2u, 4u, 8u}) {
    const std::string spec = R"({ "type": "core.VoxelizedMesh", "params": { "resolution": )" +
                             std::to_string(r) + " } }";
    const BuiltMap built =
        build_map("voxel_" + std::to_string(r), spec, {{"mesh", {"box.obj", box}}});
    const GMap& map = built.map();
    ASSERT_TRUE(map.is_valid()) << map.validate().message;
    ASSERT_EQ(map.dimension(), 3u);
    const std::size_t w = r, h = r / 2, d = r / 2;
    EXPECT_EQ(count_cells(map, 3), w * h * d) << "resolution " << r;
    EXPECT_EQ(count_cells(map, 4), 1u);
    EXPECT_EQ(euler(map), 1);
    // the boundary is the box's surface in voxel faces: area 2(2*1 + 2*1 + 1*1) over (2/r)^2
    const std::size_t boundary_faces = free_darts(map, 3) / 8;
    EXPECT_EQ(boundary_faces, 2 * (w * h + h * d + w * d));
    // and it is a closed surface (a sphere): V - E + F = 2 over the cells touching it
    long long chi = static_cast<long long>(boundary_faces);
    for (unsigned k = 0; k <= 1; ++k) {
      std::size_t on_boundary = 0;
      foreach_cell(map, k, [&](Dart x) {
        bool touches = false;
        foreach_dart_of_cell(map, k, x, [&](Dart y) { touches = touches || map.is_free(3, y); });
        if (touches) ++on_boundary;
      });
      chi += (k == 0 ? 1 : -1) * static_cast<long long>(on_boundary);
    }
    EXPECT_EQ(chi, 2) << "resolution " << r;
  }
}

TEST(VoxelizedMesh, RefusesAnOpenSurface) {
  const std::string open_box =  // the cube without its top
      "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
      "f 1 4 3 2\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n";
  try {
    build_map("voxel_open", R"({ "type": "core.VoxelizedMesh" })",
              {{"mesh", {"open.obj", open_box}}});
    FAIL();
  } catch (const std::exception& e) {
    EXPECT_THAT(e.what(), HasSubstr("open"));
  }
}

// --- Primitive ---------------------------------------------------------------------------------

struct PrimitiveCase {
  std::string params;
  unsigned dimension;
  long long euler;
};

TEST(Primitive, SurfacesAndVolumesHaveTheirEulerCharacteristic) {
  // closed surfaces: sphere-like 2, torus 0; solids: V - E + F - C of a ball 1, of a solid torus 0
  const std::vector<PrimitiveCase> cases = {
      {R"("shape": "box", "cells_x": 2, "cells_y": 3, "cells_z": 4)", 2, 2},
      {R"("shape": "bar", "segments": 5)", 2, 2},
      {R"("shape": "torus", "segments": 10, "minor_segments": 6)", 2, 0},
      {R"("shape": "cone", "segments": 7, "rings": 3)", 2, 2},
      {R"("shape": "box", "volume": true, "cells_x": 2, "cells_y": 2, "cells_z": 3)", 3, 1},
      {R"("shape": "bar", "volume": true, "cross_subdivisions": 2)", 3, 1},
      {R"("shape": "torus", "volume": true, "segments": 8, "cross_subdivisions": 2)", 3, 0},
      {R"("shape": "cone", "volume": true, "segments": 6, "rings": 2)", 3, 1},
  };
  int n = 0;
  for (const auto& c : cases) {
    const BuiltMap built =
        build_map("primitive_" + std::to_string(n++),
                  R"({ "type": "core.Primitive", "params": { )" + c.params + " } }");
    const GMap& map = built.map();
    ASSERT_TRUE(map.is_valid()) << c.params << ": " << map.validate().message;
    EXPECT_EQ(map.dimension(), c.dimension) << c.params;
    EXPECT_EQ(euler(map), c.euler) << c.params;
    EXPECT_EQ(count_cells(map, map.dimension() + 1), 1u) << c.params;
    if (c.dimension == 2) {
      EXPECT_EQ(free_darts(map, 2), 0u) << c.params << " is closed";
    }
  }
}

// Face counts from the shapes' construction: a box cut a x b x c has 2(ab + bc + ca) quads; a
// torus s x t quads; a cone with s segments and r rings s(r - 1) quads + s apex triangles + s
// base triangles.
TEST(Primitive, SurfacesHaveTheFacesOfTheirSubdivision) {
  EXPECT_EQ(count_cells(build_map("prim_box", R"({ "type": "core.Primitive",
      "params": { "cells_x": 2, "cells_y": 3, "cells_z": 4 } })")
                            .map(),
                        2),
            2u * (2 * 3 + 3 * 4 + 4 * 2));
  EXPECT_EQ(count_cells(build_map("prim_torus", R"({ "type": "core.Primitive",
      "params": { "shape": "torus", "segments": 10, "minor_segments": 6 } })")
                            .map(),
                        2),
            60u);
  EXPECT_EQ(count_cells(build_map("prim_cone", R"({ "type": "core.Primitive",
      "params": { "shape": "cone", "segments": 7, "rings": 3 } })")
                            .map(),
                        2),
            7u * 2 + 7 + 7);
}

TEST(Primitive, RefusesAnUnknownShapeAndImpossibleRadii) {
  try {
    build_map("prim_bad", R"({ "type": "core.Primitive", "params": { "shape": "sphere" } })");
    FAIL();
  } catch (const std::exception& e) {
    // shape is an enum parameter: refused when the model loads, at its pointer
    EXPECT_THAT(e.what(), HasSubstr("params/shape"));
    EXPECT_THAT(e.what(), HasSubstr("'sphere' is not one of box, bar, torus, cone"));
  }
  try {
    build_map("prim_radii", R"({ "type": "core.Primitive",
        "params": { "shape": "torus", "major_radius": 0.5, "minor_radius": 1 } })");
    FAIL();
  } catch (const std::exception& e) {
    EXPECT_THAT(e.what(), HasSubstr("minor_radius < major_radius"));
  }
}

}  // namespace
}  // namespace morphomap::host
