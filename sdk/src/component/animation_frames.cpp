#include "morphomap/component/animation_frames.hpp"

#include <cstdint>
#include <string>

#include "morphomap/topology/grid_builders.hpp"

namespace morphomap {

RestAndCurrentFrames rest_and_current_frames(const MotionSource& motion, const FrameClock& frame,
                                             long long rest_frame) {
  const auto frames = static_cast<long long>(motion.frames());
  const long long rf = rest_frame < 0 ? frame.first : rest_frame;
  if (rf < 0 || rf >= frames || frame.current < 0 || frame.current >= frames)
    throw ComponentError("frames " + std::to_string(rf) + " (rest) and " +
                         std::to_string(frame.current) + " must be in the motion (" +
                         std::to_string(frames) + " frames)");
  return {motion.frame(static_cast<std::uint32_t>(frame.current)),
          motion.frame(static_cast<std::uint32_t>(rf))};
}

unsigned clustered_cell_dimension(const GMap& map, long long dimension) {
  const unsigned dim = dimension < 0 ? map.dimension() : static_cast<unsigned>(dimension);
  if (dim > map.dimension() || dim == 0)
    throw ComponentError("dimension " + std::to_string(dim) + " is not a cell dimension of this " +
                         std::to_string(map.dimension()) + "-map (1.." +
                         std::to_string(map.dimension()) + ")");
  return dim;
}

long long clustering_frame(const MotionSource& motion, const FrameClock& frame,
                           long long frame_param) {
  const long long f = frame_param < 0 ? frame.first : frame_param;
  if (f < 0 || f >= static_cast<long long>(motion.frames()))
    throw ComponentError("frame " + std::to_string(f) + " is not in the motion (" +
                         std::to_string(motion.frames()) + " frames)");
  return f;
}

void throw_pair_past_motion(const PointPair& pair, std::uint32_t points) {
  throw ComponentError("pair (" + std::to_string(pair.a) + ", " + std::to_string(pair.b) +
                       ") names a point past the " + std::to_string(points) +
                       " points of the motion");
}

AnimationFrames animation_frames(GMap& map, const Clusters& clusters, const MotionSource& motion,
                                 const FrameClock& frame, long long rest_frame) {
  if (clusters.empty())
    throw ComponentError("there are no clusters: run a global clusterer in initial_clustering");
  const RestAndCurrentFrames frames = rest_and_current_frames(motion, frame, rest_frame);
  auto position = map.attribute<glm::vec3>(kVertex, kPositionAttribute);
  if (!map.has_attribute(kVertex, "rest_position")) {
    auto rest = map.add_attribute<glm::vec3>(kVertex, "rest_position");
    rest.column().values() = position.column().values();
  }
  auto rest = map.attribute<glm::vec3>(kVertex, "rest_position");
  return {frames.now, frames.rest, position.column().values(), rest.column().values()};
}

}  // namespace morphomap
