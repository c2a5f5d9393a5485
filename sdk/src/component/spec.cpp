#include "morphomap/component/spec.hpp"

#include <algorithm>
#include <iterator>
#include <sstream>

#include "morphomap/component/component.hpp"

namespace morphomap {

namespace {
constexpr std::pair<Family, const char*> kFamilies[] = {
    {Family::sensor, "sensor"},
    {Family::global_clusterer, "global_clusterer"},
    {Family::local_clusterer, "local_clusterer"},
    {Family::cell_selector, "cell_selector"},
    {Family::topological_modifier, "topological_modifier"},
    {Family::animator, "animator"},
    {Family::control_flow, "control_flow"},
    {Family::io, "io"},
};
constexpr std::pair<ParamType, const char*> kParamTypes[] = {
    {ParamType::boolean, "bool"},  {ParamType::integer, "int"}, {ParamType::real, "real"},
    {ParamType::string, "string"}, {ParamType::vec3, "vec3"},   {ParamType::enumeration, "enum"},
    {ParamType::ints, "ints"},     {ParamType::reals, "reals"}, {ParamType::strings, "strings"},
    {ParamType::pairs, "pairs"},
};
// ParamValue's alternatives, in order
constexpr ParamType kStoredAs[] = {ParamType::boolean, ParamType::integer, ParamType::real,
                                   ParamType::string,  ParamType::vec3,    ParamType::ints,
                                   ParamType::reals,   ParamType::strings, ParamType::pairs};
static_assert(std::size(kStoredAs) == std::variant_size_v<ParamValue>);

std::string quoted_json(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    if (c == '\n') {
      out += "\\n";
      continue;
    }
    out += c;
  }
  return out + "\"";
}

template <class T>
void write_json(std::ostream& out, const T& v) {
  if constexpr (std::is_same_v<T, bool>)
    out << (v ? "true" : "false");
  else if constexpr (std::is_same_v<T, std::string>)
    out << quoted_json(v);
  else if constexpr (std::is_same_v<T, glm::vec3>)
    out << "[" << v.x << ", " << v.y << ", " << v.z << "]";
  else if constexpr (std::is_same_v<T, IntPair>)
    out << "[" << v[0] << ", " << v[1] << "]";
  else if constexpr (std::is_arithmetic_v<T>)
    out << v;
  else {  // a list
    out << "[";
    for (std::size_t i = 0; i < v.size(); ++i) {
      if (i) out << ", ";
      write_json(out, v[i]);
    }
    out << "]";
  }
}

std::string outside(const ParamSpec& p, double x) {
  if ((!p.min || x >= *p.min) && (!p.max || x <= *p.max)) return {};
  return format_number(x) + " is outside [" + (p.min ? format_number(*p.min) : "-inf") + ", " +
         (p.max ? format_number(*p.max) : "+inf") + "]";
}

}  // namespace

const char* to_string(Family family) {
  for (const auto& [f, name] : kFamilies)
    if (f == family) return name;
  return "?";
}

std::optional<Family> family_from_string(const std::string& name) {
  for (const auto& [f, n] : kFamilies)
    if (name == n) return f;
  return std::nullopt;
}

const char* to_string(ParamType type) {
  for (const auto& [t, name] : kParamTypes)
    if (t == type) return name;
  return "?";
}

std::optional<ParamType> param_type_from_string(const std::string& name) {
  for (const auto& [t, n] : kParamTypes)
    if (name == n) return t;
  return std::nullopt;
}

ParamType type_of(const ParamValue& value) {
  return kStoredAs[value.index()];
}

std::string to_string(const ParamValue& value) {
  std::ostringstream out;
  std::visit([&](const auto& v) { write_json(out, v); }, value);
  return out.str();
}

