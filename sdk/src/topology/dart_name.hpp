#pragma once
// How the kernel's messages name a dart ("dart 42"), one spelling for every operation.

#include <string>

#include "morphomap/topology/dart.hpp"

namespace morphomap::detail {

inline std::string dart_name(Dart d) {
  return "dart " + std::to_string(d);
}

}  // namespace morphomap::detail
