#pragma once
// What an animator or a sensor checks before it reads the motion: the rest frame (a parameter,
// -1 for the run's first frame) and the current frame must both be frames of the motion. One
// function so that every component refuses a bad frame with the same words.

#include <cstdint>
#include <span>

#include <glm/vec3.hpp>

#include "morphomap/clusters/clusters.hpp"
#include "morphomap/component/component.hpp"
#include "morphomap/component/ports.hpp"
#include "morphomap/motion/afs.hpp"
#include "morphomap/topology/gmap.hpp"

namespace morphomap {

/// The current frame and the rest frame of the motion.
struct RestAndCurrentFrames {
  FrameView now;
  FrameView rest;
};

/// `rest_frame` < 0 means the run's first frame. Throws ComponentError when either frame is not
/// in the motion.
RestAndCurrentFrames rest_and_current_frames(const MotionSource& motion, const FrameClock& frame,
                                             long long rest_frame);

/// A global clusterer's parameters: the dimension of the clustered cells (`dimension` < 0: the
/// map's own) and the motion frame matched to them (`frame` < 0: the run's first). Each throws
/// ComponentError when the value is not one of the map or of the motion.
unsigned clustered_cell_dimension(const GMap& map, long long dimension);
long long clustering_frame(const MotionSource& motion, const FrameClock& frame,
                           long long frame_param);

/// Throws ComponentError naming `pair` when one of its points is not among the motion's `points`
/// (a sensor's check of every pair it reads; the throw is out of line so that the loop stays
/// small).
[[noreturn]] void throw_pair_past_motion(const PointPair& pair, std::uint32_t points);
inline void check_pair_in_motion(const PointPair& pair, std::uint32_t points) {
  if (pair.a >= points || pair.b >= points) throw_pair_past_motion(pair, points);
}

/// An animator's inputs: the two frames and the vertex columns it reads and writes.
struct AnimationFrames {
  FrameView now;
  FrameView rest;
  std::span<glm::vec3> position;             // vertex "position", written
  std::span<const glm::vec3> rest_position;  // vertex "rest_position", the positions at rest
};

/// The common start of a cluster animator: throws ComponentError when there are no clusters or a
/// frame is not in the motion; creates the vertex attribute "rest_position" from the positions
/// on first use (an unsew copies it to new vertex cells afterwards).
AnimationFrames animation_frames(GMap& map, const Clusters& clusters, const MotionSource& motion,
                                 const FrameClock& frame, long long rest_frame);

}  // namespace morphomap
