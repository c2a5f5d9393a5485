#pragma once
// The pack ABI. A pack is a shared library exporting one function, `morphomap_pack`, through
// Boost.DLL. It returns a PackHeader whose layout never changes (plain C types), so the host can
// read the ABI version of any pack, even one built against another SDK, before it touches the
// C++ part (PackBody), whose layout belongs to one ABI version.

#include <cstddef>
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
  const char*
      compiler_tag;  // compiler, standard library and language level the pack was built with
  const char* pack_name;
  const char* pack_version;
  const PackBody* (*body)();
};

/// An optional second entry point, for a pack whose components are files found on the plugin
/// path (the python pack: a spec beside a .py file). A host that finds the Boost.DLL alias
/// kPackBodyForPathAlias calls it, instead of header.body(), with the directories it searches
/// (in order); the body returned lives as long as the library. Neither PackHeader nor PackBody
/// changes, so a pack without it, or a host that ignores it, works as before.
using PackBodyForPath = const PackBody*(const char* const* dirs, std::size_t count);
inline constexpr const char* kPackBodyForPathAlias = "morphomap_pack_body_for_path";

/// The tag a pack and the host must share: C++ types cross the boundary. Three parts, '/' between
/// them: the compiler ("gcc-12", "clang-16"; clang also defines __GNUC__, as 4, so it is tested
/// first), the standard library ("libstdc++-12", "libc++-170000") and the language level
/// ("c++202002L", the value of __cplusplus, which -std sets).
#define MORPHOMAP_STRINGIFY2(x) #x
#define MORPHOMAP_STRINGIFY(x) MORPHOMAP_STRINGIFY2(x)
#if defined(__clang__)
#define MORPHOMAP_COMPILER_NAME "clang-" MORPHOMAP_STRINGIFY(__clang_major__)
#elif defined(__GNUC__)
#define MORPHOMAP_COMPILER_NAME "gcc-" MORPHOMAP_STRINGIFY(__GNUC__)
#else
#define MORPHOMAP_COMPILER_NAME "other-compiler"
#endif
#if defined(_LIBCPP_VERSION)
#define MORPHOMAP_STDLIB_NAME "libc++-" MORPHOMAP_STRINGIFY(_LIBCPP_VERSION)
#elif defined(_GLIBCXX_RELEASE)
#define MORPHOMAP_STDLIB_NAME "libstdc++-" MORPHOMAP_STRINGIFY(_GLIBCXX_RELEASE)
#else
#define MORPHOMAP_STDLIB_NAME "other-stdlib"
#endif
#define MORPHOMAP_COMPILER_TAG \
  MORPHOMAP_COMPILER_NAME "/" MORPHOMAP_STDLIB_NAME "/c++" MORPHOMAP_STRINGIFY(__cplusplus)

inline constexpr const char* kCompilerTag = MORPHOMAP_COMPILER_TAG;

}  // namespace morphomap
