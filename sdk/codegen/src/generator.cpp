#include "morphomap/codegen/generator.hpp"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <set>
#include <sstream>

#include "morphomap/io/write_atomically.hpp"

namespace morphomap::codegen {

namespace {

/// A C++ string literal for any text.
std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\t':
        out += "\\t";
        break;
      default:
        out += c;
    }
  }
  return out + "\"";
}

std::string number(double v) {
  std::ostringstream out;
  out.precision(17);
  out << v;
  std::string s = out.str();
  if (s.find_first_of(".eE") == std::string::npos && s.find("inf") == std::string::npos) s += ".0";
  return s;
}

std::string optional_number(const std::optional<double>& v) {
  return v ? number(*v) : "std::nullopt";
}

/// on_refused -> OnRefused: the C++ enum an enum parameter is read as.
std::string enum_type_name(const std::string& param) {
  std::string out;
  bool upper = true;
  for (const char c : param) {
    if (c == '_') {
      upper = true;
      continue;
    }
    out += upper ? static_cast<char>(std::toupper(static_cast<unsigned char>(c))) : c;
    upper = false;
  }
  return out;
}

const char* param_type_enumerator(ParamType t) {
  switch (t) {
    case ParamType::ints:
      return "ints";
    case ParamType::reals:
      return "reals";
    case ParamType::strings:
      return "strings";
    default:
      return "pairs";
  }
}

std::string param_cpp(const ParamSpec& p) {
  switch (p.type) {
    case ParamType::boolean:
      return "bool";
    case ParamType::integer:
      return "std::int64_t";
    case ParamType::real:
      return "double";
    case ParamType::string:
      return "std::string";
    case ParamType::vec3:
      return "glm::vec3";
    case ParamType::enumeration:
      return enum_type_name(p.name);
    case ParamType::ints:
      return "const std::vector<std::int64_t>&";
    case ParamType::reals:
      return "const std::vector<double>&";
    case ParamType::strings:
      return "const std::vector<std::string>&";
    case ParamType::pairs:
      return "const std::vector<morphomap::IntPair>&";
  }
  return "?";
}

/// The Context call that reads the parameter (an enum: through its generated conversion).
std::string param_read(const ParamSpec& p) {
  static const std::pair<ParamType, const char*> kGetters[] = {
      {ParamType::boolean, "param_bool"}, {ParamType::integer, "param_int"},
      {ParamType::real, "param_real"},    {ParamType::string, "param_string"},
      {ParamType::vec3, "param_vec3"},    {ParamType::ints, "param_ints"},
      {ParamType::reals, "param_reals"},  {ParamType::strings, "param_strings"},
      {ParamType::pairs, "param_pairs"},  {ParamType::enumeration, "param_string"}};
  std::string getter = "?";
  for (const auto& [type, name] : kGetters)
    if (type == p.type) getter = name;
  const std::string read = "context." + getter + "(" + quoted(p.name) + ")";
  if (p.type != ParamType::enumeration) return read;
  return "to_" + p.name + "(" + read + ")";
}

std::string port_cpp(const SpecFile& s, const std::string& type) {
  static const std::pair<const char*, const char*> kBuiltin[] = {
      {"bool", "bool"},
      {"int", "std::int64_t"},
      {"real", "double"},
      {"string", "std::string"},
      {"vec3", "glm::vec3"},
      {"ints", "morphomap::Ints"},
      {"reals", "morphomap::Reals"},
      {"point_pairs", "morphomap::PointPairs"},
      {"darts", "morphomap::Darts"},
      {"cells", "morphomap::Cells"},
  };
  for (const auto& [name, cpp] : kBuiltin)
    if (type == name) return cpp;
  for (const auto& c : s.custom_types)
    if (c.name == type) return c.cpp;
  return "?";
}

