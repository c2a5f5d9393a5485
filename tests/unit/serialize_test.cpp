// Save/load of G-maps: round trips keep everything (byte-identical re-save), and damaged input
// is refused with the byte offset and what was expected there.

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <algorithm>

#include <cstring>
#include <sstream>
#include <string>
#include <vector>

#include "geometry_test_support.hpp"
#include "morphomap/geometry/primitives.hpp"
#include "morphomap/topology/grid_builders.hpp"
#include "morphomap/topology/serialize.hpp"
#include "morphomap/topology/traversal.hpp"

namespace morphomap {
namespace {

using ::testing::HasSubstr;

std::string bytes_of(const GMap& m) {
  std::ostringstream out(std::ios::binary);
  GMapSerializer::save(m, out);
  return out.str();
}

GMap load_bytes(const std::string& bytes) {
  return GMapSerializer::load(std::as_bytes(std::span<const char>(bytes.data(), bytes.size())),
                              "test");
}

// A 2-map with a bit of history: attributes of several types on several levels, split cells
// (unsew), a removed component (free darts and free ids), a recycled dart.
GMap eventful_map() {
  GMap m = make_quad_grid(3, 2);
  auto pos = m.attribute<glm::vec3>(kVertex, kPositionAttribute);
  auto weight = m.add_attribute<float>(kFace, "weight", MergePolicy::average);
  auto tag = m.add_attribute<std::uint8_t>(kDartLevel, "tag");
  auto ids = m.add_attribute<std::int64_t>(kEdge, "id", MergePolicy::keep_second);
  auto colour = m.add_attribute<glm::vec4>(kFace, "color");
  auto precise = m.add_attribute<glm::dvec3>(kVertex, "precise");
  foreach_cell(m, kFace, [&](Dart f) {
    weight[f] = 0.5f + static_cast<float>(f);
    colour[f] = glm::vec4(0.1f * static_cast<float>(f % 7), 0.2f, 0.3f, 1.0f);
  });
  foreach_dart(m, [&](Dart d) { tag[d] = static_cast<std::uint8_t>(d * 7); });
  foreach_cell(m, kEdge, [&](Dart e) { ids[e] = -1000000000000LL + e; });
  foreach_cell(m, kVertex, [&](Dart v) { precise[v] = glm::dvec3(pos[v]) * 1.0000001; });
  // cut the grid along x = 1 (the right edges of quads (0, 0) and (0, 1)): the three vertices on
  // the cut split, the new cells receiving copies of the attribute values
  m.unsew(2, 2);
  m.unsew(2, 8 * 3 + 2);
  m.remove_connected_component(0);  // the left column: free darts and free cell ids
  m.add_dart();                     // recycles one of them
  m.remove_isolated_dart(m.add_dart());
  return m;
}

void expect_same_map(GMap& a, GMap& b) {
  ASSERT_EQ(a.dimension(), b.dimension());
  ASSERT_EQ(a.capacity(), b.capacity());
  EXPECT_EQ(a.dart_count(), b.dart_count());
  for (unsigned i = 0; i <= a.dimension(); ++i) {
    const auto x = a.alpha_array(i), y = b.alpha_array(i);
    EXPECT_TRUE(std::equal(x.begin(), x.end(), y.begin(), y.end())) << "alpha_" << i;
  }
  EXPECT_EQ(cell_counts(a), cell_counts(b));
  for (unsigned dim = 0; dim <= a.dimension(); ++dim) {
    EXPECT_EQ(a.has_cell_ids(dim), b.has_cell_ids(dim));
    EXPECT_EQ(a.cell_id_count(dim), b.cell_id_count(dim));
    EXPECT_EQ(a.cell_id_capacity(dim), b.cell_id_capacity(dim));
  }
}

TEST(Serialize, RoundTripKeepsEverything) {
  GMap m = eventful_map();
  ASSERT_TRUE(m.is_valid()) << m.validate().message;
  // the history is there: deleted darts waiting, vertex ids freed, cells split by the cut
  ASSERT_GT(m.capacity(), m.dart_count());
  ASSERT_LT(m.cell_id_count(kVertex), m.cell_id_capacity(kVertex));
  // what is left: quads x = 1, 2 (3 x 3 grid points) and the isolated recycled dart
  ASSERT_EQ(count_cells(m, kVertex), 3u * 3u + 1u);
  const std::string saved = bytes_of(m);
  GMap back = load_bytes(saved);
  ASSERT_TRUE(back.is_valid());
  expect_same_map(m, back);
  // values read through the public API, per dart
  auto p0 = m.attribute<glm::vec3>(kVertex, kPositionAttribute),
       p1 = back.attribute<glm::vec3>(kVertex, kPositionAttribute);
  auto w0 = m.attribute<float>(kFace, "weight"), w1 = back.attribute<float>(kFace, "weight");
  auto t0 = m.attribute<std::uint8_t>(kDartLevel, "tag"),
       t1 = back.attribute<std::uint8_t>(kDartLevel, "tag");
  auto i0 = m.attribute<std::int64_t>(kEdge, "id"), i1 = back.attribute<std::int64_t>(kEdge, "id");
  auto d0 = m.attribute<glm::dvec3>(kVertex, "precise"),
       d1 = back.attribute<glm::dvec3>(kVertex, "precise");
  foreach_dart(m, [&](Dart d) {
    EXPECT_EQ(p0[d], p1[d]);
    EXPECT_EQ(w0[d], w1[d]);
    EXPECT_EQ(t0[d], t1[d]);
    EXPECT_EQ(i0[d], i1[d]);
    EXPECT_EQ(d0[d], d1[d]);
  });
  EXPECT_EQ(back.attribute<float>(kFace, "weight").column().merge_policy(), MergePolicy::average);
  EXPECT_EQ(back.attribute<std::int64_t>(kEdge, "id").column().merge_policy(),
            MergePolicy::keep_second);
  EXPECT_EQ(bytes_of(back), saved);  // byte-identical re-save
  // the loaded map goes on like the original: same recycled darts, same splits
  EXPECT_EQ(back.add_dart(), m.add_dart());
  back.unsew(2, 10);
  m.unsew(2, 10);
  EXPECT_TRUE(back.is_valid());
  expect_same_map(m, back);
}

TEST(Serialize, VolumesAndCustomPoliciesRoundTrip) {
  TorusOptions t;
  t.major_segments = 5;
  GMap m = make_torus_volume(t);
  auto mass = m.add_attribute<double>(kVolume, "mass");
  mass.column().set_merge_function([](double& a, const double& b) { a += b; });
  m.add_attribute<std::uint32_t>(kFace, "group");
  m.add_attribute<glm::vec2>(kDartLevel, "uv");
  m.add_attribute<std::int32_t>(kEdge, "crease");
  const std::string saved = bytes_of(m);
  GMap back = load_bytes(saved);
  ASSERT_TRUE(back.is_valid());
  expect_same_map(m, back);
  EXPECT_EQ(back.attribute<double>(kVolume, "mass").column().merge_policy(), MergePolicy::custom);
  EXPECT_EQ(bytes_of(back), saved);
}

TEST(Serialize, FilesAreWrittenWhole) {
  test::TempDir dir;
  GMap m = eventful_map();
  save_gmap(m, dir.file("map.gmap"));
  const auto no_temporary = [&] {
    namespace fs = std::filesystem;
    return std::none_of(fs::directory_iterator(dir.file("")), fs::directory_iterator(),
                        [](const fs::directory_entry& e) {
                          return e.path().filename().string().find(".partial") != std::string::npos;
                        });
  };
  EXPECT_TRUE(no_temporary());
  GMap back = load_gmap(dir.file("map.gmap"));
  expect_same_map(m, back);
  // a refused save leaves nothing behind
  m.add_attribute<std::string>(kFace, "label");
  EXPECT_THROW(save_gmap(m, dir.file("other.gmap")), std::invalid_argument);
  EXPECT_FALSE(std::filesystem::exists(dir.file("other.gmap")));
  EXPECT_TRUE(no_temporary());
}

TEST(Serialize, NonSerializableColumnsAreRefusedByName) {
  GMap m = make_quad_grid(1, 1);
  m.add_attribute<std::string>(kFace, "label");
  try {
    bytes_of(m);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(std::string(e.what()), HasSubstr("attribute 'label' on 2-cells"));
    EXPECT_THAT(std::string(e.what()), HasSubstr("not trivially copyable"));
  }
  struct Pod {
    int a;
  };
  GMap n = make_quad_grid(1, 1);
  n.add_attribute<Pod>(kVertex, "pod");
  try {
    bytes_of(n);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(std::string(e.what()), HasSubstr("attribute 'pod' on 0-cells"));
    EXPECT_THAT(std::string(e.what()), HasSubstr("the loader knows only the types float, double"));
  }
}

std::uint64_t load_error_offset(const std::string& bytes, std::string* message) {
  try {
    load_bytes(bytes);
  } catch (const SerializationError& e) {
    *message = e.what();
    return e.offset();
  }
  *message = "<loaded>";
  return ~std::uint64_t{0};
}

TEST(Serialize, EveryTruncationIsReported) {
  GMap m = make_quad_grid(2, 1);
  m.add_attribute<float>(kFace, "weight");
  const std::string saved = bytes_of(m);
  for (std::size_t n = 0; n < saved.size(); ++n) {
    std::string message;
    const std::uint64_t at = load_error_offset(saved.substr(0, n), &message);
    ASSERT_THAT(message, HasSubstr("truncated")) << "prefix of " << n << " bytes";
    ASSERT_LE(at, n);
    ASSERT_THAT(message, HasSubstr("byte " + std::to_string(at) + ": "));
  }
}

TEST(Serialize, DamagedHeadersAreNamed) {
  GMap m = make_quad_grid(1, 1);
  const std::string saved = bytes_of(m);
  std::string message;

  std::string magic = saved;
  magic[0] = 'X';
  EXPECT_EQ(load_error_offset(magic, &message), 0u);
  EXPECT_THAT(message, HasSubstr("expected the magic 'MORPHOGM', found 'XORPHOGM'"));

  std::string version = saved;
  version[8] = 7;  // little-endian u32 at byte 8
  EXPECT_EQ(load_error_offset(version, &message), 8u);
  EXPECT_THAT(message,
              HasSubstr("format version 7 is not supported; this build reads versions 1 to 2"));

  std::string trailing = saved + "x";
  EXPECT_EQ(load_error_offset(trailing, &message), saved.size());
  EXPECT_THAT(message, HasSubstr("unexpected data after the end"));
}

TEST(Serialize, MaterialNamesRoundTripAndVersionOneFilesLoad) {
  GMap m = make_quad_grid(2, 1);
  auto material = m.add_attribute<std::uint32_t>(kDartLevel, "material");
  material[0] = m.material_value("cloth");
  material[1] = m.material_value("torn edge");
  m.set_material_library("/tmp/cloth.mtl");
  const GMap loaded = load_bytes(bytes_of(m));
  ASSERT_EQ(loaded.material_names().size(), 2u);
  EXPECT_EQ(loaded.material_names()[0], "cloth");
  EXPECT_EQ(loaded.material_names()[1], "torn edge");
  EXPECT_EQ(loaded.material_library(), "/tmp/cloth.mtl");

  // a version-1 file is a version-2 file without the material section at its end
  GMap plain = make_quad_grid(2, 1);
  std::string old = bytes_of(plain);
  const std::size_t section = 4 + 4;  // no names, an empty library
  old.resize(old.size() - section);
  old[8] = 1;
  const GMap from_old = load_bytes(old);
  EXPECT_TRUE(from_old.material_names().empty());
  EXPECT_EQ(from_old.dart_count(), plain.dart_count());
}

TEST(Serialize, UnknownAttributeTypeIsNamedWithItsOffset) {
  GMap m = make_quad_grid(1, 1);
  m.add_attribute<float>(kFace, "weight");
  std::string bytes = bytes_of(m);
  const std::size_t at = bytes.find("float");
  ASSERT_NE(at, std::string::npos);
  bytes[at + 3] = '@';  // "flo@t", same length
  std::string message;
  EXPECT_EQ(load_error_offset(bytes, &message), at - 4);  // the string starts with its length
  EXPECT_THAT(message, HasSubstr("attribute 'weight' on the 2-cells has the unknown type 'flo@t'"));
  EXPECT_THAT(
      message,
      HasSubstr(
          "expected one of float, double, int32, uint32, int64, uint8, vec2, vec3, vec4, dvec3"));
}

TEST(Serialize, CorruptInvolutionsAreRefused) {
  GMap m = make_quad_grid(1, 1);  // 8 darts
  const std::string saved = bytes_of(m);
  const std::size_t alpha1 = 32 + 8 * 4;  // header, then alpha_0 of 8 darts
  std::string message;

  std::string out_of_range = saved;
  const std::uint32_t big = 50;
  std::memcpy(out_of_range.data() + alpha1 + 3 * 4, &big, 4);
  EXPECT_EQ(load_error_offset(out_of_range, &message), alpha1 + 12);
  EXPECT_THAT(message, HasSubstr("alpha_1(3) = 50: expected a dart below the capacity 8"));

  std::string broken = saved;
  const std::uint32_t self = 3;  // dart 3 free for alpha_1 while its partner still points at it
  std::memcpy(broken.data() + alpha1 + 3 * 4, &self, 4);
  load_error_offset(broken, &message);
  EXPECT_THAT(message, HasSubstr("not a valid G-map (involution)"));
}

}  // namespace
}  // namespace morphomap
