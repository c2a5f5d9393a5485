#pragma once
// A loaded model as the studio's graph draws it (the protocol's "structure"): its instances with
// their wired inlets, each line's steps, the lines in execution order, the jumps of flow steps.

#include <set>
#include <string>

#include <nlohmann/json.hpp>

#include "morphomap/host/model.hpp"

namespace morphomap::host::studio {

/// `declared`: the names under /components of the text (the others were compiled from blocks).
nlohmann::json model_structure(const Model& model, const std::set<std::string>& declared);

}  // namespace morphomap::host::studio
