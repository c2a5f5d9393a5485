#pragma once
// The built-in `flow` pack: the control-flow components every model may use without listing a
// pack. Structured blocks in a model's lines (if / while / do_while / foreach) compile to them.

#include "morphomap/pack/pack.hpp"

namespace morphomap::host {

/// The header of the built-in pack (no library behind it).
const PackHeader& flow_pack_header();

}  // namespace morphomap::host
