#include "morphomap/host/model.hpp"
#include "model_migration.hpp"
#include "model_schema.hpp"
#include "morphomap/host/model_graph.hpp"
#include "morphomap/io/json_depth.hpp"
#include "process_line/line_compiler.hpp"

#include <algorithm>
#include <fstream>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "morphomap/motion/point_cache.hpp"

namespace morphomap::host {

namespace {

using nlohmann::json;

std::string join_diagnostics(const std::string& file, const std::vector<Diagnostic>& diagnostics) {
  std::ostringstream out;
  out << file << ": " << diagnostics.size() << (diagnostics.size() == 1 ? " problem" : " problems");
  for (const auto& d : diagnostics)
    out << "\n  " << (d.pointer.empty() ? "/" : d.pointer) << ": " << d.message;
  return out.str();
}

/// A JSON array whose every entry `fits`.
bool array_of(const json& v, bool (json::*fits)() const) {
  return v.is_array() &&
         std::all_of(v.begin(), v.end(), [&](const json& x) { return (x.*fits)(); });
}

/// The JSON value as a parameter value of `type`, or nothing when it is not one.
std::optional<ParamValue> param_value(ParamType type, const json& v) {
  switch (type) {
    case ParamType::boolean:
      if (v.is_boolean()) return v.get<bool>();
      break;
    case ParamType::integer:
      if (v.is_number_integer()) return v.get<std::int64_t>();
      break;
    case ParamType::real:
      if (v.is_number()) return v.get<double>();
      break;
    case ParamType::string:
    case ParamType::enumeration:
      if (v.is_string()) return v.get<std::string>();
      break;
    case ParamType::vec3:
      if (v.size() == 3 && array_of(v, &json::is_number))
        return glm::vec3(v[0].get<float>(), v[1].get<float>(), v[2].get<float>());
      break;
    case ParamType::ints:
      if (array_of(v, &json::is_number_integer)) return v.get<std::vector<std::int64_t>>();
      break;
    case ParamType::reals:
      if (array_of(v, &json::is_number)) return v.get<std::vector<double>>();
      break;
    case ParamType::strings:
      if (array_of(v, &json::is_string)) return v.get<std::vector<std::string>>();
      break;
    case ParamType::pairs:
      if (v.is_array() && std::all_of(v.begin(), v.end(), [](const json& x) {
            return x.size() == 2 && array_of(x, &json::is_number_integer);
          }))
        return v.get<std::vector<IntPair>>();
      break;
  }
  return std::nullopt;
}

/// What a value of the parameter looks like, for a message.
std::string expected(const ParamSpec& spec) {
  switch (spec.type) {
    case ParamType::enumeration: {
      std::string names;
      for (const auto& c : spec.choices) names += (names.empty() ? "" : ", ") + ("\"" + c + "\"");
      return "one of " + names;
    }
    case ParamType::ints:
      return "ints (a list of integers, [1, 2])";
    case ParamType::reals:
      return "reals (a list of numbers, [0.5, 1])";
    case ParamType::strings:
      return "strings (a list of strings, [\"a\", \"b\"])";
    case ParamType::pairs:
      return "pairs (a list of integer pairs, [[0, 1], [2, 3]])";
    default:
      return to_string(spec.type);
  }
}

std::string range_text(const ParamSpec& spec) {
  return "[" + (spec.min ? format_number(*spec.min) : "-inf") + ", " +
         (spec.max ? format_number(*spec.max) : "+inf") + "]";
}

class Checker {
 public:
  explicit Checker(std::vector<Diagnostic>& out) : out_(out) {}
  void fail(const std::string& pointer, std::string message) {
    out_.push_back({pointer, std::move(message)});
  }

