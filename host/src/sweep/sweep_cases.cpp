#include "sweep/sweep_cases.hpp"

#include <fstream>

#include <nlohmann/json.hpp>

namespace morphomap::host::sweep {
namespace {

std::vector<std::string> split_commas(const std::string& text) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  for (;;) {
    const auto comma = text.find(',', start);
    parts.push_back(text.substr(start, comma - start));
    if (comma == std::string::npos) return parts;
    start = comma + 1;
  }
}

/// instance.param: two non-empty names joined by one dot.
bool is_param_name(const std::string& name) {
  const auto dot = name.find('.');
  return dot != std::string::npos && dot > 0 && dot + 1 < name.size() &&
         name.find('.', dot + 1) == std::string::npos;
}

std::string json_value_text(const nlohmann::json& v) {
  return v.is_string() ? v.get<std::string>() : v.dump();
}

}  // namespace

VariedParam parse_vary(const std::string& text) {
  const auto eq = text.find('=');
  const auto bad = [&](const std::string& why) {
    return SweepUsageError("--vary " + text + ": " + why +
                           " (expected instance.param=V1,V2,..., e.g. sense.threshold=1.03,1.06)");
  };
  if (eq == std::string::npos) throw bad("no '='");
  VariedParam v{text.substr(0, eq), split_commas(text.substr(eq + 1))};
  if (!is_param_name(v.name)) throw bad("'" + v.name + "' is not instance.param");
  for (const auto& value : v.values)
    if (value.empty()) throw bad("an empty value");
  return v;
}

std::vector<SweepCase> cartesian_cases(const std::vector<VariedParam>& varied, int seeds,
                                       const std::string& seed_param) {
  std::vector<VariedParam> all = varied;
  for (std::size_t i = 0; i < all.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (all[i].name == all[j].name)
        throw SweepUsageError("--vary " + all[i].name + " is given twice: list its values once");
  if (seeds > 0) {
    if (!is_param_name(seed_param))
      throw SweepUsageError("--seeds " + std::to_string(seeds) +
                            " needs --seed-param instance.param, the parameter that takes them");
    VariedParam s{seed_param, {}};
    for (int k = 1; k <= seeds; ++k) s.values.push_back(std::to_string(k));
    all.push_back(std::move(s));
  }
  std::vector<SweepCase> cases{SweepCase{}};
  for (const auto& p : all) {
    std::vector<SweepCase> next;
    for (const auto& c : cases)
      for (const auto& value : p.values) {
        SweepCase extended = c;
        extended.params.emplace_back(p.name, value);
        next.push_back(std::move(extended));
      }
    cases = std::move(next);
  }
  return cases;
}

std::vector<SweepCase> cases_from_file(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw SweepUsageError("--cases " + file.string() + ": cannot be read");
  nlohmann::ordered_json doc;
  try {
    doc = nlohmann::ordered_json::parse(in);
  } catch (const nlohmann::json::exception& e) {  // parse_error, or out_of_range (2e308)
    throw SweepUsageError("--cases " + file.string() + ": not JSON: " + e.what());
  }
  if (!doc.is_array() || doc.empty())
    throw SweepUsageError("--cases " + file.string() +
                          ": expected a non-empty array of objects, e.g. "
                          "[{\"sense.threshold\": 1.03}, {\"sense.threshold\": 1.06}]");
  std::vector<SweepCase> cases;
  for (std::size_t i = 0; i < doc.size(); ++i) {
    const auto where = "--cases " + file.string() + ": case " + std::to_string(i);
    if (!doc[i].is_object()) throw SweepUsageError(where + " is not an object");
    SweepCase c;
    for (const auto& [name, value] : doc[i].items()) {
      if (!is_param_name(name))
        throw SweepUsageError(where + ": '" + name + "' is not instance.param");
      if (value.is_object() || value.is_array() || value.is_null())
        throw SweepUsageError(where + ": " + name + " must be a number, a boolean or a string");
      c.params.emplace_back(name, json_value_text(value));
    }
    cases.push_back(std::move(c));
  }
  return cases;
}

std::string case_label(const SweepCase& c) {
  std::string label;
  for (const auto& [name, value] : c.params) {
    if (!label.empty()) label += ' ';
    label += name + "=" + value;
  }
  return label.empty() ? "(the model as it is)" : label;
}

}  // namespace morphomap::host::sweep
