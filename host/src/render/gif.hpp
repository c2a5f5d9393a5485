#pragma once
// An animated GIF of rendered frames, for a preview that plays anywhere (a browser, a chat, a
// review tool). Frames are added one at a time and written as they come, so a long run never
// holds its frames in memory: that is why the palette is fixed (a 6 x 7 x 6 colour cube plus
// greys, ordered dithering) rather than computed from all frames. The file appears under its name
// only once closed; until then it is written under a temporary name.

#include <filesystem>
#include <memory>
#include <stdexcept>

#include "render/image.hpp"

namespace morphomap::render {

class GifError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class GifWriter {
 public:
  /// Throws GifError naming the file when it cannot be created. delay_centiseconds: time each
  /// frame is shown (GIF counts in 1/100 s; 2 or more, as browsers treat smaller as 10).
  GifWriter(std::filesystem::path file, int width, int height, int delay_centiseconds);
  ~GifWriter();  // removes the temporary file when close() was not reached
  GifWriter(const GifWriter&) = delete;
  GifWriter& operator=(const GifWriter&) = delete;

  /// Appends one frame; it must have the size given at construction.
  void add(const Image& frame);
  /// Finishes the file and gives it its name. Throws GifError when the writing failed.
  void close();
  std::size_t frames() const { return frames_; }

 private:
  struct File;
  std::filesystem::path file_, partial_;
  int width_, height_, delay_;
  std::size_t frames_ = 0;
  std::unique_ptr<File> gif_;
};

/// Delay per frame for a frame rate, in GIF centiseconds (at least 2).
int gif_delay_for_rate(double frames_per_second);

}  // namespace morphomap::render
