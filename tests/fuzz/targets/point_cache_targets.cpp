// The point-cache readers: PC2 and MDD in memory and memory-mapped (both must agree), CSV. An
// accepted cache has as many finite values as its counts say, a positive finite frame rate and a
// finite start time.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <optional>

#include "fuzz_target.hpp"
#include "morphomap/motion/point_cache.hpp"

namespace morphomap::fuzz {
namespace {

// A cache of no points may claim 2^31 frames in 32 bytes; its frames cost nothing to check, but
// not nothing to visit: a few are enough.
constexpr std::uint32_t kFramesVisitedWithoutPoints = 64;

std::uint32_t frames_to_visit(const MotionSource& m) {
  return m.points() == 0 ? std::min(m.frames(), kFramesVisitedWithoutPoints) : m.frames();
}

void check_info(const MotionSource& m) {
  const auto& info = m.info();
  require(info.dimension >= 1 && info.dimension <= 3, "a dimension outside 1..3");
  require(std::isfinite(info.frame_rate) && info.frame_rate > 0.0,
          "a frame rate that is not a positive finite number");
  require(std::isfinite(info.start_time), "a start time that is not finite");
}

void check_afs(const AnimationFunctionsSet& afs) {
  check_info(afs);
  require(afs.data().size() == std::size_t{afs.frames()} * afs.points() * afs.dimension(),
          "the values do not match frames x points x dimension");
  for (const float v : afs.data()) require(std::isfinite(v), "a value that is not finite");
  for (std::uint32_t f = 0; f < frames_to_visit(afs); ++f)
    require(afs.frame(f).size() == afs.points(), "a frame of another point count");
}

/// The mapped source of the same bytes: refused exactly when the reader in memory refuses (at
/// open, or on a frame's values), with the same values otherwise.
void check_mapped_agrees(Bytes bytes, const char* name,
                         const std::optional<AnimationFunctionsSet>& in_memory) {
  const auto file = write_scratch(name, bytes);
  bool refused = false;
  try {
    const MappedPointCache mapped(file);
    check_info(mapped);
    if (in_memory) {
      require(mapped.frames() == in_memory->frames() && mapped.points() == in_memory->points(),
              "the mapped cache has other counts than the one read into memory");
      require(mapped.info().frame_rate == in_memory->info().frame_rate &&
                  mapped.info().start_time == in_memory->info().start_time,
              "the mapped cache has another frame rate or start time");
    }
    for (std::uint32_t f = 0; f < frames_to_visit(mapped); ++f) {
      const auto frame = mapped.frame(f);
      if (in_memory) {
        const auto theirs_frame = in_memory->frame(f);
        const auto mine = frame.raw();
        const auto theirs = theirs_frame.raw();
        // (memcmp of an empty frame's null data is undefined, even for 0 bytes)
        require(
            mine.size() == theirs.size() &&
                (mine.empty() || std::memcmp(mine.data(), theirs.data(), mine.size_bytes()) == 0),
            "frame " + std::to_string(f) + " differs between the mapped and in-memory reads");
      }
    }
  } catch (const MotionFormatError& e) {
    require(std::strlen(e.what()) != 0, "a refusal without a message");
    refused = true;
  }
  require(refused == !in_memory.has_value(),
          refused ? "the mapped cache refuses what the in-memory reader accepts"
                  : "the mapped cache accepts what the in-memory reader refuses");
}

template <class Read>
Verdict binary_cache(Bytes bytes, const char* name, Read read) {
  std::optional<AnimationFunctionsSet> afs;
  const Verdict v = refused_on<MotionFormatError>([&] {
    afs = read(std::as_bytes(bytes));
    check_afs(*afs);
  });
  check_mapped_agrees(bytes, name, afs);
  return v;
}

MORPHOMAP_FUZZ_TARGET(pc2, [](Bytes bytes) {
  return binary_cache(bytes, "input.pc2", [](auto b) { return read_pc2(b, "input.pc2"); });
});

MORPHOMAP_FUZZ_TARGET(mdd, [](Bytes bytes) {
  return binary_cache(bytes, "input.mdd", [](auto b) { return read_mdd(b, "input.mdd"); });
});

MORPHOMAP_FUZZ_TARGET(csv, [](Bytes bytes) {
  return refused_on<MotionFormatError>([&] { check_afs(read_csv(as_text(bytes), "input.csv")); });
});

}  // namespace
}  // namespace morphomap::fuzz
