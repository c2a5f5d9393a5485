#pragma once
// The studio's logic, apart from any socket (docs/design/0016-studio.md): the model text, the
// loaded Model and its Engine, run control, breakpoints, bypasses, watches and the model file.
// The network part (studio_server.hpp) feeds it text messages and runs its slices; a test or a
// fuzzer can drive it with nothing but handle() and tick().
//
// Everything happens on one thread but for compute_frame(), which the server runs on its engine
// thread while it holds messages back. A command that makes the engine run (run, step, restart
// with run) only sets what to do; each tick() then runs one slice: one frame normally, one
// component when stepping by component or line or when a breakpoint is enabled, so a message
// arriving during a run is handled between two slices.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "morphomap/host/engine.hpp"
#include "morphomap/host/model.hpp"
#include "morphomap/host/pack_registry.hpp"
#include "studio/component_workshop.hpp"
#include "studio/frame_geometry.hpp"
#include "studio/studio_library.hpp"

namespace morphomap::host::studio {

/// Where a session's messages go: one page's connection.
struct StudioOutput {
  virtual ~StudioOutput() = default;
  /// A JSON text message.
  virtual void text(std::string json) = 0;
  /// A binary geometry message carrying `content` beside the positions (a receiver that cannot
  /// send it may drop it only for a newer one whose content covers it: OutgoingQueue).
  virtual void binary(std::shared_ptr<const std::string> bytes, FrameContent content) = 0;
};

struct StudioOptions {
  std::filesystem::path model_file;         // empty: a new model, not saved yet
  std::filesystem::path output_dir;         // of the runs
  std::filesystem::path packs_dir = {};     // the component editor's pack folders; empty: no editor
  std::filesystem::path library_file = {};  // the library pane's and the drafts'; empty: none
};

class StudioSession {
 public:
  /// `packs` gains the packs built in the component editor (load_new_version).
  StudioSession(PackRegistry& packs, StudioOptions options);
  ~StudioSession();
  StudioSession(const StudioSession&) = delete;
  StudioSession& operator=(const StudioSession&) = delete;

  /// Called when the session has slices to run (after a command); the server posts tick().
  void set_wake(std::function<void()> wake) { wake_ = std::move(wake); }

  /// A new connection: hello, model, state. detach() before the output dies.
  void attach(StudioOutput& out);
  void detach(StudioOutput& out);
  /// One text message from `from`: parsed, checked against the protocol, done. Never throws.
  void handle(StudioOutput& from, std::string_view text);
  /// A binary message from a client: the protocol has none; answered with an error.
  void handle_binary(StudioOutput& from);
  /// Runs one slice; true when there is more to run (call again, after other messages).
  bool tick();
  /// Whether the next slice is a whole frame (running by frames, no breakpoint enabled). Such a
  /// slice may be split: compute_frame() on another thread, then complete_frame() here.
  bool next_slice_is_a_frame() const;
  /// The frame's engine step and geometry. It touches the engine, the model and the geometry
  /// only, never the pages nor what messages change: while it runs, the caller holds every
  /// message (handle, attach, poll_file) back; detach() may be called.
  void compute_frame();
  /// The rest of the frame: frame_done, geometry and state to the pages, or the run's error.
  /// Returns tick()'s value.
  bool complete_frame();
  /// Compares the model file with what was last read or written; sends file_changed when it
  /// differs. The server calls it every 500 ms.
  void poll_file();

  /// Called from the build's thread when a pack build is done: the server then calls
  /// deliver_background() on its own thread, between messages and never during compute_frame().
  void set_background_ready(std::function<void()> ready);
  /// Takes a finished build: its result to the pages, the new pack version loaded, the model
  /// checked again and restarted from frame 0.
  void deliver_background();
  /// Whether a pack build is running (tests wait for it).
  bool building() const { return workshop_ && workshop_->building(); }

  /// GET /api/session: {model_file, output_dir, text, problems, valid}.
  nlohmann::json session_json() const;
  const PackRegistry& packs() const { return packs_; }

 private:
  enum class Status { idle, running, paused, done, failed, invalid };
  enum class Unit { frame, line, component };
  struct Breakpoint {
    bool enabled = true;
    nlohmann::json condition;  // null: always
  };
  struct Peer {  // what it has once the frames queued for it arrive
    std::uint32_t revision = FrameGeometry::kNothing;  // of the connectivity
    std::uint32_t colours = FrameGeometry::kNothing;
  };

  // commands (studio_session_commands.cpp)
  void dispatch(StudioOutput& from, const nlohmann::json& m);
  void on_edit(StudioOutput& from, const nlohmann::json& m);
  void on_run(StudioOutput& from, const nlohmann::json& m);
  void on_pause(StudioOutput& from, const nlohmann::json& m);
  void on_step(StudioOutput& from, const nlohmann::json& m);
  void on_restart(StudioOutput& from, const nlohmann::json& m);
  void on_set_param(StudioOutput& from, const nlohmann::json& m);
  void on_save(StudioOutput& from, const nlohmann::json& m);
  void on_reload(StudioOutput& from, const nlohmann::json& m);
  void on_breakpoint(StudioOutput& from, const nlohmann::json& m);
  void on_bypass(StudioOutput& from, const nlohmann::json& m);
  void on_inspect(StudioOutput& from, const nlohmann::json& m);
  void on_watch(StudioOutput& from, const nlohmann::json& m);

