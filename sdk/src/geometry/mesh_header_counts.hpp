#pragma once
// Internal: the element counts an OFF or PLY header claims, checked against the file's size before
// OpenMesh reads it. OpenMesh's readers trust them: an ASCII OFF claiming 2 billion vertices in a
// 20-byte file makes its reader loop 2 billion times on a stream that has ended (and the importer
// reserve room for them). Every element takes at least one byte of the file, so a count above the
// file's size is a hostile or broken header, refused at once.

#include <filesystem>

namespace morphomap::geometry_detail {

/// Throws MeshImportError naming the file, the element and its claimed count when an OFF or PLY
/// header claims more elements than the file has bytes, then checks a PLY's lists
/// (check_ply_lists); other formats, and headers it cannot read (left to OpenMesh to refuse), pass.
void check_header_counts(const std::filesystem::path& file);

}  // namespace morphomap::geometry_detail
