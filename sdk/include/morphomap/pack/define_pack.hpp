#pragma once
// Included once per pack, in the file that lists its components:
//
//   MORPHOMAP_DEFINE_PACK("0.1.0", {
//     morphomap::component_entry<QuadGrid>(),
//     ...
//   })
//
// The pack's name comes from morphomap_add_component_pack() (MORPHOMAP_PACK_NAME).

#include <boost/dll/alias.hpp>

#include "morphomap/pack/pack.hpp"

#ifndef MORPHOMAP_PACK_NAME
#error "MORPHOMAP_PACK_NAME is set by morphomap_add_component_pack(); build packs with it"
#endif

// For testing a host's refusal only: morphomap_add_component_pack(... STAMP_ABI n), or
// -DMORPHOMAP_PACK_STAMP_ABI=n at configure time, stamps the pack with ABI n instead of this SDK's
// (docs/components/abi.md). A host of another ABI refuses the pack with its one-line message.
#ifdef MORPHOMAP_PACK_ABI_STAMP
#define MORPHOMAP_PACK_ABI_VERSION_ MORPHOMAP_PACK_ABI_STAMP
#else
#define MORPHOMAP_PACK_ABI_VERSION_ ::morphomap::kAbiVersion
#endif

namespace morphomap {

/// An entry for a component class with a static `spec()` and a default constructor. A class with
/// ports also has static `make_outlets()` and `make_inlet_defaults()` (generated from its spec).
template <class C>
ComponentEntry component_entry() {
  ComponentEntry e{C::spec(), [] { return std::unique_ptr<Component>(new C()); }, {}, {}};
  if constexpr (requires { C::make_outlets(); })
    e.make_outlets = &C::make_outlets;
  else
    e.make_outlets = [] { return std::vector<PortSlot>{}; };
  if constexpr (requires { C::make_inlet_defaults(); })
    e.make_inlet_defaults = &C::make_inlet_defaults;
  else
    e.make_inlet_defaults = [] { return std::vector<PortSlot>{}; };
  return e;
}

}  // namespace morphomap

#define MORPHOMAP_DEFINE_PACK(pack_version, ...)                 \
  namespace morphomap_pack_definition {                          \
  inline const ::morphomap::PackBody* body() {                   \
    static const ::morphomap::PackBody pack_body{                \
        std::vector<::morphomap::ComponentEntry> __VA_ARGS__};   \
    return &pack_body;                                           \
  }                                                              \
  inline const ::morphomap::PackHeader* header() {               \
    static const ::morphomap::PackHeader pack_header{            \
        ::morphomap::kPackMagic,                                 \
        static_cast<std::uint32_t>(MORPHOMAP_PACK_ABI_VERSION_), \
        MORPHOMAP_VERSION_STRING,                                \
        MORPHOMAP_COMPILER_TAG,                                  \
        MORPHOMAP_PACK_NAME,                                     \
        pack_version,                                            \
        &body};                                                  \
    return &pack_header;                                         \
  }                                                              \
  }                                                              \
  BOOST_DLL_ALIAS(morphomap_pack_definition::header, morphomap_pack)
