#pragma once
// `morphomap run --render`: pictures as the run goes, straight from the state (no mesh file is
// read back), so a long run can be watched and a failed one still shows its last frames. Faces
// can be coloured by cluster here for real: the clusters are in the state, not guessed from file
// colours.
//
// The camera must frame the whole animation before its end is known. It frames the first frame's
// mesh together with every motion point of the run's frames (the motion is known in advance;
// the map follows it), plus a margin, and stays fixed for the run.

#include <filesystem>
#include <memory>
#include <optional>
#include <ostream>
#include <vector>

#include "morphomap/component/component.hpp"
#include "morphomap/geometry/mesh_export.hpp"
#include "render/camera.hpp"
#include "render/gif.hpp"
#include "render/offscreen_renderer.hpp"
#include "render/render_mesh.hpp"

namespace morphomap::render {

struct RunRenderOptions {
  std::filesystem::path dir;  // frame_NNNN.png, sheet.png, camera.json (and the GIF) go here
  ColorBy color_by = ColorBy::cluster;
  RenderOptions options;
  std::string camera = "auto";  // or a camera file
  bool sheet = true;            // at most 36 frames, evenly spaced, the last one included
  std::optional<std::filesystem::path> gif;  // an animated GIF of every frame
  /// The frames the run will make, for the camera (every motion point of these is framed).
  long long first = 0, last = 0, step = 1;
};

/// The faces of the current map as the renderer draws them, with one key per face for the
/// colour: its cluster (the lowest-numbered cluster holding the face's cell of the clusters'
/// dimension; faces in no cluster get the key past the last cluster), its connected component,
/// or the map's face colours.
struct StateFrame {
  RenderMesh mesh;
  std::vector<glm::vec3> colors;
};

class RunRenderer {
 public:
  RunRenderer(RunRenderOptions options, std::ostream* log = nullptr);
  ~RunRenderer();
  RunRenderer(const RunRenderer&) = delete;
  RunRenderer& operator=(const RunRenderer&) = delete;

  /// Renders the state after a frame: writes dir/frame_NNNN.png (and a GIF frame). Throws
  /// RenderError when the state has no map with positions, PngError / GifError on writing.
  void frame(const State& state);
  /// Writes the contact sheet and closes the GIF. Called after the last frame (also after a failed
  /// one, so what was rendered is kept).
  void finish();

  const std::vector<std::filesystem::path>& frame_files() const { return frame_files_; }
  const Camera& camera() const { return camera_; }
  /// The picture of the last frame, for a viewer or a test.
  const Image& last_image() const { return last_image_; }

 private:
  StateFrame extract(const State& state);

  RunRenderOptions options_;
  std::ostream* log_;
  std::unique_ptr<OffscreenRenderer> renderer_;
  MeshExtraction extraction_;  // rebuilt every frame: a render costs far more than a rebuild
  Camera camera_;
  bool has_camera_ = false;
  std::unique_ptr<GifWriter> gif_;
  Image last_image_;
  std::vector<Image> tiles_;
  std::vector<std::string> labels_;
  std::vector<std::filesystem::path> frame_files_;
};

}  // namespace morphomap::render
