// Checkpoints: the whole state of a run between two frames, in one file written atomically, and
// the resume that continues from it. Format and decisions:
// docs/design/0007-checkpoint-and-resume.md.
#include <algorithm>
#include <fstream>
#include <optional>
#include <set>
#include <span>
#include <sstream>

#include "morphomap/clusters/clusters_archive.hpp"
#include "morphomap/host/checkpoint.hpp"
#include "morphomap/io/write_atomically.hpp"
#include "morphomap/topology/serialize.hpp"
#include "port_archive.hpp"

namespace morphomap::host {

namespace fs = std::filesystem;

namespace {

constexpr char kMagic[8] = {'M', 'O', 'R', 'P', 'H', 'O', 'C', 'K'};
constexpr std::uint32_t kFormatVersion = 1;

void write_header(const CheckpointHeader& h, StateWriter& w) {
  w.write(h.model_file.string());
  w.write(h.model_hash);
  w.write(static_cast<std::uint64_t>(h.param_overrides.size()));
  for (const auto& [key, value] : h.param_overrides) {
    w.write(key);
    w.write(value);
  }
  w.write(static_cast<std::uint64_t>(h.input_overrides.size()));
  for (const auto& [name, file] : h.input_overrides) {
    w.write(name);
    w.write(file.string());
  }
  w.write(h.first_frame);
  w.write(h.last_frame);
  w.write(h.frame_step);
  w.write(h.check);
  w.write(h.max_steps_per_line);
  w.write(h.checkpoint_every);
  w.write(h.next_frame);
}

CheckpointHeader read_header(StateReader& r) {
  CheckpointHeader h;
  h.model_file = r.read<std::string>();
  r.read(h.model_hash);
  const auto sets = r.read<std::uint64_t>();
  for (std::uint64_t i = 0; i < sets && !r.at_end(); ++i) {
    auto key = r.read<std::string>();
    h.param_overrides.emplace_back(std::move(key), r.read<std::string>());
  }
  const auto inputs = r.read<std::uint64_t>();
  for (std::uint64_t i = 0; i < inputs && !r.at_end(); ++i) {
    auto name = r.read<std::string>();
    h.input_overrides[name] = r.read<std::string>();
  }
  r.read(h.first_frame);
  r.read(h.last_frame);
  r.read(h.frame_step);
  r.read(h.check);
  r.read(h.max_steps_per_line);
  r.read(h.checkpoint_every);
  r.read(h.next_frame);
  return h;
}

std::string read_file(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in)
    throw CheckpointError(
        "cannot read " + file.string() +
        ": expected the checkpoint of a run made with --checkpoint-every in this directory");
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return bytes.str();
}

/// Reads the magic, the version and the header; the reader is left on what follows.
CheckpointHeader open_checkpoint(StateReader& r) {
  char magic[8];
  for (char& c : magic) r.read(c);
  if (!std::equal(std::begin(magic), std::end(magic), std::begin(kMagic)))
    throw CheckpointError(r.source() +
                          ": not a MorphoMap checkpoint (expected the bytes MORPHOCK first)");
  const auto version = r.read<std::uint32_t>();
  if (version != kFormatVersion)
    throw CheckpointError(r.source() + ": checkpoint format " + std::to_string(version) +
                          ", this morphomap reads " + std::to_string(kFormatVersion) +
                          " only: resume it with the version that wrote it");
  return read_header(r);
}

void write_record(const FrameRecord& f, StateWriter& w) {
  w.write(f.frame);
  w.write(static_cast<std::uint64_t>(f.darts));
  w.write(f.cells);
  w.write(static_cast<std::uint64_t>(f.line_ms.size()));
  for (const auto& [line, ms] : f.line_ms) {
    w.write(line);
    w.write(ms);
  }
  w.write(f.events.sews);
  w.write(f.events.unsews);
  w.write(f.events.removed_darts);
}

FrameRecord read_record(StateReader& r) {
  FrameRecord f;
  r.read(f.frame);
  f.darts = static_cast<std::size_t>(r.read<std::uint64_t>());
  r.read(f.cells);
  const auto lines = r.read<std::uint64_t>();
  for (std::uint64_t i = 0; i < lines && !r.at_end(); ++i) {
    auto line = r.read<std::string>();
    f.line_ms.emplace_back(std::move(line), r.read<double>());
  }
  r.read(f.events.sews);
  r.read(f.events.unsews);
  r.read(f.events.removed_darts);
  return f;
}

/// Every regular file under `dir`, relative, sorted; the checkpoint and its temporary excluded.
std::vector<std::string> output_files(const fs::path& dir) {
  std::vector<std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (!e.is_regular_file()) continue;
    const std::string name = fs::relative(e.path(), dir).generic_string();
    if (name == kCheckpointFile || name == std::string(kCheckpointFile) + ".tmp") continue;
    files.push_back(name);
  }
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace

CheckpointHeader read_checkpoint_header(const fs::path& run_dir) {
  const fs::path file = run_dir / kCheckpointFile;
  const std::string bytes = read_file(file);
  StateReader r(bytes, file.string());
  try {
    return open_checkpoint(r);
  } catch (const SerializationError& e) {
    throw CheckpointError(e.what());
  }
}

RunOptions resume_options(const CheckpointHeader& header, const fs::path& run_dir) {
  RunOptions options(run_dir);
  options.first = header.first_frame;
  options.last = header.last_frame;
  options.frame_step = header.frame_step;
  options.check = header.check;
  options.max_steps_per_line = header.max_steps_per_line;
  options.checkpoint_every = header.checkpoint_every;
  options.param_overrides = header.param_overrides;
  options.input_overrides = header.input_overrides;
  return options;
}

void check_checkpointable(const EngineSnapshot& run) {
  for (std::size_t i = 0; i < run.instance_count(); ++i) {
    const InstanceSnapshot s = run.instance(i);
    const Instance& inst = s.instance;
    if (s.component.persistence() == Persistence::undeclared)
      throw CheckpointError(
          "component '" + inst.name + "' (" + inst.type +
          ") keeps members between frames and does not say how to checkpoint them: its class "
          "needs save_state and load_state overrides, or `static constexpr Persistence "
          "persistence_kind = Persistence::stateless;` if a fresh instance behaves the same "
          "(docs/components/writing-a-component.md, Persistence). Run without "
          "--checkpoint-every meanwhile");
    const auto& outlets = inst.component.entry->spec.outlets;
    for (std::size_t o = 0; o < outlets.size(); ++o)
      if (!port_type_has_archive(s.outlets[o].type))
        throw CheckpointError("outlet '" + inst.name + "." + outlets[o].name +
                              "' has the pack-defined port type '" + s.outlets[o].type +
                              "', which checkpoints cannot hold (only the built-in port types of "
                              "component/ports.hpp): run without --checkpoint-every");
  }
}

namespace {

CheckpointHeader header_of(const EngineSnapshot& run) {
  const RunOptions& options = run.options();
  CheckpointHeader h;
  h.model_file = run.model().file;
  h.model_hash = run.model().hash;
  h.param_overrides = options.param_overrides;
  h.input_overrides = options.input_overrides;
  h.first_frame = run.first_frame();
  h.last_frame = run.last_frame();
  h.frame_step = options.frame_step;
  h.check = options.check;
  h.max_steps_per_line = options.max_steps_per_line;
  h.checkpoint_every = options.checkpoint_every;
  h.next_frame = run.next_frame();
  return h;
}

void write_map(const EngineSnapshot& run, StateWriter& w) {
  const std::optional<GMap>& map = run.state().gmap;
  w.write(map.has_value());
  if (!map) return;
  for (unsigned dim = 0; dim <= map->dimension() + 1; ++dim) {
    const unsigned level = dim <= map->dimension() ? dim : kDartLevel;
    for (const auto* column : map->columns(level))
      if (column->merge_policy() == MergePolicy::custom)
        throw CheckpointError(
            "frame " + std::to_string(run.records().back().frame) + ": the map's attribute '" +
            column->name() +
            "' merges with a custom function, which is code and cannot be checkpointed: run "
            "without --checkpoint-every, or give the column a built-in merge policy");
  }
  std::ostringstream map_bytes;
  GMapSerializer::save(*map, map_bytes);
  w.write_block(map_bytes.str());
}

void write_instance(const InstanceSnapshot& s, StateWriter& w) {
  w.write(s.instance.name);
  w.write(s.instance.type);
  w.write(static_cast<std::uint64_t>(s.outlets.size()));
  for (const auto& slot : s.outlets) {
    w.write(slot.type);
    StateWriter value;
    save_port_value(slot, value);
    w.write_block(value.bytes());
  }
  w.write(s.component.persistence());
  StateWriter state;
  if (s.component.persistence() == Persistence::saved) s.component.save_state(state);
  w.write_block(state.bytes());
}

}  // namespace

void write_checkpoint(const EngineSnapshot& run) {
  if (!run.between_frames())
    throw CheckpointError(
        "a checkpoint is written between frames only (the engine is inside frame " +
        std::to_string(run.state().frame.current) + ")");
  check_checkpointable(run);
  StateWriter w;
  for (const char c : kMagic) w.write(c);
  w.write(kFormatVersion);
  write_header(header_of(run), w);

  w.write(static_cast<std::uint64_t>(run.records().size()));
  for (const auto& r : run.records()) write_record(r, w);
  write_map(run, w);
  ClustersArchive::save(run.state().clusters, w);

  w.write(static_cast<std::uint64_t>(run.instance_count()));
  for (std::size_t i = 0; i < run.instance_count(); ++i) write_instance(run.instance(i), w);
  const fs::path& dir = run.options().output_dir;
  w.write(output_files(dir));
  try {
    write_atomically(dir / kCheckpointFile, w.bytes());
  } catch (const WriteError& e) {
    throw CheckpointError(e.what());
  }
}

namespace {

/// A checkpoint resumes only the run that wrote it: the same model and overrides, the same frames.
void check_same_run(const CheckpointHeader& h, const std::string& file,
                    const std::string& model_hash, long long first_frame, long long last_frame,
                    long long frame_step) {
  if (h.model_hash != model_hash)
    throw CheckpointError(file +
                          " was written by a run of another model or other --set values (hash " +
                          h.model_hash + ", this model has " + model_hash +
                          "): resume with the model and options of that run");
  if (h.first_frame != first_frame || h.last_frame != last_frame || h.frame_step != frame_step)
    throw CheckpointError(file + " is of a run over frames " + std::to_string(h.first_frame) + ":" +
                          std::to_string(h.last_frame) + ":" + std::to_string(h.frame_step) +
                          ", not the frames asked for now: resume without --frames");
}

std::vector<FrameRecord> read_records(StateReader& r) {
  std::vector<FrameRecord> records;
  const auto count = r.read<std::uint64_t>();
  for (std::uint64_t i = 0; i < count; ++i) records.push_back(read_record(r));
  return records;
}

std::optional<GMap> read_map(StateReader& r, const std::string& file) {
  if (!r.read<bool>()) return std::nullopt;
  const auto map_bytes = r.read_block();
  return GMapSerializer::load(map_bytes, file + " (the map)");
}

/// The outlets a component had at the checkpoint, one value each, of the types its spec has now.
void restore_outlets(StateReader& r, std::span<PortSlot> outlets, const std::string& file,
                     const std::string& name) {
  const auto count = r.read<std::uint64_t>();
  if (count != outlets.size())
    throw CheckpointError(file + ": component '" + name + "' saved " + std::to_string(count) +
                          " outlets, its spec now has " + std::to_string(outlets.size()) +
                          ": the pack changed since the checkpoint");
  for (auto& slot : outlets) {
    const auto slot_type = r.read<std::string>();
    if (slot_type != slot.type)
      throw CheckpointError(file + ": an outlet of '" + name + "' saved as '" + slot_type +
                            "' is now '" + slot.type + "': the pack changed since the checkpoint");
    StateReader value(r.read_block(), file + " (an outlet of '" + name + "')");
    load_port_value(slot, value);
  }
}

/// What a component saved of itself, loaded back by it, which must read all of it.
void restore_component_state(StateReader& r, Component& component, const std::string& file,
                             const std::string& name, const std::string& type) {
  const auto persistence = r.read<Persistence>();
  StateReader state(r.read_block(), file + " (the state of '" + name + "')");
  if (persistence != component.persistence())
    throw CheckpointError(file + ": component '" + name +
                          "' saved its state another way than its pack now does: the pack "
                          "changed since the checkpoint");
  if (persistence != Persistence::saved) return;
  try {
    component.load_state(state);
  } catch (const std::exception& e) {
    throw CheckpointError("component '" + name + "' (" + type +
                          ") could not load its state: " + e.what());
  }
  if (!state.at_end())
    throw CheckpointError(
        "component '" + name + "' (" + type + ") read " + std::to_string(state.offset()) +
        " of the " + std::to_string(state.size()) +
        " bytes it saved: its load_state does not read what its save_state writes");
}

/// Files made after the checkpoint come from frames that run again; a file half-written when the
/// run was killed must not survive them.
void remove_files_not_listed(const fs::path& dir, const std::vector<std::string>& listed) {
  const std::set<std::string> keep(listed.begin(), listed.end());
  for (const auto& name : output_files(dir))
    if (!keep.count(name)) fs::remove(dir / name);
}

/// The next frame and the records saved must be those of a run over these frames.
void check_next_frame(const CheckpointHeader& h, std::size_t records, const std::string& file,
                      long long first_frame, long long last_frame, long long frame_step) {
  if (h.next_frame < first_frame || (h.next_frame - first_frame) % frame_step != 0 ||
      static_cast<long long>(records) != (h.next_frame - first_frame) / frame_step)
    throw CheckpointError(file + ": its next frame " + std::to_string(h.next_frame) + " and its " +
                          std::to_string(records) + " frame records do not fit frames " +
                          std::to_string(first_frame) + ":" + std::to_string(last_frame) + ":" +
                          std::to_string(frame_step));
}

/// Each instance's outlets and own state, matched by name: the model's instances are the same
/// ones, in the same order, as when the checkpoint was written.
void restore_instances(StateReader& r, const std::string& where, EngineRestore& into) {
  const auto steps = r.read<std::uint64_t>();
  if (steps != into.instance_count())
    throw CheckpointError(where + " holds " + std::to_string(steps) +
                          " component instances, the model " +
                          std::to_string(into.instance_count()));
  for (std::uint64_t i = 0; i < steps; ++i) {
    const auto name = r.read<std::string>();
    const auto type = r.read<std::string>();
    std::size_t at = 0;
    while (at < into.instance_count() && into.instance(at).instance.name != name) ++at;
    if (at == into.instance_count() || into.instance(at).instance.type != type)
      throw CheckpointError(where + " holds component '" + name + "' (" + type +
                            "), which this model does not have");
    const InstanceRestore s = into.instance(at);
    restore_outlets(r, s.outlets, where, name);
    restore_component_state(r, s.component, where, name, type);
  }
}

/// What follows the header, into an engine whose initial lines have run again.
void restore_run(StateReader& r, const CheckpointHeader& h, const EngineSnapshot& run,
                 EngineRestore& into) {
  const std::string& where = r.source();
  std::vector<FrameRecord> records = read_records(r);
  into.map() = read_map(r, where);
  ClustersArchive::load(into.clusters(), r);
  restore_instances(r, where, into);
  const auto listed = r.read<std::vector<std::string>>();
  if (!r.at_end())
    throw CheckpointError(where + ": unexpected bytes after the end of the checkpoint");
  remove_files_not_listed(run.options().output_dir, listed);

  check_next_frame(h, records.size(), where, run.first_frame(), run.last_frame(),
                   run.options().frame_step);
  into.continue_at(std::move(records), h.next_frame);
}

}  // namespace

void resume_from_checkpoint(Engine& engine) {
  const EngineSnapshot run = engine.snapshot();
  if (run.stepped()) throw CheckpointError("resume() must come before any step of the engine");
  const fs::path file = run.options().output_dir / kCheckpointFile;
  const std::string where = file.string();
  const std::string bytes = read_file(file);
  StateReader r(bytes, where);
  try {
    const CheckpointHeader h = open_checkpoint(r);
    check_same_run(h, where, run.model().hash, run.first_frame(), run.last_frame(),
                   run.options().frame_step);
    engine.restore([&](EngineRestore& into) { restore_run(r, h, run, into); });
  } catch (const SerializationError& e) {
    throw CheckpointError(std::string("cannot resume: ") + e.what());
  }
}

}  // namespace morphomap::host