std::string state_mask(std::uint8_t mask) {
  static const std::pair<std::uint8_t, const char*> kBits[] = {
      {kStateMotion, "morphomap::kStateMotion"},
      {kStateGMap, "morphomap::kStateGMap"},
      {kStateClusters, "morphomap::kStateClusters"},
      {kStateGeometry, "morphomap::kStateGeometry"},
      {kStateFrame, "morphomap::kStateFrame"}};
  std::string out;
  for (const auto& [bit, name] : kBits)
    if (mask & bit) {
      if (!out.empty()) out += " | ";
      out += name;
    }
  return out;
}

template <class T>
std::string list_literal(const std::vector<T>& v, const std::string& type) {
  std::string out = "std::vector<" + type + ">{";
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (i) out += ", ";
    if constexpr (std::is_same_v<T, std::string>)
      out += quoted(v[i]);
    else if constexpr (std::is_same_v<T, double>)
      out += number(v[i]);
    else if constexpr (std::is_same_v<T, IntPair>)
      out += "morphomap::IntPair{" + std::to_string(v[i][0]) + ", " + std::to_string(v[i][1]) + "}";
    else
      out += "std::int64_t{" + std::to_string(v[i]) + "}";
  }
  return out + "}";
}

std::string default_literal(const ParamSpec& p) {
  return std::visit(
      [](const auto& v) -> std::string {
        using T = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<T, bool>)
          return v ? "true" : "false";
        else if constexpr (std::is_same_v<T, std::int64_t>)
          return "std::int64_t{" + std::to_string(v) + "}";
        else if constexpr (std::is_same_v<T, double>)
          return number(v);
        else if constexpr (std::is_same_v<T, std::string>)
          return quoted(v);
        else if constexpr (std::is_same_v<T, glm::vec3>)
          return "glm::vec3(" + number(v.x) + "f, " + number(v.y) + "f, " + number(v.z) + "f)";
        else if constexpr (std::is_same_v<T, std::vector<std::int64_t>>)
          return list_literal(v, "std::int64_t");
        else if constexpr (std::is_same_v<T, std::vector<double>>)
          return list_literal(v, "double");
        else if constexpr (std::is_same_v<T, std::vector<std::string>>)
          return list_literal(v, "std::string");
        else
          return list_literal(v, "morphomap::IntPair");
      },
      p.default_value);
}

}  // namespace

std::string pack_namespace(const std::string& pack) {
  return "morphomap_pack_" + pack;
}

