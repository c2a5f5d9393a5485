#pragma once
// Point-cache files: PC2, MDD and CSV, read into memory or memory-mapped, and written whole.
//
// PC2 (3ds Max Point Cache 2, as Blender, 3ds Max and Houdini write it), little-endian:
//   byte 0   char[12] "POINTCACHE2\0"
//   byte 12  int32    version, 1
//   byte 16  int32    number of points N (>= 0)
//   byte 20  float32  start frame (in scene frames)
//   byte 24  float32  sample rate: scene frames between two samples (1 = every frame), > 0
//   byte 28  int32    number of samples F (>= 0)
//   byte 32  F x N x float32 x y z, sample after sample
// PC2 stores no frames-per-second: the scene's rate (Pc2Options::scene_fps, 24 by default, as in
// Blender) turns it into time: frame_rate = scene_fps / sample rate, start_time = start frame /
// scene_fps. The file must end right after the last sample.
//
// MDD (NewTek MotionDesigner), big-endian:
//   byte 0   int32    number of frames F (>= 0)
//   byte 4   int32    number of points N (>= 0)
//   byte 8   F x float32, the time of each frame in seconds
//   then     F x N x float32 x y z, frame after frame
// Blender's io_shape_mdd exporter writes one extra frame of points before the F frames (its "rest
// frame", a copy of the first frame), so its files hold F + 1 frames; Blender's importer reads the
// first F of them. We accept both sizes: with exactly one extra frame, the leading rest frame is
// skipped so that frame f matches time f. We write F frames, no rest frame. The AFS is sampled
// uniformly: start_time = time[0], frame_rate = (F - 1) / (time[F-1] - time[0]) when F >= 2 and the
// times increase, otherwise MddOptions::fps. Times must be finite.
//
// CSV (text): optional lines starting with '#'; ours write
//   # morphomap motion: frame_rate=<fps> start_time=<seconds>
// which the reader honours. Then the header `frame,point,x` or `frame,point,x,y` or
// `frame,point,x,y,z` (the dimension comes from it), then one line per (frame, point), every pair
// exactly once, frames 0..F-1 and points 0..N-1, in any order. Values are written in the shortest
// form that reads back to the same float.
//
// Every reader checks sizes and values and throws MotionFormatError naming the file, the byte
// offset and what was expected there (truncation, bad magic, wrong version or counts, NaN or
// infinity with its frame, point and axis). Every writer writes a temporary file beside the target
// and renames it, so a file that exists is whole.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>

#include "morphomap/motion/afs.hpp"

namespace morphomap {

class MotionFormatError : public std::runtime_error {
 public:
  MotionFormatError(const std::string& message, std::uint64_t offset)
      : std::runtime_error(message), offset_(offset) {}
  /// Byte offset in the input where the problem was found.
  std::uint64_t offset() const { return offset_; }

 private:
  std::uint64_t offset_;
};

enum class PointCacheFormat { pc2, mdd, csv };

/// The format named by a file's extension (.pc2, .mdd, .csv, any case); throws
/// std::invalid_argument naming the file and the extensions known otherwise.
PointCacheFormat format_from_extension(const std::filesystem::path& file);

struct Pc2Options {
  double scene_fps = 24.0;  // frames per second of the scene the cache belongs to
};
struct MddOptions {
  double fps = 24.0;  // frame rate when the file's times cannot give one (F < 2, times not rising)
};

// --- reading into memory (`source` names the input in messages) ----------------------------------

AnimationFunctionsSet read_pc2(std::span<const std::byte> bytes,
                               const std::string& source = "<memory>",
                               const Pc2Options& options = {});
AnimationFunctionsSet read_mdd(std::span<const std::byte> bytes,
                               const std::string& source = "<memory>",
                               const MddOptions& options = {});
AnimationFunctionsSet read_csv(std::string_view text, const std::string& source = "<memory>");
/// Reads a whole file, format from its extension.
AnimationFunctionsSet read_motion(const std::filesystem::path& file);

// --- streaming
// --------------------------------------------------------------------------------------

/// A PC2 or MDD file memory-mapped (POSIX mmap), so a cache larger than memory runs: the header and
/// size are checked when it opens, each frame's values when it is asked for. A PC2 frame is a view
/// into the mapping (no copy, on a little-endian host); an MDD frame is decoded into a buffer owned
/// by the FrameView.
class MappedPointCache final : public MotionSource {
 public:
  explicit MappedPointCache(const std::filesystem::path& file, const Pc2Options& pc2 = {},
                            const MddOptions& mdd = {});
  ~MappedPointCache() override;
  MappedPointCache(const MappedPointCache&) = delete;
  MappedPointCache& operator=(const MappedPointCache&) = delete;

  FrameView frame(std::uint32_t f) const override;
  PointCacheFormat format() const { return format_; }
  /// Bytes before the first frame's points.
  std::uint64_t data_offset() const { return data_offset_; }

 private:
  std::string name_;
  PointCacheFormat format_ = PointCacheFormat::pc2;
  const std::byte* map_ = nullptr;
  std::size_t map_size_ = 0;
  std::uint64_t data_offset_ = 0;
};

/// A source for any motion file: mapped for PC2 and MDD, read into memory for CSV.
std::unique_ptr<MotionSource> open_motion(const std::filesystem::path& file);

// --- writing (frame by frame, so a mapped source converts without being loaded)
// ---------------------

/// Points of dimension < 3 are written with zeros for the missing axes.
void write_pc2(const MotionSource& motion, const std::filesystem::path& file,
               const Pc2Options& options = {});
void write_mdd(const MotionSource& motion, const std::filesystem::path& file);
void write_csv(const MotionSource& motion, const std::filesystem::path& file);
/// Format from the extension.
void write_motion(const MotionSource& motion, const std::filesystem::path& file);

}  // namespace morphomap
