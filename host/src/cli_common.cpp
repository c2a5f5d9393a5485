#include "cli_common.hpp"

#include <iostream>

#include "morphomap/host/checkpoint.hpp"
#include "morphomap/host/engine.hpp"
#include "morphomap/host/model.hpp"

namespace morphomap::host {

PackRegistry load_packs(const std::vector<std::filesystem::path>& plugin_dirs, bool quiet) {
  PackRegistry registry;
  for (const auto& dir : PackRegistry::search_path(plugin_dirs))
    if (std::filesystem::is_directory(dir)) registry.add_directory(dir);
  if (!quiet)
    for (const auto& d : registry.diagnostics()) std::cerr << "morphomap: " << d << "\n";
  return registry;
}

int with_exit_codes(const std::function<int()>& body) {
  try {
    return body();
  } catch (const ModelError& e) {
    std::cerr << "morphomap: " << e.what() << "\n";
    return kBadModel;
  } catch (const RunError& e) {
    std::cerr << "morphomap: " << e.what() << "\n";
    return kComponentFailed;
  } catch (const CheckpointError& e) {
    std::cerr << "morphomap: " << e.what() << "\n";
    return kCheckpoint;
  } catch (const std::exception& e) {
    std::cerr << "morphomap: " << e.what() << "\n";
    return kBadInput;
  }
}

}  // namespace morphomap::host
