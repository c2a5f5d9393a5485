#pragma once
// Internal: the lengths of a PLY file's lists (a face's vertex count) checked against the bytes
// that follow them, before OpenMesh reads the file. OpenMesh's PLY reader trusts a list's length:
// a face claiming 2 billion vertices in a 200-byte file made it gather 2 billion indices from an
// ended stream. Walking the body by the header's elements and properties costs one pass over the
// file and no allocation by a claimed size.

#include <filesystem>

namespace morphomap::geometry_detail {

/// Throws MeshImportError naming the file, the element, its index and the claimed length when a
/// list is longer than the rest of the file could hold (a byte per item in ASCII, the item size
/// in binary). A header or body it cannot follow is left to OpenMesh to refuse.
void check_ply_lists(const std::filesystem::path& file);

}  // namespace morphomap::geometry_detail
