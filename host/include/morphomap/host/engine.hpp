#pragma once
// The process-line engine: runs a loaded model, the initial lines once, then every frame line
// per frame, in order. It can be driven one frame at a time, with its state inspectable between
// frames. A failure names the frame and the component instance.

#include <chrono>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "morphomap/component/component.hpp"
#include "morphomap/host/model.hpp"

namespace morphomap::host {

class RunError : public std::runtime_error {
 public:
  RunError(long long frame, std::string instance, const std::string& message)
      : std::runtime_error(message), frame_(frame), instance_(std::move(instance)) {}
  long long frame() const { return frame_; }
  const std::string& instance() const { return instance_; }

 private:
  long long frame_;
  std::string instance_;
};

struct RunOptions {
  RunOptions(std::filesystem::path out = {}, std::ostream* log_to = nullptr)  // NOLINT: {dir, log} reads well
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
};

/// What one frame did, for run.json.
struct FrameRecord {
  long long frame = 0;
  std::size_t darts = 0;
  std::vector<std::size_t> cells;  // per dimension 0..n, then connected components
  std::vector<std::pair<std::string, double>> line_ms;
  TopologyEvents events;  // applied during this frame
};

class Engine {
 public:
  Engine(const Model& model, RunOptions options);
  ~Engine();

  /// Runs the initial lines (once).
  void initialise();
  /// Runs every frame line for the next frame; false once the last frame has run.
  /// Frames: first, first + step, ... up to last.
  bool step();
  /// initialise() then step() until done, then writes run.json (also when a frame fails, with
  /// status "failed"). `on_frame` is called after every frame.
  void run(const std::function<void(const FrameRecord&)>& on_frame = {});
  /// Number of frames the run will have made when done.
  long long frame_count() const { return (last_frame_ - first_frame_) / options_.frame_step + 1; }

  State& state() { return state_; }
  /// The current value of an outlet, for inspection between steps (a debugger, a test).
  const PortSlot& outlet(const std::string& instance, const std::string& outlet) const;
  const std::vector<FrameRecord>& records() const { return records_; }
  /// Writes <output>/run.json (atomically): model, packs and versions, one record per frame.
  void write_run_report(const std::string& status) const;

 private:
  struct Step;
  double run_line(const std::string& line);

  const Model& model_;
  RunOptions options_;
  // Declared before the state: members die in reverse order, so the map (whose attribute columns
  // a pack may have created) is destroyed while every pack is still loaded.
  std::vector<std::unique_ptr<Step>> steps_;
  std::map<std::string, std::vector<Step*>> line_steps_;  // each line's steps, in order
  State state_;
  std::vector<FrameRecord> records_;
  bool initialised_ = false;
  long long first_frame_, last_frame_;
  long long next_frame_;
};

}  // namespace morphomap::host
