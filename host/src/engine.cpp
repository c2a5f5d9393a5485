#include "morphomap/host/engine.hpp"

#include <algorithm>
#include <fstream>

#include <nlohmann/json.hpp>

#include "morphomap/topology/traversal.hpp"

namespace morphomap::host {

/// A created component instance; it holds its pack so the library outlives the component.
struct Engine::Step {
  const Instance* instance;
  std::shared_ptr<const LoadedPack> pack;
  std::unique_ptr<Component> component;
  std::vector<PortSlot> outlets;         // created once; inlets point into them, so never resized
  std::vector<PortSlot> inlet_defaults;  // what an unwired optional inlet reads
  std::vector<const PortSlot*> inlets;
};

Engine::Engine(const Model& model, RunOptions options)
    : model_(model),
      options_(std::move(options)),
      first_frame_(options_.first.value_or(model.first_frame)),
      last_frame_(options_.last.value_or(model.last_frame)),
      next_frame_(first_frame_) {
  if (options_.frame_step < 1) throw std::invalid_argument("the frame step must be at least 1");
  if (last_frame_ < first_frame_)
    throw std::invalid_argument("frames " + std::to_string(first_frame_) + ":" + std::to_string(last_frame_) +
                                ": the last frame is before the first");
  state_.frame = {first_frame_, last_frame_, first_frame_, model.frame_rate};
  state_.output_dir = options_.output_dir;
  state_.motion = model.motion;
  state_.input_files = model.inputs;
  std::filesystem::create_directories(options_.output_dir);
  for (const auto& [name, inst] : model_.instances) {
    auto step = std::make_unique<Step>();
    step->instance = &inst;
    step->pack = inst.component.pack;
    try {
      step->component = inst.component.entry->create();
    } catch (const std::exception& e) {
      throw RunError(model.first_frame, name, "component '" + name + "' (" + inst.type + ") could not be created: " + e.what());
    }
    const ComponentEntry& entry = *inst.component.entry;
    step->outlets = entry.make_outlets();
    step->inlet_defaults = entry.make_inlet_defaults();
    if (step->outlets.size() != entry.spec.outlets.size() || step->inlet_defaults.size() != entry.spec.inlets.size())
      throw RunError(model.first_frame, name, "component '" + name + "' (" + inst.type +
                                                  "): its pack gives port values that do not match its spec; rebuild the pack");
    steps_.push_back(std::move(step));
  }
  for (const auto& [line, names] : model_.lines)
    for (const auto& name : names)
      for (const auto& step : steps_)
        if (step->instance->name == name) line_steps_[line].push_back(step.get());
  for (auto& step : steps_) {
    const Instance& inst = *step->instance;
    step->inlets.assign(inst.inputs.size(), nullptr);
    for (std::size_t i = 0; i < inst.inputs.size(); ++i) {
      if (!inst.inputs[i]) {
        step->inlets[i] = &step->inlet_defaults[i];
        continue;
      }
      for (const auto& from : steps_)
        if (from->instance->name == inst.inputs[i]->instance) step->inlets[i] = &from->outlets[inst.inputs[i]->outlet];
    }
  }
}

Engine::~Engine() {
  // the state and the components go first, their packs (held by the steps) last
  state_ = State{};
  for (auto& s : steps_) s->component.reset();
}

double Engine::run_line(const std::string& line) {
  const auto it = line_steps_.find(line);
  if (it == line_steps_.end()) return 0.0;
  const auto start = std::chrono::steady_clock::now();
  const std::vector<Step*>& steps = it->second;
  std::uint64_t executed = 0;
  const Step* last_jump = nullptr;
  for (std::size_t pc = 0; pc < steps.size();) {
    Step& s = *steps[pc];
    const std::string& name = s.instance->name;
    if (++executed > options_.max_steps_per_line)
      throw RunError(state_.frame.current, last_jump ? last_jump->instance->name : name,
                     "frame " + std::to_string(state_.frame.current) + ", line " + line + ": ran " +
                         std::to_string(options_.max_steps_per_line) +
                         " steps without reaching its end, a loop that never ends? The last jump was made by '" +
                         (last_jump ? last_jump->instance->name : std::string("none")) +
                         "'. Check its condition, or raise the bound with --max-steps");
    Context context(name, s.instance->component.entry->spec, s.instance->params, state_, s.inlets, s.outlets);
    try {
      s.component->process(context);
    } catch (const std::exception& e) {
      throw RunError(state_.frame.current, name,
                     "frame " + std::to_string(state_.frame.current) + ", line " + line + ", component '" + name +
                         "' (" + s.instance->type + "): " + e.what());
    }
    if (options_.check && state_.gmap && s.instance->component.entry->spec.family == Family::topological_modifier) {
      const Validity v = state_.gmap->validate();
      if (!v.ok)
        throw RunError(state_.frame.current, name,
                       "frame " + std::to_string(state_.frame.current) + ", line " + line + ", component '" + name +
                           "' (" + s.instance->type + ") left a broken G-map: rule " + v.rule + ": " + v.message);
    }
    if (const auto& jump = context.jump_request()) {
      const long long target = static_cast<long long>(pc) + *jump;
      if (target < 0 || target > static_cast<long long>(steps.size()))
        throw RunError(state_.frame.current, name,
                       "frame " + std::to_string(state_.frame.current) + ", line " + line + ", component '" + name +
                           "': a jump of " + std::to_string(*jump) + " from step " + std::to_string(pc) +
                           " leaves the line (it has " + std::to_string(steps.size()) + " steps)");
      pc = static_cast<std::size_t>(target);
      last_jump = &s;
    } else {
      ++pc;
    }
  }
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

const PortSlot& Engine::outlet(const std::string& instance, const std::string& outlet) const {
  for (const auto& s : steps_) {
    if (s->instance->name != instance) continue;
    const auto& outlets = s->instance->component.entry->spec.outlets;
    for (std::size_t i = 0; i < outlets.size(); ++i)
      if (outlets[i].name == outlet) return s->outlets[i];
    throw std::out_of_range(s->instance->type + " has no outlet '" + outlet + "'");
  }
  throw std::out_of_range("no component instance '" + instance + "'");
}

void Engine::initialise() {
  if (initialised_) return;
  for (const auto& line : kInitialLines) run_line(line);
  initialised_ = true;
}

bool Engine::step() {
  initialise();
  if (next_frame_ > last_frame_) return false;
  state_.frame.current = next_frame_;
  FrameRecord record;
  record.frame = next_frame_;
  const TopologyEvents before = state_.gmap ? state_.gmap->events() : TopologyEvents{};
  for (const auto& line : kFrameLines) record.line_ms.emplace_back(line, run_line(line));
  if (state_.gmap) {
    record.darts = state_.gmap->dart_count();
    record.cells = cell_counts(*state_.gmap);
    const TopologyEvents& after = state_.gmap->events();
    record.events = {after.sews - before.sews, after.unsews - before.unsews, after.removed_darts - before.removed_darts};
  }
  if (options_.log) {
    *options_.log << "frame " << record.frame << ": " << record.darts << " darts";
    if (!record.cells.empty()) *options_.log << ", " << record.cells.back() << " connected components";
    *options_.log << "\n";
  }
  records_.push_back(std::move(record));
  next_frame_ += options_.frame_step;
  return true;
}

void Engine::run(const std::function<void(const FrameRecord&)>& on_frame) {
  try {
    while (step())
      if (on_frame) on_frame(records_.back());
  } catch (...) {
    write_run_report("failed");
    throw;
  }
  write_run_report("ok");
}

void Engine::write_run_report(const std::string& status) const {
  nlohmann::ordered_json report;
  report["morphomap"] = kVersionString;
  report["model"] = model_.file.string();
  report["model_hash"] = model_.hash;
  report["status"] = status;
  report["first_frame"] = first_frame_;
  report["last_frame"] = last_frame_;
  report["frame_step"] = options_.frame_step;
  for (const auto& name : model_.packs)
    for (const auto& s : steps_)
      if (s->pack->name() == name) {
        report["packs"][name] = s->pack->version();
        break;
      }
  auto& frames = report["frames"];
  frames = nlohmann::ordered_json::array();
  for (const auto& r : records_) {
    nlohmann::ordered_json f;
    f["frame"] = r.frame;
    f["darts"] = r.darts;
    f["cells"] = r.cells;  // per dimension 0..n, then connected components
    f["events"] = {{"sews", r.events.sews}, {"unsews", r.events.unsews}, {"removed_darts", r.events.removed_darts}};
    for (const auto& [line, ms] : r.line_ms) f["ms"][line] = ms;
    frames.push_back(std::move(f));
  }
  const auto path = options_.output_dir / "run.json";
  const auto tmp = options_.output_dir / "run.json.tmp";
  {
    std::ofstream out(tmp);
    out << report.dump(2) << "\n";
    if (!out) throw std::runtime_error("cannot write " + tmp.string());
  }
  std::filesystem::rename(tmp, path);
}

}  // namespace morphomap::host
