#include "spec_json.hpp"

namespace morphomap::host {

nlohmann::ordered_json spec_json(const std::string& pack, const ComponentSpec& spec) {
  nlohmann::ordered_json j;
  j["name"] = pack + "." + spec.name;
  j["family"] = to_string(spec.family);
  j["doc"] = spec.doc;
  j["params"] = nlohmann::ordered_json::array();
  for (const auto& p : spec.params) {
    nlohmann::ordered_json pj;
    pj["name"] = p.name;
    pj["type"] = to_string(p.type);
    pj["default"] = nlohmann::ordered_json::parse(to_string(p.default_value));
    pj["min"] = p.min ? nlohmann::ordered_json(*p.min) : nlohmann::ordered_json();
    pj["max"] = p.max ? nlohmann::ordered_json(*p.max) : nlohmann::ordered_json();
    pj["doc"] = p.doc;
    j["params"].push_back(pj);
  }
  for (const auto* ports : {&spec.inlets, &spec.outlets}) {
    auto& arr = j[ports == &spec.inlets ? "inlets" : "outlets"];
    arr = nlohmann::ordered_json::array();
    for (const auto& port : *ports) {
      nlohmann::ordered_json pj{{"name", port.name}, {"type", port.type}, {"doc", port.doc}};
      if (ports == &spec.inlets) pj["optional"] = port.optional;
      arr.push_back(pj);
    }
  }
  j["state"] = {{"reads", state_names(spec.reads)}, {"writes", state_names(spec.writes)}};
  return j;
}

nlohmann::ordered_json all_specs_json(const PackRegistry& packs) {
  nlohmann::ordered_json all = nlohmann::ordered_json::array();
  for (const auto& [name, pack] : packs.packs())
    for (const auto& entry : pack->body->components) all.push_back(spec_json(name, entry.spec));
  return all;
}

}  // namespace morphomap::host
