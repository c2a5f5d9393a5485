#pragma once
// A whole render as one call, apart from the command line so tests and tools can run it: select
// the frames, read them, frame them all with one camera, render each, write the PNGs, the
// contact sheet and the camera used.

#include <filesystem>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "render/camera.hpp"
#include "render/contact_sheet.hpp"
#include "render/offscreen_renderer.hpp"
#include "render/render_mesh.hpp"

namespace morphomap::render {

struct RenderJob {
  std::vector<std::filesystem::path> inputs;  // a run directory and/or mesh files
  /// A directory (frames are <mesh file stem>.png, the sheet sheet.png, the camera camera.json),
  /// or a .png file: the single frame, or the sheet when sheet is set (then no frame files).
  std::filesystem::path output;
  std::string frames;           // A:B:S, empty for all
  std::string camera = "auto";  // or a camera file
  ColorBy color_by = ColorBy::component;
  RenderOptions options;
  bool sheet = false;
  SheetLayout sheet_layout;
  int sheet_scale =
      0;  // tiles are frames shrunk by this factor; 0: the smallest making them <= 320 wide
  std::ostream* log = nullptr;  // progress and notes; nothing when null
  /// Also an animated GIF of the selected frames, shown fps frames per second.
  std::optional<std::filesystem::path> gif;
  double fps = 12.0;
};

struct RenderResult {
  std::vector<std::filesystem::path> frame_files;  // PNGs written, in frame order
  std::optional<std::filesystem::path> sheet_file;
  std::optional<std::filesystem::path> gif_file;
  std::optional<std::filesystem::path> camera_file;
  Camera camera;
  std::string renderer;  // GL_RENDERER
};

/// Throws FrameSelectionError, MeshImportError, CameraError, RenderError or PngError with a
/// message naming the file at fault.
RenderResult run_render_job(const RenderJob& job);

/// "640x480" -> {640, 480}; throws std::invalid_argument.
std::pair<int, int> parse_size(const std::string& text);

}  // namespace morphomap::render
