// PC2 and MDD: header checks, frame decoding, in-memory readers and writers (see point_cache.hpp
// for the byte layouts).
#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <ostream>
#include <vector>

#include "cache_layout.hpp"
#include "morphomap/io/write_atomically.hpp"

namespace morphomap {

namespace detail {

namespace {

constexpr char kPc2Magic[12] = {'P', 'O', 'I', 'N', 'T', 'C', 'A', 'C', 'H', 'E', '2', '\0'};
constexpr std::uint64_t kPc2HeaderBytes = 32;
constexpr std::uint64_t kPointBytes = 12;  // float32 x y z

[[noreturn]] void fail(const std::string& source, std::uint64_t at, const std::string& what) {
  throw MotionFormatError(source + ": byte " + std::to_string(at) + ": " + what, at);
}

// Reads 4-byte fields in a declared byte order, naming what it reads when the input ends.
class FieldReader {
 public:
  FieldReader(std::span<const std::byte> bytes, const std::string& source, bool big_endian)
      : bytes_(bytes), source_(source), big_endian_(big_endian) {}

  std::uint32_t u32(std::uint64_t at, const char* what) const {
    need(at, 4, what);
    std::uint32_t v;
    std::memcpy(&v, bytes_.data() + at, 4);
    const bool swap = big_endian_ == (std::endian::native == std::endian::little);
    return swap ? byteswap32(v) : v;
  }
  std::int32_t i32(std::uint64_t at, const char* what) const {
    return std::bit_cast<std::int32_t>(u32(at, what));
  }
  float f32(std::uint64_t at, const char* what) const {
    return std::bit_cast<float>(u32(at, what));
  }
  void need(std::uint64_t at, std::uint64_t size, const std::string& what) const {
    if (bytes_.size() < at + size)
      fail(source_, bytes_.size(),
           "the file ends inside " + what + " (bytes " + std::to_string(at) + ".." +
               std::to_string(at + size - 1) + ")");
  }

