#include "library/line_walk.hpp"

namespace morphomap::host::library {

using nlohmann::json;

namespace {

void walk(const json& steps, const std::string& pointer,
          const std::function<void(const json&, const std::string&)>& on_step) {
  if (!steps.is_array()) return;
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const std::string p = pointer + "/" + std::to_string(i);
    on_step(steps[i], p);
    if (steps[i].is_object())
      for (const char* key : kBodyKeys)
        if (steps[i].contains(key)) walk(steps[i][key], p + "/" + key, on_step);
  }
}

}  // namespace

std::string instance_of(const std::string& reference) {
  const auto dot = reference.find('.');
  return dot == std::string::npos ? "" : reference.substr(0, dot);
}

std::set<std::string> line_members(const json& steps) {
  std::set<std::string> out;
  walk(steps, "", [&](const json& step, const std::string&) {
    if (step.is_string()) out.insert(step.get<std::string>());
    if (step.is_object() && step.contains("as") && step["as"].is_string())
      out.insert(step["as"].get<std::string>());
  });
  return out;
}

void for_each_condition(const json& steps,
                        const std::function<void(const std::string&, const std::string&)>& visit) {
  walk(steps, "", [&](const json& step, const std::string& pointer) {
    if (!step.is_object()) return;
    for (const char* key : kConditionKeys)
      if (step.contains(key) && step[key].is_string())
        visit(pointer + "/" + key, step[key].get<std::string>());
  });
}

json rename_in_steps(const json& steps,
                     const std::function<std::string(const std::string&)>& rename) {
  json out = steps;
  const auto reference = [&](const std::string& r) {
    const std::string inst = instance_of(r);
    return inst.empty() ? r : rename(inst) + r.substr(inst.size());
  };
  walk(steps, "", [&](const json& step, const std::string& pointer) {
    auto& target = out[json::json_pointer(pointer)];
    if (step.is_string()) target = rename(step.get<std::string>());
    if (!step.is_object()) return;
    if (step.contains("as") && step["as"].is_string())
      target["as"] = rename(step["as"].get<std::string>());
    for (const char* key : kConditionKeys)
      if (step.contains(key) && step[key].is_string())
        target[key] = reference(step[key].get<std::string>());
  });
  return out;
}

}  // namespace morphomap::host::library
