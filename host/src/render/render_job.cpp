#include "render/render_job.hpp"

#include <algorithm>
#include <memory>
#include <stdexcept>

#include "render/frame_files.hpp"
#include "render/gif.hpp"
#include "render/png.hpp"

namespace morphomap::render {
namespace fs = std::filesystem;

std::pair<int, int> parse_size(const std::string& text) {
  const auto x = text.find_first_of("xX");
  const auto bad = [&] {
    return std::invalid_argument("--size " + text +
                                 ": expected WxH with 16 <= W, H <= 8192 (e.g. 640x480)");
  };
  if (x == std::string::npos) throw bad();
  int w = 0, h = 0;
  try {
    std::size_t used_w = 0, used_h = 0;
    w = std::stoi(text.substr(0, x), &used_w);
    h = std::stoi(text.substr(x + 1), &used_h);
    if (used_w != x || used_h != text.size() - x - 1) throw bad();
  } catch (const std::invalid_argument&) {
    throw bad();
  } catch (const std::out_of_range&) {
    throw bad();
  }
  if (w < 16 || h < 16 || w > 8192 || h > 8192) throw bad();
  return {w, h};
}

RenderResult run_render_job(const RenderJob& job) {
  auto files = collect_frame_files(job.inputs);
  if (!job.frames.empty()) {
    const auto range = parse_frame_range(job.frames);
    const auto all = files;
    files = select_frames(all, range);
    if (files.empty())
      throw FrameSelectionError("--frames " + job.frames + " selects none of the " +
                                std::to_string(all.size()) + " frames (numbered " +
                                std::to_string(all.front().frame) + " .. " +
                                std::to_string(all.back().frame) + ")");
  }

  const bool to_file = job.output.extension() == ".png";
  if (to_file && !job.sheet && files.size() > 1)
    throw FrameSelectionError("-o " + job.output.string() + " is one PNG but " +
                              std::to_string(files.size()) +
                              " frames are selected: give a directory, --sheet, or --frames N");
  const fs::path dir = to_file ? job.output.parent_path() : job.output;
  if (!dir.empty()) fs::create_directories(dir);

  // Every frame is read before any is drawn: the camera frames them all.
  std::vector<RenderMesh> meshes;
  meshes.reserve(files.size());
  Bounds bounds;
  for (const auto& f : files) {
    meshes.push_back(load_render_mesh(f.path));
    bounds.add(mesh_bounds(meshes.back().soup));
  }
  if (bounds.empty) throw FrameSelectionError("the selected frames have no faces to render");

  RenderResult result;
  const float aspect =
      static_cast<float>(job.options.width) / static_cast<float>(job.options.height);
  result.camera = job.camera == "auto" ? auto_camera(bounds, aspect)
                                       : with_clip_planes(load_camera(job.camera), bounds);
  if (!to_file) {
    result.camera_file = dir / "camera.json";
    save_camera(*result.camera_file, result.camera);
  }

  OffscreenRenderer renderer;
  result.renderer = renderer.renderer_name();
  if (job.log)
    *job.log << "morphomap render: " << files.size() << " frame(s), " << job.options.width << "x"
             << job.options.height << ", " << result.renderer << "\n";
  const int scale =
      job.sheet_scale > 0 ? job.sheet_scale : std::max(1, (job.options.width + 319) / 320);
  std::vector<Image> tiles;
  std::vector<std::string> labels;
  std::unique_ptr<GifWriter> gif;
  if (job.gif)
    gif = std::make_unique<GifWriter>(*job.gif, job.options.width, job.options.height,
                                      gif_delay_for_rate(job.fps));
  std::string last_note;
  for (std::size_t i = 0; i < files.size(); ++i) {
    std::string note;
    const auto colors = face_colors(meshes[i], job.color_by, &note);
    if (job.log && !note.empty() && note != last_note)
      *job.log << "morphomap render: " << note << "\n";
    last_note = note;
    const Image image = renderer.render(meshes[i], colors, result.camera, job.options);
    if (!job.sheet || !to_file) {
      const fs::path png = to_file ? job.output : dir / (files[i].path.stem().string() + ".png");
      write_png(png, image);
      result.frame_files.push_back(png);
    }
    if (gif) gif->add(image);
    if (job.sheet) {
      tiles.push_back(downscale(image, scale));
      labels.push_back(std::to_string(files[i].frame));
    }
  }
  if (job.sheet) {
    result.sheet_file = to_file ? job.output : dir / "sheet.png";
    write_png(*result.sheet_file, make_contact_sheet(tiles, labels, job.sheet_layout));
  }
  if (gif) {
    gif->close();
    result.gif_file = job.gif;
  }
  if (job.log) {
    if (result.gif_file)
      *job.log << "morphomap render: animation " << result.gif_file->string() << "\n";
    if (to_file && !result.frame_files.empty())
      *job.log << "morphomap render: wrote " << result.frame_files.front().string() << "\n";
    else if (!result.frame_files.empty())
      *job.log << "morphomap render: wrote " << result.frame_files.size() << " PNG(s) to "
               << fs::absolute(dir).string() << "\n";
    if (result.sheet_file)
      *job.log << "morphomap render: contact sheet " << result.sheet_file->string() << "\n";
  }
  return result;
}

}  // namespace morphomap::render