 private:
  std::span<const std::byte> bytes_;
  const std::string& source_;
  bool big_endian_;
};

std::uint32_t count(const FieldReader& r, std::uint64_t at, const char* what,
                    const std::string& source) {
  const auto v = r.i32(at, what);
  if (v < 0) fail(source, at, std::string(what) + " is " + std::to_string(v) + "; expected >= 0");
  return static_cast<std::uint32_t>(v);
}

// Frames x points x 12 bytes after `offset`, or a clear refusal when that overflows 64 bits.
std::uint64_t data_end(std::uint64_t offset, std::uint32_t frames, std::uint32_t points,
                       const std::string& source) {
  const std::uint64_t per_frame = std::uint64_t{points} * kPointBytes;
  if (per_frame != 0 && frames > (std::numeric_limits<std::uint64_t>::max() - offset) / per_frame)
    fail(source, 0,
         std::to_string(points) + " points x " + std::to_string(frames) +
             " frames is too large for a file");
  return offset + per_frame * frames;
}

// Where the data ends early, say which frame and point it ends in.
void check_size(std::span<const std::byte> bytes, std::uint64_t offset, std::uint64_t end,
                std::uint32_t points, std::uint32_t frames, const char* unit,
                const std::string& source) {
  if (bytes.size() >= end) return;
  const std::uint64_t inside = (bytes.size() - offset) / kPointBytes;
  fail(source, bytes.size(),
       "the file ends inside " + std::string(unit) + " " + std::to_string(inside / points) +
           ", point " + std::to_string(inside % points) + "; " + std::to_string(points) +
           " points x " + std::to_string(frames) + " " + unit + "s take " + std::to_string(end) +
           " bytes");
}

void refuse_trailing(std::span<const std::byte> bytes, std::uint64_t end, const std::string& source,
                     const std::string& expected) {
  if (bytes.size() > end)
    fail(source, end,
         std::to_string(bytes.size() - end) + " bytes after the last frame; expected the file " +
             "to end here (" + expected + ")");
}

}  // namespace

CacheLayout parse_pc2(std::span<const std::byte> bytes, const std::string& source,
                      const Pc2Options& options) {
  const FieldReader r(bytes, source, /*big_endian=*/false);
  // The magic is checked on what there is of it, so a wrong file is named as such even if short.
  const std::size_t have = std::min<std::size_t>(bytes.size(), sizeof kPc2Magic);
  if (have != 0 && std::memcmp(bytes.data(), kPc2Magic, have) != 0)
    fail(source, 0, "expected the PC2 magic \"POINTCACHE2\\0\"; this is not a PC2 file");
  r.need(0, sizeof kPc2Magic, "the magic \"POINTCACHE2\\0\"");
  const auto version = r.i32(12, "the version (int32)");
  if (version != 1) fail(source, 12, "PC2 version " + std::to_string(version) + "; expected 1");
  CacheLayout layout;
  layout.format = PointCacheFormat::pc2;
  layout.info.points = count(r, 16, "the number of points (int32)", source);
  const float start_frame = r.f32(20, "the start frame (float32)");
  if (!std::isfinite(start_frame))
    fail(source, 20, "the start frame is not finite; expected a finite number");
  const float sampling = r.f32(24, "the sample rate (float32)");
  if (!(std::isfinite(sampling) && sampling > 0.0f))
    fail(source, 24,
         "the sample rate is " + std::to_string(sampling) +
             "; expected a positive number of frames between samples");
  layout.info.frames = count(r, 28, "the number of samples (int32)", source);
  layout.info.dimension = 3;
  layout.info.frame_rate = options.scene_fps / double{sampling};
  layout.info.start_time = double{start_frame} / options.scene_fps;
  layout.data_offset = kPc2HeaderBytes;
  const auto end = data_end(kPc2HeaderBytes, layout.info.frames, layout.info.points, source);
  check_size(bytes, kPc2HeaderBytes, end, layout.info.points, layout.info.frames, "sample", source);
  refuse_trailing(bytes, end, source, "32 header bytes + samples x points x 12");
  return layout;
}

CacheLayout parse_mdd(std::span<const std::byte> bytes, const std::string& source,
                      const MddOptions& options) {
  const FieldReader r(bytes, source, /*big_endian=*/true);
  CacheLayout layout;
  layout.format = PointCacheFormat::mdd;
  layout.big_endian = true;
  const auto frames = count(r, 0, "the number of frames (int32, big-endian)", source);
  const auto points = count(r, 4, "the number of points (int32, big-endian)", source);
  layout.info.frames = frames;
  layout.info.points = points;
  layout.info.dimension = 3;
  const std::uint64_t times_end = 8 + std::uint64_t{frames} * 4;
  r.need(8, std::uint64_t{frames} * 4, "the " + std::to_string(frames) + " frame times");
  std::vector<float> times(frames);
  for (std::uint32_t f = 0; f < frames; ++f) {
    times[f] = r.f32(8 + std::uint64_t{f} * 4, "a frame time");
    if (!std::isfinite(times[f]))
      fail(source, 8 + std::uint64_t{f} * 4,
           "the time of frame " + std::to_string(f) + " is not finite; expected seconds");
  }
  layout.info.start_time = frames ? double{times[0]} : 0.0;
  layout.info.frame_rate = options.fps;
  if (frames >= 2 && times[frames - 1] > times[0])
    layout.info.frame_rate = (frames - 1) / (double{times[frames - 1]} - double{times[0]});
  // F frames, or F + 1 with Blender's leading rest frame, which we skip.
  const auto end = data_end(times_end, frames, points, source);
  const std::uint64_t frame_bytes = std::uint64_t{points} * kPointBytes;
  layout.data_offset = times_end;
  if (frame_bytes != 0 && bytes.size() == end + frame_bytes) {
    layout.data_offset = times_end + frame_bytes;
    return layout;
  }
  check_size(bytes, times_end, end, points, frames, "frame", source);
  refuse_trailing(bytes, end, source,
                  "8 + 4 x frames header bytes + frames x points x 12, or one more frame as "
                  "Blender writes");
  return layout;
}

void check_finite(const float* values, const CacheLayout& layout, std::uint32_t f,
                  const std::string& source) {
  const std::size_t n = std::size_t{layout.info.points} * 3;
  for (std::size_t i = 0; i < n; ++i)
    if (!std::isfinite(values[i])) {
      const std::uint64_t at = layout.data_offset + (std::uint64_t{f} * n + i) * 4;
      fail(source, at,
           "frame " + std::to_string(f) + ", point " + std::to_string(i / 3) + ": " + "xyz"[i % 3] +
               " is " + (std::isnan(values[i]) ? "NaN" : "infinite") +
               "; expected a finite number");
    }
}

void decode_frame(std::span<const std::byte> bytes, const CacheLayout& layout, std::uint32_t f,
                  float* out, const std::string& source) {
  const std::size_t n = std::size_t{layout.info.points} * 3;
  if (n == 0) return;
  const std::byte* src = bytes.data() + layout.data_offset + std::uint64_t{f} * n * 4;
  std::memcpy(out, src, n * 4);
  const bool swap = layout.big_endian == (std::endian::native == std::endian::little);
  if (swap)
    for (std::size_t i = 0; i < n; ++i)
      out[i] = std::bit_cast<float>(byteswap32(std::bit_cast<std::uint32_t>(out[i])));
  check_finite(out, layout, f, source);
}

void check_writable(const FrameView& frame, std::uint32_t f, const std::filesystem::path& file) {
  const auto raw = frame.raw();
  for (std::size_t i = 0; i < raw.size(); ++i)
    if (!std::isfinite(raw[i]))
      throw std::invalid_argument("cannot write " + file.string() + ": frame " + std::to_string(f) +
                                  ", point " + std::to_string(i / frame.dimension()) + ": " +
                                  "xyz"[i % frame.dimension()] + " is not finite");
}

}  // namespace detail

namespace {

AnimationFunctionsSet read_layout(std::span<const std::byte> bytes,
                                  const detail::CacheLayout& layout, const std::string& source) {
  AnimationFunctionsSet afs(layout.info);
  // A cache of no points has nothing to decode (and its frames no buffer: memcpy to null is
  // undefined even for 0 bytes), however many frames its 32 bytes claim.
  if (layout.info.points == 0) return afs;
  for (std::uint32_t f = 0; f < layout.info.frames; ++f)
    detail::decode_frame(bytes, layout, f, afs.mutable_frame(f).data(), source);
  return afs;
}

// Frame f as N x 3 floats in the file's byte order.
void encode_frame(const FrameView& frame, bool big_endian, std::vector<std::uint32_t>& out) {
  out.assign(std::size_t{frame.size()} * 3, 0u);
  const bool swap = big_endian == (std::endian::native == std::endian::little);
  const auto raw = frame.raw();
  const std::uint32_t d = frame.dimension();
  for (std::uint32_t p = 0; p < frame.size(); ++p)
    for (std::uint32_t c = 0; c < d; ++c) {
      const auto bits = std::bit_cast<std::uint32_t>(raw[std::size_t{p} * d + c]);
      out[std::size_t{p} * 3 + c] = swap ? detail::byteswap32(bits) : bits;
    }
}

void put(std::ostream& out, std::uint32_t host_value, bool big_endian) {
  const bool swap = big_endian == (std::endian::native == std::endian::little);
  const std::uint32_t v = swap ? detail::byteswap32(host_value) : host_value;
  out.write(reinterpret_cast<const char*>(&v), 4);
}

void check_counts(const MotionSource& motion, const std::filesystem::path& file) {
  constexpr auto kMax = static_cast<std::uint32_t>(std::numeric_limits<std::int32_t>::max());
  if (motion.points() > kMax || motion.frames() > kMax)
    throw std::invalid_argument("cannot write " + file.string() +
                                ": the format counts points and frames in int32");
}

}  // namespace

AnimationFunctionsSet read_pc2(std::span<const std::byte> bytes, const std::string& source,
                               const Pc2Options& options) {
  return read_layout(bytes, detail::parse_pc2(bytes, source, options), source);
}

AnimationFunctionsSet read_mdd(std::span<const std::byte> bytes, const std::string& source,
                               const MddOptions& options) {
  return read_layout(bytes, detail::parse_mdd(bytes, source, options), source);
}

void write_pc2(const MotionSource& motion, const std::filesystem::path& file,
               const Pc2Options& options) {
  check_counts(motion, file);
  const auto& info = motion.info();
  const auto start_frame = static_cast<float>(info.start_time * options.scene_fps);
  const auto sampling = static_cast<float>(options.scene_fps / info.frame_rate);
  write_atomically(file, [&](std::ostream& out) {
    out.write(detail::kPc2Magic, sizeof detail::kPc2Magic);
    put(out, 1u, false);
    put(out, info.points, false);
    put(out, std::bit_cast<std::uint32_t>(start_frame), false);
    put(out, std::bit_cast<std::uint32_t>(sampling), false);
    put(out, info.frames, false);
    std::vector<std::uint32_t> buffer;
    for (std::uint32_t f = 0; f < info.frames; ++f) {
      const auto frame = motion.frame(f);
      detail::check_writable(frame, f, file);
      encode_frame(frame, false, buffer);
      out.write(reinterpret_cast<const char*>(buffer.data()),
                static_cast<std::streamsize>(buffer.size() * 4));
    }
  });
}

void write_mdd(const MotionSource& motion, const std::filesystem::path& file) {
  check_counts(motion, file);
  const auto& info = motion.info();
  write_atomically(file, [&](std::ostream& out) {
    put(out, info.frames, true);
    put(out, info.points, true);
    for (std::uint32_t f = 0; f < info.frames; ++f)
      put(out, std::bit_cast<std::uint32_t>(static_cast<float>(info.time(f))), true);
    std::vector<std::uint32_t> buffer;
    for (std::uint32_t f = 0; f < info.frames; ++f) {
      const auto frame = motion.frame(f);
      detail::check_writable(frame, f, file);
      encode_frame(frame, true, buffer);
      out.write(reinterpret_cast<const char*>(buffer.data()),
                static_cast<std::streamsize>(buffer.size() * 4));
    }
  });
}

}  // namespace morphomap
