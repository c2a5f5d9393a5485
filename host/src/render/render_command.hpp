#pragma once
// `morphomap render`: mesh frames (a run directory or files) to PNG images through offscreen
// OpenGL, with an optional contact sheet. See docs/rendering.md.

#include "subcommand.hpp"

namespace morphomap::host {

Subcommand add_render_command(CLI::App& app);

}  // namespace morphomap::host
