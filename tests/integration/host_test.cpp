#include <algorithm>
#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "morphomap/host/engine.hpp"
#include "morphomap/host/model.hpp"
#include "morphomap/host/pack_registry.hpp"
#include "morphomap/topology/traversal.hpp"

namespace morphomap::host {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;

fs::path temp_dir(const std::string& name) {
  const auto dir = fs::temp_directory_path() /
                   ("morphomap_host_test_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

PackRegistry core_packs() {
  PackRegistry r;
  r.add_directory(MORPHOMAP_TEST_PACK_DIR);
  return r;
}

fs::path write_model(const fs::path& dir, const std::string& text) {
  const auto file = dir / "model.json";
  std::ofstream(file) << text;
  return file;
}

TEST(PackRegistry, LoadsTheCorePack) {
  const auto packs = core_packs();
  ASSERT_NE(packs.find_pack("core"), nullptr) << ::testing::PrintToString(packs.diagnostics());
  std::string why;
  EXPECT_NE(packs.resolve("core.QuadGrid", &why).entry, nullptr) << why;
  EXPECT_EQ(packs.resolve("core.NoSuchThing", &why).entry, nullptr);
  EXPECT_THAT(why, HasSubstr("has no component 'NoSuchThing'"));
  EXPECT_EQ(packs.resolve("nopack.X", &why).entry, nullptr);
  EXPECT_THAT(why, HasSubstr("pack 'nopack' is not on the plugin path"));
}

TEST(PackRegistry, RefusesAnotherAbiAndSkipsFilesThatAreNotPacks) {
  const auto dir = temp_dir("bad_packs");
  fs::copy(MORPHOMAP_TEST_BAD_PACK_DIR, dir, fs::copy_options::recursive);
  std::ofstream(dir / "corrupt.so") << "this is not an ELF file";
  PackRegistry r;
  r.add_directory(dir);
  EXPECT_EQ(r.packs().size(), 1u);  // only the built-in flow pack
  EXPECT_TRUE(r.packs().count("flow"));
  const auto& d = r.diagnostics();
  ASSERT_EQ(d.size(), 3u) << ::testing::PrintToString(d);
  const std::string all = d[0] + "\n" + d[1] + "\n" + d[2];
  // one line naming the pack, the file, both versions and what to do
  EXPECT_THAT(all, HasSubstr("pack 'wrongabi'"));
  EXPECT_THAT(all, HasSubstr("ABI " + std::to_string(kAbiVersion + 1) + " (SDK 9.9.9)"));
  EXPECT_THAT(all, HasSubstr("this host has ABI " + std::to_string(kAbiVersion)));
  EXPECT_THAT(all, HasSubstr("rebuild the pack"));
  EXPECT_THAT(all, HasSubstr("not a MorphoMap pack"));
  EXPECT_THAT(all, HasSubstr("corrupt.so: cannot be loaded"));
  for (const auto& line : d) EXPECT_EQ(line.find('\n'), std::string::npos);
}

// STAMP_ABI, the documented way for a pack author to see the refusal: the host names the pack,
// the stamped ABI and its own, and skips it.
TEST(PackRegistry, APackStampedForAnotherAbiIsRefusedWithBothVersions) {
  PackRegistry r;
  r.add_directory(MORPHOMAP_TEST_STAMPED_PACK_DIR);
  EXPECT_EQ(r.find_pack("stampedabi"), nullptr);
  ASSERT_EQ(r.diagnostics().size(), 1u);
  const std::string& d = r.diagnostics()[0];
  EXPECT_THAT(d, HasSubstr("pack 'stampedabi'"));
  EXPECT_THAT(d, HasSubstr("was built for MorphoMap ABI 999"));
  EXPECT_THAT(d, HasSubstr("this host has ABI " + std::to_string(kAbiVersion)));
}

// A model needing a pack whose file was refused says why it was refused, not that it is missing:
// with --quiet, that line is all one sees of the refusal.
TEST(Model, APackRefusedForItsAbiIsReportedWithTheRefusal) {
  PackRegistry r = core_packs();
  r.add_directory(MORPHOMAP_TEST_BAD_PACK_DIR);
  const auto dir = temp_dir("refused_pack");
  const auto file = write_model(dir, R"({
    "morphomap": 1, "packs": ["core", "wrongabi"],
    "components": { "x": { "type": "wrongabi.Anything" } }, "lines": {}
  })");
  try {
    load_model(file, r);
    FAIL() << "the model should have been refused";
  } catch (const ModelError& e) {
    auto by_pointer = e.by_pointer();
    for (const char* ptr : {"/packs/1", "/components/x/type"}) {
      EXPECT_THAT(by_pointer[ptr], HasSubstr("pack 'wrongabi' was found on the plugin path but not "
                                             "loaded: pack 'wrongabi' ("))
          << ptr;
      EXPECT_THAT(by_pointer[ptr], HasSubstr("was built for MorphoMap ABI " +
                                             std::to_string(kAbiVersion + 1) + " (SDK 9.9.9)"));
      EXPECT_THAT(by_pointer[ptr], HasSubstr("rebuild the pack against this SDK"));
      EXPECT_THAT(by_pointer[ptr], Not(HasSubstr("not on the plugin path")));
      EXPECT_THAT(by_pointer[ptr], Not(HasSubstr("skipped")));
    }
  }
}

TEST(PackRegistry, ACompilerTagMismatchSaysWhichPartDiffers) {
  EXPECT_EQ(compiler_tag_mismatch(kCompilerTag, kCompilerTag), "");
#if defined(__GNUC__) && !defined(__clang__)
  EXPECT_THAT(kCompilerTag, ::testing::StartsWith("gcc-" + std::to_string(__GNUC__) + "/"));
#endif
  const std::string std17 =
      compiler_tag_mismatch("gcc-12/libstdc++-12/c++201703L", "gcc-12/libstdc++-12/c++202002L");
  EXPECT_THAT(std17, HasSubstr("another C++ standard, C++17, this host for C++20"));
  EXPECT_THAT(std17, HasSubstr("rebuild the pack with -std=c++20"));
  EXPECT_THAT(std17, HasSubstr("set(CMAKE_CXX_STANDARD 20)"));
  EXPECT_THAT(std17, Not(HasSubstr("compiler")));
  const std::string clang =
      compiler_tag_mismatch("clang-16/libstdc++-12/c++202002L", "gcc-12/libstdc++-12/c++202002L");
  EXPECT_THAT(clang, HasSubstr("was built with clang-16/libstdc++-12/c++202002L, this host with "
                               "gcc-12/libstdc++-12/c++202002L"));
  EXPECT_THAT(clang, HasSubstr("rebuild the pack with the host's compiler, gcc-12"));
  EXPECT_THAT(
      compiler_tag_mismatch("gcc-12/libstdc++-12/c++201709L", "gcc-12/libstdc++-12/c++202002L"),
      HasSubstr("C++20"));
}

TEST(PackRegistry, ADuplicatePackNameIsSkipped) {
  PackRegistry r;
  r.add_directory(MORPHOMAP_TEST_PACK_DIR);
  const auto before = r.packs().size();
  const auto dir = temp_dir("dup");
  fs::copy_file(fs::path(MORPHOMAP_TEST_PACK_DIR) / "morphomap_pack_core.so",
                dir / "morphomap_pack_core_copy.so");
  r.add_directory(dir);
  EXPECT_EQ(r.packs().size(), before);  // the copy of core is not loaded
  ASSERT_FALSE(r.diagnostics().empty());
  EXPECT_THAT(r.diagnostics().back(), HasSubstr("duplicates the one already loaded"));
}

// The studio's component editor loads each build of a pack as a new version.
fs::path testpack_file() {
  return fs::path(MORPHOMAP_TEST_TEST_PACK_DIR) / "morphomap_pack_testpack.so";
}

TEST(PackRegistry, ANewVersionOfAPackIsRefusedUnlessItMayReplaceTheLoadedOne) {
  PackRegistry r;
  ASSERT_TRUE(r.add_file(testpack_file())) << ::testing::PrintToString(r.diagnostics());
  const LoadedPack* before = r.find_pack("testpack");
  try {
    r.load_new_version(testpack_file(), [](const LoadedPack&) { return false; });
    FAIL() << "a second testpack was loaded over the first";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("has the name of the one loaded from"));
    EXPECT_THAT(e.what(), HasSubstr("give the new pack another name"));
  }
  EXPECT_EQ(r.find_pack("testpack"), before);  // nothing changed
}

TEST(PackRegistry, ANewVersionIsMappedAnewAndModelsMadeBeforeKeepTheOldOne) {
  PackRegistry r;
  ASSERT_TRUE(r.add_file(testpack_file()));
  std::string why;
  const ResolvedComponent old = r.resolve("testpack.Counter", &why);
  ASSERT_NE(old.entry, nullptr) << why;
  const PackHeader* old_header = old.pack->header;
  EXPECT_EQ(r.load_new_version(testpack_file(), [](const LoadedPack&) { return true; }),
            "testpack");
  const LoadedPack* now = r.find_pack("testpack");
  ASSERT_NE(now, nullptr);
  // the same file loaded again is another mapping (the loader would hand back the old one for
  // the same path), so a rebuilt library's code is the new code
  EXPECT_NE(now->header, old_header);
  EXPECT_EQ(now->file, testpack_file());
  // what was resolved before still works: its library stays mapped while it is held
  EXPECT_EQ(old.pack->header, old_header);
  EXPECT_EQ(std::string(old.entry->spec.name), "Counter");
  EXPECT_NE(r.resolve("testpack.Counter", &why).entry, old.entry);
}

TEST(PackRegistry, ANewVersionRefusedForItsAbiChangesNothing) {
  PackRegistry r;
  ASSERT_TRUE(r.add_file(testpack_file()));
  const auto count = r.packs().size();
  try {
    r.load_new_version(fs::path(MORPHOMAP_TEST_BAD_PACK_DIR) / "morphomap_test_pack_wrong_abi.so",
                       [](const LoadedPack&) { return true; });
    FAIL() << "a pack of another ABI was loaded";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("pack 'wrongabi'"));
    EXPECT_THAT(e.what(), HasSubstr("rebuild the pack"));
  }
  EXPECT_EQ(r.packs().size(), count);
  EXPECT_EQ(r.find_pack("wrongabi"), nullptr);
}

