#pragma once
// The process-line engine: runs a loaded model, the initial lines once, then every frame line
// per frame, in order. It can be driven one frame, one line or one component at a time, with its
// state inspectable between steps (a debugger, an IDE). A failure names the frame and the
// component instance. With checkpoint_every it writes checkpoints a killed run resumes from
// (docs/design/0007-checkpoint-and-resume.md).

#include <chrono>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <ostream>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "morphomap/component/component.hpp"
#include "morphomap/host/model.hpp"
#include "morphomap/io/background_writer.hpp"
#include "morphomap/topology/census.hpp"

namespace morphomap::host {

/// The checkpoint's name in the output directory.
inline constexpr const char* kCheckpointFile = "checkpoint.mmck";

class CheckpointError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The frames asked for (RunOptions::first, last) go past the motion's last frame: refused before
/// frame 0 (the command exits with 1, a usage error).
class FrameRangeError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

class RunError : public std::runtime_error {
 public:
  RunError(long long frame, std::string instance, const std::string& message,
           bool input_mismatch = false)
      : std::runtime_error(message),
        frame_(frame),
        instance_(std::move(instance)),
        input_mismatch_(input_mismatch) {}
  long long frame() const { return frame_; }
  const std::string& instance() const { return instance_; }
  /// The component found that the model's inputs do not fit each other (InputMismatchError).
  bool input_mismatch() const { return input_mismatch_; }

 private:
  long long frame_;
  std::string instance_;
  bool input_mismatch_ = false;
};

struct RunOptions {
  RunOptions(std::filesystem::path out = {},
             std::ostream* log_to = nullptr)  // NOLINT: {dir, log} reads well
      : output_dir(std::move(out)), log(log_to) {}

  std::filesystem::path output_dir;
  std::ostream* log = nullptr;  // one line per frame when set
  /// Run GMap::validate() after every topological modifier; stop at the first broken rule.
  bool check = false;
  /// Frame range override (--frames A:B:S); defaults to the model's range, every frame.
  std::optional<long long> first, last;
  long long frame_step = 1;
  /// A line that runs more steps than this in one frame is stopped (a loop that never ends).
  std::uint64_t max_steps_per_line = 1'000'000;
  /// Write <output>/checkpoint.mmck after every K-th frame of the run (0: never). Components and
  /// outlets that a checkpoint cannot hold are refused before frame 0.
  long long checkpoint_every = 0;
  /// false: components may skip outlets that nothing reads (Context::outlet_required), those no
  /// inlet is wired to and read_outlets does not name; Engine::outlet() refuses them. The run
  /// command sets it; the default computes every outlet, for callers that inspect any of them.
  bool compute_unread_outlets = true;
  /// "instance.outlet" names the caller reads between steps (with compute_unread_outlets false).
  std::vector<std::string> read_outlets;
  /// Frame files (Context::write_file: the mesh exporters) written on a background thread while
  /// the next frames run (docs/design/0037). The engine waits for them before a checkpoint and
  /// before run() ends; a failed write fails the run at the frame and component that made the
  /// file. The run command sets it (--sync-writes turns it off); off by default, for callers that
  /// step the engine and read the files between steps (they may call finish_writes()).
  bool background_writes = false;
  /// What the files waiting to be written may hold at most (a file larger goes alone).
  std::size_t max_pending_write_bytes = BackgroundWriter::kDefaultPendingBytes;
  /// How the model was loaded: kept in checkpoints, so that a resume loads it the same way.
  ParamOverrides param_overrides;
  InputOverrides input_overrides;
};

/// What the engine will run next; `instance` is empty between frames and once done.
struct EnginePosition {
  bool initialised = false;  // every initial line has run
  bool done = false;         // the last frame has run
  long long frame = 0;       // the frame in progress, or the next one
  std::string line;
  std::size_t index = 0;  // of the next component in its line
  std::string instance;
};

/// The map's size now: darts, cells per dimension 0..n, then connected components.
struct MapStatistics {
  std::size_t darts = 0;
  std::vector<std::size_t> cells;
};

/// What one frame did, for run.json.
struct FrameRecord {
  long long frame = 0;
  std::size_t darts = 0;
  std::vector<std::size_t> cells;  // per dimension 0..n, then connected components
  std::vector<std::pair<std::string, double>> line_ms;
  TopologyEvents events;  // applied during this frame
};

/// One instance's runs and time: in the last completed frame, and since the engine was made.
struct InstanceStats {
  std::uint64_t runs_frame = 0;
  double ms_frame = 0.0;
  std::uint64_t runs_total = 0;
  double ms_total = 0.0;
};

class Engine;
// The process-line concept, host/src/process_line/: a created instance, each line's steps, and
// the cursor on the next one.
struct LineStep;
class ProcessLines;
class LineCursor;

/// One component instance in an EngineSnapshot: its outlets, and the component, whose
/// persistence() and save_state() say what it keeps between frames.
struct InstanceSnapshot {
  const Instance& instance;
  std::span<const PortSlot> outlets;
  const Component& component;
};

/// A read-only view of a run, what a checkpoint is written from (checkpoint.hpp); it reads the
/// engine it was taken from, so it sees the run as it is when read.
class EngineSnapshot {
 public:
  const Model& model() const;
  const RunOptions& options() const;
  long long first_frame() const;
  long long last_frame() const;
  long long next_frame() const;  // the first frame not made yet
  /// The cursor: the initial lines have run and no frame is open, the only place a run can be
  /// checkpointed.
  bool between_frames() const;
  /// A step has run: too late for Engine::restore.
  bool stepped() const;
  const State& state() const;  // the map, the clusters, the frame clock
  const std::vector<FrameRecord>& records() const;
  std::size_t instance_count() const;
  InstanceSnapshot instance(std::size_t index) const;  // in the order of their names

