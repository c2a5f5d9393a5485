#include "studio/studio_protocol.hpp"

#include <map>
#include <memory>

#include <valijson/adapters/nlohmann_json_adapter.hpp>
#include <valijson/schema.hpp>
#include <valijson/schema_parser.hpp>
#include <valijson/validation_results.hpp>
#include <valijson/validator.hpp>

namespace morphomap::host::studio {
namespace {

using nlohmann::json;

// One compiled schema per definition that messages are checked against: the whole document with
// its root replaced by a reference, so every "#/definitions/..." inside still resolves.
class CompiledSchemas {
 public:
  CompiledSchemas() : document_(json::parse(protocol_schema_text())) {}

  const valijson::Schema& schema(const std::string& definition) {
    auto& slot = compiled_[definition];
    if (slot) return slot->schema;
    json root = document_;
    root.erase("oneOf");
    root.erase("$id");
    root["$ref"] = "#/definitions/" + definition;
    slot = std::make_unique<Compiled>();
    slot->document = std::move(root);
    valijson::SchemaParser parser(valijson::SchemaParser::kDraft7);
    valijson::adapters::NlohmannJsonAdapter adapter(slot->document);
    parser.populateSchema(adapter, slot->schema);
    return slot->schema;
  }

  bool has_definition(const std::string& name) const {
    return document_["definitions"].contains(name);
  }

  std::vector<std::string> types_of(const std::string& family) const {
    return document_["definitions"][family]["properties"]["type"]["enum"]
        .get<std::vector<std::string>>();
  }

 private:
  struct Compiled {
    json document;  // valijson's schema points into it: kept beside it, never moved
    valijson::Schema schema;
  };
  json document_;
  std::map<std::string, std::unique_ptr<Compiled>> compiled_;
};

CompiledSchemas& schemas() {
  static CompiledSchemas compiled;  // the server has one thread; tests validate on theirs
  return compiled;
}

bool valid(const valijson::Schema& schema, const json& message,
           valijson::ValidationResults* results) {
  valijson::Validator validator;
  valijson::adapters::NlohmannJsonAdapter target(message);
  return validator.validate(schema, target, results);
}

// "<root>" "[granularity]" -> "/granularity"
std::string where(const std::vector<std::string>& context) {
  std::string out;
  for (const auto& c : context) {
    if (c == "<root>") continue;
    if (c.size() >= 2 && c.front() == '[' && c.back() == ']') {
      std::string token = c.substr(1, c.size() - 2);
      if (token.size() >= 2 && token.front() == '"' && token.back() == '"')
        token = token.substr(1, token.size() - 2);
      out += "/" + token;
    } else {
      out += "/" + c;
    }
  }
  return out.empty() ? "/" : out;
}

std::string join(const std::vector<std::string>& items) {
  std::string out;
  for (const auto& s : items) out += (out.empty() ? "" : ", ") + s;
  return out;
}

std::string check(const json& message, const std::string& family, const char* who) {
  CompiledSchemas& compiled = schemas();
  if (valid(compiled.schema(family), message, nullptr)) return {};
  const std::vector<std::string> types = compiled.types_of(family);
  if (!message.is_object()) return std::string("a ") + who + " message is a JSON object";
  const auto type = message.find("type");
  if (type == message.end() || !type->is_string())
    return std::string("a ") + who + " message needs \"type\", a string: one of " + join(types);
  const std::string name = type->get<std::string>();
  if (std::find(types.begin(), types.end(), name) == types.end() || !compiled.has_definition(name))
    return "unknown message type '" + name + "' (expected one of " + join(types) + ")";
  // The family's oneOf only says "no branch matched"; the branch of this type says why.
  valijson::ValidationResults results;
  if (valid(compiled.schema(name), message, &results))
    return "'" + name + "' message does not fit the protocol";
  std::string out = "'" + name + "' message: ";
  std::size_t shown = 0;
  for (const auto& e : results) {
    if (shown++ == 3) break;
    out += (shown > 1 ? "; " : "") + where(e.context) + ": " + e.description;
  }
  return out;
}

}  // namespace

std::string check_client_message(const json& message) {
  return check(message, "client_message", "client");
}

std::string check_server_message(const json& message) {
  return check(message, "server_message", "server");
}

}  // namespace morphomap::host::studio
