#include "render/gif.hpp"

#include <fcntl.h>
#include <gif_lib.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "morphomap/io/write_atomically.hpp"

namespace morphomap::render {
namespace fs = std::filesystem;
namespace {

// 6 red x 7 green x 6 blue levels (green has the most, as the eye is most sensitive to it) and
// four greys between the cube's: 256 entries.
constexpr int kRed = 6, kGreen = 7, kBlue = 6, kCube = kRed * kGreen * kBlue;

std::array<GifColorType, 256> fixed_palette() {
  std::array<GifColorType, 256> palette{};
  const auto level = [](int i, int n) { return static_cast<GifByteType>(i * 255 / (n - 1)); };
  for (int r = 0; r < kRed; ++r)
    for (int g = 0; g < kGreen; ++g)
      for (int b = 0; b < kBlue; ++b)
        palette[static_cast<std::size_t>((r * kGreen + g) * kBlue + b)] = {
            level(r, kRed), level(g, kGreen), level(b, kBlue)};
  for (int k = 0; k < 256 - kCube; ++k) {
    const auto v = static_cast<GifByteType>(25 + k * 50);
    palette[static_cast<std::size_t>(kCube + k)] = {v, v, v};
  }
  return palette;
}

// A 4 x 4 Bayer matrix, thresholds in (0, 1): the pattern that breaks the banding of 6 levels
// into a texture the eye averages, the same for every frame (no crawling between frames).
constexpr std::array<float, 16> kBayer = {
    0.5f / 16, 8.5f / 16,  2.5f / 16, 10.5f / 16, 12.5f / 16, 4.5f / 16, 14.5f / 16, 6.5f / 16,
    3.5f / 16, 11.5f / 16, 1.5f / 16, 9.5f / 16,  15.5f / 16, 7.5f / 16, 13.5f / 16, 5.5f / 16};

int quantize(std::uint8_t value, int levels, float threshold) {
  const float scaled = static_cast<float>(value) * static_cast<float>(levels - 1) / 255.0f;
  const int low = static_cast<int>(scaled);
  return std::min(levels - 1, low + (scaled - static_cast<float>(low) > threshold ? 1 : 0));
}

std::string gif_message(int code) {
  const char* text = GifErrorString(code);
  return text ? text : "error " + std::to_string(code);
}

}  // namespace

struct GifWriter::File {
  GifFileType* handle = nullptr;
  ColorMapObject* colors = nullptr;
  ~File() {
    if (handle) {
      int ignored = 0;
      EGifCloseFile(handle, &ignored);
    }
    if (colors) GifFreeMapObject(colors);
  }
};

int gif_delay_for_rate(double frames_per_second) {
  if (!(frames_per_second > 0.0)) return 8;
  return std::max(2, static_cast<int>(std::lround(100.0 / frames_per_second)));
}

GifWriter::GifWriter(fs::path file, int width, int height, int delay_centiseconds)
    : file_(std::move(file)),
      width_(width),
      height_(height),
      delay_(std::max(2, delay_centiseconds)),
      gif_(std::make_unique<File>()) {
  partial_ = temporary_beside(file_);
  const auto fail = [&](const std::string& what) { return GifError(file_.string() + ": " + what); };
  if (width < 1 || height < 1 || width > 65535 || height > 65535)
    throw fail("a GIF image is 1..65535 pixels wide and high, not " + std::to_string(width) + "x" +
               std::to_string(height));
  // Opened here rather than by EGifOpenFileName, which creates files readable by their owner
  // only: this one gets the usual 0666 less the umask, like every other output.
  const int fd = ::open(partial_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0666);
  if (fd < 0) throw fail("cannot be written (" + std::string(std::strerror(errno)) + ")");
  int error = 0;
  gif_->handle = EGifOpenFileHandle(fd, &error);  // owns fd from here, closes it on close
  if (!gif_->handle) {
    ::close(fd);
    throw fail("cannot be written (" + gif_message(error) + ")");
  }
  const auto palette = fixed_palette();
  gif_->colors = GifMakeMapObject(256, palette.data());
  if (!gif_->colors) throw fail("out of memory for the palette");
  EGifSetGifVersion(gif_->handle, true);  // GIF89a: delays and looping
  if (EGifPutScreenDesc(gif_->handle, width, height, 8, 0, gif_->colors) == GIF_ERROR)
    throw fail(gif_message(gif_->handle->Error));
  // The Netscape extension that makes viewers loop for ever.
  static const GifByteType kLoop[3] = {1, 0, 0};
  if (EGifPutExtensionLeader(gif_->handle, APPLICATION_EXT_FUNC_CODE) == GIF_ERROR ||
      EGifPutExtensionBlock(gif_->handle, 11, "NETSCAPE2.0") == GIF_ERROR ||
      EGifPutExtensionBlock(gif_->handle, 3, kLoop) == GIF_ERROR ||
      EGifPutExtensionTrailer(gif_->handle) == GIF_ERROR)
    throw fail(gif_message(gif_->handle->Error));
}

GifWriter::~GifWriter() {
  if (gif_ && gif_->handle) {
    gif_.reset();
    std::error_code ignored;
    fs::remove(partial_, ignored);
  }
}

void GifWriter::add(const Image& frame) {
  if (!gif_ || !gif_->handle) throw GifError(file_.string() + ": frame added after close()");
  if (frame.width != width_ || frame.height != height_)
    throw GifError(file_.string() + ": frame " + std::to_string(frames_) + " is " +
                   std::to_string(frame.width) + "x" + std::to_string(frame.height) +
                   ", the animation is " + std::to_string(width_) + "x" + std::to_string(height_));
  GraphicsControlBlock control{};
  control.DisposalMode = DISPOSE_DO_NOT;
  control.DelayTime = delay_;
  control.TransparentColor = NO_TRANSPARENT_COLOR;
  GifByteType extension[4];
  const auto extension_size = EGifGCBToExtension(&control, extension);
  const auto fail = [&] {
    return GifError(file_.string() + ": " + gif_message(gif_->handle->Error));
  };
  if (EGifPutExtension(gif_->handle, GRAPHICS_EXT_FUNC_CODE, static_cast<int>(extension_size),
                       extension) == GIF_ERROR ||
      EGifPutImageDesc(gif_->handle, 0, 0, width_, height_, false, nullptr) == GIF_ERROR)
    throw fail();
  std::vector<GifPixelType> row(static_cast<std::size_t>(width_));
  for (int y = 0; y < height_; ++y) {
    const std::uint8_t* p = frame.pixels.data() + static_cast<std::size_t>(y) * width_ * 4;
    for (int x = 0; x < width_; ++x, p += 4) {
      const float t = kBayer[static_cast<std::size_t>((y & 3) * 4 + (x & 3))];
      const int r = quantize(p[0], kRed, t), g = quantize(p[1], kGreen, t),
                b = quantize(p[2], kBlue, t);
      row[static_cast<std::size_t>(x)] = static_cast<GifPixelType>((r * kGreen + g) * kBlue + b);
    }
    if (EGifPutLine(gif_->handle, row.data(), width_) == GIF_ERROR) throw fail();
  }
  ++frames_;
}

void GifWriter::close() {
  if (!gif_ || !gif_->handle) return;
  int error = 0;
  const int status = EGifCloseFile(gif_->handle, &error);
  gif_->handle = nullptr;
  if (status == GIF_ERROR) {
    std::error_code ignored;
    fs::remove(partial_, ignored);
    throw GifError(file_.string() + ": " + gif_message(error));
  }
  try {
    replace_with(partial_, file_);
  } catch (const WriteError& e) {
    throw GifError(e.what());
  }
}

}  // namespace morphomap::render
