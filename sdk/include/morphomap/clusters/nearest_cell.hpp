#pragma once
// Nearest cell centre for many query points, through a uniform bucket grid: what a global
// clusterer's seeding needs on a million cells without comparing every point to every cell.

#include <cstdint>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

#include "morphomap/motion/afs.hpp"

namespace morphomap {

/// For every point of `points`, the index c with `usable[c]` != 0 whose `centres[c]` is nearest
/// (squared distance computed as (centre - point) in float; ties: the lowest index), or
/// 0xffffffff when no centre is usable. The same answer as comparing every point to every centre,
/// in about (points + centres) time for centres spread over a surface or a volume.
void nearest_centres(std::span<const glm::vec3> centres, std::span<const std::uint8_t> usable,
                     const FrameView& points, std::vector<std::uint32_t>& nearest);

}  // namespace morphomap
