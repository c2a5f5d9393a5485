#pragma once
// One palette for every picture MorphoMap makes: the renderer colours components and clusters
// with it, and exporters that write face colours use it too, so a cluster has the same colour in
// a mesh file viewed elsewhere as in `morphomap render`.

#include <cstdint>

#include <glm/vec3.hpp>

namespace morphomap {

/// The i-th colour of a palette of well-separated, mid-bright hues (deterministic, RGB in [0, 1]).
glm::vec3 palette_color(std::uint32_t i);

}  // namespace morphomap
