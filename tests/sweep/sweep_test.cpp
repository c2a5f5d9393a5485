// `morphomap sweep` (issue 20) end to end through the binary: three cases of the plate with one
// made to fail, the manifest and CSV checked against the runs' own files (pieces counted from the
// last mesh), and a sweep killed part way that --resume completes without rerunning what was done.
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <map>
#include <numeric>
#include <sstream>
#include <thread>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

fs::path temp_dir(const std::string& name) {
  const auto dir = fs::temp_directory_path() /
                   ("morphomap_sweep_test_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string read_text(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

nlohmann::json read_json(const fs::path& file) {
  return nlohmann::json::parse(read_text(file));
}

struct Result {
  int exit_code = -1;
  std::string output;
};

/// Runs morphomap with the test packs; stdout and stderr together.
Result morphomap(const std::vector<std::string>& args, const fs::path& log) {
  std::string command = std::string("'") + MORPHOMAP_TEST_BINARY + "' --plugins '" +
                        MORPHOMAP_TEST_TEST_PACK_DIR + "'";
  for (const auto& a : args) command += " '" + a + "'";
  command += " > '" + log.string() + "' 2>&1";
  const int status = std::system(command.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, read_text(log)};
}

/// Connected pieces of an OBJ file: faces joined when they share a vertex (a crack duplicates
/// the vertices along it, so the pieces share none). A piece of one face is not counted: a face
/// OpenMesh refuses as non-manifold (where a crack meets the surface at a vertex only) is exported
/// with vertices of its own (mesh_export.cpp), and no piece of a solid has a single face.
std::size_t obj_pieces(const fs::path& file) {
  std::ifstream in(file);
  std::vector<std::vector<std::size_t>> faces;
  std::size_t vertices = 0;
  for (std::string line; std::getline(in, line);) {
    std::istringstream words(line);
    std::string tag;
    words >> tag;
    if (tag == "v") ++vertices;
    if (tag != "f") continue;
    faces.emplace_back();
    for (std::string corner; words >> corner;)
      faces.back().push_back(std::stoul(corner.substr(0, corner.find('/'))) - 1);
  }
  std::vector<std::size_t> parent(vertices);
  std::iota(parent.begin(), parent.end(), 0);
  const auto root = [&](std::size_t v) {
    while (parent[v] != v) v = parent[v] = parent[parent[v]];
    return v;
  };
  for (const auto& f : faces)
    for (const auto v : f) parent[root(v)] = root(f.front());
  std::map<std::size_t, std::size_t> faces_of_piece;
  for (const auto& f : faces) ++faces_of_piece[root(f.front())];
  return static_cast<std::size_t>(
      std::count_if(faces_of_piece.begin(), faces_of_piece.end(),
                    [](const auto& piece) { return piece.second > 1; }));
}

std::vector<std::vector<std::string>> csv_rows(const fs::path& file) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream lines(read_text(file));
  for (std::string line; std::getline(lines, line);) {
    rows.emplace_back();
    std::string field;
    bool quoted = false;
    for (std::size_t i = 0; i < line.size(); ++i) {
      const char c = line[i];
      if (c == '"' && quoted && i + 1 < line.size() && line[i + 1] == '"') {
        field += '"';
        ++i;
      } else if (c == '"') {
        quoted = !quoted;
      } else if (c == ',' && !quoted) {
        rows.back().push_back(field);
        field.clear();
      } else {
        field += c;
      }
    }
    rows.back().push_back(field);
  }
  return rows;
}

std::size_t column(const std::vector<std::string>& header, const std::string& name) {
  const auto it = std::find(header.begin(), header.end(), name);
  EXPECT_NE(it, header.end()) << "no column " << name;
  return static_cast<std::size_t>(it - header.begin());
}

const fs::path kPlate = fs::path(MORPHOMAP_TEST_EXAMPLES) / "plate_cracks" / "model.json";

TEST(Sweep, ThreeCasesOneFailingGiveTheManifestTheTableAndTheSheet) {
  const auto dir = temp_dir("local"), out = dir / "sweep";
  const auto r = morphomap({"sweep", kPlate.string(), "--vary", "sense.threshold=1.03,-5,1.10",
                            "--out", out.string(), "--jobs", "2"},
                           dir / "log.txt");
  EXPECT_EQ(r.exit_code, 6) << r.output;  // a case failed: the sweep says so
  EXPECT_THAT(r.output, HasSubstr("2 of 3 case(s) ok, 1 failed"));

  const auto manifest = read_json(out / "sweep.json");
  const auto& cases = manifest.at("cases");
  ASSERT_EQ(cases.size(), 3u);
  const std::vector<std::string> thresholds{"1.03", "-5", "1.10"};
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(cases[i].at("params").at("sense.threshold"), thresholds[i]);
    EXPECT_TRUE(fs::is_directory(out / cases[i].at("dir").get<std::string>()));
  }
  EXPECT_EQ(cases[1].at("status"), "failed");
  EXPECT_EQ(cases[1].at("exit_code"), 2);  // a bad model file: the parameter's range
  EXPECT_THAT(cases[1].at("message").get<std::string>(), HasSubstr("outside its range"));

  const auto rows = csv_rows(out / "sweep.csv");
  ASSERT_EQ(rows.size(), 4u);
  const auto& h = rows[0];
  for (const std::size_t i : {0u, 2u}) {
    ASSERT_EQ(cases[i].at("status"), "ok");
    const auto run_dir = out / cases[i].at("dir").get<std::string>();
    const auto report = read_json(run_dir / "run.json");
    const auto& frames = report.at("frames");
    unsigned long long unsews = 0;
    for (const auto& f : frames) unsews += f.at("events").at("unsews").get<unsigned long long>();
    // the pieces at the last frame as the mesh shows them, not as run.json counts them
    const auto pieces = obj_pieces(run_dir / "plate_0035.obj");
    const auto& s = cases[i].at("summary");
    EXPECT_EQ(s.at("frames"), 36);
    EXPECT_EQ(s.at("last_frame"), 35);
    EXPECT_EQ(s.at("pieces").get<std::size_t>(), pieces);
    EXPECT_EQ(s.at("torn_links").get<unsigned long long>(), unsews);
    const auto& row = rows[i + 1];
    EXPECT_EQ(row[column(h, "sense.threshold")], thresholds[i]);
    EXPECT_EQ(row[column(h, "status")], "ok");
    EXPECT_EQ(row[column(h, "pieces")], std::to_string(pieces));
    EXPECT_EQ(row[column(h, "torn_links")], std::to_string(unsews));
  }
  // the more brittle plate breaks into more pieces along more torn faces
  EXPECT_GT(cases[0]["summary"]["pieces"], cases[2]["summary"]["pieces"]);
  EXPECT_GT(cases[0]["summary"]["torn_links"], cases[2]["summary"]["torn_links"]);
  EXPECT_EQ(rows[2][column(h, "status")], "failed");
  EXPECT_EQ(rows[2][column(h, "exit_code")], "2");
  EXPECT_THAT(rows[2][column(h, "message")], HasSubstr("outside its range"));
  EXPECT_EQ(rows[2][column(h, "pieces")], "");
  EXPECT_TRUE(fs::exists(out / "sheet.png"));
}

