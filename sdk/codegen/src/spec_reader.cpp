#include "morphomap/codegen/spec_reader.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>
#include <pugixml.hpp>

#include "morphomap/component/ports.hpp"
#include "morphomap/io/json_depth.hpp"

namespace morphomap::codegen {

namespace {

constexpr const char* kParamTypeList =
    "bool, int, real, string, vec3, enum, ints, reals, strings or pairs";

bool is_identifier(const std::string& s) {
  if (s.empty() || !(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_')) return false;
  return std::all_of(s.begin(), s.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
  });
}

std::optional<std::uint8_t> state_bit(const std::string& name) {
  if (name == "motion") return kStateMotion;
  if (name == "gmap") return kStateGMap;
  if (name == "clusters") return kStateClusters;
  if (name == "geometry") return kStateGeometry;
  if (name == "frame") return kStateFrame;
  return std::nullopt;
}

/// An enum's names become C++ enumerators: identifiers, not keywords, each once.
void check_choices(const SpecFile& s, const ParamSpec& p, const std::string& where) {
  static const std::vector<std::string> kKeywords = {
      "and",     "auto",   "bool",   "break",     "case",   "catch",  "char",   "class",   "const",
      "default", "delete", "do",     "double",    "else",   "enum",   "false",  "float",   "for",
      "if",      "int",    "long",   "namespace", "new",    "not",    "or",     "private", "public",
      "return",  "short",  "signed", "sizeof",    "static", "struct", "switch", "this",    "throw",
      "true",    "try",    "union",  "unsigned",  "using",  "void",   "while",  "xor"};
  if (p.choices.empty())
    throw SpecError(s.file.string(), where, "enum '" + p.name + "' lists no names");
  for (std::size_t i = 0; i < p.choices.size(); ++i) {
    const std::string& c = p.choices[i];
    if (!is_identifier(c) || std::find(kKeywords.begin(), kKeywords.end(), c) != kKeywords.end())
      throw SpecError(s.file.string(), where,
                      "enum '" + p.name + "': '" + c + "' is not an identifier that C++ allows");
    if (std::find(p.choices.begin(), p.choices.begin() + static_cast<long>(i), c) !=
        p.choices.begin() + static_cast<long>(i))
      throw SpecError(s.file.string(), where, "enum '" + p.name + "': '" + c + "' twice");
  }
}

/// Rules shared by both forms; `at(kind, index, field)` names the place for the message.
template <class Where>
void check_spec(const SpecFile& s, Where at) {
  const ComponentSpec& spec = s.spec;
  std::vector<std::string> seen;
  auto unique = [&](const std::string& name, const std::string& where) {
    if (std::find(seen.begin(), seen.end(), name) != seen.end())
      throw SpecError(s.file.string(), where, "the name '" + name + "' is used twice");
    seen.push_back(name);
  };
  for (std::size_t i = 0; i < spec.params.size(); ++i) {
    const auto& p = spec.params[i];
    unique(p.name, at("params", i, "name"));
    if (p.min && p.max && *p.min > *p.max)
      throw SpecError(s.file.string(), at("params", i, "min"), "min is greater than max");
    if (p.type == ParamType::enumeration) check_choices(s, p, at("params", i, "values"));
    if (p.type != ParamType::integer && p.type != ParamType::real)
      if (const std::string why = why_not_a_value(p, p.default_value); !why.empty())
        throw SpecError(s.file.string(), at("params", i, "default"),
                        "the default of '" + p.name + "': " + why);
    if (p.type == ParamType::integer || p.type == ParamType::real) {
      const double d = p.type == ParamType::integer
                           ? static_cast<double>(std::get<std::int64_t>(p.default_value))
                           : std::get<double>(p.default_value);
      if ((p.min && d < *p.min) || (p.max && d > *p.max))
        throw SpecError(s.file.string(), at("params", i, "default"),
                        "the default of '" + p.name + "' is outside [min, max]");
    }
  }
  seen.clear();
  for (const auto* ports : {&spec.inlets, &spec.outlets}) {
    const char* kind = ports == &spec.inlets ? "inlets" : "outlets";
    for (std::size_t i = 0; i < ports->size(); ++i) {
      const auto& port = (*ports)[i];
      unique(port.name, at(kind, i, "name"));
      const auto& builtin = builtin_port_types();
      const bool known = std::find(builtin.begin(), builtin.end(), port.type) != builtin.end() ||
                         std::any_of(s.custom_types.begin(), s.custom_types.end(),
                                     [&](const CustomPortType& c) { return c.name == port.type; });
      if (!known) {
        std::string names;
        for (const auto& b : builtin) {
          if (!names.empty()) names += ", ";
          names += b;
        }
        throw SpecError(s.file.string(), at(kind, i, "type"),
                        "unknown port type '" + port.type + "' (built-in: " + names +
                            "; a pack's own type is written pack.name with cpp and include)");
      }
    }
  }
}

std::string read_text(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw SpecError(file.string(), "0", "cannot read the spec file");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// --- XML ---------------------------------------------------------------------------------------

struct XmlReader {
  const std::string& text;
  const std::string& file;

  std::string line(const pugi::xml_node& n) const {
    const auto offset = static_cast<std::size_t>(std::max<std::ptrdiff_t>(0, n.offset_debug()));
    return std::to_string(
        1 + std::count(text.begin(),
                       text.begin() + static_cast<std::ptrdiff_t>(std::min(offset, text.size())),
                       '\n'));
  }
  [[noreturn]] void fail(const pugi::xml_node& n, const std::string& what) const {
    throw SpecError(file, line(n), what);
  }

  std::string required(const pugi::xml_node& n, const char* attr) const {
    const auto a = n.attribute(attr);
    if (!a) fail(n, std::string("<") + n.name() + "> needs the attribute " + attr);
    return a.value();
  }
  std::optional<double> number(const pugi::xml_node& n, const char* attr) const {
    const auto a = n.attribute(attr);
    if (!a) return std::nullopt;
    char* end = nullptr;
    const double v = std::strtod(a.value(), &end);
    if (end == a.value() || *end != '\0' || !std::isfinite(v))
      fail(n, std::string("attribute ") + attr + "=\"" + a.value() + "\" is not a finite number");
    return v;
  }
  ParamValue value(const pugi::xml_node& n, ParamType type, const std::string& textv) const {
    std::istringstream in(textv);
    auto bad = [&]() -> ParamValue {
      fail(n, "default=\"" + textv + "\" is not a " + to_string(type));
    };
    switch (type) {
      case ParamType::boolean:
        if (textv == "true") return true;
        if (textv == "false") return false;
        return bad();
      case ParamType::integer: {
        long long v;
        if (!(in >> v) || !in.eof()) return bad();
        return static_cast<std::int64_t>(v);
      }
      case ParamType::real: {
        double v;
        if (!(in >> v) || !in.eof()) return bad();
        return v;
      }
      case ParamType::string:
      case ParamType::enumeration:
        return textv;
      case ParamType::vec3: {
        glm::vec3 v;
        if (!(in >> v.x >> v.y >> v.z)) return bad();
        return v;
      }
      case ParamType::ints:
      case ParamType::pairs: {
        std::vector<std::int64_t> v;
        for (long long x; in >> x;) v.push_back(x);
        if (!in.eof()) return bad();
        if (type == ParamType::ints) return v;
        if (v.size() % 2)
          fail(n, "default=\"" + textv + "\": pairs need an even count of integers");
        std::vector<IntPair> pairs;
        for (std::size_t i = 0; i + 1 < v.size(); i += 2) pairs.push_back({v[i], v[i + 1]});
        return pairs;
      }
      case ParamType::reals: {
        std::vector<double> v;
        for (double x; in >> x;) v.push_back(x);
        if (!in.eof()) return bad();
        return v;
      }
      case ParamType::strings: {
        std::vector<std::string> v;
        for (std::string x; in >> x;) v.push_back(x);
        return v;
      }
    }
    return bad();
  }
};

}  // namespace

SpecFile read_spec_xml(const std::string& text, const std::string& file) {
  SpecFile out;
  out.file = file;
  pugi::xml_document doc;
  const auto parsed = doc.load_buffer(text.data(), text.size());
  XmlReader r{text, file};
  if (!parsed) {
    const auto line =
        1 + std::count(text.begin(),
                       text.begin() + std::min<std::ptrdiff_t>(
                                          parsed.offset, static_cast<std::ptrdiff_t>(text.size())),
                       '\n');
    throw SpecError(file, std::to_string(line),
                    std::string("not well-formed XML: ") + parsed.description());
  }
  const auto c = doc.child("component");
  if (!c)
    throw SpecError(file, "1", "expected a <component name=\"...\" family=\"...\"> root element");
  ComponentSpec& spec = out.spec;
  spec.name = r.required(c, "name");
  if (!is_identifier(spec.name))
    r.fail(c, "component name '" + spec.name + "' is not an identifier");
  const auto family = family_from_string(r.required(c, "family"));
  if (!family)
    r.fail(c, "unknown family '" + std::string(c.attribute("family").value()) +
                  "' (expected sensor, global_clusterer, local_clusterer, cell_selector, "
                  "topological_modifier, animator, control_flow or io)");
  spec.family = *family;
  for (const auto& n : c.children()) {
    if (n.type() != pugi::node_element) continue;
    const std::string tag = n.name();
    if (tag == "doc") {
      spec.doc = n.text().get();
    } else if (tag == "param") {
      ParamSpec p;
      p.name = r.required(n, "name");
      if (!is_identifier(p.name)) r.fail(n, "parameter name '" + p.name + "' is not an identifier");
      const auto type = param_type_from_string(r.required(n, "type"));
      if (!type)
        r.fail(n, "unknown parameter type '" + std::string(n.attribute("type").value()) +
                      "' (expected " + kParamTypeList + ")");
      p.type = *type;
      if (p.type == ParamType::enumeration) {
        std::istringstream names(r.required(n, "values"));
        for (std::string name; names >> name;) p.choices.push_back(name);
      } else if (n.attribute("values")) {
        r.fail(n, "values=\"...\" is for a parameter of type enum");
      }
      p.default_value = r.value(n, p.type, r.required(n, "default"));
      p.min = r.number(n, "min");
      p.max = r.number(n, "max");
      p.doc = n.attribute("doc").value();
      spec.params.push_back(std::move(p));
    } else if (tag == "inlet" || tag == "outlet") {
      PortSpec port;
      port.name = r.required(n, "name");
      if (!is_identifier(port.name))
        r.fail(n, "port name '" + port.name + "' is not an identifier");
      port.type = r.required(n, "type");
      port.doc = n.attribute("doc").value();
      port.optional = n.attribute("optional").as_bool(false);
      if (tag == "outlet" && n.attribute("optional")) r.fail(n, "only inlets can be optional");
      if (n.attribute("cpp"))
        out.custom_types.push_back(
            {port.type, n.attribute("cpp").value(), r.required(n, "include")});
      (tag == "inlet" ? spec.inlets : spec.outlets).push_back(std::move(port));
    } else if (tag == "state") {
      for (const char* attr : {"reads", "writes"}) {
        std::istringstream words(n.attribute(attr).value());
        std::string w;
        while (words >> w) {
          const auto bit = state_bit(w);
          if (!bit)
            r.fail(n, "unknown state variable '" + w +
                          "' (expected motion, gmap, clusters, geometry, frame)");
          (std::string(attr) == "reads" ? spec.reads : spec.writes) |= *bit;
        }
      }
    } else {
      r.fail(n, "unknown element <" + tag + "> (expected doc, param, inlet, outlet, state)");
    }
  }
  // the line of the n-th element of a kind, for the shared checks
  check_spec(out, [&](const char* kind, std::size_t index, const char*) {
    const std::string tag = std::string(kind) == "params"   ? "param"
                            : std::string(kind) == "inlets" ? "inlet"
                                                            : "outlet";
    std::size_t k = 0;
    for (const auto& n : c.children(tag.c_str()))
      if (k++ == index) return r.line(n);
    return r.line(c);
  });
  return out;
}

// --- JSON --------------------------------------------------------------------------------------

namespace {

using nlohmann::json;

/// Reads the JSON form; every message names the JSON pointer of the place.
struct JsonReader {
  const std::string& file;

  [[noreturn]] void fail(const std::string& pointer, const std::string& what) const {
    throw SpecError(file, pointer, what);
  }
  std::string string_at(const json& obj, const std::string& key, const std::string& pointer,
                        bool required) const {
    if (!obj.contains(key)) {
      if (required) fail(pointer + "/" + key, "missing (expected a string)");
      return std::string();
    }
    if (!obj[key].is_string())
      fail(pointer + "/" + key, "expected a string, got " + obj[key].dump());
    return obj[key].get<std::string>();
  }
};

json parse_spec_json(const std::string& text, const std::string& file) {
  if (const auto at = json_too_deep_at(text); at != std::string::npos)
    throw SpecError(
        file, "byte " + std::to_string(at),
        "nested deeper than " + std::to_string(kMaxJsonDepth) + " levels, more than any spec");
  try {
    return json::parse(text);
  } catch (const json::parse_error& e) {
    throw SpecError(file, "byte " + std::to_string(e.byte),
                    std::string("not valid JSON: ") + e.what());
  } catch (const json::out_of_range& e) {  // a number it cannot hold, such as 2e308
    throw SpecError(file, "a number", std::string("not valid JSON: ") + e.what());
  }
}

/// The document is an object of known keys only.
void check_top_level(const JsonReader& r, const json& doc) {
  if (!doc.is_object())
    r.fail("", "expected an object {\"component\": \"Name\", \"family\": \"...\", ...}");
  static const std::vector<std::string> kKeys = {"$schema", "component", "family",  "doc",
                                                 "params",  "inlets",    "outlets", "state"};
  for (const auto& [key, value] : doc.items())
    if (std::find(kKeys.begin(), kKeys.end(), key) == kKeys.end())
      r.fail("/" + key,
             "unknown key (expected component, family, doc, params, inlets, outlets, state)");
}

/// A JSON array whose every entry `fits`.
bool array_of(const json& d, bool (json::*fits)() const) {
  return d.is_array() &&
         std::all_of(d.begin(), d.end(), [&](const json& x) { return (x.*fits)(); });
}

/// A parameter's default, of its type.
ParamValue json_default(const JsonReader& r, const json& j, ParamType type,
                        const std::string& ptr) {
  if (!j.contains("default")) r.fail(ptr + "/default", "missing (every parameter has a default)");
  const json& d = j["default"];
  const bool ok =
      (type == ParamType::boolean && d.is_boolean()) ||
      (type == ParamType::integer && d.is_number_integer()) ||
      (type == ParamType::real && d.is_number()) ||
      ((type == ParamType::string || type == ParamType::enumeration) && d.is_string()) ||
      (type == ParamType::vec3 && d.size() == 3 && array_of(d, &json::is_number)) ||
      (type == ParamType::ints && array_of(d, &json::is_number_integer)) ||
      (type == ParamType::reals && array_of(d, &json::is_number)) ||
      (type == ParamType::strings && array_of(d, &json::is_string)) ||
      (type == ParamType::pairs && d.is_array() &&
       std::all_of(d.begin(), d.end(), [](const json& x) {
         return x.size() == 2 && array_of(x, &json::is_number_integer);
       }));
  if (!ok)
    r.fail(ptr + "/default", std::string("expected a ") + to_string(type) + ", got " + d.dump());
  switch (type) {
    case ParamType::boolean:
      return d.get<bool>();
    case ParamType::integer:
      return d.get<std::int64_t>();
    case ParamType::real:
      return d.get<double>();
    case ParamType::string:
    case ParamType::enumeration:
      return d.get<std::string>();
    case ParamType::vec3:
      return glm::vec3(d[0].get<float>(), d[1].get<float>(), d[2].get<float>());
    case ParamType::ints:
      return d.get<std::vector<std::int64_t>>();
    case ParamType::reals:
      return d.get<std::vector<double>>();
    case ParamType::strings:
      return d.get<std::vector<std::string>>();
    case ParamType::pairs:
      return d.get<std::vector<IntPair>>();
  }
  r.fail(ptr + "/type", "unknown parameter type");
}

ParamSpec read_json_param(const JsonReader& r, const json& j, const std::string& ptr) {
  if (!j.is_object()) r.fail(ptr, "expected {\"name\", \"type\", \"default\", ...}");
  ParamSpec p;
  p.name = r.string_at(j, "name", ptr, true);
  if (!is_identifier(p.name))
    r.fail(ptr + "/name", "parameter name '" + p.name + "' is not an identifier");
  const auto type = param_type_from_string(r.string_at(j, "type", ptr, true));
  if (!type)
    r.fail(ptr + "/type", std::string("unknown parameter type (expected ") + kParamTypeList + ")");
  p.type = *type;
  if (j.contains("values")) {
    if (p.type != ParamType::enumeration)
      r.fail(ptr + "/values", "values are for a parameter of type enum");
    if (!array_of(j["values"], &json::is_string))
      r.fail(ptr + "/values", "expected an array of names");
    p.choices = j["values"].get<std::vector<std::string>>();
  } else if (p.type == ParamType::enumeration) {
    r.fail(ptr + "/values", "missing (an enum parameter lists the names it may take)");
  }
  p.default_value = json_default(r, j, p.type, ptr);
  for (const char* bound : {"min", "max"})
    if (j.contains(bound)) {
      if (!j[bound].is_number()) r.fail(ptr + "/" + bound, "expected a number");
      (std::string(bound) == "min" ? p.min : p.max) = j[bound].get<double>();
    }
  p.doc = r.string_at(j, "doc", ptr, false);
  return p;
}

void read_json_params(const JsonReader& r, const json& doc, ComponentSpec& spec) {
  if (!doc.contains("params")) return;
  if (!doc["params"].is_array()) r.fail("/params", "expected an array of parameters");
  for (std::size_t i = 0; i < doc["params"].size(); ++i)
    spec.params.push_back(read_json_param(r, doc["params"][i], "/params/" + std::to_string(i)));
}

/// One inlet or outlet; a port of a pack's own type adds that type to `custom_types`.
PortSpec read_json_port(const JsonReader& r, const json& j, const std::string& ptr, bool outlet,
                        std::vector<CustomPortType>& custom_types) {
  if (!j.is_object()) r.fail(ptr, "expected {\"name\", \"type\", \"doc\"}");
  PortSpec port;
  port.name = r.string_at(j, "name", ptr, true);
  if (!is_identifier(port.name))
    r.fail(ptr + "/name", "port name '" + port.name + "' is not an identifier");
  port.type = r.string_at(j, "type", ptr, true);
  port.doc = r.string_at(j, "doc", ptr, false);
  if (j.contains("optional")) {
    if (!j["optional"].is_boolean()) r.fail(ptr + "/optional", "expected true or false");
    if (outlet) r.fail(ptr + "/optional", "only inlets can be optional");
    port.optional = j["optional"].get<bool>();
  }
  if (j.contains("cpp"))
    custom_types.push_back(
        {port.type, r.string_at(j, "cpp", ptr, true), r.string_at(j, "include", ptr, true)});
  return port;
}

void read_json_ports(const JsonReader& r, const json& doc, SpecFile& out) {
  for (const char* kind : {"inlets", "outlets"}) {
    if (!doc.contains(kind)) continue;
    if (!doc[kind].is_array()) r.fail(std::string("/") + kind, "expected an array of ports");
    const bool outlets = std::string(kind) == "outlets";
    for (std::size_t i = 0; i < doc[kind].size(); ++i) {
      const std::string ptr = std::string("/") + kind + "/" + std::to_string(i);
      PortSpec port = read_json_port(r, doc[kind][i], ptr, outlets, out.custom_types);
      (outlets ? out.spec.outlets : out.spec.inlets).push_back(std::move(port));
    }
  }
}

/// {"reads": [...], "writes": [...]}: names of state variables, as bits.
void read_json_state(const JsonReader& r, const json& doc, ComponentSpec& spec) {
  if (!doc.contains("state")) return;
  const json& st = doc["state"];
  if (!st.is_object()) r.fail("/state", "expected {\"reads\": [...], \"writes\": [...]}");
  for (const char* kind : {"reads", "writes"}) {
    if (!st.contains(kind)) continue;
    if (!st[kind].is_array())
      r.fail(std::string("/state/") + kind, "expected an array of state variable names");
    for (std::size_t i = 0; i < st[kind].size(); ++i) {
      const std::string ptr = std::string("/state/") + kind + "/" + std::to_string(i);
      const auto bit =
          st[kind][i].is_string() ? state_bit(st[kind][i].get<std::string>()) : std::nullopt;
      if (!bit)
        r.fail(ptr, "unknown state variable " + st[kind][i].dump() +
                        " (expected motion, gmap, clusters, geometry, frame)");
      (std::string(kind) == "reads" ? spec.reads : spec.writes) |= *bit;
    }
  }
}

}  // namespace

SpecFile read_spec_json(const std::string& text, const std::string& file) {
  SpecFile out;
  out.file = file;
  const json doc = parse_spec_json(text, file);
  const JsonReader r{file};
  check_top_level(r, doc);
  ComponentSpec& spec = out.spec;
  spec.name = r.string_at(doc, "component", "", true);
  if (!is_identifier(spec.name))
    r.fail("/component", "component name '" + spec.name + "' is not an identifier");
  const auto family = family_from_string(r.string_at(doc, "family", "", true));
  if (!family) r.fail("/family", "unknown family '" + doc["family"].get<std::string>() + "'");
  spec.family = *family;
  spec.doc = r.string_at(doc, "doc", "", false);
  read_json_params(r, doc, spec);
  read_json_ports(r, doc, out);
  read_json_state(r, doc, spec);
  check_spec(out, [](const char* kind, std::size_t index, const char* field) {
    return "/" + std::string(kind) + "/" + std::to_string(index) + "/" + field;
  });
  return out;
}

SpecFile read_spec_file(const std::filesystem::path& file) {
  const std::string text = read_text(file);
  const auto ext = file.extension().string();
  if (ext == ".xml") return read_spec_xml(text, file.string());
  if (ext == ".json") return read_spec_json(text, file.string());
  throw SpecError(file.string(), "0", "a spec is a .xml or a .json file");
}

}  // namespace morphomap::codegen
