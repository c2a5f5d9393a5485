#pragma once
// What the host's targets share: the core pack, loaded once per process from the build's pack
// folder, and the small model the checkpoint and studio targets run.

#include <filesystem>
#include <string>

#include "morphomap/host/pack_registry.hpp"

namespace morphomap::fuzz {

/// The built-in flow pack and the build's core and physics packs; throws when one is missing.
/// Not const: a studio session takes it so (its component editor, off in the fuzz target, adds
/// packs).
host::PackRegistry& core_packs();

/// tests/fuzz/small_model.json: a 4 x 3 quad grid torn and waved over four frames.
std::filesystem::path small_model_file();

/// tests/fuzz/model_inputs: where the model target's input is taken to be, beside the files its
/// seeds name (a scene, a point cache).
std::filesystem::path model_inputs_dir();

}  // namespace morphomap::fuzz
