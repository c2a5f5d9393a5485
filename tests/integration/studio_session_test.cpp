// The studio's logic without sockets (host/src/studio/studio_session.hpp): the fabric example
// driven by protocol messages, every message it sends checked against the protocol's schema.

#include <algorithm>
#include <chrono>
#include <iostream>
#include <set>

#include "morphomap/geometry/flat_mesh.hpp"
#include "morphomap/geometry/mesh_export.hpp"
#include "morphomap/host/engine.hpp"
#include "morphomap/topology/grid_builders.hpp"
#include "studio_test_support.hpp"

namespace morphomap::host::studio {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

using test::decode_frame;
using test::file_text;
using test::GeometryFrame;
using test::RecordingPage;

constexpr int kFabricFrames = 48;  // examples/fabric_tearing: frames 0..47

class StudioSessionTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::fabric_copy(::testing::UnitTest::GetInstance()->current_test_info()->name());
    open(dir_ / "model.json");
  }
  void TearDown() override {
    if (session_) session_->detach(page_);
    session_.reset();
    fs::remove_all(dir_);
  }

  void open(const fs::path& model) {
    if (session_) session_->detach(page_);
    session_ =
        std::make_unique<StudioSession>(test::studio_packs(), StudioOptions{model, dir_ / "out"});
    session_->attach(page_);
  }
  void send(const json& m) { session_->handle(page_, m.dump()); }
  /// Runs every slice the session has (what the server's posted ticks do).
  void drain() {
    for (int guard = 0; session_->tick(); ++guard) ASSERT_LT(guard, 1'000'000);
  }
  json last_state() const { return page_.last("state"); }

  fs::path dir_;
  RecordingPage page_;
  std::unique_ptr<StudioSession> session_;
};

TEST_F(StudioSessionTest, ConnectSendsHelloModelState) {
  ASSERT_GE(page_.messages.size(), 3u);
  EXPECT_EQ(page_.messages[0]["type"], "hello");
  EXPECT_EQ(page_.messages[1]["type"], "model");
  EXPECT_EQ(page_.messages[2]["type"], "state");
  const json& hello = page_.messages[0];
  EXPECT_EQ(hello["model_file"], (dir_ / "model.json").string());
  const auto& components = hello["components"];
  EXPECT_TRUE(std::any_of(components.begin(), components.end(),
                          [](const json& c) { return c["name"] == "core.Unsew"; }));
  const json& model = page_.messages[1];
  EXPECT_TRUE(model["valid"].get<bool>());
  EXPECT_EQ(model["text"], file_text(dir_ / "model.json"));
  EXPECT_EQ(model["structure"]["lines"]["modification"], json::array({"sense", "select", "tear"}));
  EXPECT_EQ(model["frames"]["last"], kFabricFrames - 1);
  EXPECT_EQ(page_.messages[2]["status"], "idle");
  EXPECT_EQ(page_.messages[2]["position"]["instance"], "simulate");
}

TEST_F(StudioSessionTest, BadMessagesGetAnErrorAndTheSessionGoesOn) {
  page_.clear();
  session_->handle(page_, "{not json");
  session_->handle(page_, R"({"type": "fly", "id": 3})");
  session_->handle(page_, R"({"type": "step", "id": 4})");
  session_->handle(page_, R"({"type": "step", "granularity": "frame", "colour": 1})");
  session_->handle(page_, R"([1, 2])");
  session_->handle_binary(page_);
  const auto errors = page_.of_type("error");
  ASSERT_EQ(errors.size(), 6u);
  EXPECT_NE(errors[0]["message"].get<std::string>().find("not valid JSON"), std::string::npos);
  EXPECT_NE(errors[1]["message"].get<std::string>().find("unknown message type 'fly'"),
            std::string::npos);
  EXPECT_EQ(errors[1]["id"], 3);
  EXPECT_NE(errors[2]["message"].get<std::string>().find("granularity"), std::string::npos);
  EXPECT_EQ(errors[2]["id"], 4);
  EXPECT_NE(errors[3]["message"].get<std::string>().find("colour"), std::string::npos);
  send({{"type", "ping"}, {"id", 9}});
  EXPECT_EQ(page_.messages.back(), json({{"type", "reply"}, {"id", 9}}));
}

