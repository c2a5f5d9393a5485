// The client messages of the studio protocol, one function each; every one has been checked
// against the schema before it gets here, so members the schema requires are there.
#include <unordered_map>

#include "studio/outlet_summary.hpp"

#include "studio/studio_files.hpp"
#include "studio/studio_protocol.hpp"
#include "studio/studio_session.hpp"

namespace morphomap::host::studio {

using nlohmann::json;

void StudioSession::dispatch(StudioOutput& from, const json& m) {
  using Handler = void (StudioSession::*)(StudioOutput&, const json&);
  static const std::unordered_map<std::string, Handler> kHandlers = {
      {"edit", &StudioSession::on_edit},
      {"run", &StudioSession::on_run},
      {"pause", &StudioSession::on_pause},
      {"step", &StudioSession::on_step},
      {"restart", &StudioSession::on_restart},
      {"set_param", &StudioSession::on_set_param},
      {"save", &StudioSession::on_save},
      {"reload", &StudioSession::on_reload},
      {"breakpoint", &StudioSession::on_breakpoint},
      {"bypass", &StudioSession::on_bypass},
      {"inspect", &StudioSession::on_inspect},
      {"watch", &StudioSession::on_watch},
      {"component_new", &StudioSession::on_component_new},
      {"component_open", &StudioSession::on_component_open},
      {"component_check", &StudioSession::on_component_check},
      {"component_build", &StudioSession::on_component_build},
      {"library_list", &StudioSession::on_library_list},
      {"library_show", &StudioSession::on_library_show},
      {"library_insert", &StudioSession::on_library_insert},
      {"library_publish", &StudioSession::on_library_publish},
      {"library_write_out", &StudioSession::on_library_write_out},
  };
  const std::string type = m["type"].get<std::string>();
  if (type == "ping") {
    reply(from, request_id(m));
    return;
  }
  const auto it = kHandlers.find(type);
  if (it == kHandlers.end()) {  // in the schema but not here: a server older than its schema
    error(from, request_id(m), "'" + type + "' is not implemented by this server");
    return;
  }
  (this->*(it->second))(from, m);
}

void StudioSession::on_edit(StudioOutput& from, const json& m) {
  set_text(m["text"].get<std::string>(), &from, false, request_id(m));
  reply(from, request_id(m));
}

void StudioSession::on_run(StudioOutput& from, const json& m) {
  if (status_ == Status::done) reset_engine();  // run again, from frame 0
  if (!engine_) {
    error(from, request_id(m),
          "run: the model has problems (see the model message): fix them first");
    return;
  }
  if (status_ == Status::failed) {
    error(from, request_id(m), "run: the run failed; restart it (from frame 0) to run again");
    return;
  }
  start(Unit::frame, -1, nullptr, json());
  reply(from, request_id(m));
}

void StudioSession::on_pause(StudioOutput& from, const json& m) {
  if (running_) stop(Status::paused, "pause");
  reply(from, request_id(m));
}

void StudioSession::on_step(StudioOutput& from, const json& m) {
  if (!engine_) {
    error(from, request_id(m),
          "step: the model has problems (see the model message): fix them first");
    return;
  }
  if (status_ == Status::failed || status_ == Status::done) {
    error(from, request_id(m),
          std::string("step: the run ") + (status_ == Status::done ? "is done" : "failed") +
              "; restart it to step from frame 0");
    return;
  }
  const std::string g = m["granularity"].get<std::string>();
  const Unit unit = g == "component" ? Unit::component : g == "line" ? Unit::line : Unit::frame;
  start(unit, m.value("count", 1LL), &from, request_id(m));  // replied when the steps are done
}

void StudioSession::on_restart(StudioOutput& from, const json& m) {
  if (!model_) {
    error(from, request_id(m), "restart: the model has problems (see the model message): fix them");
    return;
  }
  finish_request();
  reset_engine();
  reason_ = "restart";
  if (m.value("run", false) && engine_)
    start(Unit::frame, -1, nullptr, json());
  else
    broadcast_state();
  reply(from, request_id(m));
}

void StudioSession::on_set_param(StudioOutput& from, const json& m) {
  nlohmann::ordered_json doc = nlohmann::ordered_json::parse(text_, nullptr, false);
  if (doc.is_discarded() || !doc.is_object())
    throw std::invalid_argument("the model text is not a JSON object; fix it in the editor first");
  const std::string instance = m["instance"].get<std::string>();
  auto components = doc.find("components");
  if ((components == doc.end() || !components->is_object() || !components->contains(instance)) &&
      write_out_line_of(doc, instance))  // level 1 on a line that names a library entry
    components = doc.find("components");
  if (components == doc.end() || !components->is_object() || !components->contains(instance) ||
      !(*components)[instance].is_object())
    throw std::invalid_argument("no component instance '" + instance + "' under /components");
  auto& decl = (*components)[instance];
  if (decl.contains("params") && !decl["params"].is_object())
    throw std::invalid_argument("/components/" + instance + "/params is not an object");
  decl["params"][m["param"].get<std::string>()] = nlohmann::ordered_json::parse(m["value"].dump());
  set_text(doc.dump(2) + "\n", &from, true, request_id(m));
  if (engine_) start(Unit::frame, -1, nullptr, json());  // level 1: see it at once, from frame 0
  reply(from, request_id(m));
}

void StudioSession::on_save(StudioOutput& from, const json& m) {
  namespace fs = std::filesystem;
  const std::string text = m["text"].get<std::string>();
  fs::path target = options_.model_file;
  const fs::path folder =
      options_.model_file.empty() ? fs::current_path() : options_.model_file.parent_path();
  if (m.contains("path")) {
    target = m["path"].get<std::string>();
    if (target.is_relative()) target = folder / target;
    if (!path_within(target, folder))
      throw std::invalid_argument("save: " + target.string() + " is outside the model's folder " +
                                  fs::absolute(folder).string() + ": save inside it");
  }
  if (target.empty())
    throw std::invalid_argument(
        "save: this model has no file yet: give a path to save it as, {\"path\": "
        "\"model.json\"}");
  const bool same_file = target == options_.model_file;
  if (same_file && m.contains("base_revision") && !m.value("force", false) &&
      m["base_revision"].get<long long>() < static_cast<long long>(disk_revision_))
    throw std::invalid_argument("save: conflict: the file changed on disk (revision " +
                                std::to_string(disk_revision_) +
                                ") after the text was edited from revision " +
                                std::to_string(m["base_revision"].get<long long>()) +
                                "; reload it, or save with force to overwrite it");
  const fs::path backup = save_atomically(target, text);
  disk_text_ = text;
  ++disk_revision_;
  json saved{{"type", "saved"}, {"file", target.string()}, {"disk_revision", disk_revision_}};
  if (!backup.empty()) saved["backup"] = backup.string();
  if (!request_id(m).is_null()) saved["id"] = request_id(m);
  send(from, saved);
  if (!same_file) {  // its folder is where inputs are now, its name what drafts are named after
    options_.model_file = target;
    library_.set_model_file(target);
  }
  if (!same_file || text != text_) set_text(text, &from, false, json());
  reply(from, request_id(m));
}

void StudioSession::on_reload(StudioOutput& from, const json& m) {
  if (options_.model_file.empty())
    throw std::invalid_argument("reload: this model has no file yet (save it first)");
  std::optional<std::string> text = read_text(options_.model_file);
  if (!text) throw std::invalid_argument("reload: cannot read " + options_.model_file.string());
  if (!disk_text_ || *disk_text_ != *text) ++disk_revision_;
  disk_text_ = *text;
  finish_request();
  set_text(*text, &from, true, request_id(m));
  reply(from, request_id(m));
}

void StudioSession::on_breakpoint(StudioOutput& from, const json& m) {
  const std::string instance = m["instance"].get<std::string>();
  if (m.value("remove", false)) {
    breakpoints_.erase(instance);
  } else {
    if (model_ && !model_->instances.count(instance))
      throw std::invalid_argument("no component instance '" + instance + "' in the model");
    Breakpoint b;
    b.enabled = m["enabled"].get<bool>();
    if (m.contains("condition") && m["condition"].is_object()) {
      check_outlet(m["condition"]["outlet"].get<std::string>());
      b.condition = m["condition"];
    }
    breakpoints_[instance] = std::move(b);
  }
  broadcast_state();
  reply(from, request_id(m));
}

void StudioSession::on_bypass(StudioOutput& from, const json& m) {
  const std::string instance = m["instance"].get<std::string>();
  const bool enabled = m["enabled"].get<bool>();
  if (!model_ || !engine_)
    throw std::invalid_argument("the model has problems (see the model message): fix them first");
  engine_->set_bypassed(instance, enabled);  // says why not: unknown, or a control-flow step
  if (enabled)
    bypassed_.insert(instance);
  else
    bypassed_.erase(instance);
  broadcast_state();
  reply(from, request_id(m));
}

void StudioSession::on_inspect(StudioOutput& from, const json& m) {
  const std::string name = m["instance"].get<std::string>() + "." + m["outlet"].get<std::string>();
  check_outlet(name);
  if (!engine_) throw std::invalid_argument("no run to inspect: the engine could not start");
  const PortSlot& slot =
      engine_->outlet(m["instance"].get<std::string>(), m["outlet"].get<std::string>());
  json answer{{"type", "outlet_value"}, {"value", summarize(name, slot)}};
  if (!request_id(m).is_null()) answer["id"] = request_id(m);
  send(from, answer);
  reply(from, request_id(m));
}

void StudioSession::on_watch(StudioOutput& from, const json& m) {
  std::vector<std::string> outlets = m["outlets"].get<std::vector<std::string>>();
  for (const auto& o : outlets) check_outlet(o);
  watches_ = std::move(outlets);
  watch_fingerprints_.clear();
  reply(from, request_id(m));
}

}  // namespace morphomap::host::studio
