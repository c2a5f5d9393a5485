// The component editor's messages (docs/design/0020-component-editor.md): create, open and check
// a component of the packs folder, build its pack apart, and load what the build made.
#include <algorithm>

#include "spec_json.hpp"
#include "studio/studio_protocol.hpp"
#include "studio/studio_session.hpp"

namespace morphomap::host::studio {

using nlohmann::json;

namespace {

json build_problems_json(const std::vector<BuildDiagnostic>& diagnostics) {
  return json::parse(host::diagnostics_json(diagnostics));  // as `pack build --json` prints them
}

json scope_json(const std::vector<codegen::ScopeName>& scope) {
  json out = json::array();
  for (const auto& s : scope)
    out.push_back({{"name", s.name}, {"cpp_type", s.cpp_type}, {"kind", s.kind}, {"doc", s.doc}});
  return out;
}

/// Whether the model text names `pack` in a component type ("pack.Component").
bool model_uses_pack(const std::string& text, const std::string& pack) {
  const json doc = json::parse(text, nullptr, false);
  if (!doc.is_object() || !doc.contains("components") || !doc["components"].is_object())
    return false;
  for (const auto& [name, decl] : doc["components"].items())
    if (decl.is_object() && decl.contains("type") && decl["type"].is_string() &&
        decl["type"].get<std::string>().rfind(pack + ".", 0) == 0)
      return true;
  return false;
}

}  // namespace

ComponentWorkshop& StudioSession::workshop() const {
  if (!workshop_)
    throw std::invalid_argument(
        "this studio has no packs folder for new components (start it with --packs-dir DIR)");
  return *workshop_;
}

json StudioSession::component_source_message(const ComponentSource& source) const {
  const WorkshopComponent& c = source.component;
  const SpecCheck check = workshop().check(c, source.spec);
  return {{"type", "component_source"},
          {"pack", c.pack},
          {"name", c.name},
          {"spec_file", c.spec_file.string()},
          {"snippet_file", c.snippet_file.string()},
          {"spec_format", c.spec_file.extension() == ".json" ? "json" : "xml"},
          {"spec", source.spec},
          {"snippet", source.snippet},
          {"scope", scope_json(check.scope)},
          {"problems", build_problems_json(check.problems)}};
}

json StudioSession::components_message() const {
  json list = json::array();
  if (workshop_)
    for (const auto& c : workshop_->components())
      list.push_back({{"pack", c.pack},
                      {"name", c.name},
                      {"spec_file", c.spec_file.string()},
                      {"snippet_file", c.snippet_file.string()},
                      {"loaded", packs_.find_pack(c.pack) != nullptr}});
  return {{"type", "components"},
          {"components", json::parse(all_specs_json(packs_).dump())},
          {"workshop",
           {{"packs_dir", workshop_ ? workshop_->packs_dir().string() : ""},
            {"building", building()},
            {"components", list}}}};
}

void StudioSession::on_component_new(StudioOutput& from, const json& m) {
  const ComponentSource source = workshop().create(
      m["pack"].get<std::string>(), m["name"].get<std::string>(), m["family"].get<std::string>());
  json answer = component_source_message(source);
  if (!request_id(m).is_null()) answer["id"] = request_id(m);
  send(from, answer);
  log("info", "created " + source.component.pack + "." + source.component.name + ": " +
                  source.component.spec_file.string() + " and its snippet");
  broadcast(components_message());
  reply(from, request_id(m));
}

void StudioSession::on_component_open(StudioOutput& from, const json& m) {
  json answer = component_source_message(
      workshop().open(m["pack"].get<std::string>(), m["name"].get<std::string>()));
  if (!request_id(m).is_null()) answer["id"] = request_id(m);
  send(from, answer);
  reply(from, request_id(m));
}

void StudioSession::on_component_check(StudioOutput& from, const json& m) {
  const ComponentSource source =
      workshop().open(m["pack"].get<std::string>(), m["name"].get<std::string>());
  const SpecCheck check = workshop().check(source.component, m["spec"].get<std::string>());
  json answer{{"type", "component_scope"},
              {"pack", source.component.pack},
              {"name", source.component.name},
              {"scope", scope_json(check.scope)},
              {"problems", build_problems_json(check.problems)}};
  if (!request_id(m).is_null()) answer["id"] = request_id(m);
  send(from, answer);
  reply(from, request_id(m));
}

void StudioSession::on_component_build(StudioOutput& from, const json& m) {
  ComponentWorkshop& w = workshop();
  const std::string pack = m["pack"].get<std::string>();
  if (m.contains("name")) {
    const ComponentSource source = w.open(pack, m["name"].get<std::string>());
    w.write(source.component, m.value("spec", source.spec), m.value("snippet", source.snippet));
  }
  w.start_build(pack, [this] {
    std::lock_guard lock(background_mutex_);
    if (background_ready_) background_ready_();
  });
  log("info", "building pack " + pack + " (" + w.pack_dir(pack).string() + ")");
  broadcast(components_message());  // "building": the pages disable their build buttons
  reply(from, request_id(m));
}

void StudioSession::set_background_ready(std::function<void()> ready) {
  std::lock_guard lock(background_mutex_);
  background_ready_ = std::move(ready);
}

bool StudioSession::load_built_pack(const FinishedBuild& build, std::string& failure) {
  try {
    const std::string name =
        packs_.load_new_version(build.result.libraries.front(),
                                [this](const LoadedPack& p) { return workshop_->owns(p.file); });
    const LoadedPack* pack = packs_.find_pack(name);
    log("info", "pack " + name + " " + pack->version() + " loaded from " +
                    build.result.libraries.front().string());
    return true;
  } catch (const std::exception& e) {  // ABI, another pack's name, a symbol missing
    failure = e.what();
    log("error", "the pack was built but not loaded: " + failure + "; nothing else changed");
    return false;
  }
}

void StudioSession::deliver_background() {
  if (!workshop_) return;
  std::optional<FinishedBuild> build = workshop_->take_finished();
  if (!build) return;
  std::string failure = build->result.failure;
  bool loaded = build->result.ok && load_built_pack(*build, failure);
  json result{{"type", "build_result"},
              {"pack", build->pack},
              {"ok", loaded},
              {"seconds", build->seconds},
              {"diagnostics", build_problems_json(build->result.diagnostics)}};
  if (!loaded) {
    result["failure"] = failure.empty() ? "the build failed" : failure;
    const std::size_t tail = 4000;  // what the tools said last, when no diagnostic says it
    const std::string& out = build->result.output;
    result["output"] = out.size() > tail ? out.substr(out.size() - tail) : out;
  }
  broadcast(components_message());  // not building any more, and the new version when loaded
  broadcast(result);
  if (!loaded) {
    const auto& d = build->result.diagnostics;
    const auto first =
        std::find_if(d.begin(), d.end(), [](const auto& p) { return p.severity == "error"; });
    log("error",
        "build of pack " + build->pack + " failed: " +
            (first != d.end() ? format_diagnostic(*first) : result["failure"].get<std::string>()) +
            (d.size() > 1 ? " (and " + std::to_string(d.size() - 1) + " more)" : ""));
    return;
  }
  // every model is checked again (one that named the pack before it existed becomes valid); one
  // that uses the pack restarts from frame 0 with the new code, and shows it
  const bool uses = model_uses_pack(text_, build->pack);
  revalidate();
  if (uses && engine_) start(Unit::frame, 1, nullptr, json());
}

void StudioSession::revalidate() {
  finish_request();
  ++revision_;
  load();
  broadcast(model_message(false));  // the pages have the text
  broadcast_state();
}

}  // namespace morphomap::host::studio