// The session steps the way the engine's stepping API says: a reference engine on the same
// model, stepped alike, is where the session says it is after every step.
TEST_F(StudioSessionTest, StepsMoveAsTheEngineSteps) {
  const Model model = load_model(dir_ / "model.json", test::studio_packs());
  Engine reference(model, RunOptions(dir_ / "reference"));
  const std::vector<std::pair<std::string, int>> steps = {
      {"component", 1}, {"component", 2}, {"line", 1},  {"frame", 1},
      {"component", 3}, {"line", 2},      {"frame", 2}, {"line", 1}};
  int id = 100;
  for (const auto& [granularity, count] : steps) {
    page_.clear();
    send({{"type", "step"}, {"id", ++id}, {"granularity", granularity}, {"count", count}});
    drain();
    for (int i = 0; i < count; ++i) {
      if (granularity == "component") reference.step_component();
      if (granularity == "line") reference.step_line();
      if (granularity == "frame") reference.step();
    }
    const EnginePosition p = reference.position();
    const json state = last_state();
    SCOPED_TRACE(granularity + " x" + std::to_string(count));
    EXPECT_EQ(state["status"], "paused");
    EXPECT_EQ(state["reason"], "step");
    EXPECT_EQ(state["position"]["initialised"], p.initialised);
    EXPECT_EQ(state["position"]["frame"], p.frame);
    EXPECT_EQ(state["position"]["line"], p.line);
    EXPECT_EQ(state["position"]["index"], p.index);
    EXPECT_EQ(state["position"]["instance"], p.instance);
    EXPECT_EQ(state["frames_done"], reference.records().size());
    EXPECT_EQ(page_.last("reply")["id"], id);  // replied once the steps are done
    EXPECT_EQ(page_.of_type("frame_done").size(), page_.frames.size());
  }
}

// Positions of a map's vertices by vertex cell id, from the map itself.
std::vector<glm::vec3> vertex_positions(GMap& map) {
  auto position = map.attribute<glm::vec3>(kVertex, kPositionAttribute);
  std::vector<glm::vec3> out(map.cell_id_capacity(kVertex), glm::vec3(0.0f));
  for (Dart d = 0; d < map.capacity(); ++d)
    if (map.is_alive(d)) out[map.cell_id(kVertex, d)] = position[d];
  return out;
}

// Faces as sorted corner lists, in no particular order: equal meshes, equal sets.
std::multiset<std::vector<std::uint32_t>> face_set(std::span<const std::uint32_t> offsets,
                                                   std::span<const std::uint32_t> corners) {
  std::multiset<std::vector<std::uint32_t>> faces;
  for (std::size_t f = 0; f + 1 < offsets.size(); ++f) {
    std::vector<std::uint32_t> face(corners.begin() + offsets[f], corners.begin() + offsets[f + 1]);
    std::sort(face.begin(), face.end());
    faces.insert(std::move(face));
  }
  return faces;
}

