#include "pack_build.hpp"

#include <cstdlib>
#include <fstream>
#include <stdexcept>
#include <thread>

#include <boost/dll/runtime_symbol_info.hpp>

#include "child_process.hpp"

#ifndef MORPHOMAP_HOST_CXX_COMPILER
#error "MORPHOMAP_HOST_CXX_COMPILER: the compiler the host was built with (host/CMakeLists.txt)"
#endif

namespace morphomap::host {

namespace fs = std::filesystem;

namespace {

const char* kConfig = "MorphoMapConfig.cmake";

/// <prefix>/lib*/cmake/MorphoMap and <prefix>/lib/<multiarch>/cmake/MorphoMap for the host in
/// <prefix>/bin, the configured place first.
std::optional<fs::path> installed_config(const fs::path& bin) {
  const fs::path configured = (bin / MORPHOMAP_CONFIG_FROM_BIN).lexically_normal();
  if (fs::exists(configured / kConfig)) return configured;
  const fs::path prefix = bin.parent_path();
  std::error_code ec;
  for (const auto& lib : fs::directory_iterator(prefix, ec)) {
    if (!lib.path().filename().string().starts_with("lib")) continue;
    if (fs::exists(lib.path() / "cmake/MorphoMap" / kConfig)) return lib.path() / "cmake/MorphoMap";
    for (const auto& arch : fs::directory_iterator(lib.path(), ec))
      if (fs::exists(arch.path() / "cmake/MorphoMap" / kConfig))
        return arch.path() / "cmake/MorphoMap";
  }
  return std::nullopt;
}

std::string env(const char* name) {
  const char* value = std::getenv(name);
  return value != nullptr ? value : "";
}

void remove_pack_libraries(const fs::path& build_dir) {
  std::error_code ec;
  for (const auto& f : fs::directory_iterator(build_dir, ec))
    if (f.path().filename().string().starts_with("morphomap_pack_")) fs::remove(f.path(), ec);
}

std::vector<fs::path> pack_libraries(const fs::path& build_dir) {
  std::vector<fs::path> found;
  std::error_code ec;
  for (const auto& f : fs::directory_iterator(build_dir, ec))
    if (f.path().filename().string().starts_with("morphomap_pack_") &&
        f.path().extension() == ".so")
      found.push_back(f.path());
  return found;
}

std::vector<std::string> configure_command(const PackBuildRequest& r, const fs::path& build) {
  std::vector<std::string> args{"cmake",
                                "-S",
                                r.pack_dir.string(),
                                "-B",
                                build.string(),
                                "-DCMAKE_BUILD_TYPE=Release",
                                std::string("-DCMAKE_CXX_COMPILER=") + MORPHOMAP_HOST_CXX_COMPILER};
  if (const auto config = morphomap_config_dir())
    args.push_back("-DMorphoMap_DIR=" + config->string());
  return args;
}

std::vector<std::string> build_command(const fs::path& build) {
  const unsigned jobs = std::max(1u, std::thread::hardware_concurrency());
  return {"cmake", "--build", build.string(), "--parallel", std::to_string(jobs)};
}

}  // namespace

std::optional<fs::path> morphomap_config_dir() {
  const fs::path bin = boost::dll::program_location().parent_path();
  if (!fs::exists(bin.parent_path() / "CMakeCache.txt")) {
    if (auto config = installed_config(bin)) return config;
  }
  if (!env("MORPHOMAP_DIR").empty()) return fs::path(env("MORPHOMAP_DIR"));
  if (!env("CMAKE_PREFIX_PATH").empty()) return std::nullopt;
  if (fs::exists(bin.parent_path() / "CMakeCache.txt"))
    throw std::runtime_error(
        "this morphomap runs from its build tree (" + bin.parent_path().string() +
        "), which cannot serve as the SDK a pack builds against (docs/components/packs.md): "
        "install MorphoMap (cmake --install BUILD --prefix P) and run P/bin/morphomap, or set "
        "MORPHOMAP_DIR to P/lib/cmake/MorphoMap or CMAKE_PREFIX_PATH to P");
  throw std::runtime_error("no " + std::string(kConfig) + " under " + bin.parent_path().string() +
                           "/lib*/cmake/MorphoMap: set MORPHOMAP_DIR to the folder that has it, "
                           "or CMAKE_PREFIX_PATH to the prefix MorphoMap was installed to");
}

PackBuildResult build_pack(const PackBuildRequest& r) {
  PackBuildResult result;
  const fs::path build = r.build_dir.empty() ? r.pack_dir / "build" : r.build_dir;
  const std::vector<std::string> english{"LC_ALL=C"};  // gcc's severities, untranslated
  auto step = run_child(configure_command(r, build), english, r.echo);
  result.output = step.output;
  if (step.exit_code == 0) {
    step = run_child(build_command(build), english, r.echo);
    result.output += step.output;
  }
  std::ofstream(build / "morphomap-pack-build.log") << result.output;
  result.diagnostics = parse_build_output(result.output, r.pack_dir);
  if (step.exit_code != 0) {
    remove_pack_libraries(build);
    result.failure = step.exit_code < 0 ? step.output : "the build failed";
    return result;
  }
  result.libraries = pack_libraries(build);
  result.ok = !result.libraries.empty();
  if (!result.ok) result.failure = "the build wrote no morphomap_pack_*.so in " + build.string();
  return result;
}

}  // namespace morphomap::host
