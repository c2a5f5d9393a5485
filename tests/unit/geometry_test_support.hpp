#pragma once
// Helpers shared by the geometry tests: a scratch directory per test, small file writers, counts,
// the importer's refusals.

#include <gtest/gtest.h>

#include <unistd.h>
#include <filesystem>
#include <fstream>
#include <string>

#include "morphomap/geometry/mesh_import.hpp"
#include "morphomap/topology/gmap.hpp"
#include "morphomap/topology/grid_builders.hpp"
#include "morphomap/topology/traversal.hpp"

namespace morphomap::test {

/// A fresh directory under the system temp dir, removed with its content at the end of the test.
class TempDir {
 public:
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = std::filesystem::temp_directory_path() /
            ("morphomap-" + std::string(info->test_suite_name()) + "-" + info->name() + "-" +
             std::to_string(::getpid()));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  std::filesystem::path file(const std::string& name) const { return path_ / name; }
  std::filesystem::path write(const std::string& name, const std::string& text) const {
    const auto p = file(name);
    std::ofstream(p, std::ios::binary) << text;
    return p;
  }

 private:
  std::filesystem::path path_;
};

/// How many darts of `m` are free at index `i`.
inline std::size_t free_darts(const GMap& m, unsigned i) {
  std::size_t n = 0;
  foreach_dart(m, [&](Dart d) { n += m.is_free(i, d) ? 1 : 0; });
  return n;
}

/// A dart of an edge sewn along alpha_2 whose two ends both lie at x (the first in dart order), or
/// kNoDart: the place to tear a strip of quads between two of them.
inline Dart sewn_dart_at_x(GMap& m, float x) {
  auto pos = m.attribute<glm::vec3>(kVertex, kPositionAttribute);
  Dart seam = kNoDart;
  foreach_dart(m, [&](Dart d) {
    if (seam == kNoDart && pos[d].x == x && pos[m.alpha(0, d)].x == x && !m.is_free(2, d)) seam = d;
  });
  return seam;
}

/// import_surface_mesh refuses `text`, written to `file` in `dir`, with MeshImportError naming the
/// file and containing `message`.
inline void expect_import_refused(const TempDir& dir, const std::string& file,
                                  const std::string& text, const std::string& message) {
  SCOPED_TRACE(text);
  try {
    import_surface_mesh(dir.write(file, text));
    ADD_FAILURE() << "accepted";
  } catch (const MeshImportError& e) {
    EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(file), std::string::npos) << e.what();
  }
}

}  // namespace morphomap::test