  /// Converts a JSON value to a parameter of the spec's type, or records why not.
  std::optional<ParamValue> param(const std::string& pointer, const ParamSpec& spec,
                                  const json& v) {
    std::optional<ParamValue> value = param_value(spec.type, v);
    if (!value) {
      fail(pointer, "parameter '" + spec.name + "' expects " + expected(spec) + ", got " +
                        json_kind(v) + " " + v.dump());
      return std::nullopt;
    }
    if (const std::string why = why_not_a_value(spec, *value); !why.empty()) {
      const bool range = spec.type == ParamType::integer || spec.type == ParamType::real;
      fail(pointer, "parameter '" + spec.name + "' = " + v.dump() +
                        (range ? " is outside its range " + range_text(spec) : ": " + why));
      return std::nullopt;
    }
    return value;
  }

 private:
  std::vector<Diagnostic>& out_;
};

/// FNV-1a over the canonical model text and the overrides: equal models, equal hashes.
std::string fingerprint(const std::string& text, const ParamOverrides& overrides) {
  std::uint64_t h = 1469598103934665603ull;
  auto feed = [&](const std::string& s) {
    for (unsigned char c : s) {
      h ^= c;
      h *= 1099511628211ull;
    }
    h ^= 0xff;
    h *= 1099511628211ull;
  };
  feed(text);
  for (const auto& [k, v] : overrides) {
    feed(k);
    feed(v);
  }
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

}  // namespace

ModelError::ModelError(std::string file, std::vector<Diagnostic> diagnostics)
    : std::runtime_error(join_diagnostics(file, diagnostics)),
      diagnostics_(std::move(diagnostics)) {}

namespace {

/// The model text parsed, migrated to the current schema version; throws ModelError when it is
/// not a JSON object or cannot be migrated (nothing else can be checked then).
json read_document(const std::string& text, const std::string& where) {
  if (const auto at = json_too_deep_at(text); at != std::string::npos)
    throw ModelError(where,
                     {{"", "byte " + std::to_string(at) + ": nested deeper than " +
                               std::to_string(kMaxJsonDepth) + " levels, more than any model"}});
  json doc;
  try {
    doc = json::parse(text);
  } catch (const json::exception& e) {  // parse_error, or out_of_range for a number like 2e308
    throw ModelError(where, {{"", std::string("not valid JSON: ") + e.what()}});
  }
  if (!doc.is_object()) throw ModelError(where, {{"", "a model is a JSON object"}});
  // schema version: another version's keys mean other things, so it is migrated or refused alone
  if (const auto version = doc.find("morphomap");
      version != doc.end() && version->is_number_integer() &&
      version->get<long long>() != kModelSchemaVersion) {
    if (const std::string why = migrate_model(doc, version->get<long long>()); !why.empty())
      throw ModelError(where, {{"/morphomap", why}});
  }
  return doc;
}

std::string names_of(const std::vector<std::string>& names) {
  std::string known;
  for (const auto& n : names) {
    if (!known.empty()) known += ", ";
    known += n;
  }
  return known.empty() ? "none" : known;
}

template <class Specs>
std::string port_names(const Specs& specs) {
  std::vector<std::string> names;
  for (const auto& p : specs) names.push_back(p.name);
  return names_of(names);
}

/// One load: the semantic checks by concept, each recording its problems and going on, so that
/// every problem is reported at once.
class Loader {
 public:
  Loader(const json& doc, const std::filesystem::path& file, std::string where,
         const PackRegistry& packs, const ParamOverrides& overrides, const InputOverrides& inputs)
      : doc_(doc),
        file_(file),
        where_(std::move(where)),
        packs_(packs),
        overrides_(overrides),
        input_overrides_(inputs) {
    model_.file = file;
  }

