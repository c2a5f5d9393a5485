#pragma once
// A built-in 3 x 5 bitmap font for the labels of contact sheets: digits, letters (lower case is
// drawn as upper case), space and - . : = _ , ( ) / +. Enough for frame numbers and a sweep's
// "sense.threshold=1.03" without a font library; anything else is drawn as a filled box so a missing
// glyph is visible rather than silently dropped.

#include <string_view>

#include "render/image.hpp"

namespace morphomap::render {

inline constexpr int kGlyphWidth = 3;
inline constexpr int kGlyphHeight = 5;

/// Width in pixels of text drawn at the given scale (one blank column between glyphs).
int text_width(std::string_view text, int scale);
/// Draws text with its top-left corner at (x, y), each font pixel a scale x scale square.
void draw_text(Image& image, int x, int y, std::string_view text, int scale, Rgba color);

}  // namespace morphomap::render
