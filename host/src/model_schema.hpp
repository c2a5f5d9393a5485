#pragma once
// The model file's JSON Schema (host/schema/model.schema.json, compiled into the host so a moved
// install still has it) and the structural problems it finds in a model, in the loader's words.

#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "morphomap/host/model.hpp"

namespace morphomap::host {

/// The schema's text, byte for byte the file installed as share/morphomap/model.schema.json.
std::string_view model_schema_text();

/// Every place where `doc` breaks the schema, each with the JSON pointer of the offending value
/// (of the missing key, for a missing one) and what was expected there. `rejected` receives the
/// subtrees the schema rejected (an object lacking a required key is one), whose semantic checks
/// would only repeat or guess.
std::vector<Diagnostic> check_model_schema(const nlohmann::json& doc,
                                           std::vector<std::string>* rejected = nullptr);

/// `at` (a JSON pointer) with `key` appended as one token, escaped as RFC 6901 says.
std::string pointer_below(const std::string& at, const std::string& key);

/// What a JSON value is, for messages: "null", "a boolean", "an integer", "a string", ...
const char* json_kind(const nlohmann::json& value);

/// True when `pointer` is `ancestor` or lies inside it ("/a/b" is inside "/a", not inside "/ab").
bool pointer_within(const std::string& pointer, const std::string& ancestor);

}  // namespace morphomap::host
