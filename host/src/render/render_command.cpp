#include "render/render_command.hpp"

#include <iostream>

#include "exit_codes.hpp"
#include "render/frame_files.hpp"
#include "render/png.hpp"
#include "render/render_job.hpp"

namespace morphomap::host {
namespace {

struct RenderArgs {
  std::vector<std::filesystem::path> inputs;
  std::filesystem::path output;
  std::string frames, size = "640x480", camera = "auto", color_by = "component", shading = "flat";
  int supersample = 2, sheet_columns = 0, sheet_scale = 0;
  std::filesystem::path gif;
  double fps = 12.0;
  float outline = 2.0f;
  bool wireframe = false, sheet = false, quiet = false;
};

int run(const RenderArgs& a) {
  render::RenderJob job;
  try {
    job.inputs = a.inputs;
    job.output = a.output;
    job.frames = a.frames;
    job.camera = a.camera;
    job.color_by = render::parse_color_by(a.color_by);
    std::tie(job.options.width, job.options.height) = render::parse_size(a.size);
    if (a.shading != "flat" && a.shading != "smooth")
      throw std::invalid_argument("--shading " + a.shading + ": expected flat or smooth");
    job.options.shading = a.shading == "smooth" ? render::Shading::smooth : render::Shading::flat;
    job.options.supersample = a.supersample;
    job.options.outline_width = a.outline;
    job.options.wireframe = a.wireframe;
    job.sheet = a.sheet;
    job.sheet_layout.columns = a.sheet_columns;
    job.sheet_scale = a.sheet_scale;
    if (!a.gif.empty()) {
      if (a.gif.extension() != ".gif")
        throw std::invalid_argument("--gif " + a.gif.string() + ": expected a file ending in .gif");
      job.gif = a.gif;
    }
    job.fps = a.fps;
    if (!a.frames.empty()) render::parse_frame_range(a.frames);  // a usage error, reported as such
  } catch (const std::exception& e) {
    std::cerr << "morphomap render: " << e.what() << "\n";
    return kUsage;
  }
  if (!a.quiet) job.log = &std::cout;
  try {
    render::run_render_job(job);
    return kOk;
  } catch (const std::exception& e) {
    std::cerr << "morphomap render: " << e.what() << "\n";
    return kBadInput;
  }
}

}  // namespace

Subcommand add_render_command(CLI::App& app) {
  auto args = std::make_shared<RenderArgs>();
  auto* cmd =
      app.add_subcommand("render", "render mesh frames to PNG offscreen (OpenGL through OSMesa)");
  cmd->add_option("inputs", args->inputs,
                  "a run directory (its .obj/.ply/.off files) or mesh files")
      ->required();
  cmd->add_option("-o,--out", args->output,
                  "output directory, or a .png file (one frame, or the sheet)")
      ->required();
  cmd->add_option("--frames", args->frames,
                  "frames A:B:S by the number in the file names (e.g. 0:40:4)");
  cmd->add_option("--size", args->size, "image size WxH")->capture_default_str();
  cmd->add_option("--camera", args->camera,
                  "auto (frames every selected frame) or a camera JSON file")
      ->capture_default_str();
  cmd->add_option("--color-by", args->color_by, "cluster, component or face")
      ->capture_default_str();
  cmd->add_option("--shading", args->shading, "flat or smooth")->capture_default_str();
  cmd->add_option("--supersample", args->supersample, "render k times larger and average (1 = off)")
      ->check(CLI::Range(1, 4))
      ->capture_default_str();
  cmd->add_option("--outline", args->outline, "width in pixels of open boundary edges (0 = none)")
      ->check(CLI::Range(0.0f, 16.0f))
      ->capture_default_str();
  cmd->add_flag("--wireframe", args->wireframe, "draw every edge as a thin line");
  cmd->add_flag("--sheet", args->sheet, "also write a contact sheet of the frames (sheet.png)");
  cmd->add_option("--sheet-columns", args->sheet_columns, "tiles per row (default: about a square)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--sheet-scale", args->sheet_scale,
                  "shrink tiles by this factor (default: to <= 320 px wide)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--gif", args->gif, "also an animated GIF of the frames (a .gif file)");
  cmd->add_option("--fps", args->fps, "frames per second of the GIF")
      ->check(CLI::Range(0.5, 50.0))
      ->capture_default_str();
  cmd->add_flag("--quiet,-q", args->quiet, "print nothing but errors");
  return {cmd, [args] { return run(*args); }};
}

}  // namespace morphomap::host