 private:
  friend class Engine;
  explicit EngineSnapshot(const Engine& engine) : engine_(engine) {}
  const Engine& engine_;
};

/// One component instance in an EngineRestore: a span of outlets, since inlets point into them.
struct InstanceRestore {
  const Instance& instance;
  std::span<PortSlot> outlets;
  Component& component;  // created afresh, to load_state
};

/// Write access to a fresh engine's run, given only to the function Engine::restore calls.
class EngineRestore {
 public:
  std::optional<GMap>& map();
  Clusters& clusters();
  std::size_t instance_count() const;
  InstanceRestore instance(std::size_t index);  // in the order of EngineSnapshot::instance
  /// The records of the frames made before, and the frame the run goes on with.
  void continue_at(std::vector<FrameRecord> records, long long next_frame);

 private:
  friend class Engine;
  explicit EngineRestore(Engine& engine) : engine_(engine) {}
  Engine& engine_;
};

class Engine {
 public:
  Engine(const Model& model, RunOptions options);
  ~Engine();

  /// Runs the initial lines (once); what of them is left when stepping finer.
  void initialise();
  /// Runs the rest of the frame in progress, or the whole next frame (the initial lines first);
  /// false once the last frame has run. Frames: first, first + step, ... up to last.
  bool step();
  /// Runs to the end of the current line (an initial line, then the frame lines one by one).
  bool step_line();
  /// Runs one component (one execution: a control-flow component counts as one). A line or frame
  /// that it ends is closed before returning (the frame's record is in records()). A frame with
  /// no component at all is one step by itself. False once the last frame has run.
  bool step_component();
  /// Between frames: opens the next frame without running anything, so that position() names
  /// the component that runs first (a debugger checks its breakpoint before it runs). False when
  /// not between frames or when done.
  bool begin_frame();
  EnginePosition position() const;
  MapStatistics map_statistics() const;
  /// initialise() then step() until done, then writes run.json (also when a frame fails, with
  /// status "failed"). `on_frame` is called after every frame.
  void run(const std::function<void(const FrameRecord&)>& on_frame = {});
  /// Number of frames the run will have made when done.
  long long frame_count() const { return (last_frame_ - first_frame_) / options_.frame_step + 1; }

