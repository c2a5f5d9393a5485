#pragma once
// Older model schema versions: each written migration turns a version-N document into version
// N + 1, so a model is carried to kModelSchemaVersion one step at a time before it is checked.
// A version with no migration (older ones not written, newer ones from a later host) is refused
// with its number named.

#include <string>

#include <nlohmann/json.hpp>

namespace morphomap::host {

struct SchemaMigration {
  long long from;  // the version this step reads; it writes from + 1
  nlohmann::json (*apply)(nlohmann::json document);
};

/// Carries `document` from `version` to kModelSchemaVersion, or says why it cannot.
/// Returns the empty string on success.
std::string migrate_model(nlohmann::json& document, long long version);

}  // namespace morphomap::host
