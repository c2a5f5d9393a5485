// The parts of a sweep without running one: the cases of --vary and --cases, the CSV's quoting,
// the job array's index list, the batch script as the shell reads it, and the sheet's frames.
#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "sweep/sweep_cases.hpp"
#include "sweep/sweep_manifest.hpp"
#include "sweep/sweep_sheet.hpp"
#include "sweep/sweep_slurm.hpp"

namespace morphomap::host::sweep {
namespace {

namespace fs = std::filesystem;
using ::testing::ElementsAre;
using ::testing::HasSubstr;

fs::path temp_dir(const std::string& name) {
  const auto dir = fs::temp_directory_path() /
                   ("morphomap_sweep_parts_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

TEST(SweepCases, TheProductVariesTheFirstParameterSlowest) {
  const auto cases = cartesian_cases({parse_vary("a.x=1,2"), parse_vary("b.y=p,q,r")}, 2, "c.seed");
  ASSERT_EQ(cases.size(), 2u * 3u * 2u);
  EXPECT_THAT(cases.front().params, ElementsAre(ParamSetting{"a.x", "1"}, ParamSetting{"b.y", "p"},
                                                ParamSetting{"c.seed", "1"}));
  EXPECT_THAT(cases[1].params[2], (ParamSetting{"c.seed", "2"}));
  EXPECT_THAT(cases[2].params[1], (ParamSetting{"b.y", "q"}));
  EXPECT_THAT(cases.back().params, ElementsAre(ParamSetting{"a.x", "2"}, ParamSetting{"b.y", "r"},
                                               ParamSetting{"c.seed", "2"}));
  for (std::size_t i = 0; i < cases.size(); ++i)
    for (std::size_t j = 0; j < i; ++j) EXPECT_NE(cases[i].params, cases[j].params);
}

TEST(SweepCases, MalformedArgumentsAreRefusedWithWhatIsWrong) {
  EXPECT_THROW(parse_vary("threshold=1,2"), SweepUsageError);  // no instance
  EXPECT_THROW(parse_vary("a.x=1,,2"), SweepUsageError);
  EXPECT_THROW(cartesian_cases({parse_vary("a.x=1"), parse_vary("a.x=2")}, 0, ""), SweepUsageError);
  try {
    cartesian_cases({}, 3, "");
    FAIL() << "--seeds without --seed-param";
  } catch (const SweepUsageError& e) {
    EXPECT_THAT(e.what(), HasSubstr("--seed-param"));
  }
}

TEST(SweepCases, ACasesFileListsEachCaseAsAnObject) {
  const auto dir = temp_dir("cases");
  std::ofstream(dir / "cases.json")
      << R"([{"sense.threshold": 1.03, "plate.width": 16}, {"sense.relative": false, "s.name": "x y"}])";
  const auto cases = cases_from_file(dir / "cases.json");
  ASSERT_EQ(cases.size(), 2u);
  EXPECT_THAT(cases[0].params, ElementsAre(ParamSetting{"sense.threshold", "1.03"},
                                           ParamSetting{"plate.width", "16"}));
  EXPECT_THAT(cases[1].params,
              ElementsAre(ParamSetting{"sense.relative", "false"}, ParamSetting{"s.name", "x y"}));
  std::ofstream(dir / "bad.json") << R"([{"sense.threshold": [1, 2]}])";
  try {
    cases_from_file(dir / "bad.json");
    FAIL() << "an array value";
  } catch (const SweepUsageError& e) {
    EXPECT_THAT(e.what(), HasSubstr("case 0: sense.threshold must be a number"));
  }
}

TEST(SweepManifest, TheTableQuotesWhatWouldBreakACsvAndRoundTripsTheManifest) {
  SweepManifest m;
  m.model = "/m/model.json";
  m.binary = "/bin/morphomap";
  m.cases.push_back({SweepCase{{{"a.x", "1,5"}}}, "case_000", {}});
  m.cases[0].result = {"failed", 2, "morphomap: \"x\", bad", 0.25, std::nullopt};
  m.cases.push_back({SweepCase{{{"a.x", "2"}}}, "case_001", {}});
  m.cases[1].result = {"ok", 0, "", 1.5, RunSummary{36, 35, 4, 128, 12288}};
  const auto table = manifest_table(m);
  EXPECT_THAT(table, HasSubstr("case,dir,a.x,status,exit_code,seconds,frames,last_frame,pieces,"
                               "torn_links,darts,message\n"));
  EXPECT_THAT(table,
              HasSubstr("0,case_000,\"1,5\",failed,2,0.250,,,,,,\"morphomap: \"\"x\"\", bad\"\n"));
  EXPECT_THAT(table, HasSubstr("1,case_001,2,ok,0,1.500,36,35,4,128,12288,\n"));
  const auto dir = temp_dir("manifest");
  write_manifest(dir, m);
  const auto back = read_manifest(dir);
  ASSERT_EQ(back.cases.size(), 2u);
  EXPECT_EQ(back.cases[0].params.params, m.cases[0].params.params);
  EXPECT_EQ(back.cases[0].result.message, m.cases[0].result.message);
  ASSERT_TRUE(back.cases[1].result.summary);
  EXPECT_EQ(back.cases[1].result.summary->torn_links, 128u);
  EXPECT_EQ(manifest_table(back), table);
}

TEST(SweepSlurm, TheArrayListsRunsOfIndicesAsRanges) {
  EXPECT_EQ(array_spec({0, 1, 2}), "0-2");
  EXPECT_EQ(array_spec({1, 3, 4, 5, 9}), "1,3-5,9");
  EXPECT_EQ(array_spec({7}), "7");
}

TEST(SweepSlurm, TheBatchScriptRunsTheTasksCaseWithPathsTheShellKeepsWhole) {
  const auto dir = temp_dir("script") / "a folder with 'quotes'";
  fs::create_directories(dir);
  // a stand-in for morphomap that says what it was given, one argument a line
  const auto fake = dir / "fake morphomap";
  std::ofstream(fake) << "#!/bin/sh\nfor a in \"$@\"; do echo \"[$a]\"; done\n";
  fs::permissions(fake, fs::perms::owner_all);
  SweepManifest m;
  m.model = "/m/model.json";
  m.binary = fake;
  const auto script = batch_script(m, dir, {1, 2}, {"short", "00:10:00", "2G"});
  EXPECT_THAT(script, HasSubstr("#SBATCH --array=1-2\n"));
  EXPECT_THAT(script,
              HasSubstr("#SBATCH --partition=short\n#SBATCH --time=00:10:00\n#SBATCH --mem=2G\n"));
  std::ofstream(dir / "job.sh") << script;
  // sh JOB with SLURM_ARRAY_TASK_ID=2, as a task of the array runs it, no shell around it
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::setenv("SLURM_ARRAY_TASK_ID", "2", 1);
    const int out = ::open((dir / "out.txt").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(out, 1);
    ::execlp("sh", "sh", (dir / "job.sh").c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  std::ifstream in(dir / "out.txt");
  std::stringstream s;
  s << in.rdbuf();
  EXPECT_EQ(s.str(), "[sweep]\n[run-case]\n[" + fs::absolute(dir).string() + "]\n[2]\n");
}

TEST(SweepSheet, FramesAreFiveSpreadOrThoseOfTheRange) {
  const std::vector<long long> all{0, 1, 2, 3, 4, 5, 6, 7, 8};
  EXPECT_THAT(sheet_frame_numbers(all, ""), ElementsAre(0, 2, 4, 6, 8));
  EXPECT_THAT(sheet_frame_numbers({3, 4}, ""), ElementsAre(3, 4));
  EXPECT_THAT(sheet_frame_numbers(all, "1:7:3"), ElementsAre(1, 4, 7));
  EXPECT_TRUE(sheet_frame_numbers(all, "20:30").empty());
}

}  // namespace
}  // namespace morphomap::host::sweep