  State& state() { return state_; }
  /// The current value of an outlet, for inspection between steps (a debugger, a test).
  const PortSlot& outlet(const std::string& instance, const std::string& outlet) const;
  const std::vector<FrameRecord>& records() const { return records_; }
  /// Per instance (by name): runs and milliseconds; a bypassed instance does not run.
  std::map<std::string, InstanceStats> instance_stats() const;
  /// A bypassed instance is skipped where its line would run it, its outlets reset to empty
  /// values (what reads them sees nothing). Throws std::out_of_range for an unknown instance and
  /// std::invalid_argument for a control-flow step (skipping a jump would change the line).
  void set_bypassed(const std::string& instance, bool bypassed);
  bool bypassed(const std::string& instance) const;
  /// The instance that ran (or was skipped) last; empty before the first.
  const std::string& last_instance() const;
  /// Lines (with at least one component) ended so far: step_line()'s unit, for callers that
  /// step by component and need to know where a line ends.
  std::uint64_t lines_ended() const { return lines_ended_; }
  /// Writes <output>/run.json (atomically): model, packs and versions, one record per frame.
  /// A failed run names the failing frame and component under "failure".
  void write_run_report(const std::string& status, const RunError* failure = nullptr) const;

  /// The run as a checkpoint holds it.
  EngineSnapshot snapshot() const;
  /// Puts back a saved run, before any step (std::logic_error after one): runs the initial lines
  /// (they rebuild what is an input, such as the motion), creates every component afresh, then
  /// calls `load`, which restores the map, the clusters, the outlets, each component's state,
  /// the records and the next frame.
  void restore(const std::function<void(EngineRestore&)>& load);
  /// host::write_checkpoint(snapshot()) (checkpoint.hpp); run() calls it every checkpoint_every
  /// frames.
  void write_checkpoint();
  /// host::resume_from_checkpoint(*this) (checkpoint.hpp).
  void resume();
  /// Waits until every frame file handed to the background writer is written; a failed one is a
  /// RunError at its frame and component, and the records from that frame on are dropped (the
  /// frames before it are whole). Nothing to wait for without background_writes.
  void finish_writes();

 private:
  friend class EngineSnapshot;
  friend class EngineRestore;
  enum class Granularity { component, line, frame };
  enum class Settled { none, line, frame };
  bool advance(Granularity granularity);
  void run_component();
  Settled settle();
  void open_frame();
  void close_frame();
  /// The frames to run all in the motion, once it is there (read at load, or made by an initial
  /// line); else a FrameRangeError (--frames), or a ModelError at /frames/last (the model's own).
  void check_frames_in_motion() const;
  void mark_required_outlets();
  /// The failure of a background write as the run's failure; drops the records from its frame on.
  RunError write_failure_error(const WriteFailure& failure);
  /// run()'s failure: waits for the files of the earlier frames, writes the report with the first
  /// failure (a write of an earlier frame wins), throws it.
  [[noreturn]] void fail_run(const RunError* error);

  const Model& model_;
  RunOptions options_;
  // Declared before the state: members die in reverse order, so the map (whose attribute columns
  // a pack may have created) is destroyed while every pack is still loaded.
  std::vector<std::unique_ptr<LineStep>> steps_;  // one per instance, in the order of their names
  std::unique_ptr<const ProcessLines> lines_;     // each line's steps, in order
  std::unique_ptr<LineCursor> cursor_;            // where the next step is
  State state_;
  std::vector<FrameRecord> records_;
  long long first_frame_, last_frame_;
  long long next_frame_;
  const LineStep* last_run_ = nullptr;
  std::uint64_t lines_ended_ = 0;
  double line_ms_ = 0.0;
  bool frame_open_ = false;
  bool stepped_ = false;  // restore() only before the first step
  FrameRecord record_;
  TopologyEvents before_;
  CellCensus census_;  // the record's cell counts, reused over frames that change no topology
};

}  // namespace morphomap::host
