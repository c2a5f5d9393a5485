#pragma once
// An 8-bit RGBA image in memory, rows top to bottom: what the renderer produces and the PNG
// writer, the contact sheet and the tests consume. Kept plain (a vector of bytes) so comparing two
// renders byte for byte is a vector comparison.

#include <cstddef>
#include <cstdint>
#include <vector>

namespace morphomap::render {

struct Rgba {
  std::uint8_t r = 0, g = 0, b = 0, a = 255;
  friend bool operator==(const Rgba&, const Rgba&) = default;
};

struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> pixels;  // width * height * 4 bytes, row 0 is the top row

  Image() = default;
  Image(int w, int h, Rgba fill = {});

  Rgba at(int x, int y) const;
  void set(int x, int y, Rgba c);
  bool contains(int x, int y) const { return x >= 0 && y >= 0 && x < width && y < height; }
  /// Copies src with its top-left corner at (x, y), clipped to this image.
  void blit(const Image& src, int x, int y);
  /// Fills the rectangle [x, x + w) x [y, y + h), clipped.
  void fill_rect(int x, int y, int w, int h, Rgba c);
  friend bool operator==(const Image&, const Image&) = default;
};

/// A smaller copy: each output pixel is the mean of a factor x factor block (factor >= 1; the
/// size is rounded down, at least 1 x 1).
Image downscale(const Image& src, int factor);

/// How many pixels differ from c (all four channels compared).
std::size_t count_pixels_not(const Image& image, Rgba c);

}  // namespace morphomap::render
