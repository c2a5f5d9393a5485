#include "model_schema.hpp"

#include <algorithm>
#include <cctype>
#include <set>
#include <string>

#include <valijson/adapters/nlohmann_json_adapter.hpp>
#include <valijson/schema.hpp>
#include <valijson/schema_parser.hpp>
#include <valijson/validation_results.hpp>
#include <valijson/validator.hpp>

namespace morphomap::host {

namespace {

using nlohmann::json;

// Parsed once: valijson's schema is neither copied nor moved.
struct ParsedSchema {
  ParsedSchema() : document(json::parse(model_schema_text())) {
    valijson::SchemaParser parser(valijson::SchemaParser::kDraft7);
    valijson::adapters::NlohmannJsonAdapter adapter(document);
    parser.populateSchema(adapter, schema);
  }
  json document;
  valijson::Schema schema;
};

const ParsedSchema& parsed_schema() {
  static const ParsedSchema parsed;
  return parsed;
}

std::string to_pointer(const std::vector<std::string>& tokens) {
  std::string out;
  for (const auto& t : tokens) out = pointer_below(out, t);
  return out;
}

std::string kind_name(const std::string& schema_type) {
  if (schema_type == "integer") return "an integer";
  if (schema_type == "number") return "a number";
  if (schema_type == "string") return "a string";
  if (schema_type == "array") return "an array";
  if (schema_type == "object") return "an object";
  if (schema_type == "boolean") return "a boolean";
  return schema_type;
}

/// What the model holds at a place, shortened: a whole component would drown the message.
std::string shown(const json& v) {
  std::string text = v.dump();
  if (text.size() > 40) text = text.substr(0, 37) + "...";
  return json_kind(v) + (" " + text);
}

bool matches_type(const json& schema_type, const json& v) {
  const auto one = [&](const std::string& t) {
    if (t == "object") return v.is_object();
    if (t == "array") return v.is_array();
    if (t == "string") return v.is_string();
    if (t == "integer") return v.is_number_integer();
    if (t == "number") return v.is_number();
    if (t == "boolean") return v.is_boolean();
    return v.is_null();
  };
  if (schema_type.is_string()) return one(schema_type.get<std::string>());
  return std::any_of(schema_type.begin(), schema_type.end(),
                     [&](const json& t) { return one(t.get<std::string>()); });
}

/// The schema's nodes that apply to one value: the node, what its $ref names and the branch of its
/// if/then/else the value takes. Only the forms model.schema.json uses are followed: a local $ref
/// and an "if" testing "type" or "required".
class SchemaWalker {
 public:
  explicit SchemaWalker(const json& root) : root_(root) {}

  std::vector<const json*> nodes_at(const json& doc, const std::vector<std::string>& tokens) const {
    std::vector<const json*> nodes;
    expand(root_, doc, nodes);
    const json* value = &doc;
    for (const auto& token : tokens) {
      const json* child = child_schema(nodes, token, *value);
      if (value->is_object() && value->contains(token))
        value = &(*value)[token];
      else if (value->is_array() &&
               std::all_of(token.begin(), token.end(),
                           [](unsigned char c) { return std::isdigit(c) != 0; }) &&
               std::stoul(token) < value->size())
        value = &(*value)[std::stoul(token)];
      else
        return {};
      nodes.clear();
      if (child) expand(*child, *value, nodes);
    }
    return nodes;
  }

  static const json* first(const std::vector<const json*>& nodes, const char* key) {
    for (const json* n : nodes)
      if (n->contains(key)) return &(*n)[key];
    return nullptr;
  }

  std::string description(const std::vector<const json*>& nodes) const {
    const json* d = first(nodes, "description");
    return d && d->is_string() ? d->get<std::string>() : std::string();
  }

  /// The description of a property of the object these nodes describe.
  std::string property_description(const std::vector<const json*>& nodes,
                                   const std::string& key) const {
    const json* child = child_schema(nodes, key, json());
    if (!child) return {};
    std::vector<const json*> child_nodes;
    expand(*child, json(), child_nodes);
    return description(child_nodes);
  }

  static std::vector<std::string> known_keys(const std::vector<const json*>& nodes) {
    std::vector<std::string> keys;
    for (const json* n : nodes)
      if (n->contains("properties"))
        for (const auto& [k, v] : (*n)["properties"].items()) keys.push_back(k);
    return keys;
  }

 private:
  void expand(const json& node, const json& value, std::vector<const json*>& out) const {
    if (!node.is_object()) return;
    out.push_back(&node);
    if (const auto ref = node.find("$ref"); ref != node.end() && ref->is_string()) {
      const json* target = &root_;
      try {
        target = &root_.at(json::json_pointer(ref->get<std::string>().substr(1)));
      } catch (const json::exception&) {
        target = nullptr;
      }
      if (target) expand(*target, value, out);
    }
    if (const auto cond = node.find("if"); cond != node.end() && cond->is_object()) {
      const char* branch = holds(*cond, value) ? "then" : "else";
      if (node.contains(branch)) expand(node[branch], value, out);
    }
  }

