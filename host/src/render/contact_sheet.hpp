#pragma once
// A contact sheet: frames side by side in a grid, each with its frame number under it, so a whole
// animation reads at a glance (and a reviewer sees the tear open without playing anything).

#include <string>
#include <vector>

#include "render/image.hpp"

namespace morphomap::render {

struct SheetLayout {
  int columns = 0;      // 0: ceil(sqrt(N))
  int padding = 8;      // pixels around and between tiles
  int label_scale = 3;  // font pixel size of the frame numbers
  Rgba background{40, 40, 44, 255};
  Rgba label_color{235, 235, 235, 255};
};

/// Label strip height under each tile for a layout.
int sheet_label_height(const SheetLayout& layout);

/// The sheet of tiles (all of the size of the first) with labels[i] under tile i. The sheet is
/// columns * w + (columns + 1) * padding wide and rows * (h + label height) + (rows + 1) * padding
/// high. Throws std::invalid_argument on no tiles, tiles of different sizes or a label count
/// that does not match.
Image make_contact_sheet(const std::vector<Image>& tiles, const std::vector<std::string>& labels,
                         const SheetLayout& layout = {});

}  // namespace morphomap::render
