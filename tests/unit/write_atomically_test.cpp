// write_atomically: a file is the old one or the new one, never part of either, and no
// temporary is left beside it.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

#include "geometry_test_support.hpp"
#include "morphomap/io/write_atomically.hpp"

namespace fs = std::filesystem;
using morphomap::write_atomically;
using morphomap::write_atomically_via;
using morphomap::WriteError;

namespace {

std::string read(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::set<std::string> names_in(const fs::path& dir) {
  std::set<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.insert(e.path().filename().string());
  return names;
}

}  // namespace

TEST(WriteAtomically, ReplacesTheFileWhole) {
  morphomap::test::TempDir dir;
  const fs::path file = dir.file("a.txt");
  write_atomically(file, "first");
  write_atomically(file, std::string(100000, 'x'));
  EXPECT_EQ(read(file), std::string(100000, 'x'));
  EXPECT_EQ(names_in(dir.file("")), std::set<std::string>{"a.txt"});
}

TEST(WriteAtomically, AFailingWriterLeavesTheOldFileAndNoTemporary) {
  morphomap::test::TempDir dir;
  const fs::path file = dir.file("a.txt");
  write_atomically(file, "old");
  EXPECT_THROW(write_atomically(file,
                                [](std::ostream& out) {
                                  out << "half of the new";
                                  throw std::runtime_error("the writer failed");
                                }),
               std::runtime_error);
  EXPECT_EQ(read(file), "old");
  EXPECT_EQ(names_in(dir.file("")), std::set<std::string>{"a.txt"});
}

TEST(WriteAtomically, APathWriterKeepsTheExtensionLastAndMustMakeAFile) {
  morphomap::test::TempDir dir;
  const fs::path file = dir.file("mesh.obj");
  fs::path seen;
  write_atomically_via(file, [&](const fs::path& temporary) {
    seen = temporary;
    std::ofstream(temporary) << "v 0 0 0\n";
  });
  EXPECT_EQ(seen.extension(), ".obj");
  EXPECT_EQ(seen.parent_path(), file.parent_path());
  EXPECT_NE(seen, file);
  EXPECT_EQ(read(file), "v 0 0 0\n");
  EXPECT_THROW(write_atomically_via(dir.file("none.obj"), [](const fs::path&) {}), WriteError);
  EXPECT_FALSE(fs::exists(dir.file("none.obj")));
}

TEST(WriteAtomically, AMissingFolderIsAnErrorNamingTheFile) {
  morphomap::test::TempDir dir;
  const fs::path file = dir.file("no/such/folder/a.txt");
  try {
    write_atomically(file, "x");
    FAIL() << "expected WriteError";
  } catch (const WriteError& e) {
    EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
  }
}
