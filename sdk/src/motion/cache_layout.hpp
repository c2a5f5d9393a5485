#pragma once
// Internal: the layout of a binary point cache (PC2 or MDD) once its header is checked, shared by
// the in-memory readers and the memory-mapped source, so both refuse the same files with the same
// messages and decode the same floats.

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <functional>
#include <iosfwd>
#include <span>
#include <string>

#include "morphomap/motion/point_cache.hpp"

namespace morphomap::detail {

struct CacheLayout {
  PointCacheFormat format = PointCacheFormat::pc2;
  MotionInfo info;
  std::uint64_t data_offset = 0;  // byte of frame 0, point 0, x
  bool big_endian = false;
};

/// Check the header and the total size of `bytes` (the whole file); throw MotionFormatError naming
/// `source`, the byte offset and what was expected.
CacheLayout parse_pc2(std::span<const std::byte> bytes, const std::string& source,
                      const Pc2Options& options);
CacheLayout parse_mdd(std::span<const std::byte> bytes, const std::string& source,
                      const MddOptions& options);

/// Frame f's N * 3 floats into `out`, in host order, each checked to be finite.
void decode_frame(std::span<const std::byte> bytes, const CacheLayout& layout, std::uint32_t f,
                  float* out, const std::string& source);
/// The same check on floats already in host order (a PC2 frame viewed in place).
void check_finite(const float* values, const CacheLayout& layout, std::uint32_t f,
                  const std::string& source);

/// Throws std::invalid_argument naming the file, frame, point and axis of the first value that is
/// not finite, so no writer writes what a reader would refuse.
void check_writable(const FrameView& frame, std::uint32_t f, const std::filesystem::path& file);

inline std::uint32_t byteswap32(std::uint32_t v) {
  return __builtin_bswap32(v);
}

}  // namespace morphomap::detail
