#include "studio/model_structure.hpp"

#include <algorithm>

namespace morphomap::host::studio {
namespace {

using nlohmann::json;

json instance_json(const Instance& inst, const std::set<std::string>& declared,
                   const Model& model) {
  const ComponentSpec& spec = inst.component.entry->spec;
  json inputs = json::object();
  for (std::size_t i = 0; i < inst.inputs.size() && i < spec.inlets.size(); ++i) {
    if (!inst.inputs[i]) continue;
    const Instance& from = model.instances.at(inst.inputs[i]->instance);
    inputs[spec.inlets[i].name] =
        from.name + "." + from.component.entry->spec.outlets[inst.inputs[i]->outlet].name;
  }
  return {{"name", inst.name},
          {"type", inst.type},
          {"family", to_string(spec.family)},
          {"synthetic", declared.count(inst.name) == 0},
          {"inputs", std::move(inputs)}};
}

// A control-flow step jumps by its "offset" parameter (process_line/flow_pack.cpp); the target is
// clamped to the line's end, which is what the engine accepts.
void add_jumps(const Model& model, const std::string& line, const std::vector<std::string>& steps,
               json& jumps) {
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const auto it = model.instances.find(steps[i]);
    if (it == model.instances.end()) continue;
    if (it->second.component.entry->spec.family != Family::control_flow) continue;
    const auto offset = it->second.params.find("offset");
    if (offset == it->second.params.end()) continue;
    const auto* by = std::get_if<std::int64_t>(&offset->second);
    if (!by) continue;
    const long long to = static_cast<long long>(i) + *by;
    if (to < 0 || to > static_cast<long long>(steps.size())) continue;
    jumps.push_back({{"line", line}, {"from", i}, {"to", to}});
  }
}

}  // namespace

json model_structure(const Model& model, const std::set<std::string>& declared) {
  json instances = json::array();
  for (const auto& [name, inst] : model.instances)
    instances.push_back(instance_json(inst, declared, model));
  json lines = json::object();
  json order = json::array();
  json jumps = json::array();
  std::vector<std::string> names = kInitialLines;
  names.insert(names.end(), kFrameLines.begin(), kFrameLines.end());
  for (const auto& [line, steps] : model.lines)
    if (std::find(names.begin(), names.end(), line) == names.end()) names.push_back(line);
  for (const auto& line : names) {
    order.push_back(line);
    const auto it = model.lines.find(line);
    lines[line] = it == model.lines.end() ? std::vector<std::string>{} : it->second;
    if (it != model.lines.end()) add_jumps(model, line, it->second, jumps);
  }
  return {{"instances", std::move(instances)},
          {"lines", std::move(lines)},
          {"line_order", std::move(order)},
          {"jumps", std::move(jumps)}};
}

}  // namespace morphomap::host::studio