  Model load() {
    // The schema's problems come first; the checks below need the packs and specs (types, ports,
    // ranges) and skip what the schema already rejected, so nothing is reported twice.
    std::vector<std::string> rejected_by_schema;
    const std::vector<Diagnostic> structural = check_model_schema(doc_, &rejected_by_schema);
    read_packs();
    read_inputs();
    read_frames();
    read_components();
    read_lines();
    connect();
    apply_overrides();
    if (problems_.empty() && structural.empty()) {
      // wiring against the order of execution needs a model whose parts all resolved
      auto order = check_execution_order(model_, build_model_graph(model_));
      problems_.insert(problems_.end(), order.begin(), order.end());
    }
    if (!structural.empty()) {
      const auto rejected = [&](const Diagnostic& d) {
        return std::any_of(
            rejected_by_schema.begin(), rejected_by_schema.end(),
            [&](const std::string& r) { return !r.empty() && pointer_within(d.pointer, r); });
      };
      problems_.erase(std::remove_if(problems_.begin(), problems_.end(), rejected),
                      problems_.end());
      problems_.insert(problems_.begin(), structural.begin(), structural.end());
    }
    if (!problems_.empty()) throw ModelError(where_, std::move(problems_));
    model_.hash = fingerprint(doc_.dump(), overrides_);
    return std::move(model_);
  }

 private:
  struct Wiring {
    std::string instance;
    json inputs;
    std::string pointer;
    bool exact;  // a block's step: every problem points at the block's condition, not at an inlet
  };

  void read_packs();
  void read_inputs();
  void read_input(const std::string& key, const json& value);
  void read_frames();
  void read_components();
  void read_component(const std::string& name, const json& decl);
  void read_lines();
  void connect();
  void connect_inlet(Instance& inst, const Wiring& w, const std::string& inlet, const json& source,
                     std::vector<bool>& mentioned);
  void apply_overrides();

