#include "morphomap/host/model.hpp"
#include "morphomap/host/model_graph.hpp"
#include "line_compiler.hpp"
#include "model_migration.hpp"
#include "model_schema.hpp"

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
  for (const auto& d : diagnostics) out << "\n  " << (d.pointer.empty() ? "/" : d.pointer) << ": " << d.message;
  return out.str();
}

std::string escape_pointer(const std::string& token) {
  std::string out;
  for (char c : token) {
    if (c == '~') out += "~0";
    else if (c == '/') out += "~1";
    else out += c;
  }
  return out;
}

const char* json_kind(const json& v) {
  switch (v.type()) {
    case json::value_t::null: return "null";
    case json::value_t::boolean: return "a boolean";
    case json::value_t::number_integer:
    case json::value_t::number_unsigned: return "an integer";
    case json::value_t::number_float: return "a number";
    case json::value_t::string: return "a string";
    case json::value_t::array: return "an array";
    case json::value_t::object: return "an object";
    default: return "a value";
  }
}

class Checker {
 public:
  explicit Checker(std::vector<Diagnostic>& out) : out_(out) {}
  void fail(const std::string& pointer, std::string message) { out_.push_back({pointer, std::move(message)}); }

  /// Converts a JSON value to a parameter of the spec's type, or records why not.
  std::optional<ParamValue> param(const std::string& pointer, const ParamSpec& spec, const json& v) {
    std::optional<ParamValue> value;
    switch (spec.type) {
      case ParamType::boolean:
        if (v.is_boolean()) value = v.get<bool>();
        break;
      case ParamType::integer:
        if (v.is_number_integer()) value = v.get<std::int64_t>();
        break;
      case ParamType::real:
        if (v.is_number()) value = v.get<double>();
        break;
      case ParamType::string:
        if (v.is_string()) value = v.get<std::string>();
        break;
      case ParamType::vec3:
        if (v.is_array() && v.size() == 3 && std::all_of(v.begin(), v.end(), [](const json& x) { return x.is_number(); }))
          value = glm::vec3(v[0].get<float>(), v[1].get<float>(), v[2].get<float>());
        break;
    }
    if (!value) {
      fail(pointer, "parameter '" + spec.name + "' expects " + to_string(spec.type) + ", got " + json_kind(v) + " " +
                        v.dump());
      return std::nullopt;
    }
    if (spec.type == ParamType::integer || spec.type == ParamType::real) {
      const double x = spec.type == ParamType::integer ? static_cast<double>(std::get<std::int64_t>(*value))
                                                        : std::get<double>(*value);
      if ((spec.min && x < *spec.min) || (spec.max && x > *spec.max)) {
        std::ostringstream range;
        range << "[" << (spec.min ? format_number(*spec.min) : "-inf") << ", "
              << (spec.max ? format_number(*spec.max) : "+inf") << "]";
        fail(pointer, "parameter '" + spec.name + "' = " + v.dump() + " is outside its range " + range.str());
        return std::nullopt;
      }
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
    : std::runtime_error(join_diagnostics(file, diagnostics)), diagnostics_(std::move(diagnostics)) {}

Model load_model(const std::filesystem::path& file, const PackRegistry& packs, const ParamOverrides& overrides,
                 const InputOverrides& input_overrides) {
  // The schema's problems come first; the checks below need the packs and specs (types, ports,
  // ranges) and skip what the schema already rejected, so nothing is reported twice.
  std::vector<Diagnostic> problems;
  Checker check(problems);
  Model model;
  model.file = file;

  std::ifstream in(file);
  if (!in) throw ModelError(file.string(), {{"", "cannot open the model file"}});
  json doc;
  try {
    doc = json::parse(in);
  } catch (const json::parse_error& e) {
    throw ModelError(file.string(), {{"", std::string("not valid JSON: ") + e.what()}});
  }
  if (!doc.is_object()) throw ModelError(file.string(), {{"", "a model is a JSON object"}});

  // schema version: another version's keys mean other things, so it is migrated or refused alone
  if (const auto version = doc.find("morphomap");
      version != doc.end() && version->is_number_integer() &&
      version->get<long long>() != kModelSchemaVersion) {
    if (const std::string why = migrate_model(doc, version->get<long long>()); !why.empty())
      throw ModelError(file.string(), {{"/morphomap", why}});
  }
  std::vector<std::string> rejected_by_schema;
  const std::vector<Diagnostic> structural = check_model_schema(doc, &rejected_by_schema);

  // packs
  if (const auto it = doc.find("packs"); it == doc.end() || !it->is_array()) {
    check.fail("/packs", "expected an array of pack names, e.g. [\"core\"]");
  } else {
    for (std::size_t i = 0; i < it->size(); ++i) {
      const auto& p = (*it)[i];
      const std::string ptr = "/packs/" + std::to_string(i);
      if (!p.is_string()) {
        check.fail(ptr, "expected a pack name, got " + p.dump());
      } else if (!packs.find_pack(p.get<std::string>())) {
        check.fail(ptr, "pack '" + p.get<std::string>() + "' is not on the plugin path (--plugins DIR or MORPHOMAP_PLUGIN_PATH)");
      } else {
        model.packs.push_back(p.get<std::string>());
      }
    }
  }

  // inputs: the motion (a point cache) and files for builders, relative to the model's folder
  bool frames_given = doc.contains("frames");
  json inputs_doc = doc.value("inputs", json::object());
  for (const auto& [key, path] : input_overrides) inputs_doc[key] = "--input " + key;  // placeholder, replaced below
  if (!inputs_doc.is_object()) {
    check.fail("/inputs", "expected an object of input files, {\"motion\": \"cloth.pc2\"}");
  } else {
    {
      for (const auto& [key, value] : inputs_doc.items()) {
        const auto given = input_overrides.find(key);
        const std::string ptr = given != input_overrides.end() ? "--input " + key : "/inputs/" + escape_pointer(key);
        if (!value.is_string()) {
          check.fail(ptr, "expected a file name, got " + value.dump());
          continue;
        }
        // a file named in the model is relative to the model's folder; one given with --input, to here
        std::filesystem::path path =
            given != input_overrides.end() ? given->second : std::filesystem::path(value.get<std::string>());
        if (path.is_relative() && given == input_overrides.end()) path = file.parent_path() / path;
        if (!std::filesystem::exists(path)) {
          check.fail(ptr, "no such file: " + path.string());
          continue;
        }
        model.inputs[key] = path;
        if (key == "motion") {
          try {
            model.motion = open_motion(path);
          } catch (const std::exception& e) {
            check.fail(ptr, std::string("cannot read the motion: ") + e.what());
          }
        }
      }
    }
  }

  // frames
  if (const auto it = doc.find("frames"); it != doc.end()) {
    if (!it->is_object()) {
      check.fail("/frames", "expected {\"first\": 0, \"last\": N, \"rate\": 24}");
    } else {
      for (const auto& [key, value] : it->items()) {
        const std::string ptr = "/frames/" + escape_pointer(key);
        if (key == "first" || key == "last") {
          if (!value.is_number_integer()) check.fail(ptr, "expected an integer frame number, got " + value.dump());
          else (key == "first" ? model.first_frame : model.last_frame) = value.get<long long>();
        } else if (key == "rate") {
          if (!value.is_number() || value.get<double>() <= 0) check.fail(ptr, "expected a positive frame rate, got " + value.dump());
          else model.frame_rate = value.get<double>();
        } else {
          check.fail(ptr, "unknown key (expected first, last, rate)");
        }
      }
      if (model.motion && model.last_frame >= static_cast<long long>(model.motion->frames()))
        check.fail("/frames/last", "frame " + std::to_string(model.last_frame) + " is past the motion's last frame, " +
                                       std::to_string(static_cast<long long>(model.motion->frames()) - 1));
      const auto valid_frame = [&](const char* key) {
        return !it->contains(key) || (*it)[key].is_number_integer();
      };
      if (valid_frame("first") && valid_frame("last") && model.last_frame < model.first_frame)
        check.fail("/frames", "last frame " + std::to_string(model.last_frame) + " is before first frame " +
                                  std::to_string(model.first_frame));
    }
  }

  if (!frames_given && model.motion) {
    // without "frames", a model runs over its whole motion, at the motion's rate
    model.first_frame = 0;
    model.last_frame = static_cast<long long>(model.motion->frames()) - 1;
    model.frame_rate = model.motion->info().frame_rate;
  }

  // components (a declared instance whose type is wrong is reported once, not again by each use)
  std::set<std::string> declared;
  if (const auto it = doc.find("components"); it == doc.end() || !it->is_object()) {
    check.fail("/components", "expected an object of component instances, {\"name\": {\"type\": \"pack.Component\"}}");
  } else {
    for (const auto& [name, decl] : it->items()) {
      declared.insert(name);
      const std::string ptr = "/components/" + escape_pointer(name);
      if (!decl.is_object() || !decl.contains("type") || !decl["type"].is_string())
        continue;  // the schema said why
      Instance inst;
      inst.name = name;
      inst.type = decl["type"].get<std::string>();
      std::string why;
      inst.component = packs.resolve(inst.type, &why);
      if (!inst.component.entry) {
        check.fail(ptr + "/type", why);
        continue;
      }
      const ComponentSpec& spec = inst.component.entry->spec;
      for (const auto& p : spec.params) inst.params[p.name] = p.default_value;
      if (const auto params = decl.find("params"); params != decl.end()) {
        if (!params->is_object()) {
          check.fail(ptr + "/params", "expected an object of parameters");
        } else {
          for (const auto& [pname, pvalue] : params->items()) {
            const std::string pptr = ptr + "/params/" + escape_pointer(pname);
            const ParamSpec* ps = spec.param(pname);
            if (!ps) {
              std::string known;
              for (const auto& p : spec.params) {
                if (!known.empty()) known += ", ";
                known += p.name;
              }
              check.fail(pptr, inst.type + " has no parameter '" + pname + "' (it has: " + (known.empty() ? "none" : known) + ")");
            } else if (auto v = check.param(pptr, *ps, pvalue)) {
              inst.params[pname] = *v;
            }
          }
        }
      }
      model.instances.emplace(name, std::move(inst));
    }
  }

  // lines (structured blocks compile to flow.* steps, which join the instances)
  std::vector<SyntheticInstance> synthetic;
  if (const auto it = doc.find("lines"); it == doc.end() || !it->is_object()) {
    check.fail("/lines", "expected an object of process lines, {\"initial_geometry\": [\"grid\"], ...}");
  } else {
    for (const auto& [line, steps] : it->items())
      compile_line(steps, "/lines/" + escape_pointer(line), line, declared, model.lines[line], synthetic, problems);
  }
  struct Wiring {
    std::string instance;
    json inputs;
    std::string pointer;
    bool exact;  // a block's step: every problem points at the block's condition, not at an inlet
  };
  std::vector<Wiring> wiring;
  for (auto& syn : synthetic) {
    Instance inst;
    inst.name = syn.name;
    inst.type = syn.type;
    std::string why;
    inst.component = packs.resolve(syn.type, &why);
    if (!inst.component.entry) {
      check.fail(syn.pointer, why);
      continue;
    }
    for (const auto& p : inst.component.entry->spec.params) inst.params[p.name] = p.default_value;
    for (const auto& [k, v] : syn.params) inst.params[k] = v;
    wiring.push_back({syn.name, syn.inputs, syn.pointer, true});
    model.instances.emplace(syn.name, std::move(inst));
  }
  if (const auto it = doc.find("components"); it != doc.end() && it->is_object())
    for (const auto& [name, decl] : it->items())
      if (model.instances.count(name) && decl.is_object())
        wiring.push_back({name, decl.value("inputs", json()), "/components/" + escape_pointer(name) + "/inputs", false});

  // connections: "inputs": {"inlet": "instance.outlet"}, checked once every instance is known
  {
    for (const auto& w : wiring) {
      Instance& inst = model.instances.at(w.instance);
      const ComponentSpec& spec = inst.component.entry->spec;
      const std::string& ptr = w.pointer;
      inst.inputs.assign(spec.inlets.size(), std::nullopt);
      std::vector<bool> mentioned(spec.inlets.size(), false);  // wired, rightly or not: reported once
      if (const json* inputs = &w.inputs; !inputs->is_null()) {
        if (!inputs->is_object()) {
          check.fail(ptr, "expected an object {\"inlet\": \"instance.outlet\"}");
        } else {
          for (const auto& [inlet, source] : inputs->items()) {
            const std::string iptr = w.exact ? ptr : ptr + "/" + escape_pointer(inlet);
            const auto inlet_spec = std::find_if(spec.inlets.begin(), spec.inlets.end(), [&](const PortSpec& p) { return p.name == inlet; });
            if (inlet_spec == spec.inlets.end()) {
              std::string known;
              for (const auto& p : spec.inlets) {
                if (!known.empty()) known += ", ";
                known += p.name;
              }
              check.fail(iptr, inst.type + " has no inlet '" + inlet + "' (it has: " + (known.empty() ? "none" : known) + ")");
              continue;
            }
            mentioned[static_cast<std::size_t>(inlet_spec - spec.inlets.begin())] = true;
            const std::string text = source.is_string() ? source.get<std::string>() : "";
            const auto dot = text.find('.');
            if (dot == std::string::npos) {
              check.fail(iptr, "expected \"instance.outlet\", got " + source.dump());
              continue;
            }
            const auto from = model.instances.find(text.substr(0, dot));
            if (from == model.instances.end() && declared.count(text.substr(0, dot))) continue;
            if (from == model.instances.end()) {
              check.fail(iptr, "no component instance '" + text.substr(0, dot) + "' in /components");
              continue;
            }
            const auto& outlets = from->second.component.entry->spec.outlets;
            const auto outlet_spec = std::find_if(outlets.begin(), outlets.end(), [&](const PortSpec& p) { return p.name == text.substr(dot + 1); });
            if (outlet_spec == outlets.end()) {
              check.fail(iptr, from->second.type + " has no outlet '" + text.substr(dot + 1) + "'");
              continue;
            }
            if (outlet_spec->type != inlet_spec->type) {
              check.fail(iptr, "type mismatch: inlet '" + inlet + "' of " + inst.type + " takes " + inlet_spec->type + ", outlet '" +
                                   outlet_spec->name + "' of " + from->second.type + " gives " + outlet_spec->type);
              continue;
            }
            inst.inputs[static_cast<std::size_t>(inlet_spec - spec.inlets.begin())] =
                Instance::Source{from->first, static_cast<std::size_t>(outlet_spec - outlets.begin())};
          }
        }
      }
      for (std::size_t i = 0; i < spec.inlets.size(); ++i)
        if (!mentioned[i] && !spec.inlets[i].optional)
          check.fail(ptr + "/" + escape_pointer(spec.inlets[i].name),
                     "inlet '" + spec.inlets[i].name + "' (" + spec.inlets[i].type + ") of " + inst.type +
                         " is not wired and has no default: wire it to an outlet, \"instance.outlet\"");
    }
  }

  // --set instance.param=value
  for (const auto& [key, text] : overrides) {
    const std::string ptr = "--set " + key;
    const auto dot = key.find('.');
    const auto inst = dot == std::string::npos ? model.instances.end() : model.instances.find(key.substr(0, dot));
    if (inst == model.instances.end()) {
      check.fail(ptr, "expected instance.param naming a component instance of the model");
      continue;
    }
    const ParamSpec* ps = inst->second.component.entry->spec.param(key.substr(dot + 1));
    if (!ps) {
      check.fail(ptr, inst->second.type + " has no parameter '" + key.substr(dot + 1) + "'");
      continue;
    }
    json v = json::parse(text, nullptr, false);
    if (v.is_discarded()) v = text;  // a bare word is a string
    if (auto value = check.param(ptr, *ps, v)) inst->second.params[ps->name] = *value;
  }

  if (problems.empty() && structural.empty()) {
    // wiring against the order of execution needs a model whose parts all resolved
    auto order = check_execution_order(model, build_model_graph(model));
    problems.insert(problems.end(), order.begin(), order.end());
  }
  if (!structural.empty()) {
    const auto rejected = [&](const Diagnostic& d) {
      return std::any_of(
          rejected_by_schema.begin(), rejected_by_schema.end(),
          [&](const std::string& r) { return !r.empty() && pointer_within(d.pointer, r); });
    };
    problems.erase(std::remove_if(problems.begin(), problems.end(), rejected), problems.end());
    problems.insert(problems.begin(), structural.begin(), structural.end());
  }
  if (!problems.empty()) throw ModelError(file.string(), std::move(problems));
  model.hash = fingerprint(doc.dump(), overrides);
  return model;
}

}  // namespace morphomap::host