TEST(PackRegistry, ANewVersionWithAMissingSymbolIsRefusedWithTheLoadersMessage) {
  PackRegistry r;
  ASSERT_TRUE(r.add_file(testpack_file()));
  const LoadedPack* before = r.find_pack("testpack");
  try {
    r.load_new_version(MORPHOMAP_TEST_UNRESOLVED_PACK, [](const LoadedPack&) { return true; });
    FAIL() << "a library with an unresolved symbol was loaded";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("cannot be loaded"));
    EXPECT_THAT(e.what(), HasSubstr("morphomap_test_symbol_defined_nowhere"));  // the loader's
    EXPECT_THAT(e.what(), HasSubstr("morphomap_test_unresolved_pack.so"));
  }
  EXPECT_EQ(r.find_pack("testpack"), before);
}

TEST(Model, ReportsEveryProblemWithItsPointer) {
  const auto dir = temp_dir("bad_model");
  const auto file = write_model(dir, R"({
    "morphomap": 1, "packs": ["core", "ghost"],
    "components": {
      "grid": { "type": "core.QuadGrid", "params": { "width": "wide", "height": -3, "colour": 1 } },
      "what": { "type": "core.Nothing" }
    },
    "lines": { "initial_geometry": ["grid", "missing"] }
  })");
  try {
    load_model(file, core_packs());
    FAIL() << "the model should have been refused";
  } catch (const ModelError& e) {
    auto by_pointer = e.by_pointer();
    EXPECT_THAT(by_pointer["/packs/1"], HasSubstr("pack 'ghost'"));
    EXPECT_THAT(by_pointer["/components/grid/params/width"],
                HasSubstr("expects int, got a string"));
    EXPECT_THAT(by_pointer["/components/grid/params/height"], HasSubstr("outside its range"));
    EXPECT_THAT(by_pointer["/components/grid/params/colour"], HasSubstr("no parameter 'colour'"));
    EXPECT_THAT(by_pointer["/components/what/type"], HasSubstr("no component 'Nothing'"));
    EXPECT_THAT(by_pointer["/lines/initial_geometry/1"],
                HasSubstr("no component instance 'missing'"));
    EXPECT_EQ(e.diagnostics().size(), 6u);
  }
}

