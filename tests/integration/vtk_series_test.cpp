// core.VtkSeries end to end: the example's tearing cloth exported for ParaView, every file read
// back with pugixml and compared with the map of the frame that wrote it.

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <set>
#include <sstream>
#include <type_traits>
#include <vector>

#include <gtest/gtest.h>
#include <zlib.h>
#include <nlohmann/json.hpp>
#include <pugixml.hpp>

#include <glm/vec3.hpp>

#include "core_components_support.hpp"
#include "morphomap/host/engine.hpp"
#include "morphomap/host/model.hpp"
#include "morphomap/topology/traversal.hpp"

namespace morphomap::host {
namespace {

namespace fs = std::filesystem;
using test::core_packs;
using test::temp_dir;

/// The core pack and the test pack (testpack.Thrower).
const PackRegistry& core_and_test_packs() {
  static const PackRegistry registry = [] {
    PackRegistry r;
    r.add_directory(MORPHOMAP_TEST_PACK_DIR);
    r.add_directory(MORPHOMAP_TEST_TEST_PACK_DIR);
    return r;
  }();
  return registry;
}

/// The example's model.json with a core.VtkSeries "vtk" after its exporter, run over frames
/// 0 .. last; with `fail_at` >= 0, testpack.Thrower fails the run at that frame, before anything
/// of the frame is exported.
Model fabric_with_vtk(const fs::path& dir, long long last, long long fail_at = -1,
                      const char* encoding = "ascii") {
  const fs::path example(MORPHOMAP_TEST_FABRIC_DIR);
  nlohmann::json model = nlohmann::json::parse(std::ifstream(example / "model.json"));
  model["inputs"]["scene"] = (example / "scene.json").string();
  model["frames"]["last"] = last;
  model["components"]["vtk"] = {{"type", "core.VtkSeries"},
                                {"params", {{"prefix", "cloth"}, {"encoding", encoding}}}};
  model["lines"]["export"].push_back("vtk");
  if (fail_at >= 0) {
    model["packs"].push_back("testpack");
    model["components"]["fail"] = {{"type", "testpack.Thrower"}, {"params", {{"at", fail_at}}}};
    model["lines"]["modification"].insert(model["lines"]["modification"].begin(), "fail");
  }
  std::ofstream(dir / "model.json") << model.dump(2);
  return load_model(dir / "model.json", core_and_test_packs());
}

std::string frame_file(long long frame) {
  std::ostringstream name;
  name << "cloth_" << std::setw(4) << std::setfill('0') << frame << ".vtu";
  return name.str();
}

/// The whitespace-separated integers of a data array.
std::vector<long long> integers(const pugi::xml_node& array) {
  std::istringstream text(array.text().get());
  std::vector<long long> values;
  for (long long v; text >> v;) values.push_back(v);
  return values;
}

pugi::xml_node data_array(const pugi::xml_node& parent, const char* name) {
  return parent.find_child_by_attribute("DataArray", "Name", name);
}

/// The collection lists frames 0 .. last, in order, each at time frame / 24, each file present.
void expect_collection_lists_frames(const fs::path& dir, long long last) {
  pugi::xml_document pvd;
  const auto parsed = pvd.load_file((dir / "cloth.pvd").c_str());
  ASSERT_TRUE(parsed) << "cloth.pvd after frame " << last << ": " << parsed.description();
  const auto collection = pvd.child("VTKFile").child("Collection");
  ASSERT_STREQ(pvd.child("VTKFile").attribute("type").value(), "Collection");
  long long expected = 0;
  for (const auto& dataset : collection.children("DataSet")) {
    EXPECT_EQ(dataset.attribute("file").value(), frame_file(expected));
    EXPECT_DOUBLE_EQ(dataset.attribute("timestep").as_double(),
                     static_cast<double>(expected) / 24.0);
    EXPECT_TRUE(fs::exists(dir / dataset.attribute("file").value()));
    ++expected;
  }
  EXPECT_EQ(expected, last + 1) << "frames listed after frame " << last;
}

TEST(VtkSeries, EveryFrameFileHoldsTheMapsVerticesAndFacesAndTheCollectionListsEveryFrame) {
  const auto dir = temp_dir("series");
  const Model model = fabric_with_vtk(dir, 20);
  Engine engine(model, RunOptions(dir));
  engine.initialise();
  std::size_t last_components = 0;
  while (engine.step()) {
    const long long f = engine.records().back().frame;
    GMap& map = *engine.state().gmap;
    pugi::xml_document vtu;
    const auto parsed = vtu.load_file((dir / frame_file(f)).c_str());
    ASSERT_TRUE(parsed) << frame_file(f) << ": " << parsed.description();
    const auto piece = vtu.child("VTKFile").child("UnstructuredGrid").child("Piece");
    const auto points = piece.attribute("NumberOfPoints").as_ullong();
    const auto cells = piece.attribute("NumberOfCells").as_ullong();
    // a 2-map's vertex cells all lie on faces: one point per vertex cell, one polygon per face
    EXPECT_EQ(points, count_cells(map, kVertex)) << "frame " << f;
    EXPECT_EQ(cells, count_cells(map, kFace)) << "frame " << f;
    const auto connectivity = integers(data_array(piece.child("Cells"), "connectivity"));
    const auto offsets = integers(data_array(piece.child("Cells"), "offsets"));
    const auto types = integers(data_array(piece.child("Cells"), "types"));
    ASSERT_EQ(offsets.size(), cells);
    ASSERT_EQ(types.size(), cells);
    EXPECT_EQ(static_cast<std::size_t>(offsets.back()), connectivity.size());
    EXPECT_EQ(std::count(types.begin(), types.end(), 9), static_cast<long>(cells));  // all quads
    for (const long long v : connectivity) ASSERT_LT(static_cast<unsigned long long>(v), points);
    std::istringstream xyz(piece.child("Points").child("DataArray").text().get());
    std::size_t coordinates = 0;
    for (double c; xyz >> c; ++coordinates) ASSERT_TRUE(std::isfinite(c));
    EXPECT_EQ(coordinates, 3 * points) << "frame " << f;
    const auto components = integers(data_array(piece.child("CellData"), "component"));
    ASSERT_EQ(components.size(), cells);
    const std::size_t pieces = count_cells(map, map.dimension() + 1);
    EXPECT_EQ(static_cast<std::size_t>(*std::max_element(components.begin(), components.end()) + 1),
              pieces)
        << "frame " << f;
    const auto clusters = integers(data_array(piece.child("CellData"), "cluster"));
    ASSERT_EQ(clusters.size(), cells);
    // one cluster per quad (keep 1): every face is in a cluster of its own
    EXPECT_EQ(std::set<long long>(clusters.begin(), clusters.end()).size(), cells);
    EXPECT_EQ(integers(data_array(piece.child("PointData"), "vertex_cell")).size(), points);
    expect_collection_lists_frames(dir, f);
    last_components = pieces;
  }
  EXPECT_EQ(last_components, 2u);  // the series shows the cloth in two pieces at its end
}

TEST(VtkSeries, ARunThatFailsPartWayLeavesASeriesThatLoads) {
  const auto dir = temp_dir("failed");
  // the model asks for 16 frames and a component fails at frame 12 (a motion that short is now
  // refused before frame 0)
  const Model model = fabric_with_vtk(dir, 15, 12);
  Engine engine(model, RunOptions(dir));
  engine.initialise();
  EXPECT_THROW(
      {
        while (engine.step()) {
        }
      },
      RunError);
  expect_collection_lists_frames(dir, 11);
  for (const auto& entry : fs::directory_iterator(dir))
    EXPECT_EQ(entry.path().string().find(".partial"), std::string::npos) << entry.path();
}

std::string bytes_of(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(VtkSeries, TwoRunsWriteTheSameBytes) {
  std::vector<fs::path> dirs;
  for (const char* name : {"same_a", "same_b"}) {
    dirs.push_back(temp_dir(name));
    const Model model = fabric_with_vtk(dirs.back(), 16);
    Engine engine(model, RunOptions(dirs.back()));
    engine.run();
  }
  std::size_t compared = 0;
  for (const auto& entry : fs::directory_iterator(dirs[0])) {
    const auto ext = entry.path().extension();
    if (ext != ".vtu" && ext != ".pvd") continue;
    EXPECT_EQ(bytes_of(entry.path()), bytes_of(dirs[1] / entry.path().filename()))
        << entry.path().filename();
    ++compared;
  }
  EXPECT_EQ(compared, 18u);  // 17 frames and the collection
}

/// The values of an appended, zlib-compressed array of `Stored` values (VTK's layout: UInt64
/// block count, block size, last block size, compressed sizes, then the blocks), as long doubles.
template <class Stored>
std::vector<long double> decoded(const std::string& file_text, const pugi::xml_node& array) {
  const std::size_t data = file_text.find("<AppendedData encoding=\"raw\">_");
  EXPECT_NE(data, std::string::npos);
  const char* at = file_text.data() + data + std::strlen("<AppendedData encoding=\"raw\">_") +
                   array.attribute("offset").as_ullong();
  std::uint64_t head[3];
  std::memcpy(head, at, sizeof head);
  const std::uint64_t blocks = head[0], block = head[1], last = head[2];
  std::vector<std::uint64_t> sizes(blocks);
  std::memcpy(sizes.data(), at + 24, 8 * blocks);
  const char* next = at + 24 + 8 * blocks;
  std::string raw;
  for (std::uint64_t b = 0; b < blocks; ++b) {
    uLongf size = (b + 1 == blocks && last != 0) ? last : block;
    std::string out(size, '\0');
    EXPECT_EQ(uncompress(reinterpret_cast<Bytef*>(out.data()), &size,
                         reinterpret_cast<const Bytef*>(next), sizes[b]),
              Z_OK);
    raw += out.substr(0, size);
    next += sizes[b];
  }
  std::vector<long double> values(raw.size() / sizeof(Stored));
  for (std::size_t i = 0; i < values.size(); ++i) {
    Stored v;
    std::memcpy(&v, raw.data() + i * sizeof(Stored), sizeof(Stored));
    values[i] = static_cast<long double>(v);
  }
  return values;
}

/// The values of an ASCII array, each read as a `Stored` (floats as floats: the file holds the
/// shortest text that reads back to the float, subnormals included).
template <class Stored>
std::vector<long double> ascii_values(const pugi::xml_node& array) {
  std::istringstream text(array.text().get());
  std::vector<long double> values;
  for (std::string word; text >> word;) {
    std::conditional_t<std::is_floating_point_v<Stored>, Stored, long long> v{};
    EXPECT_EQ(std::from_chars(word.data(), word.data() + word.size(), v).ec, std::errc()) << word;
    values.push_back(static_cast<long double>(v));
  }
  return values;
}

// The compressed series holds exactly the numbers of the ASCII one, array by array, frame by frame.
TEST(VtkSeries, CompressedFilesHoldTheSameArraysAsText) {
  const auto ascii_dir = temp_dir("series_ascii"), zlib_dir = temp_dir("series_zlib");
  Engine(fabric_with_vtk(ascii_dir, 12, -1, "ascii"), RunOptions(ascii_dir)).run();
  Engine(fabric_with_vtk(zlib_dir, 12, -1, "zlib"), RunOptions(zlib_dir)).run();
  std::size_t arrays = 0;
  for (long long f = 0; f <= 12; ++f) {
    pugi::xml_document text_doc, zlib_doc;
    ASSERT_TRUE(text_doc.load_file((ascii_dir / frame_file(f)).c_str()));
    const std::string zlib_text = bytes_of(zlib_dir / frame_file(f));
    // the XML before the appended data parses on its own
    const std::string xml = zlib_text.substr(0, zlib_text.find("<AppendedData")) + "</VTKFile>";
    ASSERT_TRUE(zlib_doc.load_string(xml.c_str()));
    const auto root = zlib_doc.child("VTKFile");
    EXPECT_STREQ(root.attribute("compressor").value(), "vtkZLibDataCompressor");
    EXPECT_STREQ(root.attribute("header_type").value(), "UInt64");
    const auto text_piece = text_doc.child("VTKFile").child("UnstructuredGrid").child("Piece");
    const auto zlib_piece = root.child("UnstructuredGrid").child("Piece");
    for (const char* group : {"PointData", "CellData", "Points", "Cells"}) {
      auto a = text_piece.child(group).child("DataArray");
      auto b = zlib_piece.child(group).child("DataArray");
      for (; a && b; a = a.next_sibling("DataArray"), b = b.next_sibling("DataArray")) {
        ASSERT_STREQ(b.attribute("format").value(), "appended");
        const std::string type = b.attribute("type").value();
        const auto values = type == "Float32" ? decoded<float>(zlib_text, b)
                            : type == "UInt8" ? decoded<std::uint8_t>(zlib_text, b)
                                              : decoded<std::int64_t>(zlib_text, b);
        const auto expected =
            type == "Float32" ? ascii_values<float>(a) : ascii_values<std::int64_t>(a);
        EXPECT_EQ(values, expected)
            << frame_file(f) << " " << group << " " << a.attribute("Name").value();
        ++arrays;
      }
      EXPECT_FALSE(a || b) << group << ": not the same arrays";
    }
  }
  // vertex_cell, cluster, component, the points, connectivity, offsets, types: 7 a frame at least
  EXPECT_GE(arrays, 13u * 7u);
}

/// The positions of an OBJ file's v lines, in order.
std::vector<glm::vec3> obj_positions(const fs::path& file) {
  std::ifstream in(file);
  std::vector<glm::vec3> out;
  for (std::string line; std::getline(in, line);) {
    std::istringstream words(line);
    std::string key;
    glm::vec3 p;
    if (words >> key && key == "v" && words >> p.x >> p.y >> p.z) out.push_back(p);
  }
  return out;
}

// core.ObjSequence, the plain OBJ writer, has the options of the other mesh exporters: Y-up
// positions (each (x, y, z) as (x, z, -y)) and a VTK series beside its frames.
TEST(VtkSeries, ObjSequenceWritesYUpAndASeries) {
  const fs::path dir = temp_dir("obj_sequence");
  const fs::path example(MORPHOMAP_TEST_FABRIC_DIR);
  nlohmann::json model = nlohmann::json::parse(std::ifstream(example / "model.json"));
  model["inputs"]["scene"] = (example / "scene.json").string();
  model["frames"]["last"] = 12;
  model["components"]["z_up"] = {{"type", "core.ObjSequence"}, {"params", {{"prefix", "z"}}}};
  model["components"]["y_up"] = {
      {"type", "core.ObjSequence"},
      {"params", {{"prefix", "y"}, {"up_axis", "y"}, {"vtk_series", true}}}};
  model["lines"]["export"].push_back("z_up");
  model["lines"]["export"].push_back("y_up");
  std::ofstream(dir / "model.json") << model.dump(2);
  const Model loaded = load_model(dir / "model.json", core_and_test_packs());
  Engine engine(loaded, RunOptions(dir));
  engine.run();

  for (const char* frame : {"0000", "0012"}) {
    const auto z = obj_positions(dir / ("z_" + std::string(frame) + ".obj"));
    const auto y = obj_positions(dir / ("y_" + std::string(frame) + ".obj"));
    ASSERT_EQ(y.size(), z.size()) << frame;
    ASSERT_FALSE(z.empty());
    for (std::size_t v = 0; v < z.size(); ++v)
      ASSERT_EQ(y[v], glm::vec3(z[v].x, z[v].z, -z[v].y)) << frame << ": vertex " << v;
  }
  pugi::xml_document pvd;
  ASSERT_TRUE(pvd.load_file((dir / "y.pvd").c_str()));
  const auto datasets = pvd.select_nodes("//DataSet");
  EXPECT_EQ(datasets.size(), 13u);
  // one point per vertex cell, as the OBJ has one v line per vertex cell
  const std::string vtu = bytes_of(dir / "y_0012.vtu");
  EXPECT_NE(vtu.find("NumberOfPoints=\"" +
                     std::to_string(obj_positions(dir / "y_0012.obj").size()) + "\""),
            std::string::npos);
}

}  // namespace
}  // namespace morphomap::host
