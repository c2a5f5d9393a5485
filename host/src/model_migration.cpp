#include "model_migration.hpp"

#include <algorithm>
#include <array>

#include "morphomap/host/model.hpp"

namespace morphomap::host {

namespace {

// Version 1 is the first schema: nothing to migrate from yet. docs/model-format.md says how a
// step is added here when version 2 comes.
constexpr std::array<SchemaMigration, 0> kMigrations{};

}  // namespace

std::string migrate_model(nlohmann::json& document, long long version) {
  const std::string current = std::to_string(kModelSchemaVersion);
  if (version > kModelSchemaVersion)
    return "schema version " + std::to_string(version) +
           " is not supported; this host reads version " + current +
           " (the model was written for a newer MorphoMap)";
  for (long long v = version; v < kModelSchemaVersion; ++v) {
    const auto step = std::find_if(kMigrations.begin(), kMigrations.end(),
                                   [&](const SchemaMigration& m) { return m.from == v; });
    if (step == kMigrations.end())
      return "schema version " + std::to_string(version) +
             " is not supported; this host reads version " + current +
             " and has no migration from version " + std::to_string(v);
    document = step->apply(std::move(document));
    document["morphomap"] = v + 1;
  }
  return {};
}

}  // namespace morphomap::host
