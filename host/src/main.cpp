// The morphomap command line (grows with the host issues).
#include <iostream>

#include <CLI/CLI.hpp>

#include "morphomap/version.hpp"

int main(int argc, char** argv) {
  CLI::App app{"morphomap: animate topological transformations"};
  app.set_version_flag("--version", std::string("morphomap ") + morphomap::kVersionString);
  app.require_subcommand(1);
  CLI11_PARSE(app, argc, argv);
  return 0;
}