std::string why_not_a_value(const ParamSpec& p, const ParamValue& value) {
  const ParamType stored = p.type == ParamType::enumeration ? ParamType::string : p.type;
  if (type_of(value) != stored)
    return std::string("expects ") + to_string(p.type) + ", got " + to_string(type_of(value));
  if (p.type == ParamType::enumeration) {
    const auto& name = std::get<std::string>(value);
    if (std::find(p.choices.begin(), p.choices.end(), name) != p.choices.end()) return {};
    std::string list;
    for (const auto& c : p.choices) list += (list.empty() ? "" : ", ") + c;
    return "'" + name + "' is not one of " + list;
  }
  if (p.type == ParamType::integer)
    return outside(p, static_cast<double>(std::get<std::int64_t>(value)));
  if (p.type == ParamType::real) return outside(p, std::get<double>(value));
  if (p.type == ParamType::ints)
    for (const auto x : std::get<std::vector<std::int64_t>>(value))
      if (auto why = outside(p, static_cast<double>(x)); !why.empty()) return "an entry: " + why;
  if (p.type == ParamType::reals)
    for (const auto x : std::get<std::vector<double>>(value))
      if (auto why = outside(p, x); !why.empty()) return "an entry: " + why;
  if (p.type == ParamType::pairs)
    for (const auto& pair : std::get<std::vector<IntPair>>(value))
      for (const auto x : pair)
        if (auto why = outside(p, static_cast<double>(x)); !why.empty()) return "an entry: " + why;
  return {};
}