namespace {

/// The code of `line` without its comments; `in_comment` carries a /* comment across lines.
std::string code_of(const std::string& line, bool& in_comment) {
  std::string code;
  for (std::size_t i = 0; i < line.size(); ++i) {
    if (in_comment) {
      if (line.compare(i, 2, "*/") == 0) {
        in_comment = false;
        ++i;
      }
    } else if (line.compare(i, 2, "//") == 0) {
      break;
    } else if (line.compare(i, 2, "/*") == 0) {
      in_comment = true;
      ++i;
    } else {
      code += line[i];
    }
  }
  return code;
}

/// Whether `code` names the function `name`: that identifier (not a longer one), then '('.
bool names_function(const std::string& code, const std::string& name) {
  const auto identifier = [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
  };
  for (auto at = code.find(name); at != std::string::npos; at = code.find(name, at + 1)) {
    const auto after = code.find_first_not_of(" \t", at + name.size());
    if ((at == 0 || !identifier(code[at - 1])) && after != std::string::npos && code[after] == '(')
      return true;
  }
  return false;
}

/// The name of an old-form section marker on `line` ("process" of "// @process"), or empty.
std::string old_marker(const std::string& line) {
  static const char* const kOldMarkers[] = {"members", "helpers", "process",
                                            "save",    "load",    "stateless"};
  const auto first = line.find_first_not_of(" \t");
  if (first == std::string::npos || line.compare(first, 4, "// @") != 0) return {};
  const auto end = line.find_first_of(" \t\r", first + 4);
  const std::string name =
      line.substr(first + 4, end == std::string::npos ? std::string::npos : end - first - 4);
  for (const char* marker : kOldMarkers)
    if (name == marker) return name;
  return {};
}

/// How a snippet of `component` is written, for the messages that refuse one.
std::string snippet_form(const std::string& component) {
  return "a snippet is a C++ file: #include \"" + component + ".generated.hpp\", then `class " +
         component + " final : public " + component +
         "Base` defining `void execute(const Params& param, const Inlets& in, Outlets& out) "
         "override`, then MORPHOMAP_COMPONENT(morphomap_pack_<pack>::" +
         component +
         ") (docs/components/writing-a-component.md, and `morphomap new-component` writes one)";
}

SpecError old_form_error(const std::string& file, int line, const std::string& marker,
                         const std::string& component) {
  return SpecError(
      file, std::to_string(line),
      "'// @" + marker +
          "' marks a section of the old snippet form, which is no longer read. To convert: " +
          snippet_form(component) +
          "; @members become members of the class, @helpers ordinary code at namespace scope "
          "(#includes at the top), @process the body of execute (gmap, motion, clusters, frame "
          "and context are then the accessors gmap(), motion(), clusters(), frame(), context()), "
          "@save and @load the functions save_state(StateWriter& archive) const and "
          "load_state(StateReader& archive), and @stateless the declaration `static constexpr "
          "Persistence persistence_kind = Persistence::stateless;`");
}

/// save_state without load_state, or the reverse: refused at the line of the one written (the
/// compiler's static_assert in MORPHOMAP_COMPONENT would point at the MORPHOMAP_COMPONENT line).
void check_save_load_pair(const std::string& file, int save_line, int load_line) {
  if ((save_line == 0) == (load_line == 0)) return;
  const bool saves = save_line != 0;
  const std::string has = saves ? "save_state" : "load_state",
                    lacks = saves ? "load_state" : "save_state";
  throw SpecError(
      file, std::to_string(saves ? save_line : load_line),
      "the component defines " + has + " but not " + lacks +
          ": a component that saves its state defines both, public, `void save_state(StateWriter& "
          "archive) const override` and `void load_state(StateReader& archive) override`, "
          "load_state reading back what save_state writes, in the same order; if nothing needs "
          "saving, remove " +
          has +
          " and declare `static constexpr Persistence persistence_kind = "
          "Persistence::stateless;` (docs/components/writing-a-component.md, Persistence)");
}

}  // namespace

void check_snippet(const std::filesystem::path& file, const std::string& component) {
  std::ifstream in(file);
  if (!in)
    throw SpecError(file.string(), "0",
                    "cannot read the snippet (the component's code, beside its spec)");
  const std::string header = component + ".generated.hpp";
  std::string line;
  int number_of_line = 0, save_line = 0, load_line = 0;
  bool includes_header = false, registers = false, in_comment = false;
  while (std::getline(in, line)) {
    ++number_of_line;
    if (const std::string marker = old_marker(line); !marker.empty())
      throw old_form_error(file.string(), number_of_line, marker, component);
    const std::string code = code_of(line, in_comment);
    if (code.find("#include") != std::string::npos &&
        code.find("\"" + header + "\"") != std::string::npos)
      includes_header = true;
    if (code.find("MORPHOMAP_COMPONENT(") != std::string::npos) registers = true;
    if (!save_line && names_function(code, "save_state")) save_line = number_of_line;
    if (!load_line && names_function(code, "load_state")) load_line = number_of_line;
  }
  if (!includes_header)
    throw SpecError(file.string(), "1",
                    "the snippet does not include \"" + header +
                        "\" (its generated base class): " + snippet_form(component));
  if (!registers)
    throw SpecError(
        file.string(), std::to_string(std::max(number_of_line, 1)),
        "the snippet has no MORPHOMAP_COMPONENT(morphomap_pack_<pack>::" + component +
            ") line, which defines the component's factory: " + snippet_form(component));
  check_save_load_pair(file.string(), save_line, load_line);
}

