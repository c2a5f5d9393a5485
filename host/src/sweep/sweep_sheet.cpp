#include "sweep/sweep_sheet.hpp"

#include <algorithm>
#include <map>

#include "render/bitmap_font.hpp"
#include "render/camera.hpp"
#include "render/contact_sheet.hpp"
#include "render/frame_files.hpp"
#include "render/offscreen_renderer.hpp"
#include "render/png.hpp"
#include "render/render_job.hpp"
#include "render/render_mesh.hpp"

namespace morphomap::host::sweep {
namespace {

namespace fs = std::filesystem;
using render::Image;

constexpr int kSpreadFrames = 5;

/// The meshes of one case, by frame number (only the frames the sheet shows).
using CaseMeshes = std::map<long long, render::RenderMesh>;

std::vector<render::FrameFile> case_frames(const fs::path& case_dir) {
  try {
    return render::collect_frame_files({case_dir});
  } catch (const render::FrameSelectionError&) {
    return {};  // a model that exports no meshes: nothing to draw
  }
}

std::string row_label(const CaseEntry& c) {
  std::string label = c.dir + "  " + case_label(c.params) + "  ";
  const auto& r = c.result;
  if (r.status != "ok")
    return label + r.status + (r.exit_code >= 0 ? ", exit " + std::to_string(r.exit_code) : "");
  if (!r.summary) return label + "ok";
  const auto pieces = r.summary->pieces;
  return label + std::to_string(pieces) + (pieces == 1 ? " piece, " : " pieces, ") +
         std::to_string(r.summary->torn_links) + " torn";
}

/// Every case's row tiles (blank where a case has no such frame) drawn with one camera.
std::vector<std::vector<Image>> render_rows(const std::vector<CaseMeshes>& meshes,
                                            const std::vector<long long>& numbers,
                                            const SheetOptions& options) {
  render::Bounds bounds;
  for (const auto& row : meshes)
    for (const auto& [frame, mesh] : row) bounds.add(render::mesh_bounds(mesh.soup));
  render::RenderOptions ro;
  ro.width = options.tile_width;
  ro.height = options.tile_height;
  ro.supersample = 2;
  const auto camera = options.camera.empty()
                          ? render::auto_camera(bounds, static_cast<float>(ro.width) /
                                                            static_cast<float>(ro.height))
                          : render::with_clip_planes(render::load_camera(options.camera), bounds);
  render::OffscreenRenderer renderer;
  std::vector<std::vector<Image>> rows;
  for (const auto& row : meshes) {
    std::vector<Image> tiles;
    for (const long long n : numbers) {
      const auto it = row.find(n);
      tiles.push_back(it == row.end() ? Image(ro.width, ro.height, render::Rgba{70, 70, 76, 255})
                                      : renderer.render(it->second,
                                                        render::face_colors(
                                                            it->second, render::ColorBy::component),
                                                        camera, ro));
    }
    rows.push_back(std::move(tiles));
  }
  return rows;
}

/// The rows one under another, each under a strip with its label.
Image stack_rows(const std::vector<Image>& rows, const std::vector<std::string>& labels) {
  const render::SheetLayout layout;
  const int strip = render::sheet_label_height(layout) + layout.padding;
  int width = 0, height = 0;
  for (const auto& r : rows) {
    width = std::max(width, r.width);
    height += strip + r.height;
  }
  for (const auto& l : labels)
    width = std::max(width, render::text_width(l, layout.label_scale) + 2 * layout.padding);
  Image sheet(width, height, layout.background);
  int y = 0;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    render::draw_text(sheet, layout.padding, y + layout.padding, labels[i], layout.label_scale,
                      layout.label_color);
    sheet.blit(rows[i], 0, y + strip - layout.padding);
    y += strip + rows[i].height;
  }
  return sheet;
}

}  // namespace

SheetOptions sheet_options(const std::string& frames, const std::string& size,
                           const std::string& camera) {
  SheetOptions o;
  o.frames = frames;
  if (!camera.empty()) {
    o.camera = fs::absolute(camera).lexically_normal();
    try {
      render::load_camera(o.camera);
    } catch (const render::CameraError& e) {
      throw SweepUsageError(std::string("--sheet-camera: ") + e.what());
    }
  }
  try {
    if (!size.empty()) std::tie(o.tile_width, o.tile_height) = render::parse_size(size);
  } catch (const std::invalid_argument& e) {
    throw SweepUsageError(std::string("--sheet-") +
                          (e.what() + 2));  // "--size ..." as --sheet-size
  }
  try {
    if (!frames.empty()) render::parse_frame_range(frames);
  } catch (const render::FrameSelectionError& e) {
    throw SweepUsageError(std::string("--sheet-frames: ") + e.what());
  }
  return o;
}

std::vector<long long> sheet_frame_numbers(const std::vector<long long>& available,
                                           const std::string& frames) {
  if (!frames.empty()) {
    const auto range = render::parse_frame_range(frames);
    std::vector<long long> chosen;
    for (const long long n : available)
      if (range.contains(n)) chosen.push_back(n);
    return chosen;
  }
  if (available.size() <= static_cast<std::size_t>(kSpreadFrames)) return available;
  std::vector<long long> chosen;
  const std::size_t last = available.size() - 1;
  for (int k = 0; k < kSpreadFrames; ++k)
    chosen.push_back(available[last * static_cast<std::size_t>(k) / (kSpreadFrames - 1)]);
  return chosen;
}

std::optional<fs::path> make_sweep_sheet(const SweepManifest& m, const fs::path& dir,
                                         const SheetOptions& options, std::ostream* log) {
  std::vector<std::vector<render::FrameFile>> files;
  std::vector<long long> available;
  for (const auto& c : m.cases) {
    files.push_back(c.result.status == "ok" ? case_frames(dir / c.dir)
                                            : std::vector<render::FrameFile>{});
    if (available.empty())
      for (const auto& f : files.back()) available.push_back(f.frame);
  }
  const auto numbers = sheet_frame_numbers(available, options.frames);
  if (numbers.empty()) {
    if (log)
      *log << "sweep: no sheet: no finished case has mesh frames"
           << (options.frames.empty() ? "" : " in --sheet-frames " + options.frames) << "\n";
    return std::nullopt;
  }
  std::vector<CaseMeshes> meshes(m.cases.size());
  for (std::size_t i = 0; i < files.size(); ++i)
    for (const auto& f : files[i])
      if (std::find(numbers.begin(), numbers.end(), f.frame) != numbers.end())
        meshes[i].emplace(f.frame, render::load_render_mesh(f.path));
  const auto tiles = render_rows(meshes, numbers, options);
  std::vector<std::string> frame_labels;
  for (const long long n : numbers) frame_labels.push_back(std::to_string(n));
  render::SheetLayout row_layout;
  row_layout.columns = static_cast<int>(numbers.size());
  std::vector<Image> rows;
  std::vector<std::string> labels;
  for (std::size_t i = 0; i < m.cases.size(); ++i) {
    rows.push_back(render::make_contact_sheet(tiles[i], frame_labels, row_layout));
    labels.push_back(row_label(m.cases[i]));
  }
  const fs::path sheet = dir / kSheetFile;
  render::write_png(sheet, stack_rows(rows, labels));
  if (log) *log << "sweep: contact sheet " << sheet.string() << "\n";
  return sheet;
}

}  // namespace morphomap::host::sweep
