// The engine's public views of its run: what checkpoint.cpp writes from and restores into,
// without reaching into the engine (docs/design/0030-engine-snapshot-and-process-lines.md).
#include "morphomap/host/checkpoint.hpp"
#include "process_line/line_cursor.hpp"

namespace morphomap::host {

const Model& EngineSnapshot::model() const {
  return engine_.model_;
}
const RunOptions& EngineSnapshot::options() const {
  return engine_.options_;
}
long long EngineSnapshot::first_frame() const {
  return engine_.first_frame_;
}
long long EngineSnapshot::last_frame() const {
  return engine_.last_frame_;
}
long long EngineSnapshot::next_frame() const {
  return engine_.next_frame_;
}
bool EngineSnapshot::between_frames() const {
  return engine_.cursor_->phase() == LinePhase::frames && !engine_.frame_open_;
}
bool EngineSnapshot::stepped() const {
  return engine_.stepped_;
}
const State& EngineSnapshot::state() const {
  return engine_.state_;
}
const std::vector<FrameRecord>& EngineSnapshot::records() const {
  return engine_.records_;
}
std::size_t EngineSnapshot::instance_count() const {
  return engine_.steps_.size();
}
InstanceSnapshot EngineSnapshot::instance(std::size_t index) const {
  const LineStep& s = *engine_.steps_.at(index);
  return {*s.instance, s.outlets, *s.component};
}

std::optional<GMap>& EngineRestore::map() {
  return engine_.state_.gmap;
}
Clusters& EngineRestore::clusters() {
  return engine_.state_.clusters;
}
std::size_t EngineRestore::instance_count() const {
  return engine_.steps_.size();
}
InstanceRestore EngineRestore::instance(std::size_t index) {
  LineStep& s = *engine_.steps_.at(index);
  return {*s.instance, s.outlets, *s.component};
}
void EngineRestore::continue_at(std::vector<FrameRecord> records, long long next_frame) {
  engine_.records_ = std::move(records);
  engine_.next_frame_ = next_frame;
  engine_.state_.frame.current = next_frame;
}

EngineSnapshot Engine::snapshot() const {
  return EngineSnapshot(*this);
}

void Engine::restore(const std::function<void(EngineRestore&)>& load) {
  if (stepped_) throw std::logic_error("restore() must come before any step of the engine");
  // The initial lines rebuild what is not saved (the motion, attribute merge functions); then
  // every component starts afresh and takes back what it saved.
  initialise();
  for (auto& s : steps_) s->component = s->instance->component.entry->create();
  EngineRestore into(*this);
  load(into);
}

void Engine::write_checkpoint() {
  finish_writes();  // a checkpoint claims no frame whose files are not on disk
  host::write_checkpoint(snapshot());
}

void Engine::resume() {
  resume_from_checkpoint(*this);
}

}  // namespace morphomap::host
