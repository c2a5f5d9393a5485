// examples/own_mesh end to end (issue 18): Blender's own OBJ (with UVs) and PC2 of that mesh run
// through the model, tear, and every face comes back with the texture coordinates it had, on
// both lips; a cache of another mesh (another point count) or of the mesh moved is refused as bad
// input data (exit 3) with what differs.
#include <cstring>
#include <map>
#include <set>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_test_support.hpp"
#include "morphomap/geometry/mesh_import.hpp"

namespace {

using namespace cli_test;
using ::testing::HasSubstr;

const fs::path kExample = fs::path(MORPHOMAP_TEST_EXAMPLES_DIR) / "own_mesh";

/// Per face, its corners' texture coordinates as text, sorted (a face's UVs whatever its start).
std::multiset<std::string> face_uvs(const fs::path& obj) {
  std::vector<std::string> vt;
  std::multiset<std::string> faces;
  std::ifstream in(obj);
  for (std::string line; std::getline(in, line);) {
    std::istringstream s(line);
    std::string key;
    s >> key;
    if (key == "vt") {
      std::string u, v;
      s >> u >> v;
      vt.push_back(std::to_string(std::stod(u)) + "," + std::to_string(std::stod(v)));
    } else if (key == "f") {
      std::vector<std::string> corners;
      for (std::string c; s >> c;) {
        const auto slash = c.find('/');
        const auto second = c.find('/', slash + 1);
        corners.push_back(vt.at(std::stoul(c.substr(slash + 1, second - slash - 1)) - 1));
      }
      std::sort(corners.begin(), corners.end());
      std::string key_text;
      for (const auto& c : corners) key_text += c + " ";
      faces.insert(key_text);
    }
  }
  return faces;
}

std::size_t count_lines(const fs::path& obj, const std::string& prefix) {
  std::ifstream in(obj);
  std::size_t n = 0;
  for (std::string line; std::getline(in, line);) n += line.rfind(prefix, 0) == 0;
  return n;
}

/// The example's PC2 with its points changed: `keep` points per frame, each moved by `offset`.
void write_changed_pc2(const fs::path& out, std::uint32_t keep, float offset) {
  // size + read: g++ 12 warns (falsely) on istreambuf_iterator at -O3
  const fs::path source = kExample / "cloth.pc2";
  std::string bytes(fs::file_size(source), '\0');
  std::ifstream(source, std::ios::binary)
      .read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  std::int32_t points = 0, samples = 0;
  std::memcpy(&points, bytes.data() + 16, 4);
  std::memcpy(&samples, bytes.data() + 28, 4);
  std::string changed = bytes.substr(0, 32);
  const std::int32_t kept = static_cast<std::int32_t>(keep);
  std::memcpy(changed.data() + 16, &kept, 4);
  for (std::int32_t f = 0; f < samples; ++f)
    for (std::uint32_t p = 0; p < keep; ++p) {
      float xyz[3];
      std::memcpy(xyz, bytes.data() + 32 + (std::size_t(f) * points + p) * 12, 12);
      xyz[0] += offset;
      changed.append(reinterpret_cast<const char*>(xyz), 12);
    }
  std::ofstream(out, std::ios::binary) << changed;
}

TEST(OwnMesh, TearsAndEveryFaceKeepsItsUVsOnBothLips) {
  const auto dir = temp_dir("own_mesh");
  const auto r = run_morphomap(
      {"run", (kExample / "model.json").string(), "--quiet", "--out", (dir / "out").string()}, dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const fs::path source = kExample / "cloth.obj", last = dir / "out" / "cloth_0039.obj";
  ASSERT_TRUE(fs::exists(last));
  // torn: vertices that a tear split are written once per lip
  EXPECT_GT(count_lines(last, "v "), count_lines(source, "v "));
  EXPECT_EQ(count_lines(last, "f "), count_lines(source, "f "));
  EXPECT_EQ(face_uvs(last), face_uvs(source)) << "every face keeps the UVs of its corners";
  // the cloth's material, and the faces along the tear their own (exposed_material "torn")
  const std::string obj = read_text(last), mtl = read_text(dir / "out" / "cloth_0039.mtl");
  EXPECT_NE(obj.find("mtllib cloth_0039.mtl\n"), std::string::npos);
  EXPECT_NE(obj.find("usemtl Cloth\n"), std::string::npos);
  EXPECT_NE(obj.find("usemtl torn\n"), std::string::npos);
  EXPECT_NE(mtl.find("newmtl Cloth\n"), std::string::npos);
  EXPECT_NE(mtl.find("map_Kd " + (kExample / "cloth_uv.png").lexically_normal().string() + "\n"),
            std::string::npos)
      << mtl;
  EXPECT_NE(mtl.find("newmtl torn\n"), std::string::npos);
  const morphomap::PolygonSoup frame0 =
      morphomap::read_polygon_soup(dir / "out" / "cloth_0000.obj");
  ASSERT_EQ(frame0.material_names.size(), 1u) << "nothing is torn at frame 0";
  EXPECT_EQ(frame0.material_names[0], "Cloth");
  // Blender's PC2 starts at its frame 1 (at 24 frames a second): run.json says where frame 0 is
  const auto report = nlohmann::json::parse(read_text(dir / "out" / "run.json"));
  EXPECT_EQ(report["motion"]["start_frame"], 1);
  EXPECT_EQ(report["motion"]["frame_rate"], 24.0);
}

TEST(OwnMesh, ACacheOfAnotherMeshIsRefusedNamingBothCounts) {
  const auto dir = temp_dir("own_mesh_count");
  write_changed_pc2(dir / "other.pc2", 300, 0.0f);
  const auto r = run_morphomap(
      {"run", (kExample / "model.json").string(), "--input",
       "motion=" + (dir / "other.pc2").string(), "--quiet", "--out", (dir / "out").string()},
      dir);
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_THAT(r.err, HasSubstr("the motion has 300 points per frame and the mesh 324 vertices"));
  EXPECT_THAT(r.err, HasSubstr("component 'assoc'"));
}

// The first mistake: Blender's plane is centred on the origin, core.QuadGrid starts there.
TEST(OwnMesh, AGridBuiltAwayFromTheCacheIsRefusedByItsZonesUnlessAllowed) {
  const auto dir = temp_dir("own_mesh_grid");
  const fs::path grid_model =
      fs::path(MORPHOMAP_TEST_EXAMPLES_DIR) / "fine_tear" / "cache.model.json";
  std::vector<std::string> run = {"run",
                                  grid_model.string(),
                                  "--input",
                                  "motion=" + (kExample / "cloth.pc2").string(),
                                  "--quiet",
                                  "--out",
                                  (dir / "out").string()};
  const auto r = run_morphomap(run, dir);
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_THAT(r.err, HasSubstr("component 'zones'"));
  EXPECT_THAT(r.err, HasSubstr("is not over the map at rest: map box (0, 0, 0) .. (1.6, 1.6, 0)"));
  EXPECT_THAT(r.err, HasSubstr("allow_offset"));
  run.insert(run.end(), {"--set", "zones.allow_offset=true", "--frames", "0:2"});
  const auto allowed = run_morphomap(run, dir);
  EXPECT_EQ(allowed.exit_code, 0) << allowed.err;
}

TEST(OwnMesh, ACacheOfTheMeshMovedIsRefusedUnlessAllowed) {
  const auto dir = temp_dir("own_mesh_offset");
  write_changed_pc2(dir / "moved.pc2", 324, 2.0f);
  const std::vector<std::string> run = {"run",
                                        (kExample / "model.json").string(),
                                        "--input",
                                        "motion=" + (dir / "moved.pc2").string(),
                                        "--quiet",
                                        "--out",
                                        (dir / "out").string()};
  const auto r = run_morphomap(run, dir);
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_THAT(r.err, HasSubstr("is not the mesh at rest: mesh box"));
  EXPECT_THAT(r.err, HasSubstr("centres apart by (2, 0, 0)"));
  EXPECT_THAT(r.err, HasSubstr("allow_offset"));
  auto allowed = run;
  allowed.insert(allowed.end(), {"--set", "assoc.allow_offset=true"});
  EXPECT_EQ(run_morphomap(allowed, dir).exit_code, 0);
}

TEST(OwnMesh, MotionInfoWithTheMeshSaysHowItsEdgesStretch) {
  const auto dir = temp_dir("own_mesh_info");
  const auto r = run_morphomap({"motion", "info", (kExample / "cloth.pc2").string(), "--mesh",
                                (kExample / "cloth.obj").string(), "--json"},
                               dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out)["edge_stretch"];
  EXPECT_EQ(j["vertices"], 324);
  EXPECT_EQ(j["edges"], 2 * 17 * 18);  // a grid of 17 x 17 quads
  ASSERT_EQ(j["per_frame"].size(), 40u);
  EXPECT_EQ(j["per_frame"][0], nlohmann::json::array({1.0, 1.0}));  // frame 0 is the rest
  for (const auto& f : j["per_frame"]) EXPECT_GE(f[0].get<double>(), f[1].get<double>());
  const auto& t = j["suggested_threshold"];
  EXPECT_LE(t["min"].get<double>(), t["max"].get<double>());
  EXPECT_EQ(t["max"], j["per_frame"][t["frame"].get<std::size_t>()][0]);
  write_changed_pc2(dir / "other.pc2", 300, 0.0f);
  const auto other = run_morphomap(
      {"motion", "info", (dir / "other.pc2").string(), "--mesh", (kExample / "cloth.obj").string()},
      dir);
  EXPECT_EQ(other.exit_code, 3);
  EXPECT_THAT(other.err, HasSubstr("300 points per frame"));
  EXPECT_THAT(other.err, HasSubstr("324 vertices"));
}

}  // namespace
