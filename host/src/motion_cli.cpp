// `morphomap motion info|convert` and `morphomap simulate`.
#include "motion_cli.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <limits>
#include <memory>
#include <optional>
#include <ostream>

#include <unistd.h>

#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>

#include "edge_stretch.hpp"
#include "exit_codes.hpp"
#include "morphomap/motion/mass_interaction.hpp"
#include "morphomap/motion/point_cache.hpp"
#include "morphomap/motion/scene_json.hpp"

namespace morphomap::host {

namespace {

namespace fs = std::filesystem;

struct MotionSummary {
  glm::vec3 low{std::numeric_limits<float>::infinity()};
  glm::vec3 high{-std::numeric_limits<float>::infinity()};
  // Per frame f >= 1: the smallest and largest distance a point moved since frame f - 1.
  std::vector<std::pair<float, float>> steps;
};

// One pass over the frames, two frames alive at a time: a mapped cache is never loaded whole.
MotionSummary summarize(const MotionSource& motion) {
  MotionSummary s;
  FrameView previous;
  for (std::uint32_t f = 0; f < motion.frames(); ++f) {
    const auto frame = motion.frame(f);
    float lo = std::numeric_limits<float>::infinity(), hi = 0.0f;
    for (std::uint32_t p = 0; p < frame.size(); ++p) {
      const glm::vec3 x = frame[p];
      s.low = glm::min(s.low, x);
      s.high = glm::max(s.high, x);
      if (f > 0) {
        const float d = glm::distance(x, previous[p]);
        lo = std::min(lo, d);
        hi = std::max(hi, d);
      }
    }
    if (f > 0) s.steps.emplace_back(frame.empty() ? 0.0f : lo, hi);
    previous = frame;
  }
  return s;
}

nlohmann::ordered_json stretch_json(const EdgeStretch& e, const fs::path& mesh) {
  nlohmann::ordered_json j;
  j["mesh"] = mesh.string();
  j["vertices"] = e.vertices;
  j["edges"] = e.edges;
  auto& per_frame = j["per_frame"] = nlohmann::ordered_json::array();
  for (const auto& [largest, p99] : e.per_frame) per_frame.push_back({largest, p99});
  j["suggested_threshold"] = {
      {"min", e.suggested_min}, {"max", e.suggested_max}, {"frame", e.peak_frame}};
  return j;
}

void print_stretch(const EdgeStretch& e, const fs::path& mesh) {
  std::printf("  mesh       %s: %zu vertices, %zu edges\n", mesh.string().c_str(), e.vertices,
              e.edges);
  std::printf("  edge stretch (length / length at frame 0): frame, largest, 99th percentile\n");
  for (std::size_t f = 0; f < e.per_frame.size(); ++f)
    std::printf("    %4zu  %.3f  %.3f\n", f, e.per_frame[f].first, e.per_frame[f].second);
  std::printf(
      "  suggested relative threshold (core.PairDistance, relative: true): %.2f .. %.2f\n"
      "    at frame %u, the most stretched frame, 1 %% of the edges are past %.2f and none past "
      "%.2f; a threshold in between tears where the cache stretches most\n",
      e.suggested_min, e.suggested_max, e.peak_frame, e.suggested_min, e.suggested_max);
}

int info(const fs::path& file, const fs::path& mesh, bool as_json) {
  const auto motion = open_motion(file);
  // a plain value and a flag: g++ 12 sees std::optional<EdgeStretch> as maybe uninitialised
  const bool with_mesh = !mesh.empty();
  const EdgeStretch stretch = with_mesh ? edge_stretch(*motion, mesh) : EdgeStretch{};
  const auto& i = motion->info();
  const auto s = summarize(*motion);
  float lo = std::numeric_limits<float>::infinity(), hi = 0.0f;
  std::uint32_t hi_frame = 0;
  for (std::size_t f = 0; f < s.steps.size(); ++f) {
    lo = std::min(lo, s.steps[f].first);
    if (s.steps[f].second > hi) {
      hi = s.steps[f].second;
      hi_frame = static_cast<std::uint32_t>(f + 1);
    }
  }
  if (s.steps.empty()) lo = 0.0f;
  const bool has_points = i.points != 0 && i.frames != 0;
  if (as_json) {
    nlohmann::ordered_json j;
    j["file"] = file.string();
    j["points"] = i.points;
    j["frames"] = i.frames;
    j["dimension"] = i.dimension;
    j["frame_rate"] = i.frame_rate;
    j["start_time"] = i.start_time;
    if (has_points)
      j["bounding_box"] = {{"min", {s.low.x, s.low.y, s.low.z}},
                           {"max", {s.high.x, s.high.y, s.high.z}}};
    else
      j["bounding_box"] = nullptr;
    j["displacement"] = {{"min", lo}, {"max", hi}, {"max_frame", hi_frame}};
    auto& per_frame = j["displacement_per_frame"] = nlohmann::ordered_json::array();
    for (const auto& [a, b] : s.steps) per_frame.push_back({a, b});
    if (with_mesh) j["edge_stretch"] = stretch_json(stretch, mesh);
    std::cout << j.dump(2) << "\n";
    return kOk;
  }
  std::cout << file.string() << "\n  points     " << i.points << "\n  frames     " << i.frames
            << "\n  dimension  " << i.dimension << "\n  frame rate " << i.frame_rate
            << " /s\n  start      " << i.start_time << " s\n";
  if (has_points)
    std::cout << "  bounds     (" << s.low.x << ", " << s.low.y << ", " << s.low.z << ") .. ("
              << s.high.x << ", " << s.high.y << ", " << s.high.z << ")\n";
  std::cout << "  displacement per frame " << lo << " .. " << hi;
  if (hi_frame) std::cout << " (largest at frame " << hi_frame << ")";
  std::cout << "\n" << std::flush;
  if (with_mesh) print_stretch(stretch, mesh);
  return kOk;
}

int convert(const fs::path& in, const fs::path& out) {
  const auto motion = open_motion(in);
  write_motion(*motion, out);
  std::cout << "wrote " << out.string() << " (" << motion->points() << " points, "
            << motion->frames() << " frames)\n";
  return kOk;
}

// One progress report after frame f of frames: a redrawn bar on a terminal, else a line every
// `every` frames (0: about ten lines a run) and at the last frame.
void simulate_progress(std::ostream& out, bool tty, std::uint32_t every, std::uint32_t f,
                       std::uint32_t frames, std::chrono::duration<double> elapsed) {
  const std::uint32_t done = f + 1;
  const double seconds = elapsed.count();
  const double rate = seconds > 0 ? done / seconds : 0.0;
  const double eta = rate > 0 ? (frames - done) / rate : 0.0;
  char line[160];
  if (tty) {
    constexpr int kWidth = 30;
    const int filled = frames ? static_cast<int>(std::uint64_t{kWidth} * done / frames) : kWidth;
    std::snprintf(line, sizeof line, "\r[%-*.*s] frame %u/%u  %.1f frames/s  ETA %.0fs ", kWidth,
                  filled, "##############################", done, frames, rate, eta);
    out << line << (done == frames ? "\n" : "") << std::flush;
    return;
  }
  const std::uint32_t n = every ? every : std::max<std::uint32_t>(1, (frames + 9) / 10);
  if (done % n != 0 && done != frames) return;
  std::snprintf(line, sizeof line, "frame %u/%u  %.1f frames/s  %.1fs elapsed\n", done, frames,
                rate, seconds);
  out << line << std::flush;
}

template <class F>
int guarded(const char* command, F&& body) {
  try {
    return body();
  } catch (const std::exception& e) {
    std::cerr << "morphomap " << command << ": " << e.what() << "\n";
    return kBadInput;
  }
}

}  // namespace

Subcommand add_motion_command(CLI::App& app) {
  auto* motion = app.add_subcommand("motion", "inspect and convert point caches (PC2, MDD, CSV)");
  motion->require_subcommand(1);
  struct Options {
    fs::path file, in, out, mesh;
    bool json = false;
  };
  auto options = std::make_shared<Options>();
  auto* info_cmd = motion->add_subcommand(
      "info", "points, frames, dimension, rate, start, bounds and displacement range");
  info_cmd->add_option("file", options->file, "a .pc2, .mdd or .csv file")
      ->required()
      ->check(CLI::ExistingFile);
  info_cmd->add_flag("--json", options->json, "machine-readable output (stable)");
  info_cmd
      ->add_option("--mesh", options->mesh,
                   "the mesh the cache was made for (point i = vertex i): per frame how much its "
                   "edges stretch, and a sensing threshold range")
      ->check(CLI::ExistingFile);
  auto* convert_cmd =
      motion->add_subcommand("convert", "convert between formats (chosen by the extensions)");
  convert_cmd->add_option("in", options->in, "input .pc2, .mdd or .csv")
      ->required()
      ->check(CLI::ExistingFile);
  convert_cmd->add_option("out", options->out, "output .pc2, .mdd or .csv")->required();
  return {motion, [options, info_cmd] {
            if (*info_cmd)
              return guarded("motion info",
                             [&] { return info(options->file, options->mesh, options->json); });
            return guarded("motion convert", [&] { return convert(options->in, options->out); });
          }};
}

Subcommand add_simulate_command(CLI::App& app) {
  auto* simulate_cmd =
      app.add_subcommand("simulate", "run a mass-interaction scene into a point cache");
  struct Options {
    fs::path scene, out;
    std::optional<std::uint32_t> frames;
    std::uint32_t every = 0;
    bool quiet = false;
  };
  auto options = std::make_shared<Options>();
  simulate_cmd->add_option("scene", options->scene, "the scene (JSON)")
      ->required()
      ->check(CLI::ExistingFile);
  simulate_cmd
      ->add_option("-o,--out", options->out,
                   "the cache to write (.pc2, .mdd or .csv); OUT.json beside it names the point "
                   "groups, the scene's layout and the breaks")
      ->required();
  simulate_cmd->add_option("--frames", options->frames, "override the scene's frame count");
  simulate_cmd->add_option("--progress-every", options->every,
                           "without a terminal, a progress line every N frames (default: 10 "
                           "lines per run)");
  simulate_cmd->add_flag("-q,--quiet", options->quiet, "no progress");
  return {simulate_cmd, [options] {
            return guarded("simulate", [&] {
              const auto scene = load_scene(options->scene);
              format_from_extension(options->out);  // refuse a bad name before the run
              const auto start = std::chrono::steady_clock::now();
              SimulationOptions run;
              run.frames = options->frames;
              const bool tty = ::isatty(STDERR_FILENO) != 0;
              if (!options->quiet)
                run.on_frame = [&, tty](std::uint32_t f, std::uint32_t frames) {
                  simulate_progress(std::cerr, tty, options->every, f, frames,
                                    std::chrono::steady_clock::now() - start);
                };
              const auto result = run_simulation(scene, run);
              const std::chrono::duration<double> took = std::chrono::steady_clock::now() - start;
              write_motion(result.motion, options->out);
              fs::path sidecar = options->out;
              sidecar += ".json";
              write_simulation_sidecar(sidecar, scene, result, options->out.filename().string());
              const double steps = static_cast<double>(result.steps);
              std::cout << "wrote " << options->out.string() << " (" << scene.mass_count()
                        << " masses, " << scene.links.size() << " links, " << result.motion.frames()
                        << " frames; " << steps / std::max(took.count(), 1e-9) << " steps/s) and "
                        << sidecar.string() << "\n";
              constexpr std::size_t kShown = 50;
              for (std::size_t i = 0; i < result.breaks.size() && i < kShown; ++i) {
                const auto& b = result.breaks[i];
                std::cout << "break: link " << b.link << " (masses " << b.a << "-" << b.b
                          << ") at frame " << b.frame << " (step " << b.step << ", t " << b.time
                          << " s, elongation " << b.elongation << ")\n";
              }
              if (result.breaks.size() > kShown)
                std::cout << "... and " << result.breaks.size() - kShown << " more breaks (all in "
                          << sidecar.string() << ")\n";
              std::cout << result.breaks.size() << " links broke\n";
              return kOk;
            });
          }};
}

}  // namespace morphomap::host
