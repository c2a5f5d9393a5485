#include "library/entry_insertion.hpp"

#include "library/line_walk.hpp"

namespace morphomap::host::library {

using nlohmann::json;
using nlohmann::ordered_json;

namespace {

/// Entry member -> its name in the model: unchanged, or with the prefix when the name is taken.
std::map<std::string, std::string> new_names(const ordered_json& model, const Entry& entry,
                                             const std::string& prefix) {
  const auto taken = [&](const std::string& name) { return model["components"].contains(name); };
  std::map<std::string, std::string> out;
  for (const auto& name : line_members(entry.content["steps"])) {
    if (!taken(name)) continue;
    if (prefix.empty())
      throw InsertError("the model already has a component '" + name + "', as " +
                        entry_label(entry.name, entry.version) +
                        " does: give --prefix P to insert its components as P" + name + ", ...");
    if (taken(prefix + name))
      throw InsertError("the model already has both '" + name + "' and '" + prefix + name +
                        "': choose another --prefix");
    out[name] = prefix + name;
  }
  return out;
}

/// The entry's components and steps with the new names, each inlet reading a member renamed.
json renamed_content(const Entry& entry, const std::map<std::string, std::string>& names) {
  const auto rename = [&](const std::string& n) {
    const auto it = names.find(n);
    return it == names.end() ? n : it->second;
  };
  json content = entry.content;
  content["steps"] = rename_in_steps(entry.content["steps"], rename);
  json components = json::object();
  for (const auto& [name, declared] : entry.content["components"].items()) {
    json decl = declared;
    if (decl.contains("inputs"))
      for (auto& [inlet, source] : decl["inputs"].items()) {
        const std::string inst = instance_of(source.get<std::string>());
        source = rename(inst) + source.get<std::string>().substr(inst.size());
      }
    components[rename(name)] = decl;
  }
  content["components"] = components;
  return content;
}

/// Writes `source` at each place that reads the port (an inlet or a block's condition).
void wire_port(json& content, const json& port, const std::string& source,
               const std::map<std::string, std::string>& names) {
  for (const auto& place : port["to"]) {
    if (place.contains("step")) {
      content["steps"][json::json_pointer(place["step"].get<std::string>())] = source;
      continue;
    }
    std::string component = place["component"].get<std::string>();
    if (const auto it = names.find(component); it != names.end()) component = it->second;
    content["components"][component]["inputs"][place["inlet"].get<std::string>()] = source;
  }
}

/// Wires every "in" port: as asked, else to the outlet of the same name when the model has its
/// instance; the others are reported and keep the name they had.
void wire_ports(json& content, const ordered_json& model, const Entry& entry,
                const InsertRequest& request, const std::map<std::string, std::string>& names,
                InsertReport& report) {
  for (const auto& port : entry.content["ports"].value("in", json::array())) {
    const std::string name = port["name"].get<std::string>();
    const auto asked = request.wires.find(name);
    std::string source = asked != request.wires.end() ? asked->second : name;
    if (asked == request.wires.end() && !model["components"].contains(instance_of(name))) {
      report.left.push_back(describe_in_port(port));
      continue;
    }
    wire_port(content, port, source, names);
    report.wired.push_back(name + " -> " + source);
  }
}

void add_packs(ordered_json& model, const Entry& entry, InsertReport& report) {
  if (!model.contains("packs")) model["packs"] = ordered_json::array();
  for (const auto& [pack, version] : entry.packs.items()) {
    bool listed = false;
    for (const auto& p : model["packs"]) listed = listed || p == pack;
    if (listed) continue;
    model["packs"].push_back(pack);
    report.packs_added.push_back(pack);
  }
}

}  // namespace

InsertReport insert_entry(ordered_json& model, const Entry& entry, const InsertRequest& request) {
  if (entry.kind != "line")
    throw InsertError(entry_label(entry.name, entry.version) +
                      " is a whole model, not a line: `library show " +
                      entry_label(entry.name, entry.version) + " --json` prints it");
  if (!model.is_object()) throw InsertError("the model is not a JSON object");
  if (!model.contains("components")) model["components"] = ordered_json::object();
  if (!model.contains("lines")) model["lines"] = ordered_json::object();
  auto& line = model["lines"][request.line];
  if (!line.is_null() && !line.is_array())
    throw InsertError("the model's line '" + request.line + "' is " + line.dump() +
                      ", not an array of steps: insert into another line, or write it out");
  InsertReport report;
  report.renamed = new_names(model, entry, request.prefix);
  json content = renamed_content(entry, report.renamed);
  wire_ports(content, model, entry, request, report.renamed, report);
  if (line.is_null()) line = ordered_json::array();
  for (const auto& step : content["steps"]) line.push_back(ordered_json::parse(step.dump()));
  for (const auto& [name, decl] : content["components"].items())
    model["components"][name] = ordered_json::parse(decl.dump());
  add_packs(model, entry, report);
  return report;
}

}  // namespace morphomap::host::library
