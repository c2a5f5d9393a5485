#pragma once
// Where a run is in its process lines: the phase, the line in it, the step in the line (the
// program counter that control flow moves, docs/design/0005-control-flow.md), and how many steps
// the line has run in this frame, bounded so that a loop whose condition never changes stops
// with a message naming the frame, the line and the last jump.

#include <cstdint>
#include <string>
#include <vector>

#include "process_lines.hpp"

namespace morphomap::host {

class LineCursor {
 public:
  LineCursor(const ProcessLines& lines, std::uint64_t max_steps_per_line)
      : lines_(lines), max_steps_(max_steps_per_line) {}

  LinePhase phase() const { return phase_; }
  /// A line of the phase is still to end.
  bool in_phase() const { return line_index_ < phase_lines(phase_).size(); }
  /// On a step of a line (else the line, or the phase, has ended).
  bool on_step() const { return in_phase() && pc_ < line_steps().size(); }
  /// The line the cursor is in (in_phase()).
  const std::string& line() const { return phase_lines(phase_)[line_index_]; }
  /// Its steps; none once the phase has ended.
  const std::vector<LineStep*>& line_steps() const;
  /// The index of the step in its line.
  std::size_t pc() const { return pc_; }
  /// The step the cursor is on (on_step()).
  LineStep& step() const { return *line_steps()[pc_]; }

  /// Counts a run of the step the cursor is on; past the bound, a RunError in `frame` that names
  /// the last jump (a loop that never ends).
  void count_run(long long frame);
  /// After the step ran without jumping (or was skipped): on to the next one.
  void next() { ++pc_; }
  /// After the step asked for a jump of `offset`: there, or a RunError in `frame` when that
  /// leaves the line (its end, one past the last step, is inside).
  void jump(long long offset, long long frame);
  /// The line has ended: the first step of the next line, with a fresh step count.
  void next_line();
  /// The phase's last line has ended: the first frame line, since the frame lines follow the
  /// initial ones and start again every frame.
  void end_phase();

 private:
  const ProcessLines& lines_;
  std::uint64_t max_steps_;
  LinePhase phase_ = LinePhase::initial;
  std::size_t line_index_ = 0, pc_ = 0;
  std::uint64_t executed_ = 0;           // steps run by the current line in this frame
  const LineStep* last_jump_ = nullptr;  // for the loop-bound message
};

}  // namespace morphomap::host