// Ten frames of a small grid, each slowed by testpack.Sleep: slow.ms sets how long a case takes.
constexpr const char* kSlowModel = R"({
  "morphomap": 1, "packs": ["core", "testpack"], "frames": {"first": 0, "last": 9, "rate": 24},
  "components": {
    "grid": { "type": "core.QuadGrid", "params": { "width": 4, "height": 4, "cell_size": 1 } },
    "save": { "type": "core.ObjSequence" },
    "slow": { "type": "testpack.Sleep", "params": { "ms": 1 } }
  },
  "lines": { "initial_geometry": ["grid"], "export": ["save", "slow"] }
})";

/// Starts morphomap in a process group of its own, so that killing the group kills the sweep
/// and the run it has started, as Ctrl-C in a terminal does.
pid_t spawn_group(const std::vector<std::string>& args) {
  std::vector<std::string> all{MORPHOMAP_TEST_BINARY, "--plugins", MORPHOMAP_TEST_TEST_PACK_DIR};
  all.insert(all.end(), args.begin(), args.end());
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::setpgid(0, 0);
    const int null = ::open("/dev/null", O_WRONLY);
    ::dup2(null, 1);
    std::vector<char*> argv;
    for (auto& a : all) argv.push_back(a.data());
    argv.push_back(nullptr);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  ::setpgid(pid, pid);
  return pid;
}

