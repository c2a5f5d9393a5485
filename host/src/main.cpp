// The morphomap command line: each subcommand lives in a file of its own and is one line here.
//
// Exit codes (cli_common.hpp): 0 success, 1 usage error, 2 bad model file, 3 bad input data, 4 a
// component failed, 5 a checkpoint cannot be written or resumed from, 6 a sweep has cases that
// failed or have not finished.
#include <CLI/CLI.hpp>

#include "cli_common.hpp"
#include "library/library_command.hpp"
#include "model_commands.hpp"
#include "morphomap/version.hpp"
#include "motion_cli.hpp"
#include "pack_command.hpp"
#include "render/render_command.hpp"
#include "run_command.hpp"
#include "scaffold.hpp"
#include "studio/studio_command.hpp"
#include "subcommand.hpp"
#include "sweep/sweep_command.hpp"

int main(int argc, char** argv) {
  using namespace morphomap::host;
  CLI::App app{
      "morphomap: animate topological transformations (motion, G-maps and their free association)"};
  app.set_version_flag("--version", std::string("morphomap ") + morphomap::kVersionString);
  app.require_subcommand(1);
  std::vector<std::filesystem::path> plugin_dirs;
  app.add_option("--plugins", plugin_dirs,
                 "a directory of component packs (repeatable; searched first; before or after the "
                 "subcommand)")
      ->allow_extra_args(false);  // one DIR each: `run --plugins DIR MODEL` leaves MODEL to run
  // a subcommand hands the options it does not know (--plugins) to the app: `run MODEL --plugins
  // DIR` as well as `--plugins DIR run MODEL`; the subcommands inherit this when they are added
  app.fallthrough();

  const LibraryFile library_file = add_library_option(app);
  std::vector<Subcommand> subcommands;
  subcommands.push_back(add_run_command(app, plugin_dirs));
  for (auto& s : add_model_commands(app, plugin_dirs)) subcommands.push_back(std::move(s));
  subcommands.push_back(add_new_component_command(app));
  subcommands.push_back(add_pack_command(app));
  subcommands.push_back(add_render_command(app));
  subcommands.push_back(add_motion_command(app));
  subcommands.push_back(add_simulate_command(app));
  subcommands.push_back(add_studio_command(app, plugin_dirs, library_file));
  subcommands.push_back(add_sweep_command(app, plugin_dirs));
  subcommands.push_back(add_library_command(app, plugin_dirs, library_file));

  CLI11_PARSE(app, argc, argv);
  for (const auto& s : subcommands)
    if (*s.app) return s.run();
  return kUsage;
}
