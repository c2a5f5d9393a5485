#pragma once
// The nesting limit of every JSON text MorphoMap reads (models, specs, scenes, studio messages).
// nlohmann_json parses any depth, but printing a value back (a message quoting it, the model's
// hash) and checking it against a schema recurse once per level: a megabyte of '[' would
// overflow the stack. No file MorphoMap reads is deeper than a dozen levels.

#include <cstddef>
#include <string_view>

namespace morphomap {

inline constexpr std::size_t kMaxJsonDepth = 256;

/// The byte offset of the first '[' or '{' that opens level max_depth + 1 (outside strings), or
/// std::string_view::npos when the text nests no deeper than max_depth. Not a validator: a text
/// this passes may still be invalid JSON, which the parser then says.
std::size_t json_too_deep_at(std::string_view text, std::size_t max_depth = kMaxJsonDepth);

}  // namespace morphomap
