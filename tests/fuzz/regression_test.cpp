// The fuzz targets in the ordinary build (g++, no fuzzer): every seed of
// tests/fuzz/corpus/<target>/ and every kept finding of tests/fuzz/regressions/<target>/ goes
// through the same target function libFuzzer calls. A regression input is named for the verdict it
// must get now that its bug is fixed (NAME.refused: the documented error with a message;
// NAME.accepted: a value that passes its own validation); a seed may get either, but never breaks
// the contract.
#include <algorithm>
#include <fstream>
#include <iostream>
#include <iterator>
#include <sstream>
#include <typeinfo>

#include <gtest/gtest.h>

#include "fuzz_target.hpp"

namespace morphomap::fuzz {
namespace {

namespace fs = std::filesystem;

const fs::path kFuzzDir = MORPHOMAP_FUZZ_DIR;

std::vector<std::string> target_names() {
  std::vector<std::string> names;
  std::stringstream list(MORPHOMAP_FUZZ_TARGET_NAMES);
  for (std::string name; std::getline(list, name, ',');) names.push_back(name);
  return names;
}

std::vector<std::uint8_t> read_bytes(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::vector<fs::path> files_in(const fs::path& dir) {
  std::vector<fs::path> files;
  if (fs::is_directory(dir))
    for (const auto& e : fs::directory_iterator(dir))
      if (e.is_regular_file()) files.push_back(e.path());
  std::sort(files.begin(), files.end());
  return files;
}

/// The target's verdict, or what broke the contract ("" when nothing did).
std::string run(const std::string& target, const fs::path& file, Verdict& verdict) {
  const auto bytes = read_bytes(file);
  try {
    verdict = targets().at(target)(Bytes(bytes.data(), bytes.size()));
    return {};
  } catch (const ContractBroken& e) {
    return std::string("contract broken: ") + e.what();
  } catch (const std::exception& e) {
    return std::string("undocumented exception ") + typeid(e).name() + ": " + e.what();
  }
}

TEST(FuzzTargets, EveryTargetIsRegisteredWithASeedCorpusAndNoFolderIsAnOrphan) {
  const auto names = target_names();
  for (const auto& name : names) {
    EXPECT_TRUE(targets().count(name)) << name << " is not registered by its source";
    EXPECT_FALSE(files_in(kFuzzDir / "corpus" / name).empty()) << name << " has no seed";
  }
  for (const char* kind : {"corpus", "regressions"})
    for (const auto& e : fs::directory_iterator(kFuzzDir / kind))
      EXPECT_NE(std::find(names.begin(), names.end(), e.path().filename().string()), names.end())
          << e.path() << " belongs to no fuzz target";
}

TEST(FuzzTargets, EverySeedKeepsTheContract) {
  for (const auto& name : target_names()) {
    std::size_t seeds = 0, accepted = 0;
    for (const auto& file : files_in(kFuzzDir / "corpus" / name)) {
      Verdict verdict{};
      EXPECT_EQ(run(name, file, verdict), "") << name << ": " << file;
      ++seeds;
      accepted += verdict == Verdict::accepted;
    }
    // A seed the reader accepts leads the fuzzer deeper than one it refuses at once.
    std::cout << name << ": " << seeds << " seeds, " << accepted << " accepted\n";
  }
}

TEST(FuzzTargets, EveryRegressionInputGetsTheVerdictItsNameSays) {
  std::size_t count = 0;
  for (const auto& name : target_names())
    for (const auto& file : files_in(kFuzzDir / "regressions" / name)) {
      const std::string ext = file.extension().string();
      ASSERT_TRUE(ext == ".refused" || ext == ".accepted")
          << file << ": a regression input is named NAME.refused or NAME.accepted";
      Verdict verdict{};
      const std::string broken = run(name, file, verdict);
      EXPECT_EQ(broken, "") << name << ": " << file;
      if (broken.empty()) {
        EXPECT_EQ(verdict, ext == ".refused" ? Verdict::refused : Verdict::accepted)
            << name << ": " << file;
      }
      ++count;
    }
  RecordProperty("regression_inputs", static_cast<int>(count));
}

}  // namespace
}  // namespace morphomap::fuzz