TEST(Model, RefusesAnotherSchemaVersionByName) {
  const auto dir = temp_dir("version");
  const auto file =
      write_model(dir, R"({"morphomap": 7, "packs": [], "components": {}, "lines": {}})");
  try {
    load_model(file, core_packs());
    FAIL();
  } catch (const ModelError& e) {
    ASSERT_EQ(e.diagnostics().size(), 1u);
    EXPECT_EQ(e.diagnostics()[0].pointer, "/morphomap");
    EXPECT_THAT(e.diagnostics()[0].message, HasSubstr("schema version 7"));
  }
}

// The smoke model tears 2 edges a frame from frame 2 along a 24-quad row, starting at the border.
// A tear of k edges splits k vertices of the line in two (the border vertex and the k - 1 between
// torn edges; the tip, still held by its untorn edge, stays whole) until the tear reaches the
// other border, whose vertex splits too; then the cloth is in two pieces.
TEST(Engine, SmokeModelTearsAsItSays) {
  const auto packs = core_packs();
  const Model model = load_model(MORPHOMAP_TEST_SMOKE_MODEL, packs);
  const auto out = temp_dir("smoke");
  Engine engine(model, {out, nullptr});
  const std::size_t grid_vertices = 25 * 13;
  while (engine.step()) {
    const auto& r = engine.records().back();
    const long long torn = std::clamp<long long>(2 * (r.frame - 2 + 1), 0, 24);
    ASSERT_TRUE(engine.state().gmap->is_valid());
    EXPECT_EQ(r.darts, 8u * 24 * 12);
    EXPECT_EQ(r.cells[0], grid_vertices + static_cast<std::size_t>(torn) + (torn == 24 ? 1 : 0))
        << "frame " << r.frame;
    EXPECT_EQ(r.cells[3], torn == 24 ? 2u : 1u) << "frame " << r.frame;
  }
  engine.write_run_report("ok");
  EXPECT_EQ(engine.records().size(), 16u);
  EXPECT_TRUE(fs::exists(out / "run.json"));
  for (int f = 0; f <= 15; ++f) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%04d.obj", f);
    EXPECT_TRUE(fs::exists(out / name)) << name;
  }
  EXPECT_TRUE(std::none_of(
      fs::directory_iterator(out), fs::directory_iterator(), [](const fs::directory_entry& e) {
        return e.path().filename().string().find(".partial") != std::string::npos;
      }));
}

