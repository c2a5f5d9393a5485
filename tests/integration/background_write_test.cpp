// Frame files written off the frame loop (issue 22, docs/design/0037): the same bytes as written
// in the frame, every file on disk when the run ends, a failed write failing the run at its frame
// and component with the frames before it whole, and a checkpoint claiming only written frames.

#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core_components_support.hpp"
#include "morphomap/host/engine.hpp"
#include "morphomap/host/model.hpp"
#include "morphomap/io/background_writer.hpp"

namespace morphomap::host {
namespace {

namespace fs = std::filesystem;
using test::core_packs;
using test::temp_dir;
using test::write_and_load;

std::string bytes_of(const fs::path& file) {
  std::string bytes(fs::file_size(file), '\0');
  std::ifstream(file, std::ios::binary)
      .read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  return bytes;
}

/// Every file under `dir` (relative name -> bytes) but run.json, which carries timings.
std::map<std::string, std::string> frame_files(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file() && e.path().filename() != "run.json")
      files[fs::relative(e.path(), dir).generic_string()] = bytes_of(e.path());
  return files;
}

nlohmann::json run_report(const fs::path& dir) {
  return nlohmann::json::parse(bytes_of(dir / "run.json"));
}

RunOptions options_for(const fs::path& dir, bool background) {
  RunOptions options(dir);
  options.background_writes = background;
  return options;
}

/// Runs `model` to its end into `dir`; run() returns only once every file is written.
void run_into(const Model& model, const fs::path& dir, bool background) {
  Engine engine(model, options_for(dir, background));
  engine.run();
}

void expect_same_files(const fs::path& a, const fs::path& b, std::size_t at_least) {
  const auto fa = frame_files(a), fb = frame_files(b);
  EXPECT_GE(fa.size(), at_least);
  for (const auto& [name, bytes] : fa) {
    const auto it = fb.find(name);
    ASSERT_NE(it, fb.end()) << name << " is missing from " << b;
    EXPECT_TRUE(it->second == bytes) << name << " differs between " << a << " and " << b;
  }
  for (const auto& [name, bytes] : fb) EXPECT_TRUE(fa.count(name)) << b << " has extra " << name;
}

// Every exporter that writes through Context::write_file, on a waving, tearing grid: OBJ (with its
// .mtl, the cells coloured), PLY with a VTK series, the plain OBJ sequence and the VTK series.
std::string exporters_model(int last_frame, int size = 24) {
  const std::string n = std::to_string(size);
  return R"({
    "morphomap": 1, "packs": ["core"], "frames": {"first": 0, "last": )" +
         std::to_string(last_frame) + R"(},
    "components": {
      "grid": {"type": "core.QuadGrid", "params": {"width": )" +
         n + R"(, "height": )" + n + R"(, "cell_size": 0.25}},
      "tear": {"type": "core.TearRow", "params": {"row": 5, "grid_width": )" +
         n +
         R"(, "start_frame": 1, "edges_per_frame": 2}},
      "wave": {"type": "core.Wave", "params": {"amplitude": 0.4, "split_y": 1.25}},
      "obj": {"type": "core.MeshSequence", "params": {"prefix": "mesh"}},
      "ply": {"type": "core.MeshSequence", "params": {"format": "ply", "prefix": "ply",
                                                       "vtk_series": true}},
      "plain": {"type": "core.ObjSequence", "params": {"prefix": "plain"}},
      "vtk": {"type": "core.VtkSeries", "params": {"prefix": "series"}}
    },
    "lines": {"initial_geometry": ["grid"], "modification": ["tear"], "animation": ["wave"],
              "export": ["obj", "ply", "plain", "vtk"]}
  })";
}

TEST(BackgroundWrite, EveryExporterWritesTheSameBytesWithAndWithout) {
  const auto dir = temp_dir("background_exporters");
  const Model model = write_and_load(dir, exporters_model(7));
  run_into(model, dir / "sync", false);
  run_into(model, dir / "background", true);
  // 8 frames of mesh .obj, ply .ply and .vtu, plain .obj, series .vtu, and the two .pvd
  expect_same_files(dir / "sync", dir / "background", 8 * 5 + 2);
  EXPECT_EQ(run_report(dir / "background")["status"], "ok");
  EXPECT_EQ(run_report(dir / "background")["frames"].size(), 8u);
}

TEST(BackgroundWrite, TheFabricExampleWritesTheSameFramesWithAndWithout) {
  const auto dir = temp_dir("background_fabric");
  const Model model = load_model(fs::path(MORPHOMAP_TEST_FABRIC_DIR) / "model.json", core_packs());
  run_into(model, dir / "sync", false);
  run_into(model, dir / "background", true);
  expect_same_files(dir / "sync", dir / "background", 48);  // cloth_0000.obj .. cloth_0047.obj
  const auto sync = run_report(dir / "sync"), background = run_report(dir / "background");
  ASSERT_EQ(sync["frames"].size(), 48u);
  for (std::size_t f = 0; f < 48; ++f)  // the same tears in the same frames
    EXPECT_EQ(background["frames"][f]["events"], sync["frames"][f]["events"]) << "frame " << f;
}

// A folder where frame 5's OBJ goes: its rename fails. The run fails at frame 5 naming the file
// and the component, whether the file is written in the frame or off it, and what the frames
// before wrote is there and whole.
TEST(BackgroundWrite, AFailedWriteFailsTheRunAtItsFrameAndKeepsTheFramesBefore) {
  const auto dir = temp_dir("background_failure");
  const Model model = write_and_load(dir, exporters_model(11));
  run_into(model, dir / "whole", false);
  for (const bool background : {false, true}) {
    SCOPED_TRACE(background ? "background" : "synchronous");
    const auto out = dir / (background ? "background" : "sync");
    fs::create_directories(out / "mesh_0005.obj" / "in_the_way");
    std::optional<RunError> failure;
    try {
      run_into(model, out, background);
    } catch (const RunError& e) {
      failure = e;
    }
    ASSERT_TRUE(failure) << "the run did not fail";
    EXPECT_EQ(failure->frame(), 5);
    EXPECT_EQ(failure->instance(), "obj");
    EXPECT_NE(std::string(failure->what()).find("mesh_0005.obj"), std::string::npos)
        << failure->what();
    const auto report = run_report(out);
    EXPECT_EQ(report["status"], "failed");
    EXPECT_EQ(report["failure"]["frame"], 5);
    EXPECT_EQ(report["failure"]["component"], "obj");
    ASSERT_EQ(report["frames"].size(), 5u);  // frames 0 to 4, whole
    EXPECT_EQ(report["frames"].back()["frame"], 4);
    const auto written = frame_files(out), whole = frame_files(dir / "whole");
    for (int f = 0; f < 5; ++f)
      for (const std::string prefix : {"mesh_", "plain_", "series_"}) {
        char name[32];
        std::snprintf(name, sizeof name, "%s%04d.%s", prefix.c_str(), f,
                      prefix == "series_" ? "vtu" : "obj");
        ASSERT_TRUE(written.count(name)) << name << " is missing";
        EXPECT_TRUE(written.at(name) == whole.at(name)) << name << " is not whole";
      }
    for (const auto& [name, bytes] : written) {
      EXPECT_EQ(name.find(".partial-"), std::string::npos) << "a temporary is left: " << name;
      EXPECT_FALSE(name.starts_with("mesh_0006") || name.starts_with("mesh_0007"))
          << name << ": written after the failing frame";
    }
  }
}

// A checkpoint claims the frames before it: their files must be on disk when it is written, not
// merely queued, since a resume deletes the files the checkpoint does not list (0007) and goes on
// after its frame. Stopped after the checkpoint of frame 2 and resumed, the run ends with the
// bytes of one that ran through. Large frames (96 x 96) so that a write still queued would show.
TEST(BackgroundWrite, ACheckpointWaitsForTheFilesOfItsFrames) {
  const auto dir = temp_dir("background_checkpoint");
  const Model model = write_and_load(dir, exporters_model(9, 96));
  RunOptions options = options_for(dir / "out", true);
  options.checkpoint_every = 3;
  {
    Engine engine(model, options);
    engine.initialise();
    for (int f = 0; f < 3; ++f) ASSERT_TRUE(engine.step());
    ASSERT_TRUE(fs::exists(dir / "out" / kCheckpointFile));
    for (const std::string name : {"mesh_0002.obj", "ply_0002.ply", "ply_0002.vtu",
                                   "plain_0002.obj", "series_0002.vtu", "series.pvd"})
      EXPECT_TRUE(fs::exists(dir / "out" / name)) << name << " not written at the checkpoint";
  }
  {
    Engine resumed(model, options);
    resumed.resume();
    resumed.run();
  }
  run_into(model, dir / "sync", false);
  expect_same_files(dir / "sync", dir / "out", 10 * 5 + 2);
}

// The writer alone: files in order, the pending bytes held to the bound (a larger file alone),
// and after a failure nothing more written.
TEST(BackgroundWrite, TheWriterKeepsItsBoundAndStopsAtTheFirstFailure) {
  const auto dir = temp_dir("background_writer");
  {
    BackgroundWriter writer(1000);
    for (int i = 0; i < 20; ++i)
      writer.write(dir / ("f" + std::to_string(i)), std::string(300 + (i == 7 ? 5000 : 0), 'a' + i),
                   i, "w");
    EXPECT_FALSE(writer.finish());
    EXPECT_LE(writer.peak_pending_bytes(), 5300u);
    for (int i = 0; i < 20; ++i)
      EXPECT_EQ(bytes_of(dir / ("f" + std::to_string(i))),
                std::string(300 + (i == 7 ? 5000 : 0), 'a' + i));
  }
  BackgroundWriter writer;
  fs::create_directories(dir / "g1" / "in_the_way");
  for (int i = 0; i < 4; ++i) writer.write(dir / ("g" + std::to_string(i)), "bytes", i, "w");
  const auto failure = writer.finish();
  ASSERT_TRUE(failure);
  EXPECT_EQ(failure->frame, 1);
  EXPECT_EQ(failure->file, dir / "g1");
  EXPECT_NE(failure->message.find("g1"), std::string::npos) << failure->message;
  EXPECT_TRUE(fs::exists(dir / "g0"));
  EXPECT_FALSE(fs::exists(dir / "g2"));
  EXPECT_FALSE(fs::exists(dir / "g3"));
}

}  // namespace
}  // namespace morphomap::host