  static bool holds(const json& cond, const json& value) {
    if (cond.contains("type") && !matches_type(cond["type"], value)) return false;
    if (cond.contains("required"))
      for (const auto& k : cond["required"])
        if (!value.is_object() || !value.contains(k.get<std::string>())) return false;
    return true;
  }

  static const json* child_schema(const std::vector<const json*>& nodes, const std::string& token,
                                  const json& value) {
    for (const json* n : nodes)
      if (n->contains("properties") && (*n)["properties"].contains(token))
        return &(*n)["properties"][token];
    for (const json* n : nodes) {
      if (value.is_array() || (!value.is_object() && n->contains("items"))) {
        if (const auto items = n->find("items"); items != n->end() && items->is_object())
          return &*items;
      } else if (const auto more = n->find("additionalProperties");
                 more != n->end() && more->is_object()) {
        return &*more;
      }
    }
    return nullptr;
  }

  const json& root_;
};

/// Edits (insert, delete, replace, swap two neighbours) from a to b: "pakcs" is one from "packs".
std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::vector<std::size_t>> d(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
  for (std::size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i)
    for (std::size_t j = 1; j <= b.size(); ++j) {
      d[i][j] = std::min(
          {d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  return d[a.size()][b.size()];
}

std::string unknown_key_message(const std::string& key, const std::vector<std::string>& known,
                                const std::string& where) {
  // a suggestion only when close: two edits for a long key, one for a short one
  std::string closest;
  std::size_t best = key.size() > 4 ? 3 : 2;
  for (const auto& k : known) {
    const std::size_t d = edit_distance(key, k);
    if (d < best) {
      best = d;
      closest = k;
    }
  }
  std::string list;
  for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
  std::string message =
      "unknown key" + (where.empty() ? "" : " in this " + where) + ": '" + key + "'";
  if (!closest.empty()) message += ", did you mean '" + closest + "'?";
  return message + " (expected one of " + list + ")";
}

std::string quoted_tail(const std::string& text, const std::string& prefix) {
  const auto end = text.rfind('\'');
  return end > prefix.size() ? text.substr(prefix.size(), end - prefix.size()) : std::string();
}

bool starts_with(const std::string& text, const char* prefix) {
  return text.rfind(prefix, 0) == 0;
}

std::string with_description(const std::string& what, const std::string& description) {
  return description.empty() ? what : what + " (" + description + ")";
}

class Translator {
 public:
  Translator(const json& doc, const SchemaWalker& walker) : doc_(doc), walker_(walker) {}

  void add(const valijson::ValidationResults::Error& error) {
    std::vector<std::string> tokens;
    for (const auto& c : error.context)
      if (c.size() >= 2 && c.front() == '[' && c.back() == ']')
        tokens.push_back(c.substr(1, c.size() - 2));
    const std::string pointer = to_pointer(tokens);
    const std::string& raw = error.description;
    const auto nodes = walker_.nodes_at(doc_, tokens);
    const json* value = nullptr;
    try {
      value = &doc_.at(json::json_pointer(pointer));
    } catch (const json::exception&) {
    }
    const std::string got = value ? ", got " + shown(*value) : std::string();
    const std::string description = walker_.description(nodes);

    if (starts_with(raw, "Missing required property '")) {
      const std::string key = quoted_tail(raw, "Missing required property '");
      const std::string what = walker_.property_description(nodes, key);
      // the object lacking a key is what the schema rejected, not just the key's place
      rejected_.push_back(pointer);
      leaf(pointer_below(pointer, key),
           "missing required key '" + key + "'" + (what.empty() ? "" : ": expected " + what));
    } else if (starts_with(raw, "Object contains a property that could not be validated")) {
      // valijson names only the first stray key of an object: name them all
      const auto known = SchemaWalker::known_keys(nodes);
      if (value && value->is_object())
        for (const auto& [key, v] : value->items())
          if (std::find(known.begin(), known.end(), key) == known.end())
            leaf(pointer_below(pointer, key), unknown_key_message(key, known, title(nodes)));
    } else if (starts_with(raw, "Value type not permitted")) {
      std::string expected;
      if (const json* t = SchemaWalker::first(nodes, "type")) {
        if (t->is_string())
          expected = kind_name(t->get<std::string>());
        else
          for (const auto& one : *t)
            expected += (expected.empty() ? "" : " or ") + kind_name(one.get<std::string>());
      }
      if (expected.empty()) expected = "another type";
      // "an array of steps" says more than "an array (an array of steps)"
      const bool said = starts_with(description, expected.c_str());
      leaf(pointer,
           "expected " + (said ? description : with_description(expected, description)) + got);
      wrong_type_.insert(pointer);
      type_messages_.insert(leaves_.back().message);
    } else if (starts_with(raw, "Failed to match against any enum values")) {
      const json* values = SchemaWalker::first(nodes, "enum");
      leaf(pointer,
           "expected one of " + (values ? values->dump() : std::string("the listed values")) + got);
    } else if (starts_with(raw, "Failed to match expected value set by 'const'")) {
      const json* c = SchemaWalker::first(nodes, "const");
      leaf(pointer, "expected " + (c ? c->dump() : std::string("another value")) + got);
    } else if (starts_with(raw, "Failed to match regex")) {
      leaf(pointer, "expected " + (description.empty() ? "another text" : description) + got);
    } else if (starts_with(raw, "Expected number")) {
      leaf(pointer, with_description(
                        "expected a number " + raw.substr(std::string("Expected number ").size()),
                        description) +
                        got);
    } else if (starts_with(raw, "String should be no fewer than")) {
      leaf(pointer, with_description("expected a non-empty string", description));
    } else if (starts_with(raw, "Array should contain no fewer than")) {
      const json* n = SchemaWalker::first(nodes, "minItems");
      leaf(pointer, with_description(
                        "expected at least " + (n ? n->dump() : std::string("one")) + " item(s)",
                        description));
    } else if (starts_with(raw, "Failed to validate") || starts_with(raw, "Cannot validate")) {
      // a parent's summary of its children's errors, or the only trace of a branch that admits
      // nothing ("else": false): kept to explain the value if no child said anything
      wrappers_.push_back(
          {pointer, with_description(
                        "expected " + (description.empty() ? "another value" : description), "") +
                        got});
    } else {
      leaf(pointer, raw);
    }
  }

  /// Where the schema rejected a value, or an object for a key it lacks.
  std::vector<std::string> rejected() const {
    std::vector<std::string> out = rejected_;
    for (const auto& d : leaves_) out.push_back(d.pointer);
    return out;
  }

  std::vector<Diagnostic> finish() {
    for (const auto& w : wrappers_) {
      const auto explained = [&](const Diagnostic& d) {
        return pointer_within(d.pointer, w.pointer);
      };
      const auto deeper = [&](const Diagnostic& o) {
        return o.pointer != w.pointer && pointer_within(o.pointer, w.pointer);
      };
      if (std::none_of(leaves_.begin(), leaves_.end(), explained) &&
          std::none_of(wrappers_.begin(), wrappers_.end(), deeper))
        leaf(w.pointer, w.message);
    }
    // a value of the wrong type breaks its other rules too ("const", "pattern"): say the type alone
    std::vector<Diagnostic> out;
    for (const auto& d : leaves_)
      if (!wrong_type_.count(d.pointer) || type_messages_.count(d.message)) out.push_back(d);
    return out;
  }

 private:
  void leaf(const std::string& pointer, const std::string& message) {
    if (seen_.insert(pointer + '\n' + message).second) leaves_.push_back({pointer, message});
  }

  static std::string title(const std::vector<const json*>& nodes) {
    const json* t = SchemaWalker::first(nodes, "title");
    return t && t->is_string() ? t->get<std::string>() : std::string();
  }

  const json& doc_;
  const SchemaWalker& walker_;
  std::vector<Diagnostic> leaves_;
  std::vector<Diagnostic> wrappers_;
  std::set<std::string> seen_;
  std::vector<std::string> rejected_;
  std::set<std::string> wrong_type_;     // pointers whose value has the wrong type
  std::set<std::string> type_messages_;  // what was said about them
};

}  // namespace

std::string pointer_below(const std::string& at, const std::string& key) {
  return (json::json_pointer(at) / key).to_string();
}

const char* json_kind(const json& value) {
  switch (value.type()) {
    case json::value_t::null:
      return "null";
    case json::value_t::boolean:
      return "a boolean";
    case json::value_t::number_integer:
    case json::value_t::number_unsigned:
      return "an integer";
    case json::value_t::number_float:
      return "a number";
    case json::value_t::string:
      return "a string";
    case json::value_t::array:
      return "an array";
    case json::value_t::object:
      return "an object";
    default:
      return "a value";
  }
}

bool pointer_within(const std::string& pointer, const std::string& ancestor) {
  return pointer.compare(0, ancestor.size(), ancestor) == 0 &&
         (pointer.size() == ancestor.size() || pointer[ancestor.size()] == '/');
}

std::vector<Diagnostic> check_model_schema(const json& doc, std::vector<std::string>* rejected) {
  const ParsedSchema& parsed = parsed_schema();
  valijson::Validator validator;
  valijson::ValidationResults results;
  valijson::adapters::NlohmannJsonAdapter target(doc);
  if (validator.validate(parsed.schema, target, &results)) return {};
  SchemaWalker walker(parsed.document);
  Translator translator(doc, walker);
  for (const auto& error : results) translator.add(error);
  auto problems = translator.finish();
  if (rejected) *rejected = translator.rejected();
  return problems;
}

}  // namespace morphomap::host
