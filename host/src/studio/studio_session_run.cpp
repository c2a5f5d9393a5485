// Running a session's engine in slices, and what every completed frame sends: frame_done, then
// its geometry as one binary message per page.
#include <algorithm>
#include <cmath>

#include "studio/outlet_summary.hpp"
#include "studio/studio_session.hpp"

namespace morphomap::host::studio {

using nlohmann::json;

void StudioSession::start(Unit unit, long long count, StudioOutput* requester, const json& id) {
  finish_request();
  past_breakpoint_ = reason_ == "breakpoint";  // moving on from where a breakpoint stopped
  unit_ = unit;
  remaining_ = count;
  requester_ = requester;
  request_id_ = id;
  running_ = true;
  status_ = Status::running;
  reason_.clear();
  broadcast_state();
  if (wake_) wake_();
}

bool StudioSession::tick() {
  if (!running_) return false;
  if (next_slice_is_a_frame()) {
    compute_frame();
    return complete_frame();
  }
  run_slice();
  return running_;
}

bool StudioSession::next_slice_is_a_frame() const {
  return running_ && engine_ && !fine_slices() && !engine_->position().done;
}

void StudioSession::compute_frame() {
  computed_ = ComputedFrame{};
  const std::size_t frames_before = engine_->records().size();
  try {
    engine_->step();
  } catch (const RunError& e) {
    computed_.run_error = e;
  } catch (const std::exception& e) {
    computed_.error = e.what();
  }
  computed_.frame_closed = engine_->records().size() != frames_before;
  if (computed_.frame_closed && !computed_.run_error && computed_.error.empty())
    computed_.geometry_warning = update_frame_geometry();
}

bool StudioSession::complete_frame() {
  const EnginePosition p = engine_->position();
  if (computed_.run_error) {
    const RunError e = *computed_.run_error;
    fail(e.what(), e.frame(), e.instance(), p.line, &e);
  } else if (!computed_.error.empty()) {
    fail(computed_.error, p.frame, p.instance, p.line, nullptr);
  } else {
    if (computed_.frame_closed) announce_frame(computed_.geometry_warning);
    after_slice(true, computed_.frame_closed);
  }
  return running_;
}

bool StudioSession::fine_slices() const {
  if (unit_ != Unit::frame) return true;
  for (const auto& [name, b] : breakpoints_)
    if (b.enabled) return true;
  return false;
}

bool StudioSession::condition_holds(const json& condition) const {
  if (!condition.is_object()) return true;
  try {
    const std::string outlet = condition["outlet"].get<std::string>();
    const auto dot = outlet.find('.');
    const PortSlot& slot = engine_->outlet(outlet.substr(0, dot), outlet.substr(dot + 1));
    const std::optional<double> x = measure(slot, condition["measure"].get<std::string>());
    if (!x) return false;
    const double v = condition["value"].get<double>();
    const std::string op = condition["op"].get<std::string>();
    if (op == ">") return *x > v;
    if (op == ">=") return *x >= v;
    if (op == "<") return *x < v;
    if (op == "<=") return *x <= v;
    if (op == "==") return *x == v;
    return *x != v;
  } catch (const std::exception&) {
    return false;  // an outlet that cannot be read now: the condition does not hold
  }
}

bool StudioSession::at_breakpoint() const {
  const EnginePosition p = engine_->position();
  const auto it = breakpoints_.find(p.instance);
  return !p.instance.empty() && it != breakpoints_.end() && it->second.enabled &&
         condition_holds(it->second.condition);
}

void StudioSession::run_slice() {
  Engine& engine = *engine_;
  const std::size_t frames_before = engine.records().size();
  bool unit_done = true;
  try {
    if (engine.position().done) {
      stop(Status::done, "end");
      return;
    }
    // one component (a whole frame is tick()'s compute_frame); between frames the next
    // component is not known until the frame opens
    if (engine.position().instance.empty()) engine.begin_frame();
    if (engine.records().size() == frames_before) {
      if (!past_breakpoint_ && at_breakpoint()) {
        stop(Status::paused, "breakpoint");
        return;
      }
      past_breakpoint_ = false;
      const std::uint64_t lines_before = engine.lines_ended();
      engine.step_component();
      const bool frame_closed = engine.records().size() != frames_before;
      unit_done = unit_ == Unit::component ||
                  (unit_ == Unit::line && (engine.lines_ended() != lines_before || frame_closed)) ||
                  (unit_ == Unit::frame && frame_closed);
    }
  } catch (const RunError& e) {
    const EnginePosition p = engine.position();
    fail(e.what(), e.frame(), e.instance(), p.line, &e);
    return;
  } catch (const std::exception& e) {
    const EnginePosition p = engine.position();
    fail(e.what(), p.frame, p.instance, p.line, nullptr);
    return;
  }
  const bool frame_closed = engine.records().size() != frames_before;
  if (frame_closed) announce_frame(update_frame_geometry());
  after_slice(unit_done, frame_closed);
}

void StudioSession::after_slice(bool unit_done, bool frame_closed) {
  if (unit_done && remaining_ > 0) --remaining_;
  if (engine_->position().done)
    stop(Status::done, "end");
  else if (remaining_ == 0)
    stop(Status::paused, "step");
  else if (frame_closed)
    broadcast_state();  // while running, one state per frame
}

void StudioSession::stop(Status status, const std::string& reason) {
  running_ = false;
  status_ = status;
  reason_ = reason;
  if (status == Status::done && engine_) {
    try {
      engine_->write_run_report("ok");
    } catch (const std::exception& e) {
      log("warning", std::string("run.json not written: ") + e.what());
    }
  }
  finish_request();
  broadcast_state();
}

void StudioSession::finish_request() {
  if (requester_) reply(*requester_, request_id_);
  requester_ = nullptr;
  request_id_ = json();
}

void StudioSession::fail(const std::string& message, long long frame, const std::string& instance,
                         const std::string& line, const RunError* run_error) {
  running_ = false;
  status_ = Status::failed;
  reason_ = "error";
  broadcast({{"type", "run_error"},
             {"frame", frame},
             {"line", line},
             {"instance", instance},
             {"message", message},
             {"pointer", "/components/" + instance}});
  log("error", message, frame, instance);
  try {
    engine_->write_run_report("failed", run_error);
  } catch (const std::exception&) {  // the run_error said what matters
  }
  if (requester_) error(*requester_, request_id_, message, "/components/" + instance);
  requester_ = nullptr;
  request_id_ = json();
  broadcast_state();
}

// The darts the frame's selectors and modifiers output: their vertices are highlighted.
void StudioSession::collect_highlight() {
  highlight_.clear();
  const auto stats = engine_->instance_stats();
  for (const auto& [name, inst] : model_->instances) {
    const ComponentSpec& spec = inst.component.entry->spec;
    if (spec.family != Family::topological_modifier && spec.family != Family::cell_selector)
      continue;
    const auto s = stats.find(name);
    if (s == stats.end() || s->second.runs_frame == 0) continue;
    for (const auto& port : spec.outlets) {
      if (port.type != "cells" && port.type != "darts") continue;
      const PortSlot& slot = engine_->outlet(name, port.name);
      const Darts* darts = std::any_cast<Darts>(&slot.value);
      if (const Cells* cells = std::any_cast<Cells>(&slot.value)) darts = &cells->darts;
      if (darts) highlight_.insert(highlight_.end(), darts->begin(), darts->end());
    }
  }
}

json StudioSession::watches_json() {
  json out = json::array();
  for (const auto& name : watches_) {
    const auto dot = name.find('.');
    try {
      const PortSlot& slot = engine_->outlet(name.substr(0, dot), name.substr(dot + 1));
      json summary = summarize(name, slot);
      const std::uint64_t fingerprint = value_fingerprint(slot);
      if (const auto it = watch_fingerprints_.find(name); it != watch_fingerprints_.end())
        summary["changed"] = it->second != fingerprint;
      watch_fingerprints_[name] = fingerprint;
      out.push_back(std::move(summary));
    } catch (const std::exception&) {  // checked when watched; a reload may have removed it
    }
  }
  return out;
}

std::string StudioSession::update_frame_geometry() {
  collect_highlight();
  try {
    geometry_.update(engine_->state(), engine_->records().back().frame, highlight_);
  } catch (const std::exception& e) {
    geometry_.reset();
    return std::string("no geometry for this frame: ") + e.what();
  }
  return {};
}

void StudioSession::announce_frame(const std::string& geometry_warning) {
  const FrameRecord& r = engine_->records().back();
  if (!geometry_warning.empty()) log("warning", geometry_warning, r.frame);
  json ms = json::object();
  for (const auto& [line, t] : r.line_ms) ms[line] = t;
  json done{{"type", "frame_done"},
            {"frame", r.frame},
            {"darts", r.darts},
            {"cells", r.cells},
            {"events",
             {{"sews", r.events.sews},
              {"unsews", r.events.unsews},
              {"removed_darts", r.events.removed_darts}}},
            {"ms", std::move(ms)},
            {"stats", stats_json()}};
  if (!watches_.empty()) done["watches"] = watches_json();
  broadcast(done);
  send_geometry();
  if (r.events.sews || r.events.unsews || r.events.removed_darts)
    log("info",
        "frame " + std::to_string(r.frame) + ": " + std::to_string(r.events.sews) + " sews, " +
            std::to_string(r.events.unsews) + " unsews, " + std::to_string(r.events.removed_darts) +
            " removed darts, " + std::to_string(geometry_.piece_count()) + " pieces",
        r.frame);
}

void StudioSession::send_geometry() {
  // One encoding per content and frame, shared by the pages that need it.
  std::vector<std::pair<FrameContent, std::shared_ptr<const std::string>>> encodings;
  for (auto& [out, peer] : peers_) {
    const FrameContent content = geometry_.needed(peer.revision, peer.colours);
    auto it = std::find_if(encodings.begin(), encodings.end(),
                           [&](const auto& e) { return e.first == content; });
    if (it == encodings.end()) {
      std::shared_ptr<std::string> buffer = free_frame_buffer();
      geometry_.encode(content, *buffer);
      it = encodings.emplace(encodings.end(), content, std::move(buffer));
    }
    peer.revision = geometry_.topology_revision();
    peer.colours = geometry_.colour_revision();
    out->binary(it->second, content);
  }
}

// A buffer no page's queue holds any more (only the pool does): written over, so neither its
// memory nor its pages are new each frame. Frames wait in at most three per page.
std::shared_ptr<std::string> StudioSession::free_frame_buffer() {
  for (const auto& b : frame_buffers_)
    if (b.use_count() == 1) return b;
  auto fresh = std::make_shared<std::string>();
  if (frame_buffers_.size() < kFrameBufferPool) frame_buffers_.push_back(fresh);
  return fresh;
}

}  // namespace morphomap::host::studio