TEST_F(StudioSessionTest, RunToTheEndStreamsEveryFrame) {
  page_.clear();
  send({{"type", "run"}, {"id", 1}});
  drain();
  const auto done = page_.of_type("frame_done");
  ASSERT_EQ(done.size(), static_cast<std::size_t>(kFabricFrames));
  ASSERT_EQ(page_.frames.size(), done.size());
  EXPECT_EQ(last_state()["status"], "done");
  EXPECT_EQ(last_state()["frames_done"], kFabricFrames);

  // the same run by a reference engine, for positions and counts
  const Model model = load_model(dir_ / "model.json", test::studio_packs());
  Engine reference(model, RunOptions(dir_ / "reference"));
  test::PageGeometry held;
  int patches = 0, full = 0;
  for (int f = 0; f < kFabricFrames; ++f) {
    SCOPED_TRACE("frame " + std::to_string(f));
    ASSERT_TRUE(reference.step());
    const GeometryFrame g = decode_frame(page_.frames[f]);
    EXPECT_EQ(g.magic, 0x314D4D46u);
    EXPECT_TRUE(g.length_matches);
    EXPECT_EQ(g.frame, f);
    EXPECT_EQ(done[f]["frame"], f);
    const bool tore = done[f]["events"]["unsews"].get<int>() > 0;
    const bool connectivity = (g.flags & (1 | 16)) != 0;
    if (f == 0) {
      EXPECT_TRUE(g.flags & 1) << "the first frame carries all the faces";
    }
    if (f > 0) {
      EXPECT_EQ(connectivity, g.revision != held.revision)
          << "connectivity travels when the revision changes";
    }
    if (tore && f > 0) {
      EXPECT_TRUE(g.flags & 16) << "a tear of a page's connectivity travels as a corner patch";
    }
    patches += (g.flags & 16) != 0;
    full += (g.flags & 1) != 0;
    using Connectivity = FrameContent::Connectivity;
    EXPECT_EQ(page_.contents[f].connectivity, (g.flags & 1)    ? Connectivity::full
                                              : (g.flags & 16) ? Connectivity::patch
                                                               : Connectivity::none);
    EXPECT_EQ(page_.contents[f].colours, (g.flags & 2) != 0);
    ASSERT_EQ(held.apply(g), "");
    const auto expected = vertex_positions(*reference.state().gmap);
    ASSERT_EQ(g.V, expected.size());
    for (std::size_t v = 0; v < expected.size(); v += 7)
      for (int k = 0; k < 3; ++k) ASSERT_EQ(g.positions[3 * v + k], expected[v][k]);
    ASSERT_EQ(held.offsets.size(), held.piece.size() + 1);
    EXPECT_EQ(held.offsets.front(), 0u);
    EXPECT_EQ(held.offsets.back(), held.corners.size());
    EXPECT_TRUE(std::is_sorted(held.offsets.begin(), held.offsets.end()));
    EXPECT_TRUE(std::all_of(held.corners.begin(), held.corners.end(),
                            [&](std::uint32_t c) { return c < g.V; }));
    const std::set<std::uint32_t> pieces(held.piece.begin(), held.piece.end());
    EXPECT_EQ(pieces.size(), done[f]["cells"].back().get<std::size_t>())
        << "pieces are the connected components";
    EXPECT_TRUE(g.flags & 4) << "the model has a motion: its points travel";
    // the faces the page holds are the map's, flattened afresh
    if (connectivity) {
      FlatMesh fresh;
      fresh.rebuild(*reference.state().gmap);
      EXPECT_EQ(face_set(held.offsets, held.corners),
                face_set(fresh.face_offsets(), fresh.corners()));
    }
  }
  const auto tears = std::count_if(
      done.begin(), done.end(), [](const json& d) { return d["events"]["unsews"].get<int>() > 0; });
  EXPECT_GT(tears, 0);
  EXPECT_GT(patches, 0);
  EXPECT_EQ(full, 1) << "after frame 0, unsews only: every change is a patch";
  EXPECT_LT(patches, kFabricFrames) << "connectivity travels only when it changed";
  EXPECT_EQ(done.back()["cells"].back(), 2) << "the cloth ends in two pieces";
  EXPECT_TRUE(fs::exists(dir_ / "out" / "run.json"));
}

TEST_F(StudioSessionTest, SetParamRerunsFromFrameZeroWithTheNewText) {
  send({{"type", "step"}, {"granularity", "frame"}, {"count", 3}});
  drain();
  page_.clear();
  send({{"type", "set_param"},
        {"id", 5},
        {"instance", "sense"},
        {"param", "threshold"},
        {"value", 1.4}});
  const json model = page_.last("model");
  ASSERT_TRUE(model.contains("text"));
  EXPECT_EQ(model["id"], 5);
  const json doc = json::parse(model["text"].get<std::string>());
  EXPECT_EQ(doc["components"]["sense"]["params"]["threshold"], 1.4);
  EXPECT_EQ(doc["components"]["grid"]["params"]["width"], 20) << "the rest is kept";
  EXPECT_GT(model["revision"].get<int>(), 0);
  EXPECT_EQ(last_state()["status"], "running");
  drain();
  const auto done = page_.of_type("frame_done");
  ASSERT_EQ(done.size(), static_cast<std::size_t>(kFabricFrames));
  EXPECT_EQ(done.front()["frame"], 0);
  EXPECT_EQ(last_state()["status"], "done");
}

