#pragma once
// The camera of a render. "auto" frames the bounding box of *all* selected frames, not each frame
// on its own, so the camera stays still and the motion (a tear opening, halves drifting apart)
// is visible from one image to the next. A camera file (JSON) fixes it by hand; --camera auto
// writes the one it chose beside the renders, ready to edit.

#include <filesystem>
#include <stdexcept>

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "render/render_mesh.hpp"

namespace morphomap::render {

class CameraError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Camera {
  glm::vec3 eye{0.0f, 0.0f, 3.0f};
  glm::vec3 target{0.0f};
  glm::vec3 up{0.0f, 1.0f, 0.0f};
  float fov_y_degrees = 35.0f;
  /// Clip planes; when either is <= 0 they are derived from the scene bounds at render time.
  float near_plane = 0.0f, far_plane = 0.0f;

  glm::mat4 view() const;
  glm::mat4 projection(float aspect) const;
  /// A world point -> pixel coordinates (x right, y down, pixel centres at +0.5) in a w x h
  /// image, through the same matrices the renderer loads. Near/far must be set.
  glm::vec2 project(const glm::vec3& p, int w, int h) const;
};

/// Near and far planes that hold the whole box (with a margin), for a camera that has none.
Camera with_clip_planes(Camera camera, const Bounds& bounds);

/// Looks at the box from the side of its thinnest axis (the normal of a flat cloth), turned 20
/// degrees around the up axis and raised 15 degrees so depth reads, at the distance where all
/// eight corners fit the view with a 6% margin. Up is +y, or +z when y is the thinnest axis.
Camera auto_camera(const Bounds& bounds, float aspect);

/// {"eye": [x, y, z], "target": [x, y, z], "up": [x, y, z], "fov_y_degrees": 35,
///  "near": n, "far": f}; up, fov, near and far are optional. Errors name the file and key.
Camera load_camera(const std::filesystem::path& file);
void save_camera(const std::filesystem::path& file, const Camera& camera);

}  // namespace morphomap::render
