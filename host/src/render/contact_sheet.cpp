#include "render/contact_sheet.hpp"

#include <cmath>
#include <stdexcept>

#include "render/bitmap_font.hpp"

namespace morphomap::render {

int sheet_label_height(const SheetLayout& layout) {
  return kGlyphHeight * layout.label_scale + 2 * layout.label_scale;
}

Image make_contact_sheet(const std::vector<Image>& tiles, const std::vector<std::string>& labels,
                         const SheetLayout& layout) {
  if (tiles.empty()) throw std::invalid_argument("a contact sheet needs at least one frame");
  if (labels.size() != tiles.size())
    throw std::invalid_argument("contact sheet: " + std::to_string(tiles.size()) + " frames but " +
                                std::to_string(labels.size()) + " labels");
  const int w = tiles.front().width, h = tiles.front().height;
  for (const auto& t : tiles)
    if (t.width != w || t.height != h)
      throw std::invalid_argument("contact sheet: frames of different sizes (" + std::to_string(w) +
                                  "x" + std::to_string(h) + " and " + std::to_string(t.width) +
                                  "x" + std::to_string(t.height) + ")");
  const int n = static_cast<int>(tiles.size());
  const int columns = layout.columns > 0
                          ? std::min(layout.columns, n)
                          : static_cast<int>(std::ceil(std::sqrt(static_cast<double>(n))));
  const int rows = (n + columns - 1) / columns;
  const int pad = layout.padding, label_h = sheet_label_height(layout);
  Image sheet(columns * w + (columns + 1) * pad, rows * (h + label_h) + (rows + 1) * pad,
              layout.background);
  for (int i = 0; i < n; ++i) {
    const int x = pad + (i % columns) * (w + pad);
    const int y = pad + (i / columns) * (h + label_h + pad);
    sheet.blit(tiles[static_cast<std::size_t>(i)], x, y);
    const auto& text = labels[static_cast<std::size_t>(i)];
    draw_text(sheet, x + (w - text_width(text, layout.label_scale)) / 2, y + h + layout.label_scale,
              text, layout.label_scale, layout.label_color);
  }
  return sheet;
}

}  // namespace morphomap::render