TEST_F(StudioSessionTest, SaveIsAtomicAndKeepsTheOldVersion) {
  const fs::path file = dir_ / "model.json";
  const std::string before = file_text(file);
  json doc = json::parse(before);
  doc["components"]["sense"]["params"]["threshold"] = 1.3;
  const std::string text = doc.dump(2);
  send({{"type", "save"}, {"id", 1}, {"text", text}, {"base_revision", 0}});
  const json saved = page_.last("saved");
  ASSERT_FALSE(saved.is_null()) << page_.last("error").dump();
  EXPECT_EQ(saved["file"], file.string());
  EXPECT_EQ(saved["backup"], file.string() + ".bak");
  EXPECT_EQ(saved["disk_revision"], 1);
  EXPECT_EQ(file_text(file), text);
  EXPECT_EQ(file_text(dir_ / "model.json.bak"), before);
  for (const auto& e : fs::directory_iterator(dir_))  // no temporary left beside the model
    EXPECT_EQ(e.path().filename().string().find(".partial"), std::string::npos) << e.path();
  session_->poll_file();
  EXPECT_TRUE(page_.of_type("file_changed").empty()) << "our own save is not a change on disk";

  // another editor writes the file: a save from the older revision is a conflict
  { std::ofstream(file) << before; }
  session_->poll_file();
  const json changed = page_.last("file_changed");
  ASSERT_FALSE(changed.is_null());
  EXPECT_EQ(changed["text"], before);
  EXPECT_EQ(changed["disk_revision"], 2);
  send({{"type", "save"}, {"id", 2}, {"text", text}, {"base_revision", 1}});
  EXPECT_EQ(page_.last("error")["id"], 2);
  EXPECT_NE(page_.last("error")["message"].get<std::string>().find("conflict"), std::string::npos);
  EXPECT_EQ(file_text(file), before);
  send({{"type", "save"}, {"id", 3}, {"text", text}, {"base_revision", 1}, {"force", true}});
  EXPECT_EQ(page_.last("saved")["id"], 3);
  EXPECT_EQ(file_text(file), text);

  send({{"type", "save"}, {"id", 4}, {"text", text}, {"path", "../elsewhere.json"}});
  EXPECT_EQ(page_.last("error")["id"], 4);
  EXPECT_FALSE(fs::exists(dir_.parent_path() / "elsewhere.json"));
}

TEST_F(StudioSessionTest, ARunErrorNamesTheInstance) {
  const fs::path model = dir_ / "failing.json";
  std::ofstream(model) << R"({"morphomap": 1, "packs": ["core", "testpack"],
    "frames": {"first": 0, "last": 5},
    "components": {"grid": {"type": "core.QuadGrid", "params": {"width": 3, "height": 2}},
                   "boom": {"type": "testpack.Thrower", "params": {"at": 2}}},
    "lines": {"initial_geometry": ["grid"], "export": ["boom"]}})";
  open(model);
  page_.clear();
  send({{"type", "run"}});
  drain();
  const json error = page_.last("run_error");
  ASSERT_FALSE(error.is_null());
  EXPECT_EQ(error["instance"], "boom");
  EXPECT_EQ(error["frame"], 2);
  EXPECT_EQ(error["line"], "export");
  EXPECT_EQ(error["pointer"], "/components/boom");
  EXPECT_NE(error["message"].get<std::string>().find("deliberate failure"), std::string::npos);
  EXPECT_EQ(last_state()["status"], "failed");
  EXPECT_EQ(page_.of_type("frame_done").size(), 2u);
  EXPECT_EQ(page_.last("log")["level"], "error");
  send({{"type", "step"}, {"id", 8}, {"granularity", "frame"}});
  EXPECT_EQ(page_.last("error")["id"], 8) << "a failed run does not step on";
}

std::size_t final_pieces(const RecordingPage& page) {
  const json done = page.of_type("frame_done").back();
  GeometryFrame last;  // with the colours the page holds at the end
  for (const auto& bytes : page.frames)
    if (decode_frame(bytes).flags & 2) last = decode_frame(bytes);
  const std::set<std::uint32_t> pieces(last.piece.begin(), last.piece.end());
  EXPECT_EQ(pieces.size(), done["cells"].back().get<std::size_t>());
  return pieces.size();
}

TEST_F(StudioSessionTest, BypassingTheTearLeavesOnePiece) {
  send({{"type", "bypass"}, {"id", 2}, {"instance", "tear"}, {"enabled", true}});
  EXPECT_EQ(page_.last("reply")["id"], 2);
  EXPECT_EQ(last_state()["bypassed"], json::array({"tear"}));
  page_.clear();
  send({{"type", "run"}});
  drain();
  ASSERT_EQ(page_.of_type("frame_done").size(), static_cast<std::size_t>(kFabricFrames));
  EXPECT_EQ(final_pieces(page_), 1u);
  EXPECT_EQ(last_state()["stats"]["tear"]["runs_total"], 0);

  send({{"type", "bypass"}, {"instance", "tear"}, {"enabled", false}});
  EXPECT_EQ(last_state()["bypassed"], json::array());
  page_.clear();
  send({{"type", "restart"}, {"run", true}});
  drain();
  EXPECT_EQ(final_pieces(page_), 2u);
  EXPECT_EQ(last_state()["stats"]["tear"]["runs_total"], kFabricFrames);
}

