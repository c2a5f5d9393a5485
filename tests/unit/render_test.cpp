// morphomap render: the offscreen renderer, the PNG writer, the contact sheet and a whole job.
// Expected numbers come from the projection (pixel sizes worked out from the camera), not from
// earlier runs.

#include <gtest/gtest.h>

#include <zlib.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>

#include "geometry_test_support.hpp"
#include "morphomap/geometry/mesh_export.hpp"
#include "morphomap/geometry/mesh_import.hpp"
#include "morphomap/topology/grid_builders.hpp"
#include "render/bitmap_font.hpp"
#include "render/contact_sheet.hpp"
#include "render/frame_files.hpp"
#include "render/offscreen_renderer.hpp"
#include "render/png.hpp"
#include "render/render_job.hpp"

namespace morphomap::render {
namespace {

PolygonSoup unit_square(bool reversed = false) {
  PolygonSoup s;
  s.source = "unit square";
  s.add_vertex({-0.5f, -0.5f, 0.0f});
  s.add_vertex({0.5f, -0.5f, 0.0f});
  s.add_vertex({0.5f, 0.5f, 0.0f});
  s.add_vertex({-0.5f, 0.5f, 0.0f});
  if (reversed)
    s.add_face({0, 3, 2, 1});
  else
    s.add_face({0, 1, 2, 3});
  return s;
}

Camera front_camera(float distance) {
  Camera c;
  c.eye = {0.0f, 0.0f, distance};
  c.target = {0.0f, 0.0f, 0.0f};
  c.up = {0.0f, 1.0f, 0.0f};
  c.fov_y_degrees = 40.0f;
  c.near_plane = 0.1f;
  c.far_plane = 10.0f;
  return c;
}

RenderOptions plain_options(int w, int h) {
  RenderOptions o;
  o.width = w;
  o.height = h;
  o.supersample = 1;
  return o;
}

Image draw(const RenderMesh& mesh, const Camera& camera, const RenderOptions& options) {
  OffscreenRenderer renderer;
  return renderer.render(mesh, face_colors(mesh, ColorBy::component), camera, options);
}

TEST(Render, UnitSquareCoverageMatchesTheProjection) {
  const int size = 200;
  const float distance = 2.0f;
  const Camera camera = front_camera(distance);
  // Half the square (0.5) at that distance, over the half-height of the view at that distance.
  const double side_px = size * 0.5 / (distance * std::tan(20.0 * M_PI / 180.0));
  const double expected = side_px * side_px;
  auto options = plain_options(size, size);
  const RenderMesh mesh = make_render_mesh(unit_square());
  options.outline_width = 0.0f;
  const Image bare = draw(mesh, camera, options);
  const auto covered = static_cast<double>(count_pixels_not(bare, options.background));
  // Rasterisation may gain or lose at most one pixel row along each side.
  EXPECT_NEAR(covered, expected, 4.0 * side_px + 4.0);

  // The outline adds about half its width outside every side.
  options.outline_width = 4.0f;
  const Image outlined = draw(mesh, camera, options);
  const auto with_outline = static_cast<double>(count_pixels_not(outlined, options.background));
  EXPECT_GT(with_outline, covered);
  EXPECT_NEAR(with_outline, expected, 4.0 * side_px * (options.outline_width / 2.0 + 1.0) + 16.0);
  // The outline is dark: a pixel on the projected left edge, mid-height.
  const glm::vec2 left = camera.project({-0.5f, 0.0f, 0.0f}, size, size);
  const Rgba edge = outlined.at(static_cast<int>(left.x), static_cast<int>(left.y));
  EXPECT_LT(edge.r + edge.g + edge.b, 3 * 40);
}

TEST(Render, BackFacesHaveTheirOwnColour) {
  const Camera camera = front_camera(2.0f);
  const auto options = plain_options(64, 64);
  const Image front = draw(make_render_mesh(unit_square(false)), camera, options);
  const Image back = draw(make_render_mesh(unit_square(true)), camera, options);
  const Rgba f = front.at(32, 32), b = back.at(32, 32);
  EXPECT_NE(f, options.background);
  EXPECT_NE(b, options.background);
  EXPECT_NE(f, b);
  // The back colour is reddish (back_color), the front one the first palette colour.
  EXPECT_GT(b.r, b.g);
  EXPECT_GT(b.r, b.b);
}

// An 8 x 4 grid over [0, 2] x [0, 1], torn along y = 0.5 (alpha_2 unsewn between rows 1 and 2),
// the upper half moved up by gap.
struct TornCloth {
  static constexpr unsigned kWidth = 8, kHeight = 4;
  static constexpr float kSplit = 0.5f;
  RenderMesh intact, torn;
};

TornCloth make_torn_cloth(float gap) {
  QuadGridOptions grid;
  grid.width = TornCloth::kWidth;
  grid.height = TornCloth::kHeight;
  grid.cell_size = {0.25f, 0.25f, 0.0f};
  GMap map = make_quad_grid(grid);
  MeshExtraction extraction;
  extraction.rebuild(map);
  TornCloth cloth;
  cloth.intact = make_render_mesh(polygon_soup_from_openmesh(extraction.mesh(), "intact grid"));
  // The edge between quad (x, 1) and quad (x, 2): find the dart of quad (x, 1) whose alpha_2
  // neighbour lies in quad (x, 2) (quad (x, y) owns darts [8 (y W + x), 8 (y W + x) + 8)).
  for (unsigned x = 0; x < TornCloth::kWidth; ++x) {
    const Dart first = 8 * (1 * TornCloth::kWidth + x), above = 8 * (2 * TornCloth::kWidth + x);
    for (Dart d = first; d < first + 8; ++d)
      if (!map.is_free(2, d) && map.alpha(2, d) >= above && map.alpha(2, d) < above + 8) {
        map.unsew(2, d);
        break;
      }
  }
  extraction.rebuild(map);
  PolygonSoup soup = polygon_soup_from_openmesh(extraction.mesh(), "torn grid");
  std::vector<bool> upper(soup.positions.size(), false);
  for (std::size_t f = 0; f < soup.face_count(); ++f) {
    float cy = 0.0f;
    for (const auto v : soup.face(f)) cy += soup.positions[v].y;
    if (cy / static_cast<float>(soup.face(f).size()) > TornCloth::kSplit)
      for (const auto v : soup.face(f)) upper[v] = true;
  }
  for (std::size_t v = 0; v < soup.positions.size(); ++v)
    if (upper[v]) soup.positions[v].y += gap;
  cloth.torn = make_render_mesh(std::move(soup));
  return cloth;
}

Camera cloth_camera() {
  Camera c;
  c.eye = {1.0f, 0.65f, 3.0f};
  c.target = {1.0f, 0.65f, 0.0f};
  c.fov_y_degrees = 45.0f;
  c.near_plane = 0.5f;
  c.far_plane = 10.0f;
  return c;
}

TEST(Render, TearingChangesTheSilhouette) {
  const float gap = 0.3f;
  const TornCloth cloth = make_torn_cloth(gap);
  // The tear really is one: two components, and each torn edge is now two boundary edges.
  EXPECT_EQ(cloth.intact.component_count, 1u);
  EXPECT_EQ(cloth.torn.component_count, 2u);
  EXPECT_EQ(cloth.torn.boundary_edges.size(),
            cloth.intact.boundary_edges.size() + 2 * TornCloth::kWidth);

  const auto options = plain_options(240, 180);
  const Image intact = draw(cloth.intact, cloth_camera(), options);
  const Image torn = draw(cloth.torn, cloth_camera(), options);
  std::size_t differing = 0;
  for (int y = 0; y < intact.height; ++y)
    for (int x = 0; x < intact.width; ++x) differing += intact.at(x, y) != torn.at(x, y);
  // At least the gap band (2 x gap in world units) changed, in pixels through the projection.
  const glm::vec2 a =
      cloth_camera().project({0.0f, TornCloth::kSplit, 0.0f}, options.width, options.height);
  const glm::vec2 b =
      cloth_camera().project({2.0f, TornCloth::kSplit + gap, 0.0f}, options.width, options.height);
  const double band = std::abs(b.x - a.x) * std::abs(b.y - a.y);
  EXPECT_GT(static_cast<double>(differing), 0.8 * band);
  EXPECT_NE(count_pixels_not(intact, options.background),
            count_pixels_not(torn, options.background));
}

TEST(Render, BackgroundShowsThroughTheTear) {
  const float gap = 0.3f;
  const TornCloth cloth = make_torn_cloth(gap);
  const auto options = plain_options(240, 180);
  const Image intact = draw(cloth.intact, cloth_camera(), options);
  const Image torn = draw(cloth.torn, cloth_camera(), options);
  // Along the middle of the gap, across the cloth away from its side borders.
  int checked = 0;
  for (float x = 0.1f; x <= 1.9f; x += 0.05f) {
    const glm::vec2 p = cloth_camera().project({x, TornCloth::kSplit + gap / 2.0f, 0.0f},
                                               options.width, options.height);
    const int px = static_cast<int>(p.x), py = static_cast<int>(p.y);
    ASSERT_TRUE(torn.contains(px, py));
    EXPECT_EQ(torn.at(px, py), options.background) << "at x = " << x;
    EXPECT_NE(intact.at(px, py), options.background) << "at x = " << x;
    ++checked;
  }
  EXPECT_GT(checked, 30);
}

TEST(Render, RendersAreDeterministic) {
  const TornCloth cloth = make_torn_cloth(0.2f);
  auto options = plain_options(160, 120);
  options.supersample = 2;
  options.shading = Shading::smooth;
  const Image first = draw(cloth.torn, cloth_camera(), options);
  const Image second = draw(cloth.torn, cloth_camera(), options);
  EXPECT_EQ(first, second);
  EXPECT_EQ(encode_png(first), encode_png(second));
}

// A small PNG reader of our own over zlib, independent of libpng which writes the files: checks
// the signature, every chunk's CRC and the IHDR, inflates the IDATs and undoes the five filters.
struct DecodedPng {
  std::uint32_t width = 0, height = 0;
  std::vector<std::uint8_t> rgba;
  bool ended = false;
};

std::uint32_t be32(const std::uint8_t* p) {
  return (std::uint32_t{p[0]} << 24) | (std::uint32_t{p[1]} << 16) | (std::uint32_t{p[2]} << 8) |
         p[3];
}

DecodedPng decode_independently(const std::vector<std::uint8_t>& file) {
  static const std::uint8_t kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  DecodedPng out;
  EXPECT_GE(file.size(), 8u);
  EXPECT_EQ(std::memcmp(file.data(), kSignature, 8), 0) << "bad signature";
  std::vector<std::uint8_t> packed;
  std::size_t at = 8;
  bool first = true;
  while (at + 12 <= file.size()) {
    const std::uint32_t length = be32(&file[at]);
    EXPECT_LE(at + 12 + length, file.size()) << "chunk runs past the end";
    if (at + 12 + length > file.size()) break;
    const std::string type(reinterpret_cast<const char*>(&file[at + 4]), 4);
    const std::uint8_t* data = &file[at + 8];
    const uLong crc = crc32(0L, &file[at + 4], static_cast<uInt>(length + 4));
    EXPECT_EQ(crc, be32(data + length)) << "CRC of " << type;
    if (first) {
      EXPECT_EQ(type, "IHDR");
      EXPECT_EQ(length, 13u);
      out.width = be32(data);
      out.height = be32(data + 4);
      EXPECT_EQ(data[8], 8) << "bit depth";
      EXPECT_EQ(data[9], 6) << "colour type RGBA";
      EXPECT_EQ(data[10], 0);
      EXPECT_EQ(data[11], 0);
      EXPECT_EQ(data[12], 0) << "interlace";
      first = false;
    }
    if (type == "IDAT") packed.insert(packed.end(), data, data + length);
    if (type == "IEND") out.ended = true;
    at += 12 + length;
  }
  const std::size_t row = std::size_t{out.width} * 4 + 1;
  std::vector<std::uint8_t> raw(row * out.height);
  uLongf raw_size = static_cast<uLongf>(raw.size());
  EXPECT_EQ(uncompress(raw.data(), &raw_size, packed.data(), static_cast<uLong>(packed.size())),
            Z_OK);
  EXPECT_EQ(raw_size, raw.size());
  const std::size_t stride = row - 1;
  out.rgba.assign(stride * out.height, 0);
  for (std::uint32_t y = 0; y < out.height; ++y) {
    const std::uint8_t filter = raw[y * row];
    EXPECT_LE(filter, 4) << "filter of row " << y;
    const std::uint8_t* in = &raw[y * row + 1];
    std::uint8_t* now = &out.rgba[y * stride];
    const std::uint8_t* up = y ? now - stride : nullptr;
    for (std::size_t x = 0; x < stride; ++x) {
      const int a = x >= 4 ? now[x - 4] : 0, b = up ? up[x] : 0, c = up && x >= 4 ? up[x - 4] : 0;
      const int p = a + b - c, pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
      const int paeth = pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
      const int predicted[5] = {0, a, b, (a + b) / 2, paeth};
      now[x] = static_cast<std::uint8_t>(in[x] + predicted[filter <= 4 ? filter : 0]);
    }
  }
  return out;
}

TEST(Png, OutputDecodesToTheSamePixels) {
  Image image(37, 11, {10, 20, 30, 255});
  for (int x = 0; x < image.width; ++x)
    image.set(x, x % image.height, {255, static_cast<std::uint8_t>(x * 7), 0, 128});
  const auto bytes = encode_png(image);
  const DecodedPng png = decode_independently(bytes);
  EXPECT_EQ(png.width, 37u);
  EXPECT_EQ(png.height, 11u);
  EXPECT_TRUE(png.ended);
  EXPECT_EQ(png.rgba, image.pixels);
}

TEST(Png, TheReaderRoundTripsAndRefusesDamagedOrHugeFiles) {
  Image image(19, 7, {0, 0, 0, 255});
  for (int x = 0; x < image.width; ++x) image.set(x, x % image.height, {200, 100, 50, 255});
  auto bytes = encode_png(image);
  EXPECT_EQ(morphomap::render::decode_png(bytes), image);
  auto damaged = bytes;
  damaged.resize(damaged.size() / 2);
  EXPECT_THROW(morphomap::render::decode_png(damaged), PngError);
  // the IHDR's width (bytes 16..19) claims 100000 pixels, within libpng's own limit; the CRC is
  // fixed so that only the size is wrong
  auto huge = bytes;
  const std::uint8_t wide[4] = {0x00, 0x01, 0x86, 0xA0};
  std::copy(wide, wide + 4, huge.begin() + 16);
  const uLong crc = crc32(0L, &huge[12], 17);
  for (int i = 0; i < 4; ++i) huge[29 + i] = static_cast<std::uint8_t>(crc >> (24 - 8 * i));
  try {
    morphomap::render::decode_png(huge);
    FAIL() << "a PNG claiming 100000 pixels a row was read";
  } catch (const PngError& e) {
    EXPECT_NE(std::string(e.what()).find("pixels"), std::string::npos) << e.what();
  }
}

TEST(Png, ARenderDecodes) {
  const Image image =
      draw(make_render_mesh(unit_square()), front_camera(2.0f), plain_options(50, 40));
  const DecodedPng png = decode_independently(encode_png(image));
  EXPECT_EQ(png.width, 50u);
  EXPECT_EQ(png.height, 40u);
  EXPECT_EQ(png.rgba, image.pixels);
}

TEST(ContactSheet, HasTheExpectedSizeAndLabels) {
  std::vector<Image> tiles(5, Image(40, 30, {200, 0, 0, 255}));
  const std::vector<std::string> labels = {"0", "4", "8", "12", "16"};
  SheetLayout layout;
  const Image sheet = make_contact_sheet(tiles, labels, layout);
  const int label_h = sheet_label_height(layout);
  // 5 tiles: 3 columns (ceil sqrt 5), 2 rows.
  EXPECT_EQ(sheet.width, 3 * 40 + 4 * layout.padding);
  EXPECT_EQ(sheet.height, 2 * (30 + label_h) + 3 * layout.padding);
  // Each label is drawn in the strip under its tile.
  for (int i = 0; i < 5; ++i) {
    const int x = layout.padding + (i % 3) * (40 + layout.padding);
    const int y = layout.padding + (i / 3) * (30 + label_h + layout.padding) + 30;
    Image strip(40, label_h);
    for (int yy = 0; yy < label_h; ++yy)
      for (int xx = 0; xx < 40; ++xx) strip.set(xx, yy, sheet.at(x + xx, y + yy));
    EXPECT_GT(count_pixels_not(strip, layout.background), 0u)
        << "label " << labels[static_cast<std::size_t>(i)];
  }
  EXPECT_THROW(make_contact_sheet(tiles, {"1"}, layout), std::invalid_argument);
}

TEST(BitmapFont, EveryCharacterItDrawsIsItsOwnAndUnknownOnesShowAsABox) {
  const auto drawn = [](char c) {
    Image image(kGlyphWidth, kGlyphHeight, {0, 0, 0, 255});
    draw_text(image, 0, 0, std::string(1, c), 1, {255, 255, 255, 255});
    return image;
  };
  const std::string known = "0123456789ABCDEFGHIJKLMNOPQRSTUVWXYZ-.:=_,()/+";
  const Image unknown = drawn('#');
  for (std::size_t i = 0; i < known.size(); ++i) {
    EXPECT_NE(drawn(known[i]), unknown) << known[i] << " is drawn as the unknown box";
    EXPECT_GT(count_pixels_not(drawn(known[i]), {0, 0, 0, 255}), 0u) << known[i];
    for (std::size_t j = 0; j < i; ++j)
      EXPECT_NE(drawn(known[i]), drawn(known[j])) << known[i] << " and " << known[j];
  }
  EXPECT_EQ(drawn('t'), drawn('T'));  // lower case is drawn as upper case
  EXPECT_EQ(text_width("sense.threshold=1.03", 2), (20 * 4 - 1) * 2);
}

TEST(Colors, FaceClusterAndComponent) {
  PolygonSoup soup;
  for (int i = 0; i < 9; ++i)
    soup.add_vertex({static_cast<float>(i % 3), static_cast<float>(i / 3), 0.0f});
  soup.add_face({0, 1, 4});
  soup.add_face({0, 4, 3});
  soup.add_face({5, 8, 7});  // shares no vertex with the first two: a second component
  soup.face_colors = {{1.0f, 0.0f, 0.0f, 1.0f}, {0.0f, 0.0f, 1.0f, 1.0f}, {1.0f, 0.0f, 0.0f, 1.0f}};
  const RenderMesh mesh = make_render_mesh(soup);
  EXPECT_EQ(mesh.component_count, 2u);
  const auto by_face = face_colors(mesh, ColorBy::face);
  EXPECT_EQ(by_face[1], glm::vec3(0.0f, 0.0f, 1.0f));
  const auto by_cluster = face_colors(mesh, ColorBy::cluster);
  EXPECT_EQ(by_cluster[0], by_cluster[2]);  // same file colour, same cluster
  EXPECT_NE(by_cluster[0], by_cluster[1]);
  const auto by_component = face_colors(mesh, ColorBy::component);
  EXPECT_EQ(by_component[0], by_component[1]);
  EXPECT_NE(by_component[0], by_component[2]);
  soup.face_colors.clear();
  std::string note;
  const auto fallback = face_colors(make_render_mesh(soup), ColorBy::face, &note);
  EXPECT_EQ(fallback, by_component);
  EXPECT_NE(note.find("no face colours"), std::string::npos);
}

TEST(Colors, CrackFacesHaveTheirOwnColourInEveryMode) {
  PolygonSoup soup;
  for (int i = 0; i < 4; ++i)
    soup.add_vertex({static_cast<float>(i % 2), static_cast<float>(i / 2), 0.0f});
  soup.add_face({0, 1, 3});
  soup.add_face({0, 3, 2});
  soup.material_names = {"plate", kCrackMaterial};
  soup.face_materials = {0, 1};
  const RenderMesh mesh = make_render_mesh(soup);
  for (const ColorBy by : {ColorBy::component, ColorBy::face, ColorBy::cluster}) {
    const auto colors = face_colors(mesh, by);
    EXPECT_NE(colors[0], kCrackColor);
    EXPECT_EQ(colors[1], kCrackColor);
  }
}

// OBJ frames carry face colours as materials (usemtl + the Kd of the .mtl beside them): the
// renderer reads them, a material without Kd draws grey, and a crack stays cream. Written by hand.
TEST(Colors, ObjFacesTakeTheKdOfTheirMaterial) {
  test::TempDir dir;
  std::ofstream(dir.file("f.mtl")) << "newmtl red\nKd 1 0 0\nnewmtl plain\nNs 10\n"
                                   << "newmtl blue\nKd 0 0 1\nnewmtl crack\nKd 0 1 0\n";
  std::ofstream(dir.file("f.obj")) << "mtllib f.mtl\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
                                   << "usemtl blue\nf 1 2 3\nusemtl red\nf 1 3 4\n"
                                   << "usemtl plain\nf 1 2 4\nusemtl crack\nf 2 3 4\n";
  const RenderMesh mesh = load_render_mesh(dir.file("f.obj"));
  std::string note;
  const auto colors = face_colors(mesh, ColorBy::face, &note);
  ASSERT_EQ(colors.size(), 4u);
  EXPECT_EQ(colors[0], glm::vec3(0.0f, 0.0f, 1.0f));
  EXPECT_EQ(colors[1], glm::vec3(1.0f, 0.0f, 0.0f));
  EXPECT_EQ(colors[2], glm::vec3(0.7f, 0.7f, 0.7f));
  EXPECT_EQ(colors[3], kCrackColor);
  EXPECT_TRUE(note.empty()) << note;
  // without its library the file has no colours: by component, with the note
  std::filesystem::remove(dir.file("f.mtl"));
  face_colors(load_render_mesh(dir.file("f.obj")), ColorBy::face, &note);
  EXPECT_NE(note.find("no face colours"), std::string::npos);
}

TEST(FrameFiles, RangesAndOrder) {
  EXPECT_EQ(frame_number_in_name("out/frame_0012.obj"), 12);
  EXPECT_FALSE(frame_number_in_name("cloth.obj").has_value());
  const FrameRange r = parse_frame_range("2:10:4");
  EXPECT_TRUE(r.contains(2));
  EXPECT_TRUE(r.contains(6));
  EXPECT_FALSE(r.contains(7));
  EXPECT_FALSE(r.contains(14));
  EXPECT_TRUE(parse_frame_range(":5").contains(0));
  EXPECT_TRUE(parse_frame_range("7").contains(7));
  EXPECT_FALSE(parse_frame_range("7").contains(8));
  EXPECT_THROW(parse_frame_range("1:x"), FrameSelectionError);
  EXPECT_THROW(parse_frame_range("1:5:0"), FrameSelectionError);
  EXPECT_THROW(parse_size("640"), std::invalid_argument);
  EXPECT_EQ(parse_size("64x48"), std::make_pair(64, 48));
}

// A run directory end to end: frames named out of order, the camera framing all of them, PNGs
// and a sheet of the expected size.
TEST(RenderJob, RendersARunDirectoryWithASheet) {
  test::TempDir dir;
  const auto run = dir.file("run");
  std::filesystem::create_directories(run);
  QuadGridOptions grid;
  grid.width = 6;
  grid.height = 3;
  grid.cell_size = {0.5f, 0.5f, 0.0f};
  for (const int frame : {10, 0, 5}) {
    grid.origin = {0.3f * static_cast<float>(frame), 0.0f, 0.0f};  // moves right over time
    export_surface_mesh(make_quad_grid(grid), run / ("frame_" + std::to_string(frame) + ".obj"));
  }
  RenderJob job;
  job.inputs = {run};
  job.output = dir.file("png");
  job.options = plain_options(96, 64);
  job.sheet = true;
  job.sheet_scale = 2;
  const RenderResult result = run_render_job(job);
  ASSERT_EQ(result.frame_files.size(), 3u);
  EXPECT_EQ(result.frame_files[0].filename(), "frame_0.png");
  EXPECT_EQ(result.frame_files[2].filename(), "frame_10.png");
  ASSERT_TRUE(result.sheet_file.has_value());
  std::ifstream in(*result.sheet_file, std::ios::binary);
  const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)),
                                        std::istreambuf_iterator<char>());
  const DecodedPng sheet = decode_independently(bytes);
  const SheetLayout layout;
  EXPECT_EQ(sheet.width,
            static_cast<std::uint32_t>(2 * 48 + 3 * layout.padding));  // 3 tiles: 2 columns
  EXPECT_EQ(sheet.height,
            static_cast<std::uint32_t>(2 * (32 + sheet_label_height(layout)) + 3 * layout.padding));
  // The one camera sees every frame whole: the union box projects inside the image.
  const float x_max = 0.3f * 10.0f + 3.0f;
  for (const glm::vec3 corner : {glm::vec3(0.0f, 0.0f, 0.0f), glm::vec3(x_max, 1.5f, 0.0f)}) {
    const glm::vec2 p = result.camera.project(corner, 96, 64);
    EXPECT_GE(p.x, 0.0f);
    EXPECT_LE(p.x, 96.0f);
    EXPECT_GE(p.y, 0.0f);
    EXPECT_LE(p.y, 64.0f);
  }
  ASSERT_TRUE(result.camera_file.has_value());
  const Camera reread = load_camera(*result.camera_file);
  EXPECT_NEAR(reread.eye.z, result.camera.eye.z, 1e-4f);
}

TEST(RenderJob, ErrorsNameTheProblem) {
  test::TempDir dir;
  RenderJob job;
  job.inputs = {dir.file("missing")};
  job.output = dir.file("png");
  try {
    run_render_job(job);
    FAIL() << "expected an error";
  } catch (const FrameSelectionError& e) {
    EXPECT_NE(std::string(e.what()).find("no such file"), std::string::npos) << e.what();
  }
  const auto camera = dir.write("camera.json", R"({"eye": [0, 0, 1]})");
  EXPECT_THROW(load_camera(camera), CameraError);
}

}  // namespace
}  // namespace morphomap::render
