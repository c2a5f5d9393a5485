#include "morphomap/host/engine.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>

#include <nlohmann/json.hpp>

#include "morphomap/host/checkpoint.hpp"
#include "morphomap/io/write_atomically.hpp"
#include "morphomap/topology/traversal.hpp"
#include "process_line/line_cursor.hpp"

namespace morphomap::host {

Engine::Engine(const Model& model, RunOptions options)
    : model_(model),
      options_(std::move(options)),
      first_frame_(options_.first.value_or(model.first_frame)),
      last_frame_(options_.last.value_or(model.last_frame)),
      next_frame_(first_frame_) {
  if (options_.frame_step < 1) throw std::invalid_argument("the frame step must be at least 1");
  if (last_frame_ < first_frame_)
    throw std::invalid_argument("frames " + std::to_string(first_frame_) + ":" +
                                std::to_string(last_frame_) +
                                ": the last frame is before the first");
  state_.frame = {first_frame_, last_frame_, first_frame_, model.frame_rate};
  state_.output_dir = options_.output_dir;
  state_.motion = model.motion;
  state_.input_files = model.inputs;
  std::filesystem::create_directories(options_.output_dir);
  if (options_.background_writes)
    state_.writer = std::make_shared<BackgroundWriter>(options_.max_pending_write_bytes);
  for (const auto& [name, inst] : model_.instances) {
    auto step = std::make_unique<LineStep>();
    step->instance = &inst;
    step->pack = inst.component.pack;
    try {
      step->component = inst.component.entry->create();
    } catch (const std::exception& e) {
      throw RunError(
          model.first_frame, name,
          "component '" + name + "' (" + inst.type + ") could not be created: " + e.what());
    }
    const ComponentEntry& entry = *inst.component.entry;
    step->outlets = entry.make_outlets();
    step->inlet_defaults = entry.make_inlet_defaults();
    if (step->outlets.size() != entry.spec.outlets.size() ||
        step->inlet_defaults.size() != entry.spec.inlets.size())
      throw RunError(
          model.first_frame, name,
          "component '" + name + "' (" + inst.type +
              "): its pack gives port values that do not match its spec; rebuild the pack");
    steps_.push_back(std::move(step));
  }
  lines_ = std::make_unique<const ProcessLines>(model_, steps_);
  cursor_ = std::make_unique<LineCursor>(*lines_, options_.max_steps_per_line);
  for (auto& step : steps_) {
    const Instance& inst = *step->instance;
    step->inlets.assign(inst.inputs.size(), nullptr);
    for (std::size_t i = 0; i < inst.inputs.size(); ++i) {
      if (!inst.inputs[i]) {
        step->inlets[i] = &step->inlet_defaults[i];
        continue;
      }
      for (const auto& from : steps_)
        if (from->instance->name == inst.inputs[i]->instance)
          step->inlets[i] = &from->outlets[inst.inputs[i]->outlet];
    }
  }
  mark_required_outlets();
  if (options_.checkpoint_every < 0)
    throw std::invalid_argument("checkpoint_every must be 0 (never) or more");
  if (options_.checkpoint_every > 0) check_checkpointable(snapshot());
  check_frames_in_motion();  // a motion file: before the initial lines, which may take long
  settle();                  // the cursor on the first component (empty lines skipped)
}

void Engine::check_frames_in_motion() const {
  if (!state_.motion) return;
  const auto count = static_cast<long long>(state_.motion->frames());
  if (last_frame_ < count) return;
  const std::string last = std::to_string(count - 1),
                    has = "the motion has " + std::to_string(count) + " frames, 0 to " + last;
  if (!options_.last)
    throw ModelError(model_.file.string(),
                     {{"/frames/last", "frame " + std::to_string(last_frame_) +
                                           " is past the motion's last frame (" + has +
                                           "): make \"last\" at most " + last}});
  throw FrameRangeError("frames " + std::to_string(first_frame_) + ":" +
                        std::to_string(last_frame_) + " go past the motion's last frame: " + has +
                        "; run at most to frame " + last + " (--frames " +
                        std::to_string(std::min(first_frame_, count - 1)) + ":" + last + ")");
}

Engine::~Engine() {
  // the state and the components go first, their packs (held by the steps) last
  state_ = State{};
  for (auto& s : steps_) s->component.reset();
}

void Engine::run_component() {
  LineStep& s = cursor_->step();
  const std::string& name = s.instance->name;
  cursor_->count_run(state_.frame.current);
  last_run_ = &s;
  if (s.bypassed) {
    cursor_->next();
    return;
  }
  const auto start = std::chrono::steady_clock::now();
  Context context(name, s.instance->component.entry->spec, s.instance->params, state_, s.inlets,
                  s.outlets, s.outlets_required);
  try {
    s.component->process(context);
  } catch (const std::exception& e) {
    throw RunError(state_.frame.current, name,
                   "frame " + std::to_string(state_.frame.current) + ", line " + cursor_->line() +
                       ", component '" + name + "' (" + s.instance->type + "): " + e.what(),
                   dynamic_cast<const InputMismatchError*>(&e) != nullptr);
  }
  if (options_.check && state_.gmap &&
      s.instance->component.entry->spec.family == Family::topological_modifier) {
    const Validity v = state_.gmap->validate();
    if (!v.ok)
      throw RunError(state_.frame.current, name,
                     "frame " + std::to_string(state_.frame.current) + ", line " + cursor_->line() +
                         ", component '" + name + "' (" + s.instance->type +
                         ") left a broken G-map: rule " + v.rule + ": " + v.message);
  }
  if (state_.writer && state_.writer->failed()) finish_writes();  // throws, naming the file
  if (const auto& jump = context.jump_request())
    cursor_->jump(*jump, state_.frame.current);
  else
    cursor_->next();
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  line_ms_ += ms;
  ++s.runs_open;
  s.ms_open += ms;
  ++s.stats.runs_total;
  s.stats.ms_total += ms;
}

Engine::Settled Engine::settle() {
  Settled settled = Settled::none;
  for (;;) {
    if (cursor_->phase() == LinePhase::frames && !frame_open_) return settled;
    if (cursor_->on_step()) return settled;
    if (cursor_->in_phase()) {  // the line has ended
      if (!cursor_->line_steps().empty()) {
        settled = Settled::line;
        ++lines_ended_;
      }
      if (cursor_->phase() == LinePhase::frames)
        record_.line_ms.emplace_back(cursor_->line(), line_ms_);
      cursor_->next_line();
      line_ms_ = 0.0;
      continue;
    }
    const bool initial = cursor_->phase() == LinePhase::initial;
    cursor_->end_phase();
    if (initial) {
      check_frames_in_motion();  // a motion an initial line made
      return settled;
    }
    close_frame();
    return Settled::frame;
  }
}

void Engine::open_frame() {
  state_.frame.current = next_frame_;
  record_ = FrameRecord{};
  record_.frame = next_frame_;
  before_ = state_.gmap ? state_.gmap->events() : TopologyEvents{};
  frame_open_ = true;
  for (auto& s : steps_) {  // what the initial lines ran counts in the totals only
    s->runs_open = 0;
    s->ms_open = 0.0;
  }
}

void Engine::close_frame() {
  if (state_.gmap) {
    record_.darts = state_.gmap->dart_count();
    record_.cells = census_.count(*state_.gmap);
    const TopologyEvents& after = state_.gmap->events();
    record_.events = {after.sews - before_.sews, after.unsews - before_.unsews,
                      after.removed_darts - before_.removed_darts};
  }
  if (options_.log) {
    *options_.log << "frame " << record_.frame << ": " << record_.darts << " darts";
    if (!record_.cells.empty())
      *options_.log << ", " << record_.cells.back() << " connected components";
    *options_.log << "\n";
  }
  for (auto& s : steps_) {
    s->stats.runs_frame = s->runs_open;
    s->stats.ms_frame = s->ms_open;
  }
  records_.push_back(std::move(record_));
  record_ = FrameRecord{};
  next_frame_ += options_.frame_step;
  frame_open_ = false;
  if (options_.checkpoint_every > 0 && next_frame_ <= last_frame_ &&
      static_cast<long long>(records_.size()) % options_.checkpoint_every == 0)
    write_checkpoint();
}

bool Engine::advance(Granularity granularity) {
  stepped_ = true;
  for (;;) {
    if (cursor_->phase() == LinePhase::frames && !frame_open_) {
      if (next_frame_ > last_frame_) return false;
      open_frame();
      if (settle() == Settled::frame) return true;  // a frame with no component
    }
    run_component();
    const Settled settled = settle();
    if (granularity == Granularity::component) return true;
    if (granularity == Granularity::line && settled != Settled::none) return true;
    if (settled == Settled::frame) return true;
  }
}

const PortSlot& Engine::outlet(const std::string& instance, const std::string& outlet) const {
  for (const auto& s : steps_) {
    if (s->instance->name != instance) continue;
    const auto& outlets = s->instance->component.entry->spec.outlets;
    for (std::size_t i = 0; i < outlets.size(); ++i) {
      if (outlets[i].name != outlet) continue;
      if (!s->outlets_required.empty() && !s->outlets_required[i])
        throw std::logic_error("outlet '" + instance + "." + outlet +
                               "' is not computed in this run: no inlet is wired to it; name it in "
                               "RunOptions::read_outlets to read it");
      return s->outlets[i];
    }
    throw std::out_of_range(s->instance->type + " has no outlet '" + outlet + "'");
  }
  throw std::out_of_range("no component instance '" + instance + "'");
}

// With compute_unread_outlets off, an outlet is required when an inlet is wired to it or the
// caller named it; everything else may be skipped by its component.
void Engine::mark_required_outlets() {
  if (options_.compute_unread_outlets) return;
  for (auto& s : steps_) s->outlets_required.assign(s->outlets.size(), 0);
  for (auto& s : steps_)
    for (const PortSlot* in : s->inlets)
      for (auto& from : steps_)
        for (std::size_t i = 0; i < from->outlets.size(); ++i)
          if (in == &from->outlets[i]) from->outlets_required[i] = 1;
  for (const std::string& name : options_.read_outlets) {
    const auto dot = name.find('.');
    bool found = false;
    for (auto& s : steps_) {
      if (dot == std::string::npos || s->instance->name != name.substr(0, dot)) continue;
      const auto& outlets = s->instance->component.entry->spec.outlets;
      for (std::size_t i = 0; i < outlets.size(); ++i)
        if (outlets[i].name == name.substr(dot + 1)) {
          s->outlets_required[i] = 1;
          found = true;
        }
    }
    if (!found)
      throw std::invalid_argument("read_outlets: '" + name +
                                  "' names no outlet of the model; give instance.outlet");
  }
}

void Engine::initialise() {
  while (cursor_->phase() == LinePhase::initial) advance(Granularity::line);
}

bool Engine::step() {
  return advance(Granularity::frame);
}
bool Engine::step_line() {
  return advance(Granularity::line);
}
bool Engine::step_component() {
  return advance(Granularity::component);
}

bool Engine::begin_frame() {
  if (cursor_->phase() != LinePhase::frames || frame_open_ || next_frame_ > last_frame_)
    return false;
  stepped_ = true;
  open_frame();
  settle();  // the cursor on the first component; a frame with no component closes at once
  return true;
}

EnginePosition Engine::position() const {
  EnginePosition p;
  p.initialised = cursor_->phase() == LinePhase::frames;
  p.done = p.initialised && !frame_open_ && next_frame_ > last_frame_;
  p.frame = frame_open_ ? state_.frame.current : next_frame_;
  if (!p.initialised || frame_open_) {
    p.line = cursor_->line();
    p.index = cursor_->pc();
    p.instance = cursor_->step().instance->name;
  }
  return p;
}

std::map<std::string, InstanceStats> Engine::instance_stats() const {
  std::map<std::string, InstanceStats> out;
  for (const auto& s : steps_) out[s->instance->name] = s->stats;
  return out;
}

void Engine::set_bypassed(const std::string& instance, bool bypassed) {
  for (auto& s : steps_) {
    if (s->instance->name != instance) continue;
    const ComponentEntry& entry = *s->instance->component.entry;
    if (entry.spec.family == Family::control_flow)
      throw std::invalid_argument("'" + instance + "' (" + s->instance->type +
                                  ") is a control-flow step: bypassing it would change where its "
                                  "line goes; bypass the components it guards instead");
    if (bypassed && !s->bypassed) {
      // assigned one by one: inlets point into the vector, which must not be reallocated
      std::vector<PortSlot> empty = entry.make_outlets();
      for (std::size_t i = 0; i < s->outlets.size() && i < empty.size(); ++i)
        s->outlets[i] = std::move(empty[i]);
    }
    s->bypassed = bypassed;
    return;
  }
  throw std::out_of_range("no component instance '" + instance + "'");
}

bool Engine::bypassed(const std::string& instance) const {
  for (const auto& s : steps_)
    if (s->instance->name == instance) return s->bypassed;
  return false;
}

const std::string& Engine::last_instance() const {
  static const std::string kNone;
  return last_run_ ? last_run_->instance->name : kNone;
}

MapStatistics Engine::map_statistics() const {
  MapStatistics m;
  if (!state_.gmap) return m;
  m.darts = state_.gmap->dart_count();
  m.cells = cell_counts(*state_.gmap);
  return m;
}

void Engine::run(const std::function<void(const FrameRecord&)>& on_frame) {
  try {
    while (step())
      if (on_frame) on_frame(records_.back());
    finish_writes();  // every file on disk before the run says "ok"
  } catch (const RunError& e) {
    fail_run(&e);
  } catch (...) {
    fail_run(nullptr);
  }
  write_run_report("ok");
  // a finished run leaves the same files as one made without checkpoints
  if (options_.checkpoint_every > 0) std::filesystem::remove(options_.output_dir / kCheckpointFile);
}

void Engine::finish_writes() {
  if (!state_.writer) return;
  if (const auto failure = state_.writer->finish()) throw write_failure_error(*failure);
}

RunError Engine::write_failure_error(const WriteFailure& failure) {
  std::string type;
  for (const auto& s : steps_)
    if (s->instance->name == failure.instance) type = " (" + s->instance->type + ")";
  std::erase_if(records_, [&](const FrameRecord& r) { return r.frame >= failure.frame; });
  return RunError(failure.frame, failure.instance,
                  "frame " + std::to_string(failure.frame) + ", component '" + failure.instance +
                      "'" + type +
                      ": its file was not written (background writer): " + failure.message);
}

void Engine::fail_run(const RunError* error) {
  // the files queued before the failure are of whole frames: they reach the disk first
  const auto write_failure = state_.writer ? state_.writer->finish() : std::nullopt;
  if (write_failure && (!error || write_failure->frame <= error->frame())) {
    const RunError first = write_failure_error(*write_failure);
    write_run_report("failed", &first);
    throw first;
  }
  write_run_report("failed", error);
  throw;  // the exception run() is handling
}

void Engine::write_run_report(const std::string& status, const RunError* failure) const {
  if (state_.writer) state_.writer->finish();  // run.json is final after every frame file
  nlohmann::ordered_json report;
  report["morphomap"] = kVersionString;
  report["model"] = model_.file.string();
  report["model_hash"] = model_.hash;
  report["status"] = status;
  if (failure)  // every frame before this one is whole, in "frames" and in the output files
    report["failure"] = {{"frame", failure->frame()},
                         {"component", failure->instance()},
                         {"message", failure->what()}};
  report["first_frame"] = first_frame_;
  report["last_frame"] = last_frame_;
  report["frame_step"] = options_.frame_step;
  if (state_.motion) {  // where frame 0 is in the tool the motion came from (Blender: frame 1)
    const MotionInfo& m = state_.motion->info();
    report["motion"] = {{"frame_rate", m.frame_rate},
                        {"start_time", m.start_time},
                        {"start_frame", std::llround(m.start_time * m.frame_rate)}};
  }
  for (const auto& name : model_.packs)
    for (const auto& s : steps_)
      if (s->pack->name() == name) {
        report["packs"][name] = s->pack->version();
        break;
      }
  for (const auto& l : model_.library_lines)  // which version of which entry each line ran
    report["library"][l.line] = {{"entry", l.entry}, {"version", l.version}, {"hash", l.hash}};
  auto& frames = report["frames"];
  frames = nlohmann::ordered_json::array();
  for (const auto& r : records_) {
    nlohmann::ordered_json f;
    f["frame"] = r.frame;
    f["darts"] = r.darts;
    f["cells"] = r.cells;  // per dimension 0..n, then connected components
    f["events"] = {{"sews", r.events.sews},
                   {"unsews", r.events.unsews},
                   {"removed_darts", r.events.removed_darts}};
    for (const auto& [line, ms] : r.line_ms) f["ms"][line] = ms;
    frames.push_back(std::move(f));
  }
  write_atomically(options_.output_dir / "run.json", report.dump(2) + "\n");
}

}  // namespace morphomap::host