namespace {

/// The state variables a component's generated base gives it accessors for.
struct DeclaredState {
  bool gmap = false, motion = false, clusters = false, frame = false;
  // a builder (writes gmap only) has no map before it runs: its gmap() asks the context when used
  bool gmap_later = false;
  // read-only clusters are const (the map's attributes have no const handles yet: gmap() is not)
  const char* clusters_type = "morphomap::Clusters";
};

DeclaredState declared_state(const ComponentSpec& spec) {
  DeclaredState d;
  d.gmap = spec.reads & kStateGMap;
  d.gmap_later = !d.gmap && (spec.writes & kStateGMap);
  d.motion = spec.reads & kStateMotion;
  d.frame = spec.reads & kStateFrame;
  d.clusters = (spec.reads | spec.writes) & kStateClusters;
  if (!(spec.writes & kStateClusters)) d.clusters_type = "const morphomap::Clusters";
  return d;
}

/// What the header says it is, and what it includes.
void write_header_preamble(std::ostream& h, const SpecFile& s, const std::string& ns) {
  const std::string& name = s.spec.name;
  h << "// Generated by morphomap-codegen from " << s.file.filename().string()
    << ". Do not edit: it is rewritten on every build.\n"
       "// The component's code is "
    << name << ".cpp (the author's), which defines `class " << name << " final : public " << name
    << "Base`\n// and MORPHOMAP_COMPONENT(" << ns << "::" << name
    << ") (docs/components/writing-a-component.md).\n"
    << "#pragma once\n\n#include \"morphomap/component/component_registration.hpp\"\n"
       "#include \"morphomap/component/generated_support.hpp\"\n";
  std::set<std::string> includes;
  for (const auto& c : s.custom_types) includes.insert(c.include);
  for (const auto& inc : includes) h << "#include " << quoted(inc) << "\n";
}

/// The typed views of one step: Params (by value), Inlets (const references), Outlets.
void write_port_structs(std::ostream& h, const SpecFile& s) {
  const ComponentSpec& spec = s.spec;
  for (const auto& p : spec.params) {
    if (p.type != ParamType::enumeration) continue;
    h << "  /// The names `" << p.name << "` may take.\n  enum class " << enum_type_name(p.name)
      << " {";
    for (std::size_t i = 0; i < p.choices.size(); ++i) h << (i ? ", " : " ") << p.choices[i];
    h << " };\n";
  }
  h << "  struct Params {\n";
  for (const auto& p : spec.params)
    h << "    " << param_cpp(p) << " " << p.name << ";  // " << p.doc << "\n";
  h << "  };\n  struct Inlets {\n";
  for (const auto& p : spec.inlets)
    h << "    const " << port_cpp(s, p.type) << "& " << p.name << ";  // " << p.doc << "\n";
  h << "  };\n  struct Outlets {\n";
  for (const auto& p : spec.outlets)
    h << "    " << port_cpp(s, p.type) << "& " << p.name << ";  // " << p.doc << "\n";
  h << "  };\n\n";
}

/// The accessors of the declared state (protected) and the pointers behind them (private).
void write_state_accessors(std::ostream& h, const DeclaredState& d) {
  h << "  // The state the spec declared, valid during execute.\n";
  h << "  morphomap::Context& context() const { return *context_; }\n";
  if (d.gmap) h << "  morphomap::GMap& gmap() const { return *gmap_; }\n";
  if (d.gmap_later) h << "  morphomap::GMap& gmap() const { return context_->gmap(); }\n";
  if (d.motion) h << "  const morphomap::MotionSource& motion() const { return *motion_; }\n";
  if (d.clusters) h << "  " << d.clusters_type << "& clusters() const { return *clusters_; }\n";
  if (d.frame) h << "  const morphomap::FrameClock& frame() const { return *frame_; }\n";
}

void write_state_pointers(std::ostream& h, const DeclaredState& d) {
  // First, so that the base ends with a pointer and has no tail padding: a member of the derived
  // class always makes it bigger, which is how MORPHOMAP_COMPONENT tells it has members.
  h << "  morphomap::Persistence generated_persistence_ = morphomap::Persistence::undeclared;  // "
       "first: no tail padding\n";
  h << "  morphomap::Context* context_ = nullptr;\n";
  if (d.gmap) h << "  morphomap::GMap* gmap_ = nullptr;\n";
  if (d.motion) h << "  const morphomap::MotionSource* motion_ = nullptr;\n";
  if (d.clusters) h << "  " << d.clusters_type << "* clusters_ = nullptr;\n";
  if (d.frame) h << "  const morphomap::FrameClock* frame_ = nullptr;\n";
}

/// The state accessors as the snippet sees them (write_state_accessors declares the same).
void add_state_scope(std::vector<ScopeName>& scope, const DeclaredState& d) {
  if (d.gmap || d.gmap_later)
    scope.push_back({"gmap()", "morphomap::GMap&", "state",
                     d.gmap ? "the G-map: darts, alpha, sew/unsew, cells, attributes"
                            : "the G-map this builder makes (set it with context().set_gmap)"});
  if (d.motion)
    scope.push_back({"motion()", "const morphomap::MotionSource&", "state",
                     "the moving points: rest and current positions of each frame"});
  if (d.clusters)
    scope.push_back(
        {"clusters()", std::string(d.clusters_type) + "&", "state", "clusters of {points, cells}"});
  if (d.frame)
    scope.push_back({"frame()", "const morphomap::FrameClock&", "state",
                     "the frame being computed and the first and last frames"});
  scope.push_back({"context()", "morphomap::Context&", "sdk",
                   "everything else: the state, the map's attributes, the run's folders"});
}

/// The header: the generated base class the author's class derives from.
std::string generated_header(const SpecFile& s, const std::string& ns) {
  const ComponentSpec& spec = s.spec;
  const std::string& name = spec.name;
  const std::string base = name + "Base";
  const DeclaredState state = declared_state(spec);
  std::ostringstream h;
  write_header_preamble(h, s, ns);
  h << "\nnamespace " << ns << " {\n\n";
  h << "using namespace morphomap;  // SDK names work unqualified in the pack's snippets\n\n";
  h << "/// The generated base of " << name << ": " << spec.doc << "\n";
  h << "class " << base << " : public morphomap::Component {\n public:\n";
  h << "  using GeneratedBase = " << base << ";\n";
  h << "  static morphomap::ComponentSpec spec();\n";
  h << "  static std::vector<morphomap::PortSlot> make_outlets();\n";
  h << "  static std::vector<morphomap::PortSlot> make_inlet_defaults();\n";
  h << "  /// A new " << name << "; defined by MORPHOMAP_COMPONENT(" << ns << "::" << name
    << ") in " << name << ".cpp.\n";
  h << "  static std::unique_ptr<morphomap::Component> create();\n\n";
  h << "  /// Builds the parameters, inlets and outlets, then calls execute once.\n";
  h << "  void process(morphomap::Context& context) final;\n";
  h << "  /// Derived from the component class by MORPHOMAP_COMPONENT at compile time.\n";
  h << "  morphomap::Persistence persistence() const final { return generated_persistence_; }\n\n";
  h << " protected:\n";
  write_port_structs(h, s);
  h << "  " << base << "() = default;\n";
  for (const auto& p : spec.params)
    if (p.type == ParamType::enumeration)
      h << "  static " << enum_type_name(p.name) << " to_" << p.name
        << "(const std::string& name);\n";
  h << "  /// The component's work for one step: defined by " << name << ".\n";
  h << "  virtual void execute(const Params& param, const Inlets& in, Outlets& out) = 0;\n\n";
  write_state_accessors(h, state);
  h << "\n private:\n";
  write_state_pointers(h, state);
  h << "};\n\n}  // namespace " << ns << "\n";
  return h.str();
}

/// One `.param_*(...)` line of the spec builder.
void write_param_declaration(std::ostream& c, const ParamSpec& p) {
  switch (p.type) {
    case ParamType::boolean:
      c << "      .param_bool(" << quoted(p.name) << ", " << default_literal(p) << ", "
        << quoted(p.doc) << ")\n";
      break;
    case ParamType::integer:
    case ParamType::real:
      c << "      ." << (p.type == ParamType::integer ? "param_int(" : "param_real(")
        << quoted(p.name) << ", " << default_literal(p) << ", " << optional_number(p.min) << ", "
        << optional_number(p.max) << ", " << quoted(p.doc) << ")\n";
      break;
    case ParamType::string:
      c << "      .param_string(" << quoted(p.name) << ", " << default_literal(p) << ", "
        << quoted(p.doc) << ")\n";
      break;
    case ParamType::vec3:
      c << "      .param_vec3(" << quoted(p.name) << ", " << default_literal(p) << ", "
        << quoted(p.doc) << ")\n";
      break;
    case ParamType::enumeration: {
      c << "      .param_enum(" << quoted(p.name) << ", " << default_literal(p) << ", {";
      for (std::size_t i = 0; i < p.choices.size(); ++i)
        c << (i ? ", " : "") << quoted(p.choices[i]);
      c << "}, " << quoted(p.doc) << ")\n";
      break;
    }
    case ParamType::ints:
    case ParamType::reals:
    case ParamType::strings:
    case ParamType::pairs:
      c << "      .param_list(" << quoted(p.name)
        << ", morphomap::ParamType::" << param_type_enumerator(p.type) << ", " << default_literal(p)
        << ", " << optional_number(p.min) << ", " << optional_number(p.max) << ", " << quoted(p.doc)
        << ")\n";
      break;
  }
}

/// The conversions of the enum parameters' names (checked when the model loaded) to their enums.
void write_enum_conversions(std::ostream& c, const ComponentSpec& spec, const std::string& base) {
  for (const auto& p : spec.params) {
    if (p.type != ParamType::enumeration) continue;
    const std::string type = base + "::" + enum_type_name(p.name);
    c << type << " " << base << "::to_" << p.name << "(const std::string& name) {\n";
    for (const auto& choice : p.choices)
      c << "  if (name == " << quoted(choice) << ") return " << type << "::" << choice << ";\n";
    c << "  throw morphomap::ComponentError(\"parameter '" << p.name
      << "': '\" + name + \"' is not one of its names\");\n}\n\n";
  }
}

/// Base::spec(): the spec rebuilt in code through ComponentSpecBuilder.
void write_spec_function(std::ostream& c, const ComponentSpec& spec, const std::string& base) {
  c << "morphomap::ComponentSpec " << base << "::spec() {\n";
  c << "  return morphomap::ComponentSpecBuilder(" << quoted(spec.name)
    << ", morphomap::Family::" << to_string(spec.family) << ")\n";
  c << "      .doc(" << quoted(spec.doc) << ")\n";
  for (const auto& p : spec.params) write_param_declaration(c, p);
  for (const auto& p : spec.inlets)
    c << "      .inlet(" << quoted(p.name) << ", " << quoted(p.type) << ", " << quoted(p.doc)
      << (p.optional ? ", true" : "") << ")\n";
  for (const auto& p : spec.outlets)
    c << "      .outlet(" << quoted(p.name) << ", " << quoted(p.type) << ", " << quoted(p.doc)
      << ")\n";
  if (spec.reads) c << "      .reads(" << state_mask(spec.reads) << ")\n";
  if (spec.writes) c << "      .writes(" << state_mask(spec.writes) << ")\n";
  c << "      .build();\n}\n\n";
}

/// Base::make_outlets() and Base::make_inlet_defaults(): one empty value of each port's type.
void write_slot_makers(std::ostream& c, const SpecFile& s, const std::string& base) {
  const ComponentSpec& spec = s.spec;
  for (const auto* ports : {&spec.outlets, &spec.inlets}) {
    c << "std::vector<morphomap::PortSlot> " << base
      << (ports == &spec.outlets ? "::make_outlets" : "::make_inlet_defaults")
      << "() {\n  std::vector<morphomap::PortSlot> slots;\n";
    for (const auto& p : *ports)
      c << "  slots.push_back(morphomap::PortSlot{" << quoted(p.type) << ", std::any("
        << port_cpp(s, p.type) << "{})});\n";
    c << "  return slots;\n}\n\n";
  }
}

/// Base::process(): the typed views and the state pointers filled from the context, then execute.
void write_process_function(std::ostream& c, const SpecFile& s, const std::string& base) {
  const ComponentSpec& spec = s.spec;
  const DeclaredState state = declared_state(spec);
  c << "void " << base << "::process(morphomap::Context& context) {\n";
  c << "  const Params param{";
  for (std::size_t i = 0; i < spec.params.size(); ++i)
    c << (i ? ", " : "") << param_read(spec.params[i]);
  c << "};\n  const Inlets in{";
  for (std::size_t i = 0; i < spec.inlets.size(); ++i)
    c << (i ? ", " : "") << "context.inlet<" << port_cpp(s, spec.inlets[i].type) << ">(" << i
      << ")";
  c << "};\n  Outlets out{";
  for (std::size_t i = 0; i < spec.outlets.size(); ++i)
    c << (i ? ", " : "") << "context.outlet<" << port_cpp(s, spec.outlets[i].type) << ">(" << i
      << ")";
  c << "};\n  context_ = &context;\n";
  if (state.gmap) c << "  gmap_ = &context.gmap();\n";
  if (state.motion) c << "  motion_ = &context.motion();\n";
  if (state.clusters) c << "  clusters_ = &context.clusters();\n";
  if (state.frame) c << "  frame_ = &context.frame();\n";
  c << "  execute(param, in, out);\n}\n\n";
}

/// The source: the base's spec, slot makers and process.
std::string generated_source(const SpecFile& s, const std::string& ns) {
  const std::string base = s.spec.name + "Base";
  std::ostringstream c;
  c << "// Generated by morphomap-codegen from " << s.file.filename().string() << ". Do not edit.\n"
    << "#include " << quoted(s.spec.name + ".generated.hpp") << "\n\nnamespace " << ns << " {\n\n";
  write_spec_function(c, s.spec, base);
  write_enum_conversions(c, s.spec, base);
  write_slot_makers(c, s, base);
  write_process_function(c, s, base);
  c << "}  // namespace " << ns << "\n";
  return c.str();
}

}  // namespace

