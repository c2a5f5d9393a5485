// Data-parallel frames are deterministic: the fabric tearing model run with one TBB thread and
// with two gives the same bytes — the sensed pairs, the selected and created cells, the vertex
// positions, the flat mesh and the exported OBJ files, frame by frame. The cloth is big enough
// (200 x 200 quads) that sensing, animation and the mesh copy are cut into many parallel chunks.
#include <unistd.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include "fabric_frame_plain.hpp"
#include "morphomap/geometry/flat_mesh.hpp"
#include "morphomap/host/engine.hpp"
#include "morphomap/host/model.hpp"
#include "morphomap/host/pack_registry.hpp"
#include "morphomap/topology/grid_builders.hpp"
#include "pull_motion.hpp"

namespace morphomap::host {
namespace {

namespace fs = std::filesystem;

constexpr unsigned kSide = 200;
constexpr unsigned kFrames = 6;

// The reference model (examples/fabric_tearing) on a pulled cloth instead of its simulation.
constexpr const char* kModel = R"({
  "morphomap": 1,
  "packs": ["core"],
  "components": {
    "grid": { "type": "core.QuadGrid", "params": { "width": 200, "height": 200, "cell_size": 0.1 } },
    "cluster": { "type": "core.FloodKeepAtLeast", "params": { "keep": 1 } },
    "sense": { "type": "core.PairDistance", "params": { "threshold": 1.25 } },
    "select": { "type": "core.SharedCells", "params": { "dimension": 1 }, "inputs": { "pairs": "sense.pairs" } },
    "tear": { "type": "core.Unsew", "params": { "alpha": 2 }, "inputs": { "cells": "select.cells" } },
    "regroup": { "type": "core.UpdateClusters", "inputs": { "created": "tear.created" } },
    "animate": { "type": "core.ClusterAverage" },
    "save": { "type": "core.MeshSequence", "params": { "format": "obj", "prefix": "cloth" } }
  },
  "lines": {
    "initial_geometry": ["grid"], "initial_clustering": ["cluster"],
    "modification": ["sense", "select", "tear"], "modification_update": ["regroup"],
    "animation": ["animate"], "export": ["save"]
  }
})";

template <class T>
void append_bytes(std::string& out, const T* data, std::size_t count) {
  out.append(reinterpret_cast<const char*>(data), count * sizeof(T));
}

/// Everything a run produced, as bytes: per frame the outlets and arrays, then the files.
std::string run_bytes(int threads, const std::string& name) {
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism,
                            static_cast<std::size_t>(threads));
  const fs::path dir = fs::temp_directory_path() /
                       ("morphomap_parallel_frames_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "model.json") << kModel;
  PackRegistry packs;
  packs.add_directory(MORPHOMAP_TEST_PACK_DIR);
  Model model = load_model(dir / "model.json", packs);
  model.motion = bench::make_pull_motion(bench::PullPlan::for_side(kSide, kFrames));
  model.first_frame = 0;
  model.last_frame = kFrames;
  const fs::path out = dir / "out";
  fs::create_directories(out);
  Engine engine(model, RunOptions(out));
  engine.initialise();
  FlatMesh mesh;
  std::string bytes;
  std::size_t torn = 0;
  while (engine.step()) {
    GMap& map = *engine.state().gmap;
    const auto& pairs = std::any_cast<const PointPairs&>(engine.outlet("sense", "pairs").value);
    const auto& cells = std::any_cast<const Cells&>(engine.outlet("select", "cells").value);
    const auto& created = std::any_cast<const Cells&>(engine.outlet("tear", "created").value);
    const double stretch = std::any_cast<double>(engine.outlet("sense", "max_stretch").value);
    append_bytes(bytes, pairs.data(), pairs.size());
    append_bytes(bytes, cells.darts.data(), cells.darts.size());
    append_bytes(bytes, created.darts.data(), created.darts.size());
    append_bytes(bytes, &stretch, 1);
    const auto& positions = map.attribute<glm::vec3>(kVertex, kPositionAttribute).column().values();
    append_bytes(bytes, positions.data(), positions.size());
    if (mesh.face_count() == 0)
      mesh.rebuild(map);
    else
      mesh.update(map);
    append_bytes(bytes, mesh.positions().data(), mesh.positions().size());
    append_bytes(bytes, mesh.corners().data(), mesh.corners().size());
    torn += std::any_cast<const Darts&>(engine.outlet("tear", "unsewn").value).size();
  }
  // the pull opens cuts_per_frame columns of kSide links every frame after the rest frame
  EXPECT_EQ(torn, bench::PullPlan::for_side(kSide, kFrames).tears_per_frame() * kFrames);
  for (unsigned f = 0; f <= kFrames; ++f) {
    char file[32];
    std::snprintf(file, sizeof file, "cloth_%04u.obj", f);
    const fs::path path = out / file;
    EXPECT_TRUE(fs::exists(path)) << file;
    if (!fs::exists(path)) continue;
    std::string content(fs::file_size(path), '\0');
    std::ifstream(path, std::ios::binary)
        .read(content.data(), static_cast<std::streamsize>(content.size()));
    bytes += content;
  }
  fs::remove_all(dir);
  return bytes;
}

TEST(ParallelFrames, OneThreadAndTwoThreadsGiveTheSameBytes) {
  const std::string one = run_bytes(1, "one");
  const std::string two = run_bytes(2, "two");
  ASSERT_GT(one.size(), 1000u);
  ASSERT_EQ(one.size(), two.size());
  EXPECT_TRUE(one == two) << "first difference at byte "
                          << std::distance(
                                 one.begin(),
                                 std::mismatch(one.begin(), one.end(), two.begin()).first);
}

// fabric_frame_bench's baseline is only a baseline if it does the model's work: the same map, the
// same positions and the same flat mesh every frame.
TEST(ParallelFrames, TheBenchmarksPlainFunctionMakesTheModelsFrames) {
  const fs::path dir =
      fs::temp_directory_path() / ("morphomap_parallel_frames_plain_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir / "out");
  std::ofstream(dir / "model.json") << kModel;
  PackRegistry packs;
  packs.add_directory(MORPHOMAP_TEST_PACK_DIR);
  Model model = load_model(dir / "model.json", packs);
  const auto motion = bench::make_pull_motion(bench::PullPlan::for_side(kSide, kFrames));
  model.motion = motion;
  model.first_frame = 0;
  model.last_frame = kFrames;
  Engine engine(model, RunOptions(dir / "out"));
  engine.initialise();
  bench::PlainFabric plain(kSide, motion);
  FlatMesh mesh;
  for (std::uint32_t f = 0; engine.step(); ++f) {
    plain.frame(f);
    const GMap& map = *engine.state().gmap;
    if (f == 0)
      mesh.rebuild(map);
    else
      mesh.update(map);
    ASSERT_EQ(map.capacity(), plain.map().capacity());
    ASSERT_EQ(map.events().unsews, plain.map().events().unsews) << "frame " << f;
    const auto same = [](auto a, auto b) {
      return std::equal(a.begin(), a.end(), b.begin(), b.end());
    };
    EXPECT_TRUE(same(mesh.positions(), plain.mesh().positions())) << "frame " << f;
    EXPECT_TRUE(same(mesh.corners(), plain.mesh().corners())) << "frame " << f;
  }
  EXPECT_GT(plain.map().events().unsews, 0u);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace morphomap::host
