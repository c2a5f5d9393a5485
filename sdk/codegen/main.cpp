// morphomap-codegen: turns component specs into C++. Until the spec format lands it only
// answers --version, so that the build and install layout are in place.
#include <iostream>

#include <CLI/CLI.hpp>

#include "morphomap/version.hpp"

int main(int argc, char** argv) {
  CLI::App app{"morphomap-codegen: component specs (XML or JSON) to C++"};
  app.set_version_flag("--version", std::string("morphomap-codegen ") + morphomap::kVersionString);
  CLI11_PARSE(app, argc, argv);
  std::cerr << "morphomap-codegen: no spec given (see --help)\n";
  return 2;
}