  // the component editor (studio_session_components.cpp)
  void on_component_new(StudioOutput& from, const nlohmann::json& m);
  void on_component_open(StudioOutput& from, const nlohmann::json& m);
  void on_component_check(StudioOutput& from, const nlohmann::json& m);
  void on_component_build(StudioOutput& from, const nlohmann::json& m);
  ComponentWorkshop& workshop() const;
  nlohmann::json component_source_message(const ComponentSource& source) const;
  nlohmann::json components_message() const;
  /// The new version of a pack just built, loaded; false (and logged) when the loader refused it.
  bool load_built_pack(const FinishedBuild& build, std::string& failure);
  /// The same text loaded again with the packs there are now.
  void revalidate();

  // the library pane (studio_session_library.cpp)
  void on_library_list(StudioOutput& from, const nlohmann::json& m);
  void on_library_show(StudioOutput& from, const nlohmann::json& m);
  void on_library_insert(StudioOutput& from, const nlohmann::json& m);
  void on_library_publish(StudioOutput& from, const nlohmann::json& m);
  void on_library_write_out(StudioOutput& from, const nlohmann::json& m);
  /// A draft version of each line the last change edited (the first valid model: remembered).
  void save_drafts();
  /// Writes out, in `doc`, the line naming a library entry that has `instance`; false if none.
  bool write_out_line_of(nlohmann::ordered_json& doc, const std::string& instance);

  // the model and the engine (studio_session.cpp)
  /// A new model text: loaded, then a model message to every page (with the text to all but
  /// `from`, and to `from` too when `echo`), then the state.
  void set_text(std::string text, StudioOutput* from, bool echo, const nlohmann::json& id);
  void load();
  void reset_engine();
  nlohmann::json model_message(bool with_text) const;
  nlohmann::json state_message() const;
  nlohmann::json stats_json() const;
  nlohmann::json breakpoints_json() const;
  void check_outlet(const std::string& outlet) const;

  // running (studio_session_run.cpp)
  /// Runs `count` units (-1: to the end) in slices; `requester` gets a reply with `id` when done.
  void start(Unit unit, long long count, StudioOutput* requester, const nlohmann::json& id);
  /// One component: stepping by component or line, or with a breakpoint enabled.
  void run_slice();
  bool fine_slices() const;
  bool at_breakpoint() const;
  bool condition_holds(const nlohmann::json& condition) const;
  void stop(Status status, const std::string& reason);
  void finish_request();
  void fail(const std::string& message, long long frame, const std::string& instance,
            const std::string& line, const RunError* error);
  void after_slice(bool unit_done, bool frame_closed);
  /// Returns a warning for the log ("" when none): the geometry could not be made.
  std::string update_frame_geometry();
  void announce_frame(const std::string& geometry_warning);
  void collect_highlight();
  nlohmann::json watches_json();
  void send_geometry();
  std::shared_ptr<std::string> free_frame_buffer();

  // messages
  void send(StudioOutput& to, const nlohmann::json& m);
  void broadcast(const nlohmann::json& m);
  void reply(StudioOutput& to, const nlohmann::json& id);
  void error(StudioOutput& to, const nlohmann::json& id, const std::string& message,
             const std::string& pointer = {});
  void log(const std::string& level, const std::string& message, long long frame = -1,
           const std::string& instance = {});
  void broadcast_state();

  PackRegistry& packs_;
  StudioOptions options_;
  std::function<void()> wake_;
  std::unique_ptr<ComponentWorkshop> workshop_;  // null without a packs folder
  StudioLibrary library_;
  std::mutex background_mutex_;  // guards background_ready_ (the build's thread)
  std::function<void()> background_ready_;
  std::map<StudioOutput*, Peer> peers_;

  std::string text_;
  std::uint64_t revision_ = 0;
  std::optional<std::string> disk_text_;  // what was last read from or written to the file
  std::uint64_t disk_revision_ = 0;
  std::unique_ptr<Model> model_;
  std::vector<Diagnostic> problems_;
  std::set<std::string> declared_;  // the text's /components names
  std::unique_ptr<Engine> engine_;  // dies before model_, which it refers to

  Status status_ = Status::invalid;
  std::string reason_;
  bool running_ = false;          // slices to run
  Unit unit_ = Unit::frame;       // of the request in progress
  long long remaining_ = 0;       // units left; -1: to the end
  bool past_breakpoint_ = false;  // the next component runs even if it has a breakpoint
  StudioOutput* requester_ = nullptr;
  nlohmann::json request_id_;  // replied when the request ends
  std::map<std::string, Breakpoint> breakpoints_;
  std::set<std::string> bypassed_;
  std::vector<std::string> watches_;
  std::map<std::string, std::uint64_t> watch_fingerprints_;

  struct ComputedFrame {  // compute_frame()'s outcome, for complete_frame()
    bool frame_closed = false;
    std::optional<RunError> run_error;
    std::string error;  // another exception's message
    std::string geometry_warning;
  };
  ComputedFrame computed_;
  FrameGeometry geometry_;
  std::vector<Dart> highlight_;  // scratch, per frame
  static constexpr std::size_t kFrameBufferPool = 8;
  std::vector<std::shared_ptr<std::string>> frame_buffers_;  // encoded frames, reused
};

}  // namespace morphomap::host::studio
