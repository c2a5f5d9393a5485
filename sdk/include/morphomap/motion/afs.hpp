#pragma once
// The Animation Functions Set (AFS): N moving points over F frames, each point of dimension 1..3.
//
// Storage is float and frame-major: frame f is N * dimension contiguous floats, so one frame is a
// plain span (what a component reads every frame) and a point cache file maps onto it directly.
// Every source of motion — an AFS held in memory, a memory-mapped cache larger than memory —
// answers the same `frame(f)` call; that call is the only virtual one (once per frame, never once
// per point), and the returned FrameView reads points with a branch on the dimension only.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include <glm/vec3.hpp>

namespace morphomap {

/// One frame of motion: `size()` points of `dimension()` floats each, contiguous.
/// `operator[]` gives a glm::vec3 whose unused components are 0.
class FrameView {
 public:
  FrameView() = default;
  /// `keep_alive` owns `data` when the source had to decode the frame (a big-endian file);
  /// it is empty when `data` lives in the source itself.
  FrameView(const float* data, std::uint32_t points, std::uint32_t dimension,
            std::shared_ptr<const float[]> keep_alive = {})
      : data_(data), points_(points), dimension_(dimension), keep_alive_(std::move(keep_alive)) {}

  std::uint32_t size() const { return points_; }
  std::uint32_t dimension() const { return dimension_; }
  bool empty() const { return points_ == 0; }

  glm::vec3 operator[](std::uint32_t point) const {
    const float* p = data_ + std::size_t{point} * dimension_;
    switch (dimension_) {
      case 1:
        return {p[0], 0.0f, 0.0f};
      case 2:
        return {p[0], p[1], 0.0f};
      default:
        return {p[0], p[1], p[2]};
    }
  }
  /// The frame's floats: point i, component c at raw()[i * dimension() + c].
  /// Only on a named view: a decoded frame lives as long as its view, so the span of a temporary
  /// view would dangle.
  std::span<const float> raw() const& { return {data_, std::size_t{points_} * dimension_}; }
  std::span<const float> raw() const&& = delete;

 private:
  const float* data_ = nullptr;
  std::uint32_t points_ = 0;
  std::uint32_t dimension_ = 3;
  std::shared_ptr<const float[]> keep_alive_;
};

/// A named subset of the points (a fixed border, one fragment of a scene, ...).
struct PointGroup {
  std::string name;
  std::vector<std::uint32_t> points;  // indices into the frame, ascending
};

/// What a motion source is, without its frames.
struct MotionInfo {
  std::uint32_t points = 0;
  std::uint32_t frames = 0;
  std::uint32_t dimension = 3;  // 1..3
  double frame_rate = 24.0;     // frames per second, > 0
  double start_time = 0.0;      // seconds, the time of frame 0

  /// The time of frame f in seconds.
  double time(std::uint32_t f) const { return start_time + f / frame_rate; }
};

/// Anything that can hand out frames: an AFS in memory, a memory-mapped point cache.
/// A FrameView stays valid as long as the source lives, whatever other frames are asked for.
class MotionSource {
 public:
  virtual ~MotionSource() = default;
  const MotionInfo& info() const { return info_; }
  std::uint32_t points() const { return info_.points; }
  std::uint32_t frames() const { return info_.frames; }
  std::uint32_t dimension() const { return info_.dimension; }
  /// Frame f in [0, frames()); throws std::out_of_range naming f and the frame count otherwise.
  /// A source that reads a file checks the frame's values here and throws MotionFormatError
  /// (point_cache.hpp) naming the file, byte offset, frame and point of a NaN or infinity.
  virtual FrameView frame(std::uint32_t f) const = 0;
  const std::vector<PointGroup>& groups() const { return groups_; }

 protected:
  MotionSource() = default;
  explicit MotionSource(const MotionInfo& info) : info_(info) {}
  MotionSource(const MotionSource&) = default;
  MotionSource& operator=(const MotionSource&) = default;
  MotionSource(MotionSource&&) = default;
  MotionSource& operator=(MotionSource&&) = default;
  void check_frame(std::uint32_t f) const;

  MotionInfo info_;
  std::vector<PointGroup> groups_;
};

/// An AFS held in memory.
class AnimationFunctionsSet final : public MotionSource {
 public:
  AnimationFunctionsSet() = default;
  /// Every value 0. Throws std::invalid_argument on a dimension outside 1..3, a frame rate that is
  /// not a positive finite number, or a size that does not fit in memory indices.
  explicit AnimationFunctionsSet(const MotionInfo& info);
  /// Copies every frame of `source` (its groups too).
  static AnimationFunctionsSet copy_of(const MotionSource& source);

  FrameView frame(std::uint32_t f) const override;
  /// Frame f, writable: N * dimension floats.
  std::span<float> mutable_frame(std::uint32_t f);
  void set_point(std::uint32_t f, std::uint32_t point, const glm::vec3& p);

  /// All frames, frame after frame.
  std::span<const float> data() const { return values_; }
  std::span<float> data() { return values_; }

  void set_frame_rate(double frames_per_second);
  void set_start_time(double seconds);
  /// Adds (or replaces) a group; throws std::invalid_argument naming the group and the first index
  /// out of range.
  void set_group(PointGroup group);
  /// The group of that name, or nullptr.
  const PointGroup* group(const std::string& name) const;

 private:
  std::vector<float> values_;
};

/// Same information, same floats bit for bit, same groups.
bool same_motion(const MotionSource& a, const MotionSource& b);

}  // namespace morphomap
