#include "render/run_renderer.hpp"

#include <algorithm>
#include <cstdio>

#include "morphomap/geometry/mesh_import.hpp"
#include "morphomap/topology/grid_builders.hpp"
#include "render/contact_sheet.hpp"
#include "render/png.hpp"

namespace morphomap::render {
namespace fs = std::filesystem;

namespace {

// Room around the framed box: the map's vertices may lie a little outside the motion's points
// (points at quad centres, vertices at corners).
constexpr float kMargin = 0.05f;
constexpr long long kSheetTiles = 36;

Bounds motion_bounds(const MotionSource& motion, long long first, long long last, long long step) {
  Bounds bounds;
  const auto frames = static_cast<long long>(motion.frames());
  for (long long f = std::max(0LL, first); f <= last && f < frames; f += std::max(1LL, step)) {
    const FrameView view = motion.frame(static_cast<std::uint32_t>(f));
    for (std::uint32_t i = 0; i < view.size(); ++i) bounds.add(view[i]);
  }
  return bounds;
}

}  // namespace

RunRenderer::RunRenderer(RunRenderOptions options, std::ostream* log)
    : options_(std::move(options)), log_(log) {
  fs::create_directories(options_.dir);
}

RunRenderer::~RunRenderer() = default;

StateFrame RunRenderer::extract(const State& state) {
  if (!state.gmap)
    throw RenderError("--render: frame " + std::to_string(state.frame.current) +
                      " has no map to render (no builder ran)");
  const GMap& map = *state.gmap;
  if (!map.has_attribute(0, kPositionAttribute))
    throw RenderError("--render: the map has no vertex \"" + std::string(kPositionAttribute) +
                      "\" attribute to draw");
  extraction_.rebuild(map);
  StateFrame out;
  out.mesh = make_render_mesh(polygon_soup_from_openmesh(
      extraction_.mesh(), "frame " + std::to_string(state.frame.current)));
  const auto faces = out.mesh.soup.face_count();
  ColorBy by = options_.color_by;
  const Clusters& clusters = state.clusters;
  const unsigned cluster_dim = clusters.cell_dimension();
  if (by == ColorBy::cluster &&
      (clusters.empty() || cluster_dim > map.dimension() || !map.has_cell_ids(cluster_dim)))
    by = ColorBy::component;  // before the clustering line ran, or a model without clusters
  if (by == ColorBy::face && !extraction_.has_colors()) by = ColorBy::component;
  if (by != ColorBy::cluster) {
    out.colors = face_colors(out.mesh, by);
    return out;
  }
  out.colors.resize(faces);
  const auto darts = extraction_.face_darts();
  const auto unclustered = static_cast<std::uint32_t>(clusters.size());
  for (std::size_t f = 0; f < faces; ++f) {
    const std::uint32_t cell = map.cell_id(cluster_dim, darts[f]);
    const auto of = clusters.clusters_of_cell(cell);
    const std::uint32_t key = of.empty() ? unclustered : *std::min_element(of.begin(), of.end());
    out.colors[f] = palette_color(key);
  }
  return out;
}

void RunRenderer::frame(const State& state) {
  StateFrame current = extract(state);
  const float aspect =
      static_cast<float>(options_.options.width) / static_cast<float>(options_.options.height);
  if (!has_camera_) {
    Bounds bounds = mesh_bounds(current.mesh.soup);
    if (state.motion)
      bounds.add(motion_bounds(*state.motion, options_.first, options_.last, options_.step));
    if (bounds.empty) throw RenderError("--render: the first frame has no faces to frame");
    const glm::vec3 grow = bounds.extent() * kMargin;
    bounds.add(bounds.min - grow);
    bounds.add(bounds.max + grow);
    camera_ = options_.camera == "auto" ? auto_camera(bounds, aspect)
                                        : with_clip_planes(load_camera(options_.camera), bounds);
    has_camera_ = true;
    save_camera(options_.dir / "camera.json", camera_);
    renderer_ = std::make_unique<OffscreenRenderer>();
    if (log_)
      *log_ << "morphomap: rendering " << options_.options.width << "x" << options_.options.height
            << " with " << renderer_->renderer_name() << " into " << options_.dir.string() << "\n";
  }
  last_image_ = renderer_->render(current.mesh, current.colors, camera_, options_.options);
  const Image& image = last_image_;
  char name[32];
  std::snprintf(name, sizeof name, "frame_%04lld.png", state.frame.current);
  const fs::path png = options_.dir / name;
  write_png(png, image);
  frame_files_.push_back(png);
  if (options_.gif) {
    if (!gif_)
      gif_ = std::make_unique<GifWriter>(*options_.gif, image.width, image.height,
                                         gif_delay_for_rate(state.frame.rate));
    gif_->add(image);
  }
  // A sheet of at most kSheetTiles frames, evenly spaced: tiles are kept in memory to the end.
  const long long count = (options_.last - options_.first) / options_.step + 1;
  const long long stride = (count + kSheetTiles - 1) / kSheetTiles;
  const long long index = (state.frame.current - options_.first) / options_.step;
  if (options_.sheet && (index % stride == 0 || index == count - 1)) {
    tiles_.push_back(downscale(image, std::max(1, (image.width + 319) / 320)));
    labels_.push_back(std::to_string(state.frame.current));
  }
}

void RunRenderer::finish() {
  if (gif_) {
    gif_->close();
    if (log_) *log_ << "morphomap: animation " << options_.gif->string() << "\n";
    gif_.reset();
  }
  if (options_.sheet && !tiles_.empty()) {
    const fs::path sheet = options_.dir / "sheet.png";
    write_png(sheet, make_contact_sheet(tiles_, labels_));
    if (log_) *log_ << "morphomap: contact sheet " << sheet.string() << "\n";
    tiles_.clear();
    labels_.clear();
  }
}

}  // namespace morphomap::render
