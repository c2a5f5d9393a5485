#pragma once
// Numbers appended to a text buffer with std::to_chars: no stream, no locale, no allocation once
// the buffer has grown. A float is written as its shortest text that reads back to the same float.

#include <charconv>
#include <cstddef>
#include <cstdint>
#include <string>

namespace morphomap {

inline void append_number(std::string& out, float v) {
  char buffer[32];
  out.append(buffer, std::to_chars(buffer, buffer + sizeof buffer, v).ptr);
}

inline void append_number(std::string& out, std::size_t v) {
  char buffer[24];
  out.append(buffer, std::to_chars(buffer, buffer + sizeof buffer, v).ptr);
}

inline void append_number(std::string& out, std::uint32_t v) {
  append_number(out, static_cast<std::size_t>(v));
}

}  // namespace morphomap
