#include "render/run_render_flags.hpp"

#include "render/render_job.hpp"

namespace morphomap::render {

void RunRenderFlags::add_to(CLI::App& run) {
  run.add_flag("--render", render,
               "render every frame as it is made (PNG per frame and a contact sheet, offscreen)");
  run.add_flag("--gif", gif,
               "render as --render does, plus an animated GIF, <render dir>/animation.gif");
  run.add_option("--render-dir", dir, "where --render writes (default: OUT/render)");
  run.add_option("--render-size", size, "--render image size WxH")->capture_default_str();
  run.add_option("--color-by", color_by, "--render face colours: cluster, component or face")
      ->capture_default_str();
  run.add_option("--render-camera", camera,
                 "--render camera: auto (frames the whole run) or a camera JSON file")
      ->capture_default_str();
  run.add_option("--shading", shading, "--render shading: flat or smooth")->capture_default_str();
}

std::unique_ptr<RunRenderer> RunRenderFlags::make(const std::filesystem::path& out_dir,
                                                  long long first, long long last, long long step,
                                                  std::ostream* log) const {
  if (!wanted()) return nullptr;
  RunRenderOptions options;
  options.dir = dir.empty() ? out_dir / "render" : dir;
  options.color_by = parse_color_by(color_by);
  std::tie(options.options.width, options.options.height) = parse_size(size);
  if (shading != "flat" && shading != "smooth")
    throw std::invalid_argument("--shading " + shading + ": expected flat or smooth");
  options.options.shading = shading == "smooth" ? Shading::smooth : Shading::flat;
  options.options.supersample = 2;
  options.camera = camera;
  if (camera != "auto" && !std::filesystem::is_regular_file(camera))
    throw std::invalid_argument("--render-camera " + camera + ": no such file (or give auto)");
  if (gif) options.gif = options.dir / "animation.gif";
  options.first = first;
  options.last = last;
  options.step = step;
  return std::make_unique<RunRenderer>(std::move(options), log);
}

}  // namespace morphomap::render