  const json& doc_;
  const std::filesystem::path& file_;
  const std::string where_;  // the file's name in messages
  const PackRegistry& packs_;
  const ParamOverrides& overrides_;
  const InputOverrides& input_overrides_;
  std::vector<Diagnostic> problems_;
  Checker check_{problems_};
  Model model_;
  std::set<std::string> declared_;  // a declared instance whose type is wrong is reported once
  std::vector<Wiring> wiring_;
};

void Loader::read_packs() {
  const auto it = doc_.find("packs");
  if (it == doc_.end() || !it->is_array()) {
    check_.fail("/packs", "expected an array of pack names, e.g. [\"core\"]");
    return;
  }
  for (std::size_t i = 0; i < it->size(); ++i) {
    const auto& p = (*it)[i];
    const std::string ptr = "/packs/" + std::to_string(i);
    if (!p.is_string())
      check_.fail(ptr, "expected a pack name, got " + p.dump());
    else if (!packs_.find_pack(p.get<std::string>()))
      check_.fail(ptr, packs_.why_not_loaded(p.get<std::string>()));
    else
      model_.packs.push_back(p.get<std::string>());
  }
}

// inputs: the motion (a point cache) and files for builders, relative to the model's folder
void Loader::read_inputs() {
  json inputs_doc = doc_.value("inputs", json::object());
  for (const auto& [key, path] : input_overrides_)
    inputs_doc[key] = "--input " + key;  // placeholder, replaced in read_input
  if (!inputs_doc.is_object()) {
    check_.fail("/inputs", "expected an object of input files, {\"motion\": \"cloth.pc2\"}");
    return;
  }
  for (const auto& [key, value] : inputs_doc.items()) read_input(key, value);
}

void Loader::read_input(const std::string& key, const json& value) {
  const auto given = input_overrides_.find(key);
  const std::string ptr =
      given != input_overrides_.end() ? "--input " + key : pointer_below("/inputs", key);
  if (!value.is_string()) {
    check_.fail(ptr, "expected a file name, got " + value.dump());
    return;
  }
  // a file named in the model is relative to the model's folder; one given with --input, to here
  std::filesystem::path path = given != input_overrides_.end()
                                   ? given->second
                                   : std::filesystem::path(value.get<std::string>());
  if (path.is_relative() && given == input_overrides_.end()) path = file_.parent_path() / path;
  if (!std::filesystem::exists(path)) {
    check_.fail(ptr, "no such file: " + path.string());
    return;
  }
  model_.inputs[key] = path;
  if (key != "motion") return;
  try {
    model_.motion = open_motion(path);
  } catch (const std::exception& e) {
    check_.fail(ptr, std::string("cannot read the motion: ") + e.what());
  }
}

void Loader::read_frames() {
  const auto it = doc_.find("frames");
  if (it == doc_.end()) {
    if (model_.motion) {
      // without "frames", a model runs over its whole motion, at the motion's rate
      model_.first_frame = 0;
      model_.last_frame = static_cast<long long>(model_.motion->frames()) - 1;
      model_.frame_rate = model_.motion->info().frame_rate;
    }
    return;
  }
  if (!it->is_object()) {
    check_.fail("/frames", "expected {\"first\": 0, \"last\": N, \"rate\": 24}");
    return;
  }
  for (const auto& [key, value] : it->items()) {
    const std::string ptr = pointer_below("/frames", key);
    if (key == "first" || key == "last") {
      if (!value.is_number_integer())
        check_.fail(ptr, "expected an integer frame number, got " + value.dump());
      else
        (key == "first" ? model_.first_frame : model_.last_frame) = value.get<long long>();
    } else if (key == "rate") {
      if (!value.is_number() || value.get<double>() <= 0)
        check_.fail(ptr, "expected a positive frame rate, got " + value.dump());
      else
        model_.frame_rate = value.get<double>();
    } else {
      check_.fail(ptr, "unknown key (expected first, last, rate)");
    }
  }
  if (model_.motion && model_.last_frame >= static_cast<long long>(model_.motion->frames()))
    check_.fail("/frames/last",
                "frame " + std::to_string(model_.last_frame) +
                    " is past the motion's last frame, " +
                    std::to_string(static_cast<long long>(model_.motion->frames()) - 1));
  const auto valid_frame = [&](const char* key) {
    return !it->contains(key) || (*it)[key].is_number_integer();
  };
  if (valid_frame("first") && valid_frame("last") && model_.last_frame < model_.first_frame)
    check_.fail("/frames", "last frame " + std::to_string(model_.last_frame) +
                               " is before first frame " + std::to_string(model_.first_frame));
}

void Loader::read_components() {
  const auto it = doc_.find("components");
  if (it == doc_.end() || !it->is_object()) {
    check_.fail("/components",
                "expected an object of component instances, {\"name\": {\"type\": "
                "\"pack.Component\"}}");
    return;
  }
  for (const auto& [name, decl] : it->items()) read_component(name, decl);
}

void Loader::read_component(const std::string& name, const json& decl) {
  declared_.insert(name);
  const std::string ptr = pointer_below("/components", name);
  if (!decl.is_object() || !decl.contains("type") || !decl["type"].is_string())
    return;  // the schema said why
  Instance inst;
  inst.name = name;
  inst.type = decl["type"].get<std::string>();
  std::string why;
  inst.component = packs_.resolve(inst.type, &why);
  if (!inst.component.entry) {
    check_.fail(ptr + "/type", why);
    return;
  }
  const ComponentSpec& spec = inst.component.entry->spec;
  for (const auto& p : spec.params) inst.params[p.name] = p.default_value;
  if (const auto params = decl.find("params"); params != decl.end()) {
    if (!params->is_object()) {
      check_.fail(ptr + "/params", "expected an object of parameters");
    } else {
      for (const auto& [pname, pvalue] : params->items()) {
        const std::string pptr = pointer_below(ptr + "/params", pname);
        const ParamSpec* ps = spec.param(pname);
        if (!ps)
          check_.fail(pptr, inst.type + " has no parameter '" + pname +
                                "' (it has: " + port_names(spec.params) + ")");
        else if (auto v = check_.param(pptr, *ps, pvalue))
          inst.params[pname] = *v;
      }
    }
  }
  model_.instances.emplace(name, std::move(inst));
}

// lines (structured blocks compile to flow.* steps, which join the instances)
void Loader::read_lines() {
  std::vector<SyntheticInstance> synthetic;
  if (const auto it = doc_.find("lines"); it == doc_.end() || !it->is_object()) {
    check_.fail("/lines",
                "expected an object of process lines, {\"initial_geometry\": [\"grid\"], ...}");
  } else {
    for (const auto& [line, steps] : it->items())
      compile_line(steps, pointer_below("/lines", line), line, declared_, model_.lines[line],
                   synthetic, problems_);
  }
  for (auto& syn : synthetic) {
    Instance inst;
    inst.name = syn.name;
    inst.type = syn.type;
    std::string why;
    inst.component = packs_.resolve(syn.type, &why);
    if (!inst.component.entry) {
      check_.fail(syn.pointer, why);
      continue;
    }
    for (const auto& p : inst.component.entry->spec.params) inst.params[p.name] = p.default_value;
    for (const auto& [k, v] : syn.params) inst.params[k] = v;
    wiring_.push_back({syn.name, syn.inputs, syn.pointer, true});
    model_.instances.emplace(syn.name, std::move(inst));
  }
  if (const auto it = doc_.find("components"); it != doc_.end() && it->is_object())
    for (const auto& [name, decl] : it->items())
      if (model_.instances.count(name) && decl.is_object())
        wiring_.push_back({name, decl.value("inputs", json()),
                           pointer_below("/components", name) + "/inputs", false});
}

// connections: "inputs": {"inlet": "instance.outlet"}, checked once every instance is known
void Loader::connect() {
  for (const auto& w : wiring_) {
    Instance& inst = model_.instances.at(w.instance);
    const ComponentSpec& spec = inst.component.entry->spec;
    inst.inputs.assign(spec.inlets.size(), std::nullopt);
    std::vector<bool> mentioned(spec.inlets.size(), false);  // wired, rightly or not: reported once
    if (!w.inputs.is_null()) {
      if (!w.inputs.is_object())
        check_.fail(w.pointer, "expected an object {\"inlet\": \"instance.outlet\"}");
      else
        for (const auto& [inlet, source] : w.inputs.items())
          connect_inlet(inst, w, inlet, source, mentioned);
    }
    for (std::size_t i = 0; i < spec.inlets.size(); ++i)
      if (!mentioned[i] && !spec.inlets[i].optional)
        check_.fail(pointer_below(w.pointer, spec.inlets[i].name),
                    "inlet '" + spec.inlets[i].name + "' (" + spec.inlets[i].type + ") of " +
                        inst.type +
                        " is not wired and has no default: wire it to an outlet, "
                        "\"instance.outlet\"");
  }
}

void Loader::connect_inlet(Instance& inst, const Wiring& w, const std::string& inlet,
                           const json& source, std::vector<bool>& mentioned) {
  const ComponentSpec& spec = inst.component.entry->spec;
  const std::string iptr = w.exact ? w.pointer : pointer_below(w.pointer, inlet);
  const auto inlet_spec = std::find_if(spec.inlets.begin(), spec.inlets.end(),
                                       [&](const PortSpec& p) { return p.name == inlet; });
  if (inlet_spec == spec.inlets.end()) {
    check_.fail(iptr, inst.type + " has no inlet '" + inlet +
                          "' (it has: " + port_names(spec.inlets) + ")");
    return;
  }
  mentioned[static_cast<std::size_t>(inlet_spec - spec.inlets.begin())] = true;
  const std::string text = source.is_string() ? source.get<std::string>() : "";
  const auto dot = text.find('.');
  if (dot == std::string::npos) {
    check_.fail(iptr, "expected \"instance.outlet\", got " + source.dump());
    return;
  }
  const auto from = model_.instances.find(text.substr(0, dot));
  if (from == model_.instances.end() && declared_.count(text.substr(0, dot))) return;
  if (from == model_.instances.end()) {
    check_.fail(iptr, "no component instance '" + text.substr(0, dot) + "' in /components");
    return;
  }
  const auto& outlets = from->second.component.entry->spec.outlets;
  const auto outlet_spec = std::find_if(outlets.begin(), outlets.end(), [&](const PortSpec& p) {
    return p.name == text.substr(dot + 1);
  });
  if (outlet_spec == outlets.end()) {
    check_.fail(iptr, from->second.type + " has no outlet '" + text.substr(dot + 1) + "'");
    return;
  }
  if (outlet_spec->type != inlet_spec->type) {
    check_.fail(iptr, "type mismatch: inlet '" + inlet + "' of " + inst.type + " takes " +
                          inlet_spec->type + ", outlet '" + outlet_spec->name + "' of " +
                          from->second.type + " gives " + outlet_spec->type);
    return;
  }
  inst.inputs[static_cast<std::size_t>(inlet_spec - spec.inlets.begin())] =
      Instance::Source{from->first, static_cast<std::size_t>(outlet_spec - outlets.begin())};
}

// --set instance.param=value
void Loader::apply_overrides() {
  for (const auto& [key, text] : overrides_) {
    const std::string ptr = "--set " + key;
    const auto dot = key.find('.');
    const auto inst = dot == std::string::npos ? model_.instances.end()
                                               : model_.instances.find(key.substr(0, dot));
    if (inst == model_.instances.end()) {
      check_.fail(ptr, "expected instance.param naming a component instance of the model");
      continue;
    }
    const ParamSpec* ps = inst->second.component.entry->spec.param(key.substr(dot + 1));
    if (!ps) {
      check_.fail(ptr, inst->second.type + " has no parameter '" + key.substr(dot + 1) + "'");
      continue;
    }
    json v = json::parse(text, nullptr, false);
    if (v.is_discarded()) v = text;  // a bare word is a string
    if (auto value = check_.param(ptr, *ps, v)) inst->second.params[ps->name] = *value;
  }
}

}  // namespace

namespace {

LineResolver& line_resolver() {
  static LineResolver resolver;
  return resolver;
}

bool has_line_references(const json& doc) {
  const auto lines = doc.find("lines");
  if (lines == doc.end() || !lines->is_object()) return false;
  return std::any_of(lines->begin(), lines->end(), [](const json& l) { return l.is_string(); });
}

/// The document with its "ENTRY@VERSION" lines written out by the installed resolver; throws
/// ModelError with the resolver's problems (the rest of the model depends on those lines).
json resolve_line_references(json doc, const std::string& where, const PackRegistry& packs,
                             std::vector<LibraryLine>& resolved) {
  if (!has_line_references(doc)) return doc;
  if (!line_resolver()) {
    std::vector<Diagnostic> problems;
    for (const auto& [line, steps] : doc["lines"].items())
      if (steps.is_string())
        problems.push_back({pointer_below("/lines", line),
                            "a line given as \"ENTRY@VERSION\" needs the library of the "
                            "morphomap command; write the line out as an array of steps"});
    throw ModelError(where, std::move(problems));
  }
  ResolvedLines out = line_resolver()(doc.dump(), packs);
  if (!out.problems.empty()) throw ModelError(where, std::move(out.problems));
  resolved = std::move(out.lines);
  return read_document(out.text, where);
}

}  // namespace

void set_line_resolver(LineResolver resolver) {
  line_resolver() = std::move(resolver);
}

Model load_model_text(const std::string& text, const std::filesystem::path& file,
                      const PackRegistry& packs, const ParamOverrides& overrides,
                      const InputOverrides& inputs) {
  const std::string where = file.empty() ? std::string("(new model)") : file.string();
  std::vector<LibraryLine> library_lines;
  const json doc = resolve_line_references(read_document(text, where), where, packs, library_lines);
  Model model = Loader(doc, file, where, packs, overrides, inputs).load();
  model.library_lines = std::move(library_lines);
  return model;
}

Model load_model(const std::filesystem::path& file, const PackRegistry& packs,
                 const ParamOverrides& overrides, const InputOverrides& inputs) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw ModelError(file.string(), {{"", "cannot open the model file"}});
  std::ostringstream text;
  text << in.rdbuf();
  return load_model_text(text.str(), file, packs, overrides, inputs);
}

}  // namespace morphomap::host
