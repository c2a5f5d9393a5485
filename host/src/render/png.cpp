#include "render/png.hpp"

#include <png.h>

#include <cstring>
#include <string>

#include "morphomap/io/write_atomically.hpp"

namespace morphomap::render {
namespace {

// The simplified API keeps its state in the png_image; it must be freed on every path.
struct PngImage {
  png_image image;
  PngImage() {
    std::memset(&image, 0, sizeof image);
    image.version = PNG_IMAGE_VERSION;
  }
  ~PngImage() { png_image_free(&image); }
  PngImage(const PngImage&) = delete;
  PngImage& operator=(const PngImage&) = delete;
};

std::string why(const png_image& image, const char* fallback) {
  return image.message[0] ? std::string(image.message) : std::string(fallback);
}

}  // namespace

std::vector<std::uint8_t> encode_png(const Image& image) {
  if (image.width <= 0 || image.height <= 0 ||
      image.pixels.size() !=
          static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height) * 4)
    throw PngError("cannot encode an empty or inconsistent image as PNG");
  PngImage png;
  png.image.width = static_cast<png_uint_32>(image.width);
  png.image.height = static_cast<png_uint_32>(image.height);
  png.image.format = PNG_FORMAT_RGBA;
  png_alloc_size_t size = 0;
  if (!png_image_write_get_memory_size(png.image, size, 0, image.pixels.data(), 0, nullptr))
    throw PngError("libpng cannot encode a " + std::to_string(image.width) + "x" +
                   std::to_string(image.height) + " image: " + why(png.image, "no reason given"));
  std::vector<std::uint8_t> out(size);
  if (!png_image_write_to_memory(&png.image, out.data(), &size, 0, image.pixels.data(), 0, nullptr))
    throw PngError("libpng could not encode the image: " + why(png.image, "no reason given"));
  out.resize(size);
  return out;
}

void write_png(const std::filesystem::path& file, const Image& image) {
  const auto bytes = encode_png(image);
  try {
    write_atomically(file,
                     std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
  } catch (const WriteError& e) {
    throw PngError(e.what());
  }
}

Image decode_png(const std::vector<std::uint8_t>& bytes) {
  PngImage png;
  if (!png_image_begin_read_from_memory(&png.image, bytes.data(), bytes.size()))
    throw PngError("not a PNG libpng can read: " + why(png.image, "no reason given"));
  // A header may claim any size: refuse what no render of ours would be before allocating it.
  constexpr png_uint_32 kMaxSide = 1u << 15;
  if (png.image.width > kMaxSide || png.image.height > kMaxSide)
    throw PngError("a PNG of " + std::to_string(png.image.width) + "x" +
                   std::to_string(png.image.height) + " pixels is over the " +
                   std::to_string(kMaxSide) + " pixels a side read here");
  png.image.format = PNG_FORMAT_RGBA;
  Image out(static_cast<int>(png.image.width), static_cast<int>(png.image.height));
  if (!png_image_finish_read(&png.image, nullptr, out.pixels.data(), 0, nullptr))
    throw PngError("a damaged PNG: " + why(png.image, "no reason given"));
  return out;
}

}  // namespace morphomap::render
