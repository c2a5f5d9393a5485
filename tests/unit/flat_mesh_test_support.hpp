#pragma once
// Helpers shared by the FlatMesh tests (2-maps in frame_kernels_test.cpp, 3-maps in
// flat_mesh_volume_test.cpp).

#include <algorithm>
#include <cstdint>
#include <utility>
#include <vector>

#include "morphomap/geometry/flat_mesh.hpp"

namespace morphomap::test {

/// Every face's edges as (corner, next corner) vertex pairs, sorted: on a consistently oriented
/// manifold surface each appears once.
inline std::vector<std::pair<std::uint32_t, std::uint32_t>> directed_edges(const FlatMesh& mesh) {
  std::vector<std::pair<std::uint32_t, std::uint32_t>> directed;
  for (std::size_t f = 0; f < mesh.face_count(); ++f)
    for (std::uint32_t k = mesh.face_offsets()[f]; k < mesh.face_offsets()[f + 1]; ++k) {
      const std::uint32_t next =
          k + 1 < mesh.face_offsets()[f + 1] ? k + 1 : mesh.face_offsets()[f];
      directed.emplace_back(mesh.corners()[k], mesh.corners()[next]);
    }
  std::sort(directed.begin(), directed.end());
  return directed;
}

}  // namespace morphomap::test
