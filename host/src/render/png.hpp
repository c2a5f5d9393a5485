#pragma once
// A PNG writer of our own over zlib (8-bit RGBA, no interlace, filter "none" on every row):
// enough for renders and contact sheets, and simple enough that the output is the same bytes for
// the same image on every machine with the same zlib (the tests rely on that).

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
/// encode_png + write; throws PngError naming the file when it cannot be written.
void write_png(const std::filesystem::path& file, const Image& image);

}  // namespace morphomap::render
