#include "line_cursor.hpp"

#include "morphomap/host/engine.hpp"

namespace morphomap::host {

const std::vector<LineStep*>& LineCursor::line_steps() const {
  static const std::vector<LineStep*> kPhaseEnded;
  return in_phase() ? lines_.steps(line()) : kPhaseEnded;
}

void LineCursor::count_run(long long frame) {
  if (++executed_ <= max_steps_) return;
  const std::string jumper = last_jump_ ? last_jump_->instance->name : std::string("none");
  throw RunError(
      frame, last_jump_ ? jumper : step().instance->name,
      "frame " + std::to_string(frame) + ", line " + line() + ": ran " +
          std::to_string(max_steps_) +
          " steps without reaching its end, a loop that never ends? The last jump was made by '" +
          jumper + "'. Check its condition, or raise the bound with --max-steps");
}

void LineCursor::jump(long long offset, long long frame) {
  const std::vector<LineStep*>& steps = line_steps();
  const long long target = static_cast<long long>(pc_) + offset;
  if (target < 0 || target > static_cast<long long>(steps.size()))
    throw RunError(frame, step().instance->name,
                   "frame " + std::to_string(frame) + ", line " + line() + ", component '" +
                       step().instance->name + "': a jump of " + std::to_string(offset) +
                       " from step " + std::to_string(pc_) + " leaves the line (it has " +
                       std::to_string(steps.size()) + " steps)");
  last_jump_ = &step();
  pc_ = static_cast<std::size_t>(target);
}

void LineCursor::next_line() {
  ++line_index_;
  pc_ = 0;
  executed_ = 0;
  last_jump_ = nullptr;
}

void LineCursor::end_phase() {
  line_index_ = 0;
  phase_ = LinePhase::frames;
}

}  // namespace morphomap::host
