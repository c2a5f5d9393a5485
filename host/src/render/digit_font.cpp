#include "render/digit_font.hpp"

#include <array>
#include <cstdint>

namespace morphomap::render {
namespace {

// One glyph: 5 rows of 3 bits, the high bit the left column.
using Glyph = std::array<std::uint8_t, kGlyphHeight>;

constexpr std::array<Glyph, 10> kDigits = {{
    {0b111, 0b101, 0b101, 0b101, 0b111},  // 0
    {0b010, 0b110, 0b010, 0b010, 0b111},  // 1
    {0b111, 0b001, 0b111, 0b100, 0b111},  // 2
    {0b111, 0b001, 0b111, 0b001, 0b111},  // 3
    {0b101, 0b101, 0b111, 0b001, 0b001},  // 4
    {0b111, 0b100, 0b111, 0b001, 0b111},  // 5
    {0b111, 0b100, 0b111, 0b101, 0b111},  // 6
    {0b111, 0b001, 0b010, 0b010, 0b010},  // 7
    {0b111, 0b101, 0b111, 0b101, 0b111},  // 8
    {0b111, 0b101, 0b111, 0b001, 0b111},  // 9
}};

Glyph glyph(char c) {
  if (c >= '0' && c <= '9') return kDigits[static_cast<std::size_t>(c - '0')];
  switch (c) {
    case ' ':
      return {0, 0, 0, 0, 0};
    case '-':
      return {0, 0, 0b111, 0, 0};
    case '.':
      return {0, 0, 0, 0, 0b010};
    case ':':
      return {0, 0b010, 0, 0b010, 0};
    default:
      return {0b111, 0b101, 0b101, 0b101, 0b111};  // unknown: a box
  }
}

}  // namespace

int text_width(std::string_view text, int scale) {
  if (text.empty()) return 0;
  return static_cast<int>(text.size()) * (kGlyphWidth + 1) * scale - scale;
}

void draw_text(Image& image, int x, int y, std::string_view text, int scale, Rgba color) {
  for (const char c : text) {
    const Glyph g = glyph(c);
    for (int row = 0; row < kGlyphHeight; ++row)
      for (int col = 0; col < kGlyphWidth; ++col)
        if (g[static_cast<std::size_t>(row)] & (1u << (kGlyphWidth - 1 - col)))
          image.fill_rect(x + col * scale, y + row * scale, scale, scale, color);
    x += (kGlyphWidth + 1) * scale;
  }
}

}  // namespace morphomap::render
