#include "morphomap/codegen/generator.hpp"

#include <fstream>
#include <set>
#include <sstream>

namespace morphomap::codegen {

namespace {

/// A C++ string literal for any text.
std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      default: out += c;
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

std::string optional_number(const std::optional<double>& v) { return v ? number(*v) : "std::nullopt"; }

std::string param_cpp(ParamType t) {
  switch (t) {
    case ParamType::boolean: return "bool";
    case ParamType::integer: return "std::int64_t";
    case ParamType::real: return "double";
    case ParamType::string: return "std::string";
    case ParamType::vec3: return "glm::vec3";
  }
  return "?";
}

std::string param_getter(ParamType t) {
  switch (t) {
    case ParamType::boolean: return "param_bool";
    case ParamType::integer: return "param_int";
    case ParamType::real: return "param_real";
    case ParamType::string: return "param_string";
    case ParamType::vec3: return "param_vec3";
  }
  return "?";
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
      {kStateMotion, "morphomap::kStateMotion"}, {kStateGMap, "morphomap::kStateGMap"},
      {kStateClusters, "morphomap::kStateClusters"}, {kStateGeometry, "morphomap::kStateGeometry"},
      {kStateFrame, "morphomap::kStateFrame"}};
  std::string out;
  for (const auto& [bit, name] : kBits)
    if (mask & bit) {
      if (!out.empty()) out += " | ";
      out += name;
    }
  return out;
}

std::string default_literal(const ParamSpec& p) {
  return std::visit(
      [](const auto& v) -> std::string {
        using T = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<T, bool>) return v ? "true" : "false";
        else if constexpr (std::is_same_v<T, std::int64_t>) return "std::int64_t{" + std::to_string(v) + "}";
        else if constexpr (std::is_same_v<T, double>) return number(v);
        else if constexpr (std::is_same_v<T, std::string>) return quoted(v);
        else return "glm::vec3(" + number(v.x) + "f, " + number(v.y) + "f, " + number(v.z) + "f)";
      },
      p.default_value);
}

std::string line_directive(int line, const std::filesystem::path& file) {
  return "#line " + std::to_string(line) + " " + quoted(file.string()) + "\n";
}

}  // namespace

std::string pack_namespace(const std::string& pack) { return "morphomap_pack_" + pack; }

Snippet read_snippet(const std::filesystem::path& file) {
  Snippet s;
  s.file = std::filesystem::absolute(file);
  std::ifstream in(file);
  if (!in) throw SpecError(file.string(), "0", "cannot read the snippet (the component's code, beside its spec)");
  std::string line;
  std::string* target = &s.body;
  std::string ignored_text;  // a @stateless section's text (a comment saying why)
  int number_of_line = 0;
  bool sections = false;
  while (std::getline(in, line)) {
    ++number_of_line;
    const auto marker = line.find("// @");
    if (marker != std::string::npos && line.find_first_not_of(" \t") == marker) {
      const std::string name = line.substr(marker + 4, line.find_last_not_of(" \t\r") - marker - 3);
      if (name == "members" || name == "helpers" || name == "process") {
        sections = true;
        target = name == "members" ? &s.members : name == "helpers" ? &s.helpers : &s.body;
        (name == "members" ? s.members_line : name == "helpers" ? s.helpers_line : s.body_line) = number_of_line + 1;
        continue;
      }
      if (name == "save" || name == "load" || name == "stateless") {
        sections = true;
        target = name == "save" ? &s.save : name == "load" ? &s.load : &ignored_text;
        (name == "save" ? s.save_line : s.load_line) = number_of_line + 1;
        (name == "save" ? s.has_save : name == "load" ? s.has_load : s.has_stateless) = true;
        continue;
      }
    }
    *target += line + "\n";
  }
  if (!sections) s.body_line = 1;
  if (s.has_save != s.has_load)
    throw SpecError(file.string(), "0",
                    std::string("the snippet has a // @") + (s.has_save ? "save" : "load") + " section but no // @" +
                        (s.has_save ? "load" : "save") + ": a checkpoint needs both, reading what the other writes");
  if (s.has_stateless && s.has_save)
    throw SpecError(file.string(), "0",
                    "the snippet has both // @stateless and // @save: a component is either stateless or saves its state");
  return s;
}