TEST(Engine, AFailingComponentNamesTheFrameAndTheInstance) {
  const auto dir = temp_dir("failing");
  // the tear row is outside the grid: TearRow throws at its first frame
  const auto file = write_model(dir, R"({
    "morphomap": 1, "packs": ["core"], "frames": {"first": 0, "last": 5},
    "components": {
      "grid": { "type": "core.QuadGrid", "params": { "width": 4, "height": 4 } },
      "tear": { "type": "core.TearRow", "params": { "row": 9, "grid_width": 4, "start_frame": 3 } }
    },
    "lines": { "initial_geometry": ["grid"], "modification": ["tear"] }
  })");
  const auto packs = core_packs();
  const Model model = load_model(file, packs);
  Engine engine(model, {dir / "out", nullptr});
  try {
    engine.run();
    FAIL();
  } catch (const RunError& e) {
    EXPECT_EQ(e.frame(), 3);
    EXPECT_EQ(e.instance(), "tear");
    EXPECT_THAT(e.what(), HasSubstr("frame 3"));
    EXPECT_THAT(e.what(), HasSubstr("component 'tear' (core.TearRow)"));
  }
  EXPECT_EQ(engine.records().size(), 3u);  // frames 0..2 ran whole
  std::ifstream report(dir / "out" / "run.json");
  std::stringstream text;
  text << report.rdbuf();
  EXPECT_THAT(text.str(), HasSubstr("\"status\": \"failed\""));
}

TEST(Engine, CheckModeRunsValidationAfterEveryModifierAndCountsEvents) {
  const auto packs = core_packs();
  const Model model = load_model(MORPHOMAP_TEST_SMOKE_MODEL, packs);
  const auto out = temp_dir("check");
  RunOptions o{out, nullptr};
  o.check = true;
  Engine engine(model, o);
  engine.run();
  std::uint64_t unsews = 0;
  for (const auto& r : engine.records()) unsews += r.events.unsews;
  EXPECT_EQ(unsews, 24u);  // the whole row, two edges a frame
  EXPECT_EQ(engine.records()[2].events.unsews, 2u);
  EXPECT_EQ(engine.records()[0].events.unsews, 0u);
}

}  // namespace
}  // namespace morphomap::host