std::string format_number(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

std::string state_names(std::uint8_t mask) {
  static constexpr std::pair<std::uint8_t, const char*> kNames[] = {{kStateMotion, "motion"},
                                                                    {kStateGMap, "gmap"},
                                                                    {kStateClusters, "clusters"},
                                                                    {kStateGeometry, "geometry"},
                                                                    {kStateFrame, "frame"}};
  std::string out;
  for (const auto& [bit, name] : kNames)
    if (mask & bit) {
      if (!out.empty()) out += ' ';
      out += name;
    }
  return out;
}

const ParamSpec* ComponentSpec::param(const std::string& param_name) const {
  for (const auto& p : params)
    if (p.name == param_name) return &p;
  return nullptr;
}

ComponentSpecBuilder::ComponentSpecBuilder(std::string name, Family family) {
  spec_.name = std::move(name);
  spec_.family = family;
}
ComponentSpecBuilder& ComponentSpecBuilder::doc(std::string text) {
  spec_.doc = std::move(text);
  return *this;
}
ComponentSpecBuilder& ComponentSpecBuilder::param_bool(std::string name, bool def,
                                                       std::string doc) {
  spec_.params.push_back({std::move(name), ParamType::boolean, def, {}, {}, std::move(doc)});
  return *this;
}
ComponentSpecBuilder& ComponentSpecBuilder::param_int(std::string name, std::int64_t def,
                                                      std::optional<double> min,
                                                      std::optional<double> max, std::string doc) {
  spec_.params.push_back({std::move(name), ParamType::integer, def, min, max, std::move(doc)});
  return *this;
}
ComponentSpecBuilder& ComponentSpecBuilder::param_real(std::string name, double def,
                                                       std::optional<double> min,
                                                       std::optional<double> max, std::string doc) {
  spec_.params.push_back({std::move(name), ParamType::real, def, min, max, std::move(doc)});
  return *this;
}
ComponentSpecBuilder& ComponentSpecBuilder::param_string(std::string name, std::string def,
                                                         std::string doc) {
  spec_.params.push_back(
      {std::move(name), ParamType::string, std::move(def), {}, {}, std::move(doc)});
  return *this;
}
ComponentSpecBuilder& ComponentSpecBuilder::param_vec3(std::string name, glm::vec3 def,
                                                       std::string doc) {
  spec_.params.push_back({std::move(name), ParamType::vec3, def, {}, {}, std::move(doc)});
  return *this;
}
ComponentSpecBuilder& ComponentSpecBuilder::param_enum(std::string name, std::string def,
                                                       std::vector<std::string> choices,
                                                       std::string doc) {
  spec_.params.push_back({std::move(name),
                          ParamType::enumeration,
                          std::move(def),
                          {},
                          {},
                          std::move(doc),
                          std::move(choices)});
  return *this;
}
ComponentSpecBuilder& ComponentSpecBuilder::param_list(std::string name, ParamType type,
                                                       ParamValue def, std::optional<double> min,
                                                       std::optional<double> max, std::string doc) {
  spec_.params.push_back({std::move(name), type, std::move(def), min, max, std::move(doc)});
  return *this;
}
ComponentSpecBuilder& ComponentSpecBuilder::inlet(std::string name, std::string type,
                                                  std::string doc, bool optional) {
  spec_.inlets.push_back({std::move(name), std::move(type), std::move(doc), optional});
  return *this;
}
ComponentSpecBuilder& ComponentSpecBuilder::outlet(std::string name, std::string type,
                                                   std::string doc) {
  spec_.outlets.push_back({std::move(name), std::move(type), std::move(doc)});
  return *this;
}
ComponentSpecBuilder& ComponentSpecBuilder::reads(std::uint8_t state) {
  spec_.reads |= state;
  return *this;
}
ComponentSpecBuilder& ComponentSpecBuilder::writes(std::uint8_t state) {
  spec_.writes |= state;
  return *this;
}

std::size_t Context::port_index(const std::vector<PortSpec>& ports, const std::string& name,
                                const char* kind) {
  for (std::size_t i = 0; i < ports.size(); ++i)
    if (ports[i].name == name) return i;
  throw ComponentError(std::string("no ") + kind + " '" + name + "'");
}

ComponentError Context::port_type_error(const std::string& port, const char* wanted,
                                        const std::string& held) {
  return ComponentError("port '" + port + "' holds " + held + ", read as " + wanted);
}

const std::vector<std::string>& builtin_port_types() {
  static const std::vector<std::string> names = {"bool", "int",   "real",        "string", "vec3",
                                                 "ints", "reals", "point_pairs", "darts",  "cells"};
  return names;
}

void Context::request_jump(long long offset) {
  if (spec_.family != Family::control_flow)
    throw ComponentError("only a control_flow component may change the order of a line");
  if (offset == 0) throw ComponentError("a jump of 0 steps would run this component again forever");
  jump_ = offset;
}

const MotionSource& Context::motion() const {
  if (!(spec_.reads & kStateMotion))
    throw ComponentError(
        "reads the motion but its spec does not declare it: add motion to <state reads=...>");
  if (!state_.motion)
    throw ComponentError(
        "the model has no motion: give one in \"inputs\": {\"motion\": \"cloth.pc2\"}");
  return *state_.motion;
}

void Context::set_motion(std::shared_ptr<const MotionSource> motion) {
  if (!(spec_.writes & kStateMotion))
    throw ComponentError(
        "sets the motion but its spec does not declare it: add motion to <state writes=...>");
  state_.motion = std::move(motion);
}

Clusters& Context::clusters() {
  if (!((spec_.reads | spec_.writes) & kStateClusters))
    throw ComponentError(
        "uses the clusters but its spec declares no access to them: add clusters to <state ...>");
  return state_.clusters;
}

void Context::set_gmap(GMap map) {
  if (!(spec_.writes & kStateGMap))
    throw ComponentError(
        "sets the G-map but its spec does not declare it: add gmap to <state writes=...>");
  state_.gmap = std::move(map);
}

GMap& Context::gmap() {
  if (!((spec_.reads | spec_.writes) & kStateGMap))
    throw ComponentError(
        "uses the G-map but its spec declares no access to it: add gmap to <state reads=...>");
  if (!state_.gmap)
    throw ComponentError(
        "no G-map yet: put a builder (core.QuadGrid, ...) in the initial_geometry line");
  return *state_.gmap;
}

}  // namespace morphomap
