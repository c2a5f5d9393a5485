#pragma once
// The options of `morphomap run` that render as the run goes (--render, --gif, ...), kept apart
// from main.cpp: they are declared, checked and turned into a RunRenderer here.

#include <filesystem>
#include <memory>
#include <ostream>
#include <string>

#include <CLI/CLI.hpp>

#include "render/run_renderer.hpp"

namespace morphomap::render {

struct RunRenderFlags {
  bool render = false;
  bool gif = false;
  std::filesystem::path dir;  // default: OUT/render
  std::string size = "640x480", color_by = "cluster", camera = "auto", shading = "flat";

  /// Declares the options on the `run` subcommand.
  void add_to(CLI::App& run);
  bool wanted() const { return render || gif; }
  /// The renderer for a run writing into out_dir over frames first..last every step, or null when
  /// no rendering was asked for. Throws std::invalid_argument on a bad option value (a usage
  /// error).
  std::unique_ptr<RunRenderer> make(const std::filesystem::path& out_dir, long long first,
                                    long long last, long long step, std::ostream* log) const;
};

}  // namespace morphomap::render
