// @helpers
#include <memory>

#include "morphomap/clusters/cluster_average.hpp"

// @members
// a morphomap::ClusterAverageCache (declared in the snippet's file only): the points each vertex
// cell follows, updated where the topology changed
std::shared_ptr<void> cache_;

// @process
const AnimationFrames at = animation_frames(gmap, clusters, motion, frame, param.rest_frame);
const std::span<glm::vec3> p_out = at.position;
const std::span<const glm::vec3> p_rest = at.rest_position;
if (p_rest.size() != p_out.size())
  throw ComponentError("vertex attribute 'rest_position' has " + std::to_string(p_rest.size()) +
                       " values for " + std::to_string(p_out.size()) +
                       " positions; it must follow the vertex cells");
if (!cache_) cache_ = std::make_shared<ClusterAverageCache>();
try {
  cluster_average_positions(gmap, clusters, at.now, at.rest, p_rest, p_out,
                            *static_cast<ClusterAverageCache*>(cache_.get()));
} catch (const std::invalid_argument& e) {
  throw ComponentError(e.what());
}

// @stateless
// The cache is rebuilt by a fresh instance from the same map, to the same positions.
