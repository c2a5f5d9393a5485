#pragma once
// Structured control flow in a model's lines compiles to flow.* steps (DESIGN: "nested JSON ...
// compiles down to Jumper/Popper steps"):
//
//   {"if": "inst.flag", "then": [...], "else": [...]}   If, then..., Goto, else...
//   {"while": "inst.flag", "test": [...], "do": [...]}  test..., WhileDo, do..., Goto back to test
//   {"do_while": "inst.flag", "do": [...]}              do..., DoWhile back to do
//   {"foreach": "inst.list", "as": "name", "do": [...]} Popper `name`, ForEach, do..., Goto back
//
// Blocks nest. The generated steps are instances named "<line>#<n>:<kind>" (the Popper of a foreach
// is named by "as", so the body can read name.element, name.index).

#include <map>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "morphomap/component/spec.hpp"
#include "morphomap/host/model.hpp"

namespace morphomap::host {

struct SyntheticInstance {
  std::string name;
  std::string type;
  std::map<std::string, ParamValue> params;
  nlohmann::json inputs;  // {"inlet": "instance.outlet"}
  std::string
      pointer;  // where the block names its condition (problems with the wiring point there)
};

/// Flattens one line. Plain names must be in `declared` (or made by an earlier block).
void compile_line(const nlohmann::json& steps, const std::string& pointer, const std::string& line,
                  std::set<std::string>& declared, std::vector<std::string>& out,
                  std::vector<SyntheticInstance>& synthetic, std::vector<Diagnostic>& problems);

}  // namespace morphomap::host
