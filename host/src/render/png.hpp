#pragma once
// PNG files of renders and contact sheets (8-bit RGBA), through libpng's simplified API: the same
// bytes for the same image with the same libpng, which the tests rely on.

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <vector>

#include "render/image.hpp"

namespace morphomap::render {

class PngError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The PNG file of the image, in memory.
std::vector<std::uint8_t> encode_png(const Image& image);
/// encode_png, then written whole (write_atomically); throws PngError naming the file.
void write_png(const std::filesystem::path& file, const Image& image);
/// A PNG file in memory back to 8-bit RGBA (any colour type libpng reads); throws PngError.
Image decode_png(const std::vector<std::uint8_t>& bytes);

}  // namespace morphomap::render
