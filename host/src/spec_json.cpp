#include "spec_json.hpp"

#include <sstream>
#include <utility>

namespace morphomap::host {
namespace {

using ojson = nlohmann::ordered_json;

/// A parameter's min or max: an integer for an int parameter (1, not 1.0), else a number.
ojson bound_json(const ParamSpec& p, double value) {
  if (p.type == ParamType::integer) return ojson(static_cast<std::int64_t>(value));
  return ojson(value);
}

/// name, type, default, min, max, doc; an unset min or max is null when `nulls`, else left out.
ojson param_json(const ParamSpec& p, bool nulls) {
  ojson j{{"name", p.name},
          {"type", to_string(p.type)},
          {"default", ojson::parse(to_string(p.default_value))}};
  for (const auto& [key, bound] : {std::pair{"min", &p.min}, std::pair{"max", &p.max}}) {
    if (*bound)
      j[key] = bound_json(p, **bound);
    else if (nulls)
      j[key] = nullptr;
  }
  if (p.type == ParamType::enumeration) j["values"] = p.choices;
  j["doc"] = p.doc;
  return j;
}

/// An inlet's `optional` is always there when `every_optional`, else only when it is true.
ojson ports_json(const std::vector<PortSpec>& ports, bool inlets, bool every_optional) {
  ojson arr = ojson::array();
  for (const auto& port : ports) {
    ojson pj{{"name", port.name}, {"type", port.type}, {"doc", port.doc}};
    if (inlets && (every_optional || port.optional)) pj["optional"] = port.optional;
    arr.push_back(pj);
  }
  return arr;
}

/// "motion frame" as ["motion", "frame"].
ojson state_list(std::uint8_t mask) {
  ojson list = ojson::array();
  std::istringstream names(state_names(mask));
  for (std::string name; names >> name;) list.push_back(name);
  return list;
}

/// `j` (holding the name) with the rest of the spec: in the spec file's form when `file_form`
/// (unset bounds left out, an inlet's `optional` only when true, state as arrays), else in the
/// listing's (unset bounds null, `optional` always, state as text).
ojson with_spec(ojson j, const ComponentSpec& spec, bool file_form) {
  j["family"] = to_string(spec.family);
  j["doc"] = spec.doc;
  j["params"] = ojson::array();
  for (const auto& p : spec.params) j["params"].push_back(param_json(p, !file_form));
  j["inlets"] = ports_json(spec.inlets, true, !file_form);
  j["outlets"] = ports_json(spec.outlets, false, !file_form);
  if (file_form)
    j["state"] = {{"reads", state_list(spec.reads)}, {"writes", state_list(spec.writes)}};
  else
    j["state"] = {{"reads", state_names(spec.reads)}, {"writes", state_names(spec.writes)}};
  return j;
}

}  // namespace

nlohmann::ordered_json spec_json(const std::string& pack, const ComponentSpec& spec) {
  return with_spec({{"name", pack + "." + spec.name}}, spec, false);
}

nlohmann::ordered_json spec_file_json(const ComponentSpec& spec) {
  return with_spec({{"component", spec.name}}, spec, true);
}

nlohmann::ordered_json all_specs_json(const PackRegistry& packs) {
  nlohmann::ordered_json all = nlohmann::ordered_json::array();
  for (const auto& [name, pack] : packs.packs())
    for (const auto& entry : pack->body->components) all.push_back(spec_json(name, entry.spec));
  return all;
}

}  // namespace morphomap::host