TEST_F(StudioSessionTest, BreakpointPausesBeforeTheInstance) {
  send({{"type", "breakpoint"}, {"id", 1}, {"instance", "tear"}, {"enabled", true}});
  EXPECT_EQ(last_state()["breakpoints"][0]["instance"], "tear");
  page_.clear();
  send({{"type", "run"}});
  drain();
  json state = last_state();
  EXPECT_EQ(state["status"], "paused");
  EXPECT_EQ(state["reason"], "breakpoint");
  EXPECT_EQ(state["position"]["instance"], "tear");
  EXPECT_EQ(state["position"]["frame"], 0);
  EXPECT_EQ(state["last_instance"], "select") << "paused before tear, after what precedes it";
  EXPECT_EQ(state["stats"]["tear"]["runs_total"], 0);
  send({{"type", "run"}});
  drain();
  state = last_state();
  EXPECT_EQ(state["position"]["instance"], "tear");
  EXPECT_EQ(state["position"]["frame"], 1);
  EXPECT_EQ(state["stats"]["tear"]["runs_total"], 1);

  // disabled: kept, not stopping; a condition that never holds does not stop either
  send({{"type", "breakpoint"}, {"instance", "tear"}, {"enabled", false}});
  send({{"type", "breakpoint"},
        {"instance", "regroup"},
        {"enabled", true},
        {"condition",
         {{"outlet", "tear.created"}, {"measure", "size"}, {"op", ">"}, {"value", 1e9}}}});
  EXPECT_EQ(last_state()["breakpoints"].size(), 2u);
  page_.clear();
  send({{"type", "run"}});
  drain();
  EXPECT_EQ(last_state()["status"], "done");
}

TEST_F(StudioSessionTest, ConditionalBreakpointStopsWhenTheTearStarts) {
  send({{"type", "breakpoint"},
        {"instance", "regroup"},
        {"enabled", true},
        {"condition",
         {{"outlet", "tear.created"}, {"measure", "size"}, {"op", ">"}, {"value", 0}}}});
  send({{"type", "run"}});
  drain();
  const json state = last_state();
  ASSERT_EQ(state["reason"], "breakpoint");
  EXPECT_EQ(state["position"]["instance"], "regroup");
  send({{"type", "inspect"}, {"id", 3}, {"instance", "tear"}, {"outlet", "created"}});
  const json value = page_.last("outlet_value");
  EXPECT_EQ(value["id"], 3);
  EXPECT_EQ(value["value"]["type"], "cells");
  EXPECT_GT(value["value"]["size"].get<int>(), 0);
  // the first frame that tore is the one it stopped in
  const auto done = page_.of_type("frame_done");
  for (const auto& d : done) EXPECT_EQ(d["events"]["unsews"], 0);
}

TEST_F(StudioSessionTest, InspectAndWatch) {
  send({{"type", "watch"}, {"id", 1}, {"outlets", {"sense.pairs", "grid.width_unused"}}});
  EXPECT_EQ(page_.last("error")["id"], 1) << "an outlet the model lacks is refused";
  send({{"type", "watch"}, {"id", 2}, {"outlets", {"sense.pairs"}}});
  EXPECT_EQ(page_.last("reply")["id"], 2);
  send({{"type", "step"}, {"granularity", "frame"}, {"count", 3}});
  drain();
  const auto done = page_.of_type("frame_done");
  ASSERT_EQ(done.size(), 3u);
  for (std::size_t i = 0; i < done.size(); ++i) {
    ASSERT_EQ(done[i]["watches"].size(), 1u);
    const json& w = done[i]["watches"][0];
    EXPECT_EQ(w["outlet"], "sense.pairs");
    EXPECT_EQ(w["type"], "point_pairs");
    EXPECT_LE(w["first"].size(), 8u);
    EXPECT_EQ(w.contains("changed"), i > 0);
  }
  send({{"type", "inspect"}, {"id", 4}, {"instance", "sense"}, {"outlet", "nope"}});
  EXPECT_EQ(page_.last("error")["id"], 4);
}

