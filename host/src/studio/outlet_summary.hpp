#pragma once
// An outlet's value as a person reads it (the protocol's value_summary): its type, its size, its
// first entries as text, min and max for numbers; and the measures a breakpoint's condition
// compares. Every built-in port type of ports.hpp is known; a pack's own type is named only.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "morphomap/component/ports.hpp"

namespace morphomap::host::studio {

/// {outlet, type, size, first, min?, max?}; `outlet` is "instance.outlet".
nlohmann::json summarize(const std::string& outlet, const PortSlot& slot);

/// A fingerprint of the whole value (FNV-1a over its bytes), to tell whether it changed between
/// two frames without keeping a copy.
std::uint64_t value_fingerprint(const PortSlot& slot);

/// "size", "value" (a bool, int or real), "min" or "max" (of int, real, ints, reals); nothing
/// when the measure does not apply to the value (a condition on it does not hold then).
std::optional<double> measure(const PortSlot& slot, std::string_view what);

}  // namespace morphomap::host::studio
