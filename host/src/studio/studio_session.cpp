#include "studio/studio_session.hpp"

#include "morphomap/io/json_depth.hpp"
#include "morphomap/version.hpp"
#include "spec_json.hpp"
#include "studio/model_structure.hpp"
#include "studio/studio_files.hpp"
#include "studio/studio_protocol.hpp"

namespace morphomap::host::studio {

using nlohmann::json;

namespace {

// A model with nothing in it yet: the seven lines, the core pack.
std::string empty_model_text() {
  nlohmann::ordered_json doc;
  doc["morphomap"] = kModelSchemaVersion;
  doc["packs"] = {"core"};
  doc["components"] = nlohmann::ordered_json::object();
  auto& lines = doc["lines"];
  lines = nlohmann::ordered_json::object();
  for (const auto* names : {&kInitialLines, &kFrameLines})
    for (const auto& line : *names) lines[line] = nlohmann::ordered_json::array();
  return doc.dump(2) + "\n";
}

const char* status_name(int status) {
  static const char* const kNames[] = {"idle", "running", "paused", "done", "failed", "invalid"};
  return kNames[status];
}

json problems_json(const std::vector<Diagnostic>& problems) {
  json out = json::array();
  for (const auto& d : problems) out.push_back({{"pointer", d.pointer}, {"message", d.message}});
  return out;
}

}  // namespace

StudioSession::StudioSession(PackRegistry& packs, StudioOptions options)
    : packs_(packs),
      options_(std::move(options)),
      library_(options_.library_file, options_.model_file) {
  if (!options_.packs_dir.empty())
    workshop_ = std::make_unique<ComponentWorkshop>(options_.packs_dir);
  if (options_.model_file.empty()) {
    text_ = empty_model_text();
  } else {
    disk_text_ = read_text(options_.model_file);
    if (!disk_text_)
      throw std::runtime_error("cannot read the model file " + options_.model_file.string());
    text_ = *disk_text_;
  }
  load();
}

StudioSession::~StudioSession() {
  set_background_ready({});  // a build finishing now has no server to tell
  workshop_.reset();         // waits for a build in progress
  engine_.reset();           // before the model it refers to
}

void StudioSession::attach(StudioOutput& out) {
  peers_[&out] = Peer{};
  json hello{{"type", "hello"},
             {"protocol", 1},
             {"version", kVersionString},
             {"model_file", options_.model_file.string()},
             {"output_dir", options_.output_dir.string()},
             {"components", json::parse(all_specs_json(packs_).dump())},
             {"pack_problems", packs_.diagnostics()}};
  if (workshop_) hello["workshop"] = components_message()["workshop"];
  if (library_.enabled()) {
    hello["library"] = library_.file().string();
    hello["draft_prefix"] = library_.draft_prefix();
  }
  send(out, hello);
  send(out, model_message(true));
  send(out, state_message());
}

void StudioSession::detach(StudioOutput& out) {
  peers_.erase(&out);
  if (requester_ == &out) requester_ = nullptr;
}

void StudioSession::handle(StudioOutput& from, std::string_view text) {
  if (const auto at = json_too_deep_at(text); at != std::string_view::npos) {
    error(from, nullptr,
          "the message nests deeper than " + std::to_string(kMaxJsonDepth) + " levels (byte " +
              std::to_string(at) + "): no message of the protocol does");
    return;
  }
  json m;
  try {
    m = json::parse(text);
  } catch (const json::exception& e) {  // parse_error, or out_of_range for a number like 2e308
    error(from, nullptr, std::string("the message is not valid JSON: ") + e.what());
    return;
  }
  const json id = m.is_object() && m.contains("id") && m["id"].is_number_integer() &&
                          m["id"].get<long long>() >= 0
                      ? m["id"]
                      : json();
  if (const std::string why = check_client_message(m); !why.empty()) {
    error(from, id, why);
    return;
  }
  try {
    dispatch(from, m);
  } catch (const std::exception& e) {
    error(from, id, m["type"].get<std::string>() + ": " + e.what());
  }
}

void StudioSession::handle_binary(StudioOutput& from) {
  error(from, nullptr,
        "binary messages are not part of the protocol from a page: send JSON text messages");
}

void StudioSession::poll_file() {
  if (options_.model_file.empty()) return;
  std::optional<std::string> now = read_text(options_.model_file);
  if (!now || (disk_text_ && *now == *disk_text_)) return;  // gone for now, or the same
  disk_text_ = std::move(now);
  ++disk_revision_;
  broadcast({{"type", "file_changed"}, {"text", *disk_text_}, {"disk_revision", disk_revision_}});
}

json StudioSession::session_json() const {
  return {{"model_file", options_.model_file.string()},
          {"output_dir", options_.output_dir.string()},
          {"text", text_},
          {"problems", problems_json(problems_)},
          {"valid", model_ != nullptr}};
}

// --- the model and the engine

void StudioSession::set_text(std::string text, StudioOutput* from, bool echo, const json& id) {
  finish_request();  // a step in progress ends with the engine it stepped
  text_ = std::move(text);
  ++revision_;
  load();
  // the sender of an edit has the text; every other page needs it
  const json with_text = model_message(true);
  json answer = echo ? with_text : model_message(false);
  if (!id.is_null()) answer["id"] = id;
  for (auto& [out, peer] : peers_) send(*out, out == from ? answer : with_text);
  broadcast_state();
}

void StudioSession::load() {
  engine_.reset();
  model_.reset();
  problems_.clear();
  declared_.clear();
  try {
    model_ = std::make_unique<Model>(load_model_text(text_, options_.model_file, packs_));
  } catch (const ModelError& e) {
    problems_ = e.diagnostics();
  }
  const json doc = json::parse(text_, nullptr, false);
  if (doc.is_object() && doc.contains("components") && doc["components"].is_object())
    for (const auto& [name, decl] : doc["components"].items()) declared_.insert(name);
  if (model_) {
    reset_engine();
  } else {
    running_ = false;
    status_ = Status::invalid;
    reason_ = "edit";
  }
  save_drafts();
}

void StudioSession::reset_engine() {
  running_ = false;
  engine_.reset();
  geometry_.reset();
  watch_fingerprints_.clear();
  if (!model_) return;
  try {
    engine_ = std::make_unique<Engine>(*model_, RunOptions(options_.output_dir));
  } catch (const RunError& e) {
    status_ = Status::failed;
    reason_ = "error";
    log("error", e.what(), e.frame(), e.instance());
    return;
  } catch (const std::exception& e) {
    status_ = Status::failed;
    reason_ = "error";
    log("error", std::string("the engine cannot start: ") + e.what());
    return;
  }
  for (auto it = bypassed_.begin(); it != bypassed_.end();) {
    try {
      engine_->set_bypassed(*it, true);
      ++it;
    } catch (const std::exception& e) {  // the instance left the model, or became a flow step
      log("warning", "bypass of '" + *it + "' dropped: " + e.what());
      it = bypassed_.erase(it);
    }
  }
  status_ = Status::idle;
  reason_ = "edit";
}

json StudioSession::model_message(bool with_text) const {
  json m{{"type", "model"},
         {"revision", revision_},
         {"disk_revision", disk_revision_},
         {"valid", model_ != nullptr},
         {"problems", problems_json(problems_)}};
  if (with_text) m["text"] = text_;
  if (model_) {
    m["structure"] = model_structure(*model_, declared_);
    m["frames"] = {{"first", model_->first_frame}, {"last", model_->last_frame}};
  }
  return m;
}

json StudioSession::stats_json() const {
  json out = json::object();
  if (!engine_) return out;
  for (const auto& [name, s] : engine_->instance_stats())
    out[name] = {{"runs_frame", s.runs_frame},
                 {"ms_frame", s.ms_frame},
                 {"runs_total", s.runs_total},
                 {"ms_total", s.ms_total}};
  return out;
}

json StudioSession::breakpoints_json() const {
  json out = json::array();
  for (const auto& [name, b] : breakpoints_)
    out.push_back({{"instance", name}, {"enabled", b.enabled}, {"condition", b.condition}});
  return out;
}

json StudioSession::state_message() const {
  EnginePosition p;
  if (engine_) p = engine_->position();
  json m{{"type", "state"},
         {"status", status_name(static_cast<int>(status_))},
         {"position",
          {{"initialised", p.initialised},
           {"done", p.done},
           {"frame", p.frame},
           {"line", p.line},
           {"index", p.index},
           {"instance", p.instance}}},
         {"frames_done", engine_ ? engine_->records().size() : 0},
         {"stats", stats_json()},
         {"breakpoints", breakpoints_json()},
         {"bypassed", bypassed_}};
  if (!reason_.empty()) m["reason"] = reason_;
  if (engine_ && !engine_->last_instance().empty()) m["last_instance"] = engine_->last_instance();
  return m;
}

// "instance.outlet" naming an outlet of the loaded model; throws saying what is wrong.
void StudioSession::check_outlet(const std::string& outlet) const {
  if (!model_) throw std::invalid_argument("the model has problems: fix them first");
  const auto dot = outlet.find('.');
  const auto inst = model_->instances.find(outlet.substr(0, dot));
  if (dot == std::string::npos || inst == model_->instances.end())
    throw std::invalid_argument("'" + outlet + "': no component instance '" +
                                outlet.substr(0, dot) + "' in the model");
  for (const auto& port : inst->second.component.entry->spec.outlets)
    if (port.name == outlet.substr(dot + 1)) return;
  throw std::invalid_argument("'" + outlet + "': " + inst->second.type + " has no outlet '" +
                              outlet.substr(dot + 1) + "'");
}

// --- messages

namespace {
/// A message as text. An error message may quote what a page sent (a parser's message shows the
/// bytes it stopped at): bytes that are not UTF-8 become U+FFFD instead of throwing from dump().
std::string message_text(const json& m) {
  return m.dump(-1, ' ', false, json::error_handler_t::replace);
}
}  // namespace

void StudioSession::send(StudioOutput& to, const json& m) {
  to.text(message_text(m));
}

void StudioSession::broadcast(const json& m) {
  const std::string text = message_text(m);
  for (auto& [out, peer] : peers_) out->text(text);
}

void StudioSession::reply(StudioOutput& to, const json& id) {
  if (!id.is_null()) send(to, {{"type", "reply"}, {"id", id}});
}

void StudioSession::error(StudioOutput& to, const json& id, const std::string& message,
                          const std::string& pointer) {
  json m{{"type", "error"}, {"message", message}};
  if (!id.is_null()) m["id"] = id;
  if (!pointer.empty()) m["pointer"] = pointer;
  send(to, m);
}

void StudioSession::log(const std::string& level, const std::string& message, long long frame,
                        const std::string& instance) {
  json m{{"type", "log"}, {"level", level}, {"message", message}};
  if (frame >= 0) m["frame"] = frame;
  if (!instance.empty()) {
    m["instance"] = instance;
    if (model_ && model_->instances.count(instance) && declared_.count(instance))
      m["pointer"] = "/components/" + instance;
  }
  broadcast(m);
}

void StudioSession::broadcast_state() {
  broadcast(state_message());
}

}  // namespace morphomap::host::studio
