#pragma once
// Real OpenGL, offscreen: Mesa's OSMesa renders into memory we own, with no display and no GPU
// (llvmpipe or softpipe on the CPU). The fixed-function pipeline is used on purpose: every OSMesa
// build has it, and it does what a review render needs (flat or smooth lighting, two-sided
// materials so back faces get their own colour, wide lines for the outlines of tears).

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "render/camera.hpp"
#include "render/image.hpp"
#include "render/render_mesh.hpp"

namespace morphomap::render {

class RenderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class Shading { flat, smooth };

struct RenderOptions {
  int width = 640, height = 480;
  /// Renders k times larger then averages k x k blocks: smoother edges, same output size.
  int supersample = 1;
  Shading shading = Shading::flat;
  /// Open boundary edges (one face only: tears, the border of a cloth) as dark lines, this many
  /// output pixels wide; 0 draws none.
  float outline_width = 2.0f;
  /// Every edge as a thin line, for looking at the mesh itself.
  bool wireframe = false;
  Rgba background{246, 246, 243, 255};
  glm::vec3 outline_color{0.06f, 0.06f, 0.08f};
  glm::vec3 wire_color{0.25f, 0.25f, 0.28f};
  /// The colour of every back face, so the inside of a fold or a flipped lip stands out.
  glm::vec3 back_color{0.62f, 0.2f, 0.24f};
};

class OffscreenRenderer {
 public:
  /// Creates the OSMesa context; throws RenderError when Mesa cannot.
  OffscreenRenderer();
  ~OffscreenRenderer();
  OffscreenRenderer(const OffscreenRenderer&) = delete;
  OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

  /// One frame: colours has one entry per face of the mesh. The camera's clip planes, when unset,
  /// come from the mesh's own bounds (pass a camera from with_clip_planes to fix them).
  Image render(const RenderMesh& mesh, const std::vector<glm::vec3>& colors, const Camera& camera,
               const RenderOptions& options);

  /// GL_RENDERER of the context (e.g. "llvmpipe (LLVM 15.0.6, 256 bits)").
  std::string renderer_name() const { return renderer_; }

 private:
  struct Context;
  std::unique_ptr<Context> context_;
  std::string renderer_;
};

}  // namespace morphomap::render
