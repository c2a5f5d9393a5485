#include "morphomap/motion/afs.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>

namespace morphomap {

namespace {

void check_rate(double frames_per_second) {
  if (!(std::isfinite(frames_per_second) && frames_per_second > 0.0))
    throw std::invalid_argument(
        "AFS: the frame rate must be a positive finite number of frames per "
        "second, not " +
        std::to_string(frames_per_second));
}

}  // namespace

void MotionSource::check_frame(std::uint32_t f) const {
  if (f >= info_.frames)
    throw std::out_of_range("AFS: frame " + std::to_string(f) + " asked for, the motion has " +
                            std::to_string(info_.frames) + " frames");
}

AnimationFunctionsSet::AnimationFunctionsSet(const MotionInfo& info) : MotionSource(info) {
  if (info.dimension < 1 || info.dimension > 3)
    throw std::invalid_argument("AFS: the dimension of a point must be 1, 2 or 3, not " +
                                std::to_string(info.dimension));
  check_rate(info.frame_rate);
  if (!std::isfinite(info.start_time))
    throw std::invalid_argument("AFS: the start time must be finite");
  const std::uint64_t count = std::uint64_t{info.points} * info.frames * info.dimension;
  if (count > std::numeric_limits<std::size_t>::max() / sizeof(float))
    throw std::invalid_argument("AFS: " + std::to_string(info.points) + " points x " +
                                std::to_string(info.frames) + " frames does not fit in memory");
  values_.assign(static_cast<std::size_t>(count), 0.0f);
}

AnimationFunctionsSet AnimationFunctionsSet::copy_of(const MotionSource& source) {
  AnimationFunctionsSet afs(source.info());
  for (std::uint32_t f = 0; f < source.frames(); ++f) {
    const auto frame = source.frame(f);
    const auto raw = frame.raw();
    std::copy(raw.begin(), raw.end(), afs.mutable_frame(f).begin());
  }
  afs.groups_ = source.groups();
  return afs;
}

FrameView AnimationFunctionsSet::frame(std::uint32_t f) const {
  check_frame(f);
  const std::size_t stride = std::size_t{info_.points} * info_.dimension;
  return {values_.data() + stride * f, info_.points, info_.dimension};
}

std::span<float> AnimationFunctionsSet::mutable_frame(std::uint32_t f) {
  check_frame(f);
  const std::size_t stride = std::size_t{info_.points} * info_.dimension;
  return {values_.data() + stride * f, stride};
}

void AnimationFunctionsSet::set_point(std::uint32_t f, std::uint32_t point, const glm::vec3& p) {
  if (point >= info_.points)
    throw std::out_of_range("AFS: point " + std::to_string(point) + " asked for, the motion has " +
                            std::to_string(info_.points) + " points");
  float* dst = mutable_frame(f).data() + std::size_t{point} * info_.dimension;
  for (std::uint32_t c = 0; c < info_.dimension; ++c) dst[c] = p[static_cast<int>(c)];
}

void AnimationFunctionsSet::set_frame_rate(double frames_per_second) {
  check_rate(frames_per_second);
  info_.frame_rate = frames_per_second;
}

void AnimationFunctionsSet::set_start_time(double seconds) {
  if (!std::isfinite(seconds)) throw std::invalid_argument("AFS: the start time must be finite");
  info_.start_time = seconds;
}

void AnimationFunctionsSet::set_group(PointGroup group) {
  for (const auto p : group.points)
    if (p >= info_.points)
      throw std::invalid_argument("AFS: group '" + group.name + "': point " + std::to_string(p) +
                                  " is out of range (the motion has " +
                                  std::to_string(info_.points) + " points)");
  std::sort(group.points.begin(), group.points.end());
  group.points.erase(std::unique(group.points.begin(), group.points.end()), group.points.end());
  for (auto& g : groups_)
    if (g.name == group.name) {
      g = std::move(group);
      return;
    }
  groups_.push_back(std::move(group));
}

const PointGroup* AnimationFunctionsSet::group(const std::string& name) const {
  for (const auto& g : groups_)
    if (g.name == name) return &g;
  return nullptr;
}

bool same_motion(const MotionSource& a, const MotionSource& b) {
  const auto& x = a.info();
  const auto& y = b.info();
  if (x.points != y.points || x.frames != y.frames || x.dimension != y.dimension ||
      x.frame_rate != y.frame_rate || x.start_time != y.start_time)
    return false;
  for (std::uint32_t f = 0; f < x.frames; ++f) {
    const auto fa = a.frame(f);
    const auto fb = b.frame(f);
    const auto ra = fa.raw();
    const auto rb = fb.raw();
    if (std::memcmp(ra.data(), rb.data(), ra.size_bytes()) != 0) return false;
  }
  if (a.groups().size() != b.groups().size()) return false;
  for (std::size_t i = 0; i < a.groups().size(); ++i)
    if (a.groups()[i].name != b.groups()[i].name || a.groups()[i].points != b.groups()[i].points)
      return false;
  return true;
}

}  // namespace morphomap
