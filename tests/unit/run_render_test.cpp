// Rendering as a run goes (morphomap run --render) and the animated GIF it can write.
#include <gif_lib.h>
#include <gtest/gtest.h>
#include <algorithm>

#include <cmath>
#include <filesystem>

#include "morphomap/topology/grid_builders.hpp"
#include "morphomap/topology/traversal.hpp"
#include "render/gif.hpp"
#include "render/png.hpp"
#include "render/run_renderer.hpp"

namespace morphomap::render {
namespace {
namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("morphomap_run_render_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

struct DecodedGif {
  int width = 0, height = 0, frames = 0;
  std::vector<GifColorType> palette;
  std::vector<std::vector<GifByteType>> indices;  // per frame, width * height
  int delay = -1;                                 // of the first frame, centiseconds
};

DecodedGif decode(const fs::path& file) {
  int error = 0;
  GifFileType* gif = DGifOpenFileName(file.c_str(), &error);
  EXPECT_NE(gif, nullptr) << file;
  DecodedGif out;
  if (!gif) return out;
  EXPECT_EQ(DGifSlurp(gif), GIF_OK);
  out.width = gif->SWidth;
  out.height = gif->SHeight;
  out.frames = gif->ImageCount;
  if (gif->SColorMap)
    out.palette.assign(gif->SColorMap->Colors, gif->SColorMap->Colors + gif->SColorMap->ColorCount);
  for (int i = 0; i < gif->ImageCount; ++i) {
    const SavedImage& image = gif->SavedImages[i];
    out.indices.emplace_back(image.RasterBits,
                             image.RasterBits + image.ImageDesc.Width * image.ImageDesc.Height);
    GraphicsControlBlock control;
    if (i == 0 && DGifSavedExtensionToGCB(gif, 0, &control) == GIF_OK)
      out.delay = control.DelayTime;
  }
  DGifCloseFile(gif, &error);
  return out;
}

TEST(Gif, FramesPaletteAndDelayDecodeBack) {
  const fs::path dir = scratch("gif");
  const fs::path file = dir / "a.gif";
  {
    GifWriter writer(file, 32, 24, gif_delay_for_rate(25.0));
    writer.add(Image(32, 24, Rgba{255, 0, 0, 255}));
    writer.add(Image(32, 24, Rgba{128, 128, 128, 255}));
    writer.add(Image(32, 24, Rgba{0, 0, 255, 255}));
    // Not under its name before it is whole.
    EXPECT_FALSE(fs::exists(file));
    EXPECT_THROW(writer.add(Image(16, 24)), GifError);
    writer.close();
  }
  ASSERT_TRUE(fs::exists(file));
  EXPECT_TRUE(std::none_of(
      fs::directory_iterator(dir), fs::directory_iterator(), [](const fs::directory_entry& e) {
        return e.path().filename().string().find(".partial") != std::string::npos;
      }));
  const DecodedGif gif = decode(file);
  EXPECT_EQ(gif.width, 32);
  EXPECT_EQ(gif.height, 24);
  ASSERT_EQ(gif.frames, 3);
  ASSERT_EQ(gif.palette.size(), 256u);
  EXPECT_EQ(gif.delay, 4);  // 1/25 s
  // Colours on the cube's corners are exact; no dithering noise on them.
  for (const GifByteType index : gif.indices[0]) {
    const GifColorType c = gif.palette[index];
    ASSERT_EQ(c.Red, 255);
    ASSERT_EQ(c.Green, 0);
    ASSERT_EQ(c.Blue, 0);
  }
  // A mid grey between two levels is dithered so that its mean over the pattern stays close.
  double red = 0.0, green = 0.0;
  for (const GifByteType index : gif.indices[1]) {
    red += gif.palette[index].Red;
    green += gif.palette[index].Green;
  }
  const double n = static_cast<double>(gif.indices[1].size());
  EXPECT_NEAR(red / n, 128.0, 6.0);
  EXPECT_NEAR(green / n, 128.0, 6.0);
}

TEST(Gif, AnUnclosedWriterLeavesNoFile) {
  const fs::path dir = scratch("gif_unclosed");
  {
    GifWriter writer(dir / "b.gif", 8, 8, 10);
    writer.add(Image(8, 8));
  }
  EXPECT_TRUE(fs::is_empty(dir));
}

// Two clusters, left and right halves of a flat 4 x 2 grid, rendered from the state.
State two_cluster_state() {
  State state;
  QuadGridOptions grid;
  grid.width = 4;
  grid.height = 2;
  state.gmap = make_quad_grid(grid);
  GMap& map = *state.gmap;
  if (!map.has_cell_ids(2)) map.enable_cell_ids(2);
  const auto position = map.attribute<glm::vec3>(0, kPositionAttribute);
  std::vector<std::uint32_t> left, right;
  foreach_cell(map, 2, [&](Dart d) {
    glm::vec3 sum(0.0f);
    int corners = 0;
    foreach_incident_cell(map, 2, d, 0, [&](Dart v) {
      sum += position[v];
      ++corners;
    });
    (sum.x / static_cast<float>(corners) < 2.0f ? left : right).push_back(map.cell_id(2, d));
  });
  std::vector<std::uint32_t> cells = left;
  cells.insert(cells.end(), right.begin(), right.end());
  const auto l = static_cast<std::uint32_t>(left.size());
  state.clusters.assign(2, {0, 1, 2}, {0, 1}, {0, l, static_cast<std::uint32_t>(cells.size())},
                        cells);
  return state;
}

glm::vec3 direction(Rgba c) {
  return glm::normalize(glm::vec3(c.r, c.g, c.b));
}

TEST(RunRenderer, ColoursFacesByTheirClusterFromTheState) {
  const fs::path dir = scratch("clusters");
  RunRenderOptions options;
  options.dir = dir;
  options.options.width = 200;
  options.options.height = 150;
  options.options.supersample = 1;
  options.color_by = ColorBy::cluster;
  options.gif = dir / "animation.gif";
  RunRenderer renderer(options);
  State state = two_cluster_state();
  state.frame.current = 0;
  renderer.frame(state);
  state.frame.current = 1;
  renderer.frame(state);
  renderer.finish();
  ASSERT_EQ(renderer.frame_files().size(), 2u);
  EXPECT_EQ(renderer.frame_files()[0].filename(), "frame_0000.png");
  EXPECT_TRUE(fs::exists(dir / "sheet.png"));
  EXPECT_TRUE(fs::exists(dir / "camera.json"));
  EXPECT_EQ(decode(dir / "animation.gif").frames, 2);

  // A flat grid under one light is shaded the same everywhere, so a face's pixel is its
  // cluster's palette colour times one factor: compare colour directions.
  const Image& image = renderer.last_image();
  const auto sample = [&](glm::vec3 p) {
    const glm::vec2 px = renderer.camera().project(p, image.width, image.height);
    return image.at(static_cast<int>(px.x), static_cast<int>(px.y));
  };
  const glm::vec3 left = direction(sample({0.5f, 1.0f, 0.0f}));
  const glm::vec3 right = direction(sample({3.5f, 1.0f, 0.0f}));
  EXPECT_GT(glm::dot(left, glm::normalize(palette_color(0))), 0.995f);
  EXPECT_GT(glm::dot(right, glm::normalize(palette_color(1))), 0.995f);
  EXPECT_LT(glm::dot(left, right), 0.98f);  // and the two really differ

  // The same state rendered again gives the same pixels.
  RunRenderOptions again = options;
  again.dir = scratch("clusters_again");
  again.gif.reset();
  RunRenderer second(again);
  second.frame(state);
  EXPECT_EQ(second.last_image(), image);
}

TEST(RunRenderer, WithoutClustersFallsBackToComponents) {
  RunRenderOptions options;
  options.dir = scratch("no_clusters");
  options.options.width = 64;
  options.options.height = 48;
  RunRenderer renderer(options);
  State state = two_cluster_state();
  state.clusters.clear();
  renderer.frame(state);
  // One component: every face has palette colour 0, left and right alike.
  const Image& image = renderer.last_image();
  const auto sample = [&](glm::vec3 p) {
    const glm::vec2 px = renderer.camera().project(p, image.width, image.height);
    return direction(image.at(static_cast<int>(px.x), static_cast<int>(px.y)));
  };
  EXPECT_GT(glm::dot(sample({0.5f, 1.0f, 0.0f}), sample({3.5f, 1.0f, 0.0f})), 0.999f);
}

TEST(RunRenderer, AStateWithoutAMapIsRefusedWithTheFrame) {
  RunRenderOptions options;
  options.dir = scratch("no_map");
  RunRenderer renderer(options);
  State state;
  state.frame.current = 7;
  try {
    renderer.frame(state);
    FAIL() << "expected RenderError";
  } catch (const RenderError& e) {
    EXPECT_NE(std::string(e.what()).find("frame 7"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace morphomap::render
