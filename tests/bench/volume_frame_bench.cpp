// volume_frame_bench (issue 26): the per-frame geometry of a 3-map, its boundary faces, through
// FlatMesh (docs/design/0036-flat-mesh-for-volumes.md) against MeshExtraction, the OpenMesh path
// 3-maps took before. Two solids: a 100 x 100 x 10 plate of hexahedra and the Stanford dragon
// filled with 64 voxels along its length (the PLY that examples/dragon_rifts/fetch_dragon.sh
// caches; without it the dragon rows are not registered, and a line on stderr says so). Rows:
//   Flat_Rebuild, Extraction_Rebuild: the boundary from scratch (what a frame whose topology
//     changed cost the studio and the python module before: MeshExtraction rebuilt);
//   Flat_UpdateAfterCrack: FlatMesh::update() after a crack, alpha_3 unsews over one grid plane
//     of faces (the plate: x = 50, 1,000 faces, cutting it in two; the dragon: its fullest plane
//     across x); the unsews and the sewing back are not timed;
//   Flat_Positions, Extraction_Positions: a frame without topology changes (positions copied).
// The row name ends in the solid; counters: faces, vertex cells, darts, faces the crack opened.
// A small plate (plate_8x8x2) runs in the ctest smoke run.
//
//   build/bin/volume_frame_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true

#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "dragon_mesh.hpp"
#include "morphomap/geometry/flat_mesh.hpp"
#include "morphomap/geometry/mesh_export.hpp"
#include "morphomap/geometry/soup_voxelizer.hpp"
#include "morphomap/topology/grid_builders.hpp"
#include "morphomap/topology/traversal.hpp"

namespace {

using namespace morphomap;

struct Solid {
  GMap map{3};
  std::vector<Dart> crack;  // one dart per face of the crack plane
};

/// The interior faces of the plane x = const (all four corners there) holding the most faces.
std::vector<Dart> fullest_x_plane(GMap& map) {
  const auto pos = map.attribute<glm::vec3>(kVertex, kPositionAttribute);
  std::map<float, std::vector<Dart>> planes;
  foreach_cell(map, kFace, [&](Dart d) {
    if (map.is_free(3, d)) return;
    const float x = pos[d].x;
    bool flat = true;
    foreach_dart_of_orbit(map, d, alpha_bit(0) | alpha_bit(1),
                          [&](Dart y) { flat = flat && pos[y].x == x; });
    if (flat) planes[x].push_back(d);
  });
  std::vector<Dart> best;
  for (auto& [x, faces] : planes)
    if (faces.size() > best.size()) best = std::move(faces);
  return best;
}

std::map<std::string, std::unique_ptr<Solid>>& solids() {
  static std::map<std::string, std::unique_ptr<Solid>> made;
  return made;
}

Solid& solid(const std::string& name) {
  auto& slot = solids()[name];
  if (!slot) {
    slot = std::make_unique<Solid>();
    if (name == "dragon_64") {
      VoxelizeOptions options;
      options.resolution = 64;
      options.largest_component_only = true;
      slot->map = voxelize_soup_file(test::cached_dragon(), options);
    } else {
      unsigned w = 0, h = 0, d = 0;
      std::sscanf(name.c_str(), "plate_%ux%ux%u", &w, &h, &d);
      slot->map = make_hex_grid(w, h, d);
    }
    slot->crack = fullest_x_plane(slot->map);
  }
  return *slot;
}

void count(benchmark::State& state, const Solid& s, std::size_t faces) {
  state.counters["faces"] = static_cast<double>(faces);
  state.counters["vertex_cells"] = static_cast<double>(s.map.cell_id_count(kVertex));
  state.counters["darts"] = static_cast<double>(s.map.dart_count());
  state.counters["crack_faces"] = static_cast<double>(s.crack.size());
}

void Flat_Rebuild(benchmark::State& state, const std::string& name) {
  Solid& s = solid(name);
  FlatMesh mesh;
  for (auto _ : state) {
    mesh.rebuild(s.map);
    benchmark::DoNotOptimize(mesh.corners().data());
  }
  count(state, s, mesh.face_count());
}

void Extraction_Rebuild(benchmark::State& state, const std::string& name) {
  Solid& s = solid(name);
  MeshExtraction extraction;
  for (auto _ : state) {
    extraction.rebuild(s.map);
    benchmark::DoNotOptimize(extraction.face_darts().data());
  }
  count(state, s, extraction.face_darts().size());
}

void Flat_UpdateAfterCrack(benchmark::State& state, const std::string& name) {
  Solid& s = solid(name);
  FlatMesh mesh;
  mesh.rebuild(s.map);
  const std::size_t whole = mesh.face_count();
  std::vector<std::pair<Dart, Dart>> opened;
  for (auto _ : state) {
    state.PauseTiming();
    opened.clear();
    for (const Dart d : s.crack) {
      opened.emplace_back(d, s.map.alpha(3, d));
      s.map.unsew(3, d);
    }
    state.ResumeTiming();
    const bool patched = mesh.update(s.map);
    state.PauseTiming();
    if (!patched || mesh.face_count() != whole + 2 * s.crack.size()) {
      state.SkipWithError("the update did not patch the crack's faces in");
      break;
    }
    for (const auto& [d, e] : opened) s.map.sew(3, d, e);
    mesh.rebuild(s.map);
    state.ResumeTiming();
  }
  count(state, s, whole + 2 * s.crack.size());
}

void Flat_Positions(benchmark::State& state, const std::string& name) {
  Solid& s = solid(name);
  FlatMesh mesh;
  mesh.rebuild(s.map);
  for (auto _ : state) {
    mesh.refresh_positions(s.map);
    benchmark::DoNotOptimize(mesh.positions().data());
  }
  count(state, s, mesh.face_count());
}

void Extraction_Positions(benchmark::State& state, const std::string& name) {
  Solid& s = solid(name);
  MeshExtraction extraction;
  extraction.rebuild(s.map);
  for (auto _ : state) {
    extraction.refresh_positions(s.map);
    benchmark::DoNotOptimize(extraction.mesh().points());
  }
  count(state, s, extraction.face_darts().size());
}

void register_rows(const std::string& name) {
  using Row = void (*)(benchmark::State&, const std::string&);
  const std::pair<const char*, Row> rows[] = {
      {"Flat_Rebuild", Flat_Rebuild},
      {"Extraction_Rebuild", Extraction_Rebuild},
      {"Flat_UpdateAfterCrack", Flat_UpdateAfterCrack},
      {"Flat_Positions", Flat_Positions},
      {"Extraction_Positions", Extraction_Positions},
  };
  for (const auto& [row, fn] : rows)
    benchmark::RegisterBenchmark((std::string(row) + "/" + name).c_str(), fn, name)
        ->Unit(benchmark::kMillisecond);
}

}  // namespace

int main(int argc, char** argv) {
  register_rows("plate_8x8x2");
  register_rows("plate_100x100x10");
  if (!test::cached_dragon().empty())
    register_rows("dragon_64");
  else
    std::cerr << "volume_frame_bench: no dragon rows: the Stanford dragon is not cached (run "
                 "examples/dragon_rifts/fetch_dragon.sh; it needs npm and the network)\n";
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
