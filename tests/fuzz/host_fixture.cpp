#include "host_fixture.hpp"

#include <stdexcept>

namespace morphomap::fuzz {

host::PackRegistry& core_packs() {
  static host::PackRegistry packs = [] {
    host::PackRegistry r;
    r.add_directory(MORPHOMAP_FUZZ_PACK_DIR);
    for (const char* pack : {"core", "physics"})
      if (!r.find_pack(pack))
        throw std::runtime_error(std::string("the fuzz targets need the ") + pack +
                                 " pack in " MORPHOMAP_FUZZ_PACK_DIR ": " + r.why_not_loaded(pack));
    return r;
  }();
  return packs;
}

std::filesystem::path small_model_file() {
  return MORPHOMAP_FUZZ_SMALL_MODEL;
}

std::filesystem::path model_inputs_dir() {
  return MORPHOMAP_FUZZ_MODEL_INPUTS;
}

}  // namespace morphomap::fuzz