GeneratedComponent generate_component(const SpecFile& s, const std::string& pack) {
  const std::string ns = pack_namespace(pack);
  GeneratedComponent g;
  g.header = generated_header(s, ns);
  g.source = generated_source(s, ns);
  return g;
}

std::string generate_pack(const std::string& pack, const std::string& version,
                          const std::vector<SpecFile>& specs) {
  std::ostringstream out;
  out << "// Generated by morphomap-codegen: the registration of pack '" << pack
      << "'. Do not edit.\n"
         "// It includes only generated headers: each component's create() is defined in its "
         "snippet.\n";
  for (const auto& s : specs) out << "#include " << quoted(s.spec.name + ".generated.hpp") << "\n";
  out << "#include \"morphomap/pack/define_pack.hpp\"\n\n";
  out << "MORPHOMAP_DEFINE_PACK(" << quoted(version) << ", {\n";
  for (const auto& s : specs) {
    const std::string base = pack_namespace(pack) + "::" + s.spec.name + "Base";
    out << "  morphomap::ComponentEntry{" << base << "::spec(), &" << base << "::create, &" << base
        << "::make_outlets, &" << base << "::make_inlet_defaults},\n";
  }
  out << "})\n";
  return out.str();
}

void write_if_changed(const std::filesystem::path& file, const std::string& text) {
  {
    std::ifstream in(file, std::ios::binary);
    if (in) {
      std::stringstream ss;
      ss << in.rdbuf();
      if (ss.str() == text) return;
    }
  }
  std::filesystem::create_directories(file.parent_path());
  write_atomically(file, text);
}

std::vector<ScopeName> snippet_scope(const SpecFile& s) {
  std::vector<ScopeName> scope;
  for (const auto& p : s.spec.params)
    scope.push_back({"param." + p.name, param_cpp(p), "param", p.doc});
  for (const auto& p : s.spec.inlets)
    scope.push_back({"in." + p.name, "const " + port_cpp(s, p.type) + "&", "inlet", p.doc});
  for (const auto& p : s.spec.outlets)
    scope.push_back({"out." + p.name, port_cpp(s, p.type) + "&", "outlet", p.doc});
  add_state_scope(scope, declared_state(s.spec));
  return scope;
}

}  // namespace morphomap::codegen
