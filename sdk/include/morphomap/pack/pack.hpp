#pragma once
// The pack ABI. A pack is a shared library exporting one function, `morphomap_pack`, through
// Boost.DLL. It returns a PackHeader whose layout never changes (plain C types), so the host can
// read the ABI version of any pack, even one built against another SDK, before it touches the
// C++ part (PackBody), whose layout belongs to one ABI version.

#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "morphomap/component/component.hpp"
#include "morphomap/version.hpp"

namespace morphomap {

inline constexpr std::uint32_t kPackMagic = 0x4D4D504B;  // "MMPK"

struct ComponentEntry {
  ComponentSpec spec;
  std::function<std::unique_ptr<Component>()> create;
  /// Fresh values for every outlet, and for every inlet (the value an unwired optional inlet
  /// reads), in spec order: only the pack knows the C++ types behind its port type names.
  std::function<std::vector<PortSlot>()> make_outlets;
  std::function<std::vector<PortSlot>()> make_inlet_defaults;
};

/// The ABI-versioned part: valid only when header.abi_version == kAbiVersion.
struct PackBody {
  std::vector<ComponentEntry> components;
};

/// Never reorder or change these fields: they are read from packs of every ABI version.
struct PackHeader {
  std::uint32_t magic;
  std::uint32_t abi_version;
  const char* sdk_version;
  const char* compiler_tag;  // compiler, standard library and language level the pack was built with
  const char* pack_name;
  const char* pack_version;
  const PackBody* (*body)();
};

/// The tag a pack and the host must share: C++ types cross the boundary.
#define MORPHOMAP_STRINGIFY2(x) #x
#define MORPHOMAP_STRINGIFY(x) MORPHOMAP_STRINGIFY2(x)
#define MORPHOMAP_COMPILER_TAG                                                              \
  "gcc-" MORPHOMAP_STRINGIFY(__GNUC__) "/libstdc++-" MORPHOMAP_STRINGIFY(_GLIBCXX_RELEASE) \
      "/c++" MORPHOMAP_STRINGIFY(__cplusplus)

inline constexpr const char* kCompilerTag = MORPHOMAP_COMPILER_TAG;

}  // namespace morphomap