TEST_F(StudioSessionTest, EditValidatesAndResets) {
  send({{"type", "step"}, {"granularity", "frame"}});
  drain();
  json doc = json::parse(file_text(dir_ / "model.json"));
  doc["components"]["grid"]["params"]["width"] = "wide";
  page_.clear();
  send({{"type", "edit"}, {"id", 6}, {"text", doc.dump(2)}});
  json model = page_.last("model");
  EXPECT_EQ(model["id"], 6);
  EXPECT_FALSE(model["valid"].get<bool>());
  ASSERT_FALSE(model["problems"].empty());
  EXPECT_EQ(model["problems"][0]["pointer"], "/components/grid/params/width");
  EXPECT_FALSE(model.contains("text")) << "the editor has the text it sent";
  EXPECT_EQ(last_state()["status"], "invalid");
  send({{"type", "run"}, {"id", 7}});
  EXPECT_EQ(page_.last("error")["id"], 7);

  doc["components"]["grid"]["params"]["width"] = 10;
  send({{"type", "edit"}, {"id", 8}, {"text", doc.dump(2)}});
  model = page_.last("model");
  EXPECT_TRUE(model["valid"].get<bool>());
  EXPECT_EQ(last_state()["status"], "idle");
  EXPECT_EQ(last_state()["frames_done"], 0);
}

