#pragma once
// Save and load a G-map with its cell ids and attribute columns in a versioned binary form.
//
// Format version 2 (version 1 files, which end after the levels, load too), little-endian, no padding (u8/u32/u64 = unsigned integers of 1/4/8 bytes,
// str = u32 length + bytes):
//
//   magic "MORPHOGM" (8 bytes) | u32 format version | u32 dimension n
//   u64 capacity (dart slots, deleted ones included) | u64 live dart count
//   n + 1 times: capacity x u32, the array of alpha_i (alpha_0 = 0xffffffff marks a deleted dart)
//   (capacity - live) x u32: the free list of deleted darts, in recycling order
//   n + 2 levels (cells of dimension 0..n, then the darts):
//     u8 numbered; if numbered: u32 id capacity | u64 free id count | capacity x u32 cell ids |
//                               free id count x u32 free ids
//     u32 column count; per column: str name | str type | u8 merge policy | u32 value size |
//                                   u64 value count | value count x value size bytes
//   version 2: u32 material name count | that many str names | str material library
//
// Column types the loader knows: float, double, int32, uint32, int64, uint8, vec2, vec3, vec4,
// dvec3 (attribute_type_name). A column of another type is refused on save, naming it, so a
// saved file can always be loaded. A column with the custom merge policy loads with a no-op merge
// function in place of its own (which is code, not data): it merges as keep_first, and keeps the
// custom policy, until set_merge_function is called.
//
// Loading checks every size and index against the file and the map (truncation, bad magic,
// unsupported version, unknown type, out-of-range darts or ids) and throws SerializationError with
// the byte offset and what was expected there; a loaded map passes validate().

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <iosfwd>
#include <span>
#include <stdexcept>
#include <string>

#include "morphomap/topology/gmap.hpp"

namespace morphomap {

class SerializationError : public std::runtime_error {
 public:
  SerializationError(const std::string& message, std::uint64_t offset)
      : std::runtime_error(message), offset_(offset) {}
  /// Byte offset in the input where the problem was found.
  std::uint64_t offset() const { return offset_; }

 private:
  std::uint64_t offset_;
};

class GMapSerializer {
 public:
  static constexpr char kMagic[8] = {'M', 'O', 'R', 'P', 'H', 'O', 'G', 'M'};
  static constexpr std::uint32_t kFormatVersion = 2;
  static constexpr std::uint32_t kOldestFormatVersion = 1;

  /// Writes the map. Throws std::invalid_argument (before writing anything) when a column cannot
  /// be saved, naming the attribute, its level and its type; std::runtime_error when the stream
  /// fails.
  static void save(const GMap& map, std::ostream& out);
  /// Reads a map from bytes; `source` names the input in messages.
  static GMap load(std::span<const std::byte> bytes, const std::string& source = "<memory>");
  /// Reads the rest of the stream, then load(bytes).
  static GMap load(std::istream& in, const std::string& source = "<stream>");
};

/// Saves to a file through a temporary beside it, renamed on success, so that an interrupted save
/// never leaves a half-written file under the final name.
void save_gmap(const GMap& map, const std::filesystem::path& file);
GMap load_gmap(const std::filesystem::path& file);

}  // namespace morphomap
