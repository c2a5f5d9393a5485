// export_bench (issue 22): writing one frame of an n x n quad cloth as an OBJ file, as
// core.MeshSequence does every frame: ObjText (std::to_chars into reused buffers, one write)
// against OpenMesh's writer on the same extraction. The extraction is built once; each iteration
// only writes the file (to the system's temp directory), with the positions moved a little first so
// no layer can cache the text. The row's time is the time of one frame's file; counters: MB written
// per frame and the file's bytes per vertex. ObjFrame_Background is the frame as a run with
// background writes sees it (docs/design/0037): the text formatted, its bytes handed to a
// BackgroundWriter, which writes (fsync, rename) while the next frame is formatted.
//
//   build/bin/export_bench '--benchmark_filter=/512' --benchmark_repetitions=5

#include <benchmark/benchmark.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include <OpenMesh/Core/IO/MeshIO.hh>

#include "morphomap/geometry/mesh_export.hpp"
#include "morphomap/geometry/obj_text.hpp"
#include "morphomap/io/background_writer.hpp"
#include "morphomap/topology/grid_builders.hpp"

namespace {

using namespace morphomap;

/// A cloth whose coordinates are not short decimals (as a simulated one is not).
GMap wavy_cloth(unsigned n) {
  GMap m = make_quad_grid(n, n);
  auto pos = m.attribute<glm::vec3>(kVertex, kPositionAttribute);
  for (auto& p : pos.column().values())
    p = glm::vec3(p.x * 0.0137f, p.y * 0.0131f, std::sin(p.x * 0.07f) * std::cos(p.y * 0.05f));
  return m;
}

std::filesystem::path frame_file(const char* name) {
  return std::filesystem::temp_directory_path() /
         ("morphomap_export_bench_" + std::to_string(::getpid()) + "_" + name);
}

void nudge(GMap& m, MeshExtraction& x, int iteration) {
  auto pos = m.attribute<glm::vec3>(kVertex, kPositionAttribute);
  const float dz = 1e-4f * static_cast<float>(iteration % 7);
  for (auto& p : pos.column().values()) p.z += dz;
  x.refresh_positions(m);
}

void report(benchmark::State& state, const std::filesystem::path& file, const MeshExtraction& x) {
  const auto bytes = static_cast<double>(std::filesystem::file_size(file));
  state.counters["MB_per_frame"] = bytes / 1e6;
  state.counters["bytes_per_vertex"] = bytes / static_cast<double>(x.mesh().n_vertices());
  std::filesystem::remove(file);
}

void ObjFrame_ObjText(benchmark::State& state) {
  GMap m = wavy_cloth(static_cast<unsigned>(state.range(0)));
  MeshExtraction x;
  x.rebuild(m);
  ObjText text;
  const auto file = frame_file("objtext.obj");
  int i = 0;
  for (auto _ : state) {
    state.PauseTiming();
    nudge(m, x, i++);
    state.ResumeTiming();
    write_obj_file(x, &m, file, text);
  }
  report(state, file, x);
}

// The text alone, without the file: what the write (and its fsync, which keeps earlier frames whole
// when a run dies) adds is the difference to ObjFrame_ObjText.
void ObjFrame_ObjTextFormatOnly(benchmark::State& state) {
  GMap m = wavy_cloth(static_cast<unsigned>(state.range(0)));
  MeshExtraction x;
  x.rebuild(m);
  ObjText text;
  int i = 0;
  std::size_t bytes = 0;
  for (auto _ : state) {
    state.PauseTiming();
    nudge(m, x, i++);
    state.ResumeTiming();
    bytes = text.obj(x, &m, "unused.mtl").size();
  }
  state.counters["MB_per_frame"] = static_cast<double>(bytes) / 1e6;
}

// What the frame loop waits for with background writes: the text, the copy into the writer's
// buffer, and, once `range(1)` MiB of files are pending, the writer's progress. With 32 MiB (two
// 512 x 512 frames: double buffering) and nothing else in the frame, the loop runs at the pace of
// the disk; a run with other work per frame waits less. Counters: handoff_ms, the mean time in
// BackgroundWriter::write (copy and wait); drained_ms_per_frame, the wall time of all frames and
// of the final wait for the writer, per frame (the throughput).
void ObjFrame_Background(benchmark::State& state) {
  GMap m = wavy_cloth(static_cast<unsigned>(state.range(0)));
  MeshExtraction x;
  x.rebuild(m);
  ObjText text;
  std::vector<std::filesystem::path> files;  // four names in turn, as frames are distinct files
  for (int k = 0; k < 4; ++k)
    files.push_back(frame_file(("background_" + std::to_string(k) + ".obj").c_str()));
  using Clock = std::chrono::steady_clock;
  double handoff_ms = 0.0, loop_ms = 0.0;
  int i = 0;
  {
    BackgroundWriter writer(static_cast<std::size_t>(state.range(1)) << 20);
    for (auto _ : state) {
      state.PauseTiming();
      nudge(m, x, i);
      state.ResumeTiming();
      const auto start = Clock::now();
      const std::string_view bytes = text.obj(x, &m, "unused.mtl");
      const auto formatted = Clock::now();
      writer.write(files[static_cast<std::size_t>(i % 4)], bytes, i, "bench");
      const auto end = Clock::now();
      handoff_ms += std::chrono::duration<double, std::milli>(end - formatted).count();
      loop_ms += std::chrono::duration<double, std::milli>(end - start).count();
      ++i;
    }
    const auto drain_start = Clock::now();
    if (const auto failure = writer.finish()) state.SkipWithError(failure->message.c_str());
    loop_ms += std::chrono::duration<double, std::milli>(Clock::now() - drain_start).count();
  }
  state.counters["handoff_ms"] = handoff_ms / i;
  state.counters["drained_ms_per_frame"] = loop_ms / i;
  report(state, files[0], x);
  for (const auto& f : files) std::filesystem::remove(f);
}

void ObjFrame_OpenMesh(benchmark::State& state) {
  GMap m = wavy_cloth(static_cast<unsigned>(state.range(0)));
  MeshExtraction x;
  x.rebuild(m);
  const auto file = frame_file("openmesh.obj");
  int i = 0;
  for (auto _ : state) {
    state.PauseTiming();
    nudge(m, x, i++);
    state.ResumeTiming();
    // what write_mesh_file did for .obj before ObjText: OpenMesh's writer, 9 decimals
    if (!OpenMesh::IO::write_mesh(x.mesh(), file.string(), OpenMesh::IO::Options(), 9))
      state.SkipWithError("OpenMesh could not write the frame");
  }
  report(state, file, x);
}

/// The frame after a tear: the extraction rebuilt from the map (faces, orientation, the vertex
/// table, OpenMesh's mesh), no file written. A torn cloth's first frame file pays this on top of
/// its ObjFrame_ObjText time.
void Extraction_Rebuild(benchmark::State& state) {
  GMap m = wavy_cloth(static_cast<unsigned>(state.range(0)));
  MeshExtraction x;
  x.rebuild(m);  // scratch allocated, as on every rebuild after a run's first
  for (auto _ : state) {
    x.rebuild(m);
    benchmark::DoNotOptimize(x.face_darts().data());
  }
  state.counters["faces"] = static_cast<double>(x.face_darts().size());
}

}  // namespace

BENCHMARK(Extraction_Rebuild)->Arg(64)->Arg(512)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(ObjFrame_ObjText)->Arg(64)->Arg(512)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(ObjFrame_ObjTextFormatOnly)
    ->Arg(64)
    ->Arg(512)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(ObjFrame_Background)
    ->Args({64, 32})
    ->Args({512, 32})
    ->Args({512, 256})
    ->ArgNames({"n", "bound_MiB"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(ObjFrame_OpenMesh)->Arg(64)->Arg(512)->Unit(benchmark::kMillisecond)->UseRealTime();

BENCHMARK_MAIN();