TEST(StudioNewModel, StartsEmptyAndNeedsAPathToSave) {
  const fs::path dir =
      fs::temp_directory_path() / ("morphomap_studio_new_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  RecordingPage page;
  StudioSession session(test::studio_packs(), StudioOptions{{}, dir / "out"});
  session.attach(page);
  const json model = page.last("model");
  ASSERT_FALSE(model.is_null());
  EXPECT_TRUE(model["valid"].get<bool>());
  const json doc = json::parse(model["text"].get<std::string>());
  EXPECT_EQ(doc["packs"], json::array({"core"}));
  EXPECT_EQ(doc["lines"].size(), 7u);
  EXPECT_EQ(page.messages[0]["model_file"], "");
  session.handle(page, json({{"type", "save"}, {"id", 1}, {"text", "{}"}}).dump());
  EXPECT_EQ(page.last("error")["id"], 1);
  EXPECT_NE(page.last("error")["message"].get<std::string>().find("path"), std::string::npos);
  session.detach(page);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace morphomap::host::studio

namespace morphomap::host::studio {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// A page that only counts: a 1000 x 1000 grid's frames are not copied.
class CountingPage : public StudioOutput {
 public:
  void text(std::string) override { ++texts; }
  void binary(std::shared_ptr<const std::string> bytes, FrameContent content) override {
    ++frames;
    bytes_last = bytes->size();
    faces += content.connectivity != FrameContent::Connectivity::none;
  }
  int texts = 0, frames = 0, faces = 0;
  std::size_t bytes_last = 0;
};

// A 1000 x 1000 quad cloth (about a million vertices): its faces travel once, then positions
// only, every frame. (What this costs a frame is tests/bench/studio_stream_bench.cpp's.)
TEST(StudioBigGrid, AMillionVerticesTravelAsPositionsOnlyOnceTheFacesDid) {
  const fs::path dir =
      fs::temp_directory_path() / ("morphomap_studio_big_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "model.json") << R"({"morphomap": 1, "packs": ["core"],
    "frames": {"first": 0, "last": 10},
    "components": {"grid": {"type": "core.QuadGrid",
                            "params": {"width": 1000, "height": 1000, "cell_size": 0.01}},
                   "wave": {"type": "core.Wave"}},
    "lines": {"initial_geometry": ["grid"], "animation": ["wave"]}})";
  CountingPage page;
  StudioSession session(test::studio_packs(), StudioOptions{dir / "model.json", dir / "out"});
  session.attach(page);
  session.handle(page, R"({"type": "step", "granularity": "frame"})");  // builds the map
  while (session.tick()) {
  }
  ASSERT_EQ(page.frames, 1);
  EXPECT_EQ(page.faces, 1);
  EXPECT_GT(page.bytes_last, 1'000'000u * 12);

  session.handle(page, R"({"type": "run"})");
  while (session.tick()) {
  }
  ASSERT_EQ(page.frames, 11);
  EXPECT_EQ(page.faces, 1) << "positions only, once the faces travelled";
  EXPECT_EQ(page.bytes_last, 40u + 12u * 1001u * 1001u) << "the header and the positions";
  session.detach(page);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace morphomap::host::studio

namespace morphomap::host::studio {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using test::decode_frame;
using test::RecordingPage;

struct SmallModel {
  explicit SmallModel(const std::string& name, const std::string& text)
      : dir(fs::temp_directory_path() /
            ("morphomap_studio_" + name + "_" + std::to_string(::getpid()))) {
    fs::remove_all(dir);
    fs::create_directories(dir);
    std::ofstream(dir / "model.json") << text;
    session = std::make_unique<StudioSession>(test::studio_packs(),
                                              StudioOptions{dir / "model.json", dir / "out"});
    session->attach(page);
  }
  ~SmallModel() {
    session->detach(page);
    session.reset();
    fs::remove_all(dir);
  }
  void send(const json& m) {
    session->handle(page, m.dump());
    while (session->tick()) {
    }
  }
  fs::path dir;
  RecordingPage page;
  std::unique_ptr<StudioSession> session;
};

// A 3-map travels as its boundary faces: a 3 x 3 x 3 block of hexahedra shows 6 x 9 quads on
// 4^3 - 2^3 vertices, one piece. The positions are every vertex cell's (mesh vertex i is vertex
// cell i, as for a 2-map): the 2^3 inside ones travel too, unused by any face.
TEST(StudioVolumes, AThreeMapTravelsAsItsBoundary) {
  SmallModel m("volume", R"({"morphomap": 1, "packs": ["core"], "frames": {"first": 0, "last": 1},
    "components": {"block": {"type": "core.HexGrid",
                             "params": {"width": 3, "height": 3, "depth": 3}}},
    "lines": {"initial_geometry": ["block"]}})");
  m.send({{"type", "run"}});
  ASSERT_EQ(m.page.frames.size(), 2u);
  const auto g = decode_frame(m.page.frames[0]);
  EXPECT_TRUE(g.length_matches);
  ASSERT_TRUE(g.flags & 1);
  EXPECT_EQ(g.F, 54u);
  EXPECT_EQ(g.C, 4u * 54u);
  EXPECT_EQ(g.V, 64u);
  EXPECT_TRUE(
      std::all_of(g.corners.begin(), g.corners.end(), [&](std::uint32_t c) { return c < g.V; }));
  EXPECT_EQ(std::set<std::uint32_t>(g.corners.begin(), g.corners.end()).size(), 56u);
  EXPECT_EQ(std::set<std::uint32_t>(g.piece.begin(), g.piece.end()).size(), 1u);
  float lo = 1e9f, hi = -1e9f;
  for (float x : g.positions) {
    lo = std::min(lo, x);
    hi = std::max(hi, x);
  }
  EXPECT_FLOAT_EQ(lo, 0.0f);
  EXPECT_FLOAT_EQ(hi, 3.0f) << "cell_size 1, three along each axis";
  EXPECT_FALSE(decode_frame(m.page.frames[1]).flags & 1) << "nothing changed: positions only";
}

// The plate_cracks example through the studio: every frame whose alpha_3 unsews exposed faces
// sends the whole connectivity (a corner patch cannot add faces), and the faces the page holds
// are, frame by frame, the boundary MeshExtraction finds in a reference run's map.
TEST(StudioVolumes, ACrackingPlateSendsItsExposedFaces) {
  const fs::path dir =
      fs::temp_directory_path() / ("morphomap_studio_plate_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const fs::path model_file = fs::path(MORPHOMAP_TEST_PLATE_DIR) / "model.json";
  RecordingPage page;
  auto session =
      std::make_unique<StudioSession>(test::studio_packs(), StudioOptions{model_file, dir / "out"});
  session->attach(page);
  session->handle(page, json{{"type", "run"}}.dump());
  while (session->tick()) {
  }
  const auto done = page.of_type("frame_done");
  ASSERT_EQ(page.frames.size(), done.size());
  ASSERT_GT(done.size(), 1u);
  const Model model = load_model(model_file, test::studio_packs());  // the engine refers to it
  Engine reference(model, RunOptions(dir / "reference"));
  test::PageGeometry held;
  int cracking_frames = 0;
  for (std::size_t f = 0; f < done.size(); ++f) {
    SCOPED_TRACE("frame " + std::to_string(f));
    ASSERT_TRUE(reference.step());
    const auto g = decode_frame(page.frames[f]);
    ASSERT_EQ(held.apply(g), "");
    if (f > 0 && done[f]["events"]["unsews"].get<int>() > 0) {
      ++cracking_frames;
      EXPECT_TRUE(g.flags & 1) << "faces were appended: the whole connectivity travels";
    }
    MeshExtraction boundary;
    boundary.rebuild(*reference.state().gmap);
    std::vector<std::uint32_t> offsets{0}, corners;
    for (std::size_t k = 0; k < boundary.face_darts().size(); ++k) {
      for (const std::uint32_t v : boundary.face_corners(k))
        corners.push_back(boundary.vertex_cells()[v]);
      offsets.push_back(static_cast<std::uint32_t>(corners.size()));
    }
    ASSERT_EQ(face_set(held.offsets, held.corners), face_set(offsets, corners));
    const std::set<std::uint32_t> pieces(held.piece.begin(), held.piece.end());
    EXPECT_EQ(pieces.size(), done[f]["cells"].back().get<std::size_t>());
  }
  EXPECT_GT(cracking_frames, 0);
  session->detach(page);
  session.reset();
  fs::remove_all(dir);
}

TEST(StudioControlFlow, AFlowStepCannotBeBypassedAndBlocksShowInTheStructure) {
  SmallModel m("flow", R"({"morphomap": 1, "packs": ["core"], "frames": {"first": 0, "last": 3},
    "components": {"grid": {"type": "core.QuadGrid", "params": {"width": 2, "height": 2}},
                   "every": {"type": "core.FramePeriod", "params": {"period": 2}},
                   "wave": {"type": "core.Wave"}},
    "lines": {"initial_geometry": ["grid"],
              "animation": ["every", {"if": "every.now", "then": ["wave"]}]}})");
  const json model = m.page.last("model");
  ASSERT_TRUE(model["valid"].get<bool>()) << model.dump();
  const json& structure = model["structure"];
  const auto& animation = structure["lines"]["animation"];
  ASSERT_GE(animation.size(), 3u);
  std::string flow;
  for (const auto& inst : structure["instances"])
    if (inst["synthetic"].get<bool>()) flow = inst["name"];
  ASSERT_FALSE(flow.empty()) << "the if block's step is an instance of its own";
  ASSERT_FALSE(structure["jumps"].empty());
  const json& jump = structure["jumps"][0];
  EXPECT_EQ(jump["line"], "animation");
  EXPECT_GT(jump["to"].get<int>(), jump["from"].get<int>());
  EXPECT_LE(jump["to"].get<std::size_t>(), animation.size());
  m.send({{"type", "bypass"}, {"id", 1}, {"instance", flow}, {"enabled", true}});
  const json error = m.page.last("error");
  EXPECT_EQ(error["id"], 1);
  EXPECT_NE(error["message"].get<std::string>().find("control-flow"), std::string::npos);
  EXPECT_EQ(m.page.last("state")["bypassed"], json::array());
  m.send({{"type", "run"}});
  EXPECT_EQ(m.page.last("state")["status"], "done");
  EXPECT_EQ(m.page.last("state")["stats"]["wave"]["runs_total"], 3)
      << "FramePeriod 2 over frames 0..3: frames 0, 2 and the last";
}

TEST(StudioReload, ReloadReadsTheFileAgain) {
  SmallModel m("reload", R"({"morphomap": 1, "packs": ["core"],
    "components": {"grid": {"type": "core.QuadGrid", "params": {"width": 2, "height": 2}}},
    "lines": {"initial_geometry": ["grid"]}})");
  json doc = json::parse(test::file_text(m.dir / "model.json"));
  doc["components"]["grid"]["params"]["width"] = 5;
  std::ofstream(m.dir / "model.json") << doc.dump(2);
  m.send({{"type", "reload"}, {"id", 4}});
  const json model = m.page.last("model");
  EXPECT_EQ(model["id"], 4);
  ASSERT_TRUE(model.contains("text"));
  EXPECT_EQ(json::parse(model["text"].get<std::string>())["components"]["grid"]["params"]["width"],
            5);
  EXPECT_EQ(model["disk_revision"], 1);
  m.session->poll_file();
  EXPECT_TRUE(m.page.of_type("file_changed").empty()) << "what was reloaded is what is on disk";
  m.send({{"type", "run"}});
  const auto g = decode_frame(m.page.frames.back());
  EXPECT_EQ(g.V, 6u * 3u) << "the reloaded width: a 5 x 2 grid";
}

}  // namespace
}  // namespace morphomap::host::studio
