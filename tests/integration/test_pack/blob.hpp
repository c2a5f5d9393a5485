#pragma once
// A port type of the test pack's own: not one of the SDK's.
#include <string>

#include "morphomap/component/ports.hpp"

namespace testpack {
struct Blob {
  std::string text;
  long long frame = -1;
};
}  // namespace testpack

MORPHOMAP_PORT_TYPE(testpack::Blob, "testpack.blob")
