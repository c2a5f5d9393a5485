#include "render/image.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace morphomap::render {

Image::Image(int w, int h, Rgba fill) : width(w), height(h) {
  if (w <= 0 || h <= 0)
    throw std::invalid_argument("image size must be positive, got " + std::to_string(w) + "x" +
                                std::to_string(h));
  pixels.resize(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 4);
  for (std::size_t i = 0; i < pixels.size(); i += 4) {
    pixels[i] = fill.r;
    pixels[i + 1] = fill.g;
    pixels[i + 2] = fill.b;
    pixels[i + 3] = fill.a;
  }
}

Rgba Image::at(int x, int y) const {
  const auto i = (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
                  static_cast<std::size_t>(x)) *
                 4;
  return {pixels[i], pixels[i + 1], pixels[i + 2], pixels[i + 3]};
}

void Image::set(int x, int y, Rgba c) {
  if (!contains(x, y)) return;
  const auto i = (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
                  static_cast<std::size_t>(x)) *
                 4;
  pixels[i] = c.r;
  pixels[i + 1] = c.g;
  pixels[i + 2] = c.b;
  pixels[i + 3] = c.a;
}

void Image::blit(const Image& src, int x, int y) {
  const int x0 = std::max(0, x), y0 = std::max(0, y);
  const int x1 = std::min(width, x + src.width), y1 = std::min(height, y + src.height);
  if (x0 >= x1) return;
  const auto row_bytes = static_cast<std::size_t>(x1 - x0) * 4;
  for (int row = y0; row < y1; ++row) {
    const auto* from =
        &src.pixels[(static_cast<std::size_t>(row - y) * static_cast<std::size_t>(src.width) +
                     static_cast<std::size_t>(x0 - x)) *
                    4];
    auto* to = &pixels[(static_cast<std::size_t>(row) * static_cast<std::size_t>(width) +
                        static_cast<std::size_t>(x0)) *
                       4];
    std::copy(from, from + row_bytes, to);
  }
}

void Image::fill_rect(int x, int y, int w, int h, Rgba c) {
  for (int row = std::max(0, y); row < std::min(height, y + h); ++row)
    for (int col = std::max(0, x); col < std::min(width, x + w); ++col) set(col, row, c);
}

Image downscale(const Image& src, int factor) {
  if (factor <= 1) return src;
  Image out(std::max(1, src.width / factor), std::max(1, src.height / factor));
  for (int y = 0; y < out.height; ++y)
    for (int x = 0; x < out.width; ++x) {
      unsigned sum[4] = {0, 0, 0, 0};
      unsigned n = 0;
      for (int dy = 0; dy < factor; ++dy)
        for (int dx = 0; dx < factor; ++dx) {
          const int sx = x * factor + dx, sy = y * factor + dy;
          if (!src.contains(sx, sy)) continue;
          const Rgba c = src.at(sx, sy);
          sum[0] += c.r;
          sum[1] += c.g;
          sum[2] += c.b;
          sum[3] += c.a;
          ++n;
        }
      const auto mean = [&](unsigned s) { return static_cast<std::uint8_t>((s + n / 2) / n); };
      out.set(x, y, {mean(sum[0]), mean(sum[1]), mean(sum[2]), mean(sum[3])});
    }
  return out;
}

std::size_t count_pixels_not(const Image& image, Rgba c) {
  std::size_t n = 0;
  for (std::size_t i = 0; i < image.pixels.size(); i += 4)
    if (image.pixels[i] != c.r || image.pixels[i + 1] != c.g || image.pixels[i + 2] != c.b ||
        image.pixels[i + 3] != c.a)
      ++n;
  return n;
}

}  // namespace morphomap::render
