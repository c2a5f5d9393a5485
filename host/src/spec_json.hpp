#pragma once
// A component's spec as JSON: what `morphomap components --json` and `describe --json` print and
// what the studio sends its pages (one shape, so the two never drift apart).

#include <string>

#include <nlohmann/json.hpp>

#include "morphomap/component/spec.hpp"
#include "morphomap/host/pack_registry.hpp"

namespace morphomap::host {

nlohmann::ordered_json spec_json(const std::string& pack, const ComponentSpec& spec);

/// Every component of every loaded pack, in the registry's order.
nlohmann::ordered_json all_specs_json(const PackRegistry& packs);

}  // namespace morphomap::host
