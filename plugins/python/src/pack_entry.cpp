// The python pack's entry points (docs/design/0031-python-components.md): its components are
// the spec + .py pairs on the plugin path, so its body is made per path, on demand, and kept for
// the library's lifetime.

#include <algorithm>
#include <cstdlib>
#include <iostream>
#include <map>
#include <mutex>
#include <sstream>

#include <boost/dll/alias.hpp>
#include <boost/dll/runtime_symbol_info.hpp>

#include "component_files.hpp"
#include "morphomap/pack/pack.hpp"

namespace morphomap_python_pack {

namespace fs = std::filesystem;
using morphomap::PackBody;

/// `path` (each directory and its python/ folder), then the folder of this pack's own
/// components, installed beside it.
std::vector<fs::path> folders(const std::vector<fs::path>& path) {
  std::vector<fs::path> out;
  const auto add = [&out](const fs::path& p) {
    const fs::path n = p.lexically_normal();
    if (std::find(out.begin(), out.end(), n) == out.end()) out.push_back(n);
  };
  for (const auto& dir : path) {
    add(dir);
    add(dir / "python");
  }
  add(boost::dll::this_line_location().parent_path() / "python");
  return out;
}

const PackBody* body_for(const std::vector<fs::path>& path) {
  static std::mutex mutex;
  static std::map<std::vector<fs::path>, std::unique_ptr<PackBody>> bodies;
  const std::lock_guard lock(mutex);
  const std::vector<fs::path> dirs = folders(path);
  auto& body = bodies[dirs];
  if (body) return body.get();
  morphomap_python::FoundComponents found = morphomap_python::find_components(dirs);
  for (const auto& problem : found.problems)
    std::cerr << "morphomap: pack 'python': " << problem << "; skipped\n";
  body = std::make_unique<PackBody>(PackBody{std::move(found.entries)});
  return body.get();
}

/// For a host that does not give its path: MORPHOMAP_PLUGIN_PATH, then this pack's folder.
const PackBody* body() {
  std::vector<fs::path> path;
  if (const char* env = std::getenv("MORPHOMAP_PLUGIN_PATH")) {
    std::stringstream in(env);
    for (std::string item; std::getline(in, item, ':');)
      if (!item.empty()) path.emplace_back(item);
  }
  path.push_back(boost::dll::this_line_location().parent_path());
  return body_for(path);
}

const PackBody* body_for_path(const char* const* dirs, std::size_t count) {
  return body_for(std::vector<fs::path>(dirs, dirs + count));
}

const morphomap::PackHeader* header() {
  static const morphomap::PackHeader pack_header{morphomap::kPackMagic,
                                                 static_cast<std::uint32_t>(morphomap::kAbiVersion),
                                                 MORPHOMAP_VERSION_STRING,
                                                 MORPHOMAP_COMPILER_TAG,
                                                 MORPHOMAP_PACK_NAME,
                                                 MORPHOMAP_PYTHON_PACK_VERSION,
                                                 &body};
  return &pack_header;
}

}  // namespace morphomap_python_pack

BOOST_DLL_ALIAS(morphomap_python_pack::header, morphomap_pack)
BOOST_DLL_ALIAS(morphomap_python_pack::body_for_path, morphomap_pack_body_for_path)