bool wait_for(const fs::path& file, int seconds) {
  for (int i = 0; i < seconds * 200 && !fs::exists(file); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  return fs::exists(file);
}

TEST(Sweep, AKilledSweepResumesOnlyTheCasesThatWereNotComplete) {
  const auto dir = temp_dir("resume"), out = dir / "sweep", model = dir / "model.json";
  std::ofstream(model) << kSlowModel;
  // case 0 takes about 10 ms, cases 1 and 2 about 2 s each; one at a time
  const pid_t pid = spawn_group({"sweep", model.string(), "--vary", "slow.ms=1,200,201", "--out",
                                 out.string(), "--jobs", "1", "--no-sheet"});
  ASSERT_TRUE(wait_for(out / "case_000" / "case.json", 30)) << "case 0 did not finish in 30 s";
  ASSERT_TRUE(wait_for(out / "case_001", 30)) << "case 1 did not start";
  ASSERT_EQ(::kill(-pid, SIGKILL), 0);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the sweep ended before it was killed: make it slower";
  ASSERT_FALSE(fs::exists(out / "case_001" / "case.json")) << "case 1 finished before the kill";
  std::ofstream(out / "case_000" / "untouched") << "a case that is complete is not run again\n";

  const auto r =
      morphomap({"sweep", "--out", out.string(), "--resume", "--no-sheet"}, dir / "resume.txt");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("2 of 3 case(s) to run"));
  EXPECT_TRUE(fs::exists(out / "case_000" / "untouched")) << "case 0 was run again";
  const auto cases = read_json(out / "sweep.json").at("cases");
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(cases[i].at("status"), "ok") << i;
    const auto run_dir = out / cases[i].at("dir").get<std::string>();
    EXPECT_EQ(read_json(run_dir / "run.json").at("status"), "ok") << i;
    EXPECT_EQ(cases[i].at("summary").at("frames"), 10) << i;
  }
  // resuming a complete sweep runs nothing
  const auto again =
      morphomap({"sweep", "--out", out.string(), "--resume", "--no-sheet"}, dir / "again.txt");
  EXPECT_EQ(again.exit_code, 0) << again.output;
  EXPECT_THAT(again.output, HasSubstr("0 of 3 case(s) to run"));
}

