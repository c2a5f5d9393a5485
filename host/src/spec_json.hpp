#pragma once
// A component's spec as JSON: what `morphomap components --json` prints and the studio sends its
// pages (one shape, so the two never drift apart; host/studio/protocol.schema.json), and the
// spec's own JSON form that `describe --json` prints.

#include <string>

#include <nlohmann/json.hpp>

#include "morphomap/component/spec.hpp"
#include "morphomap/host/pack_registry.hpp"

namespace morphomap::host {

nlohmann::ordered_json spec_json(const std::string& pack, const ComponentSpec& spec);

/// The spec in its own JSON form, as a Foo.json spec file holds it (component_specs/
/// spec.schema.json): state reads and writes as arrays, an int parameter's bounds as integers, no
/// unset bound. What `describe --json` prints; the codegen reads it back as a spec.
nlohmann::ordered_json spec_file_json(const ComponentSpec& spec);

/// Every component of every loaded pack, in the registry's order.
nlohmann::ordered_json all_specs_json(const PackRegistry& packs);

}  // namespace morphomap::host
