// A pack that claims another ABI version: the host must refuse it in one line.
#include <boost/dll/alias.hpp>

#include "morphomap/pack/pack.hpp"

namespace wrong_abi {
const morphomap::PackHeader* header() {
  static const morphomap::PackHeader h{morphomap::kPackMagic, morphomap::kAbiVersion + 1, "9.9.9",
                                       MORPHOMAP_COMPILER_TAG, "wrongabi", "1.0", nullptr};
  return &h;
}
}  // namespace wrong_abi
BOOST_DLL_ALIAS(wrong_abi::header, morphomap_pack)