// What an array task does, without Slurm: the dry run's script run once per task index, then
// collect reads the cases' results back into the manifest.
TEST(Sweep, ADryRunsScriptRunTaskByTaskIsCollected) {
  const auto dir = temp_dir("dry_run"), out = dir / "sweep";
  const auto r = morphomap(
      {"sweep", kPlate.string(), "--vary", "sense.threshold=1.06,1.10", "--out", out.string(),
       "--slurm", "--dry-run", "--time", "00:05:00", "--sheet-frames", "0:35:35", "--sheet-size",
       "64x48", "--sheet-camera", (kPlate.parent_path() / "camera.json").string()},
      dir / "log.txt");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("submit it with: sbatch"));
  const auto script = read_text(out / "sweep.sbatch");
  EXPECT_THAT(script, HasSubstr("#SBATCH --array=0-1\n"));
  EXPECT_THAT(script, HasSubstr("#SBATCH --time=00:05:00\n"));
  // kept in a variable: a range-for over .at() of a temporary would read freed memory
  const auto submitted = read_json(out / "sweep.json");
  // the camera is kept for collect, which makes the sheet
  EXPECT_EQ(fs::path(submitted.at("sheet_camera").get<std::string>()),
            fs::absolute(kPlate.parent_path() / "camera.json").lexically_normal());
  for (const auto& c : submitted.at("cases")) EXPECT_EQ(c.at("status"), "submitted");
  const auto before = morphomap({"sweep", "collect", out.string()}, dir / "before.txt");
  EXPECT_EQ(before.exit_code, 6) << "collected before the tasks ran: " << before.output;
  EXPECT_FALSE(fs::exists(out / "sheet.png")) << "a sheet with no case run";
  for (const char* task : {"0", "1"}) {
    const auto command = "SLURM_ARRAY_TASK_ID=" + std::string(task) + " sh '" +
                         (out / "sweep.sbatch").string() + "' > /dev/null";
    ASSERT_EQ(std::system(command.c_str()), 0) << "task " << task;
  }
  const auto after = morphomap({"sweep", "collect", out.string()}, dir / "after.txt");
  EXPECT_EQ(after.exit_code, 0) << after.output;
  const auto cases = read_json(out / "sweep.json").at("cases");
  EXPECT_EQ(cases[0].at("status"), "ok");
  EXPECT_EQ(cases[1].at("status"), "ok");
  // two rows of two 64 x 48 tiles (frames 0 and 35): wider than two tiles, taller than two
  const auto png = read_text(out / "sheet.png");
  ASSERT_GT(png.size(), 24u);
  const auto be32 = [&](std::size_t at) {
    return (static_cast<unsigned char>(png[at]) << 24) |
           (static_cast<unsigned char>(png[at + 1]) << 16) |
           (static_cast<unsigned char>(png[at + 2]) << 8) | static_cast<unsigned char>(png[at + 3]);
  };
  EXPECT_GT(be32(16), 2 * 64);
  EXPECT_GT(be32(20), 2 * 48);
}

TEST(Sweep, ArgumentsThatMakeNoSweepAreUsageErrors) {
  const auto dir = temp_dir("usage"), out = dir / "sweep";
  const auto no_values =
      morphomap({"sweep", kPlate.string(), "--vary", "sense.threshold", "--out", out.string()},
                dir / "1.txt");
  EXPECT_EQ(no_values.exit_code, 1);
  EXPECT_THAT(no_values.output, HasSubstr("--vary sense.threshold: no '='"));
  const auto no_cases = morphomap({"sweep", kPlate.string(), "--out", out.string()}, dir / "2.txt");
  EXPECT_EQ(no_cases.exit_code, 1);
  EXPECT_THAT(no_cases.output, HasSubstr("give the cases"));
  const auto not_a_sweep = morphomap({"sweep", "collect", dir.string()}, dir / "3.txt");
  EXPECT_EQ(not_a_sweep.exit_code, 3);
  EXPECT_THAT(not_a_sweep.output, HasSubstr("sweep.json is not found"));
  // a camera file that cannot be read is refused before any case runs
  const auto no_camera =
      morphomap({"sweep", kPlate.string(), "--vary", "sense.threshold=1.06", "--sheet-camera",
                 (dir / "none.json").string(), "--out", out.string()},
                dir / "4.txt");
  EXPECT_EQ(no_camera.exit_code, 1);
  EXPECT_THAT(no_camera.output, HasSubstr("--sheet-camera: "));
  EXPECT_THAT(no_camera.output, HasSubstr("none.json: cannot open the camera file"));
  EXPECT_FALSE(fs::exists(out / "sweep.json"));
}

}  // namespace