GeneratedComponent generate_component(const SpecFile& s, const Snippet& snippet, const std::string& pack) {
  const ComponentSpec& spec = s.spec;
  const std::string& name = spec.name;
  const std::string ns = pack_namespace(pack);
  GeneratedComponent g;
  std::ostringstream h;
  h << "// Generated by morphomap-codegen from " << s.file.filename().string()
    << ". Do not edit: it is rewritten on every build.\n"
       "// The component's code is its snippet, "
    << snippet.file.filename().string() << ", which the generator only reads.\n"
    << "#pragma once\n\n#include \"morphomap/component/generated_support.hpp\"\n";
  std::set<std::string> includes;
  for (const auto& c : s.custom_types) includes.insert(c.include);
  for (const auto& inc : includes) h << "#include " << quoted(inc) << "\n";
  h << "\nnamespace " << ns << " {\n\n";
  h << "/// " << spec.doc << "\n";
  h << "class " << name << " final : public morphomap::Component {\n public:\n";
  h << "  static morphomap::ComponentSpec spec();\n";
  h << "  static std::vector<morphomap::PortSlot> make_outlets();\n";
  h << "  static std::vector<morphomap::PortSlot> make_inlet_defaults();\n";
  h << "  void process(morphomap::Context& context) override;\n";
  // no members: nothing can outlive a frame, so the component is stateless by construction
  const bool stateless = snippet.has_stateless || (snippet.members.find_first_not_of(" \t\r\n") == std::string::npos);
  if (snippet.has_save) {
    h << "  morphomap::Persistence persistence() const override { return morphomap::Persistence::saved; }\n";
    h << "  void save_state(morphomap::StateWriter& archive) const override;\n";
    h << "  void load_state(morphomap::StateReader& archive) override;\n";
  } else if (stateless) {
    h << "  morphomap::Persistence persistence() const override { return morphomap::Persistence::stateless; }\n";
  }
  h << "\n private:\n";
  h << "  struct Params {\n";
  for (const auto& p : spec.params) h << "    " << param_cpp(p.type) << " " << p.name << ";  // " << p.doc << "\n";
  h << "  };\n  struct Inlets {\n";
  for (const auto& p : spec.inlets) h << "    const " << port_cpp(s, p.type) << "& " << p.name << ";  // " << p.doc << "\n";
  h << "  };\n  struct Outlets {\n";
  for (const auto& p : spec.outlets) h << "    " << port_cpp(s, p.type) << "& " << p.name << ";  // " << p.doc << "\n";
  h << "  };\n";
  h << "  void execute(morphomap::Context& context, const Params& param, const Inlets& in, Outlets& out);\n";
  if (!snippet.members.empty()) {
    h << "\n  // from the snippet's @members\n" << line_directive(snippet.members_line, snippet.file) << snippet.members;
  }
  h << "};\n\n}  // namespace " << ns << "\n";
  g.header = h.str();

  // #include lines of @helpers go to the top of the file, outside the pack's namespace
  std::string hoisted, helpers;
  {
    std::istringstream lines(snippet.helpers);
    std::string l;
    while (std::getline(lines, l)) {
      const auto first = l.find_first_not_of(" \t");
      if (first != std::string::npos && l.compare(first, 8, "#include") == 0) {
        hoisted += l + "\n";
        helpers += "\n";  // keeps the #line numbering of what follows
      } else {
        helpers += l + "\n";
      }
    }
  }
  std::ostringstream c;
  c << "// Generated by morphomap-codegen from " << s.file.filename().string() << ". Do not edit.\n"
    << "#include " << quoted(name + ".generated.hpp") << "\n" << hoisted << "\nnamespace " << ns << " {\n\n"
    << "using namespace morphomap;  // the snippet names SDK types plainly\n\n";
  if (!snippet.helpers.empty())
    c << "// from the snippet's @helpers\n" << line_directive(snippet.helpers_line, snippet.file) << helpers << "\n";
  c << "morphomap::ComponentSpec " << name << "::spec() {\n";
  c << "  return morphomap::ComponentSpecBuilder(" << quoted(name) << ", morphomap::Family::" << to_string(spec.family) << ")\n";
  c << "      .doc(" << quoted(spec.doc) << ")\n";
  for (const auto& p : spec.params) {
    switch (p.type) {
      case ParamType::boolean: c << "      .param_bool(" << quoted(p.name) << ", " << default_literal(p) << ", " << quoted(p.doc) << ")\n"; break;
      case ParamType::integer:
      case ParamType::real:
        c << "      ." << (p.type == ParamType::integer ? "param_int(" : "param_real(") << quoted(p.name) << ", " << default_literal(p) << ", "
          << optional_number(p.min) << ", " << optional_number(p.max) << ", " << quoted(p.doc) << ")\n";
        break;
      case ParamType::string: c << "      .param_string(" << quoted(p.name) << ", " << default_literal(p) << ", " << quoted(p.doc) << ")\n"; break;
      case ParamType::vec3: c << "      .param_vec3(" << quoted(p.name) << ", " << default_literal(p) << ", " << quoted(p.doc) << ")\n"; break;
    }
  }
  for (const auto& p : spec.inlets)
    c << "      .inlet(" << quoted(p.name) << ", " << quoted(p.type) << ", " << quoted(p.doc) << (p.optional ? ", true" : "") << ")\n";
  for (const auto& p : spec.outlets) c << "      .outlet(" << quoted(p.name) << ", " << quoted(p.type) << ", " << quoted(p.doc) << ")\n";
  if (spec.reads) c << "      .reads(" << state_mask(spec.reads) << ")\n";
  if (spec.writes) c << "      .writes(" << state_mask(spec.writes) << ")\n";
  c << "      .build();\n}\n\n";
  for (const auto* ports : {&spec.outlets, &spec.inlets}) {
    c << "std::vector<morphomap::PortSlot> " << name << (ports == &spec.outlets ? "::make_outlets" : "::make_inlet_defaults")
      << "() {\n  std::vector<morphomap::PortSlot> slots;\n";
    for (const auto& p : *ports)
      c << "  slots.push_back(morphomap::PortSlot{" << quoted(p.type) << ", std::any(" << port_cpp(s, p.type) << "{})});\n";
    c << "  return slots;\n}\n\n";
  }
  if (snippet.has_save) {
    c << "void " << name << "::save_state([[maybe_unused]] morphomap::StateWriter& archive) const {\n"
      << line_directive(snippet.save_line, snippet.file) << snippet.save << "}\n\n";
    c << "void " << name << "::load_state([[maybe_unused]] morphomap::StateReader& archive) {\n"
      << line_directive(snippet.load_line, snippet.file) << snippet.load << "}\n\n";
  }
  c << "void " << name << "::process(morphomap::Context& context) {\n";
  c << "  const Params param{";
  for (std::size_t i = 0; i < spec.params.size(); ++i)
    c << (i ? ", " : "") << "context." << param_getter(spec.params[i].type) << "(" << quoted(spec.params[i].name) << ")";
  c << "};\n  const Inlets in{";
  for (std::size_t i = 0; i < spec.inlets.size(); ++i) c << (i ? ", " : "") << "context.inlet<" << port_cpp(s, spec.inlets[i].type) << ">(" << i << ")";
  c << "};\n  Outlets out{";
  for (std::size_t i = 0; i < spec.outlets.size(); ++i) c << (i ? ", " : "") << "context.outlet<" << port_cpp(s, spec.outlets[i].type) << ">(" << i << ")";
  c << "};\n  execute(context, param, in, out);\n}\n\n";
  c << "void " << name << "::execute([[maybe_unused]] morphomap::Context& context, [[maybe_unused]] const Params& param,\n"
    << "    [[maybe_unused]] const Inlets& in, [[maybe_unused]] Outlets& out) {\n";
  if (spec.reads & kStateGMap) c << "  [[maybe_unused]] morphomap::GMap& gmap = context.gmap();\n";
  if (spec.reads & kStateMotion) c << "  [[maybe_unused]] const morphomap::MotionSource& motion = context.motion();\n";
  if ((spec.reads | spec.writes) & kStateClusters)
    c << "  [[maybe_unused]] morphomap::Clusters& clusters = context.clusters();\n";
  c << "  [[maybe_unused]] const morphomap::FrameClock& frame = context.frame();\n";
  c << "  // the snippet\n" << line_directive(snippet.body_line, snippet.file) << snippet.body << "}\n\n}  // namespace " << ns << "\n";
  g.source = c.str();
  return g;
}

std::string generate_pack(const std::string& pack, const std::string& version, const std::vector<SpecFile>& specs) {
  std::ostringstream out;
  out << "// Generated by morphomap-codegen: the registration of pack '" << pack << "'. Do not edit.\n";
  for (const auto& s : specs) out << "#include " << quoted(s.spec.name + ".generated.hpp") << "\n";
  out << "#include \"morphomap/pack/define_pack.hpp\"\n\n";
  out << "MORPHOMAP_DEFINE_PACK(" << quoted(version) << ", {\n";
  for (const auto& s : specs) out << "  morphomap::component_entry<" << pack_namespace(pack) << "::" << s.spec.name << ">(),\n";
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
  const auto tmp = std::filesystem::path(file.string() + ".tmp");
  {
    std::ofstream out(tmp, std::ios::binary);
    out << text;
    if (!out.flush()) throw std::runtime_error("cannot write " + tmp.string());
  }
  std::filesystem::rename(tmp, file);
}

}  // namespace morphomap::codegen
