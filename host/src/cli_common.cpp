#include "cli_common.hpp"

#include <iostream>

#include "morphomap/host/checkpoint.hpp"
#include "morphomap/host/engine.hpp"

namespace morphomap::host {

PackRegistry load_packs(const std::vector<std::filesystem::path>& plugin_dirs, bool quiet) {
  PackRegistry registry;
  registry.add_search_path(PackRegistry::search_path(plugin_dirs));
  if (!quiet)
    for (const auto& d : registry.diagnostics()) std::cerr << "morphomap: " << d << "\n";
  return registry;
}

void add_override_options(CLI::App& cmd, OverrideArgs& args) {
  cmd.add_option("--set", args.sets, "override a parameter: instance.param=VALUE (repeatable)");
  cmd.add_option("--input", args.inputs,
                 "replace an input file: NAME=FILE, e.g. motion=cloth.pc2 (repeatable)");
}

bool parse_overrides(const OverrideArgs& args, ParamOverrides& overrides, InputOverrides& inputs) {
  for (const auto& s : args.sets) {
    const auto eq = s.find('=');
    if (eq == std::string::npos) {
      std::cerr << "morphomap: --set " << s << ": expected instance.param=VALUE\n";
      return false;
    }
    overrides.emplace_back(s.substr(0, eq), s.substr(eq + 1));
  }
  for (const auto& s : args.inputs) {
    const auto eq = s.find('=');
    if (eq == std::string::npos || eq == 0) {
      std::cerr << "morphomap: --input " << s << ": expected NAME=FILE\n";
      return false;
    }
    inputs[s.substr(0, eq)] = s.substr(eq + 1);
  }
  return true;
}

int with_exit_codes(const std::function<int()>& body) {
  try {
    return body();
  } catch (const ModelError& e) {
    std::cerr << "morphomap: " << e.what() << "\n";
    return kBadModel;
  } catch (const RunError& e) {
    std::cerr << "morphomap: " << e.what() << "\n";
    return e.input_mismatch() ? kBadInput : kComponentFailed;
  } catch (const FrameRangeError& e) {
    std::cerr << "morphomap: " << e.what() << "\n";
    return kUsage;
  } catch (const CheckpointError& e) {
    std::cerr << "morphomap: " << e.what() << "\n";
    return kCheckpoint;
  } catch (const std::exception& e) {
    std::cerr << "morphomap: " << e.what() << "\n";
    return kBadInput;
  }
}

}  // namespace morphomap::host
