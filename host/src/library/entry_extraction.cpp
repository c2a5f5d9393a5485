#include "library/entry_extraction.hpp"

#include <stdexcept>

#include "library/line_walk.hpp"

namespace morphomap::host::library {

using nlohmann::json;

namespace {

/// The type of the outlet "instance.outlet" of the loaded model ("" when it is not one).
std::string outlet_type(const Model& model, const std::string& reference) {
  const auto inst = model.instances.find(instance_of(reference));
  if (inst == model.instances.end() || !inst->second.component.entry) return "";
  const std::string outlet = reference.substr(inst->first.size() + 1);
  for (const auto& p : inst->second.component.entry->spec.outlets)
    if (p.name == outlet) return p.type;
  return "";
}

/// Adds `place` to the "in" port named `reference`, making the port when it is new.
void add_in_port(json& ports, const Model& model, const std::string& reference, json place) {
  for (auto& p : ports)
    if (p["name"] == reference) {
      p["to"].push_back(std::move(place));
      return;
    }
  ports.push_back({{"name", reference},
                   {"type", outlet_type(model, reference)},
                   {"to", json::array({std::move(place)})}});
}

/// The outlets of `members` that components outside them read.
json out_ports(const json& doc, const Model& model, const std::set<std::string>& members) {
  std::map<std::string, json> read_by;
  for (const auto& [name, decl] : doc["components"].items()) {
    if (members.count(name) || !decl.is_object() || !decl.contains("inputs")) continue;
    for (const auto& [inlet, source] : decl["inputs"].items())
      if (source.is_string() && members.count(instance_of(source.get<std::string>())))
        read_by[source.get<std::string>()].push_back(name + "." + inlet);
  }
  json out = json::array();
  for (auto& [reference, readers] : read_by)
    out.push_back(
        {{"name", reference}, {"type", outlet_type(model, reference)}, {"read_by", readers}});
  return out;
}

}  // namespace

json line_content(const json& doc, const Model& model, const std::string& line) {
  const auto lines = doc.find("lines");
  if (lines == doc.end() || !lines->contains(line) || !(*lines)[line].is_array())
    throw std::invalid_argument("the model has no line '" + line + "' (written out as steps)");
  const json& steps = (*lines)[line];
  const std::set<std::string> members = line_members(steps);
  json content = {{"steps", steps}, {"components", json::object()}};
  json in = json::array();
  for (const auto& name : members) {
    const auto decl = doc["components"].find(name);
    if (decl == doc["components"].end()) continue;  // a foreach's element, not a component
    content["components"][name] = *decl;
    if (!decl->contains("inputs")) continue;
    for (const auto& [inlet, source] : (*decl)["inputs"].items())
      if (source.is_string() && !members.count(instance_of(source.get<std::string>())))
        add_in_port(in, model, source.get<std::string>(), {{"component", name}, {"inlet", inlet}});
  }
  for_each_condition(steps, [&](const std::string& pointer, const std::string& reference) {
    if (!members.count(instance_of(reference)))
      add_in_port(in, model, reference, {{"step", pointer}});
  });
  content["ports"] = {{"in", in}, {"out", out_ports(doc, model, members)}};
  return content;
}

json model_content(const json& doc) {
  json content = doc;
  content.erase("$schema");
  return content;
}

json packs_needed(const json& content, const PackRegistry& packs) {
  json out = json::object();
  const auto add = [&](const std::string& pack) {
    if (const LoadedPack* loaded = packs.find_pack(pack)) out[pack] = loaded->version();
  };
  if (content.contains("packs") && content["packs"].is_array())
    for (const auto& p : content["packs"])
      if (p.is_string()) add(p.get<std::string>());
  for (const auto& [name, decl] : content["components"].items()) {
    const std::string type = decl.value("type", "");
    if (type.find('.') != std::string::npos) add(type.substr(0, type.find('.')));
  }
  return out;
}

Entry make_entry(const json& doc, const Model& model, const PackRegistry& packs,
                 const EntryRequest& request) {
  Entry e;
  e.name = request.name;
  e.kind = request.line.empty() ? "model" : "line";
  e.content = request.line.empty() ? model_content(doc) : line_content(doc, model, request.line);
  e.doc = !request.doc.empty() || !request.line.empty() ? request.doc : doc.value("doc", "");
  e.author = request.author.empty() ? default_author() : request.author;
  e.created = utc_now();
  e.packs = packs_needed(e.content, packs);
  e.source_model =
      request.source_model.empty()
          ? std::string()
          : std::filesystem::absolute(request.source_model).lexically_normal().string();
  e.source_line = request.line;
  e.draft = request.draft;
  e.hash = content_hash(e.kind, e.content);
  return e;
}

}  // namespace morphomap::host::library
