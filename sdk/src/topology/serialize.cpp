#include "morphomap/topology/serialize.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cstring>
#include <fstream>
#include <istream>
#include <iterator>
#include <limits>
#include <memory>
#include <ostream>
#include <vector>

#include "morphomap/io/write_atomically.hpp"

namespace morphomap {

static_assert(std::endian::native == std::endian::little,
              "the G-map format is little-endian and is written with raw copies; add byte swapping "
              "to serialize.cpp before building for a big-endian host");

namespace {

constexpr std::uint32_t kUnnumbered = std::numeric_limits<std::uint32_t>::max();
constexpr std::uint64_t kHeaderBytes = 32;  // magic, version, dimension, capacity, live darts

// --- the column types a file may hold ------------------------------------------------------------

using ColumnFactory = std::unique_ptr<AttributeColumnBase> (*)(const std::string&, MergePolicy,
                                                               const std::byte*, std::size_t);
struct ColumnType {
  std::string name;
  std::uint32_t value_size;
  ColumnFactory make;
};

template <class T>
std::unique_ptr<AttributeColumnBase> make_column(const std::string& name, MergePolicy policy,
                                                 const std::byte* data, std::size_t count) {
  auto column = std::make_unique<AttributeColumn<T>>(name, MergePolicy::keep_first);
  // The stored policy goes through the checked setters. A custom policy's function is code and is
  // not in the file: a no-op stands in for it, which merges exactly like keep_first and keeps the
  // policy (and so the bytes of a re-save) until the owner calls set_merge_function.
  if (policy == MergePolicy::custom) {
    column->set_merge_function([](T&, const T&) {});
  } else {
    column->set_merge_policy(policy);
  }
  column->values().resize(count);
  if (count != 0) std::memcpy(column->values().data(), data, count * sizeof(T));
  return column;
}

template <class T>
ColumnType column_type() {
  return {attribute_type_name<T>(), static_cast<std::uint32_t>(sizeof(T)), &make_column<T>};
}

const std::vector<ColumnType>& column_types() {
  static const std::vector<ColumnType> types{
      column_type<float>(),         column_type<double>(),       column_type<std::int32_t>(),
      column_type<std::uint32_t>(), column_type<std::int64_t>(), column_type<std::uint8_t>(),
      column_type<glm::vec2>(),     column_type<glm::vec3>(),    column_type<glm::vec4>(),
      column_type<glm::dvec3>()};
  return types;
}

const ColumnType* find_type(const std::string& name) {
  for (const auto& t : column_types())
    if (t.name == name) return &t;
  return nullptr;
}

std::string known_types() {
  std::string out;
  for (const auto& t : column_types()) out += (out.empty() ? "" : ", ") + t.name;
  return out;
}

std::string level_name(unsigned level, unsigned n) {
  return level == n + 1 ? std::string("darts") : std::to_string(level) + "-cells";
}

// --- writing -----------------------------------------------------------------------------------

class Writer {
 public:
  explicit Writer(std::ostream& out) : out_(out) {}
  void bytes(const void* data, std::size_t n) {
    out_.write(static_cast<const char*>(data), static_cast<std::streamsize>(n));
  }
  void u8(std::uint8_t v) { bytes(&v, 1); }
  void u32(std::uint32_t v) { bytes(&v, 4); }
  void u64(std::uint64_t v) { bytes(&v, 8); }
  void str(const std::string& s) {
    u32(static_cast<std::uint32_t>(s.size()));
    bytes(s.data(), s.size());
  }
  void u32s(std::span<const std::uint32_t> v) { bytes(v.data(), v.size() * 4); }

 private:
  std::ostream& out_;
};

// --- reading -----------------------------------------------------------------------------------

class Reader {
 public:
  Reader(std::span<const std::byte> bytes, const std::string& source)
      : bytes_(bytes), source_(source) {}

  std::uint64_t offset() const { return pos_; }
  std::uint64_t left() const { return bytes_.size() - pos_; }

  [[noreturn]] void fail(const std::string& what, std::uint64_t at) const {
    throw SerializationError(source_ + ": byte " + std::to_string(at) + ": " + what, at);
  }
  void need(std::uint64_t n, const std::string& what) const {
    if (n > left())
      fail("truncated: expected " + what + " (" + std::to_string(n) + " bytes) but only " +
               std::to_string(left()) + " bytes are left",
           pos_);
  }
  /// `count` items of `size` bytes each; a count whose byte size does not even fit in 64 bits is
  /// refused as truncated too (count * size would wrap around and pass the check).
  void need_items(std::uint64_t count, std::uint64_t size, const std::string& what) const {
    if (count <= left() / size) return;
    const bool wraps = count > std::numeric_limits<std::uint64_t>::max() / size;
    fail("truncated: expected " + what + " (" +
             (wraps ? std::to_string(count) + " x " + std::to_string(size)
                    : std::to_string(count * size)) +
             " bytes) but only " + std::to_string(left()) + " bytes are left",
         pos_);
  }
  const std::byte* take(std::uint64_t n, const std::string& what) {
    need(n, what);
    const std::byte* p = bytes_.data() + pos_;
    pos_ += n;
    return p;
  }
  template <class T>
  T scalar(const std::string& what) {
    T v;
    std::memcpy(&v, take(sizeof(T), what), sizeof(T));
    return v;
  }
  std::uint8_t u8(const std::string& what) { return scalar<std::uint8_t>(what); }
  std::uint32_t u32(const std::string& what) { return scalar<std::uint32_t>(what); }
  std::uint64_t u64(const std::string& what) { return scalar<std::uint64_t>(what); }
  std::string str(const std::string& what) {
    const std::uint32_t n = u32("the length of " + what);
    const std::byte* p = take(n, what);
    return std::string(reinterpret_cast<const char*>(p), n);
  }
  /// count u32 values; the size is checked against the input before anything is allocated
  std::vector<std::uint32_t> u32s(std::uint64_t count, const std::string& what) {
    need_items(count, 4, what);
    const std::byte* p = take(count * 4, what);
    std::vector<std::uint32_t> v(count);
    if (count != 0) std::memcpy(v.data(), p, count * 4);
    return v;
  }

 private:
  std::span<const std::byte> bytes_;
  const std::string& source_;
  std::uint64_t pos_ = 0;
};

// Unique values below `bound`; the offset of the first offender, or nothing.
bool unique_below(const std::vector<std::uint32_t>& values, std::uint64_t bound, std::size_t& bad) {
  std::vector<std::uint8_t> seen(bound, 0);
  for (std::size_t k = 0; k < values.size(); ++k) {
    if (values[k] >= bound || seen[values[k]]) {
      bad = k;
      return false;
    }
    seen[values[k]] = 1;
  }
  return true;
}

// --- loading, one part of the format after the other
// ----------------------------------------------

struct Header {
  std::uint32_t version = 0;
  std::uint32_t dimension = 0;
  std::uint64_t capacity = 0;  // dart slots, deleted ones included
  std::uint64_t live = 0;
};

void read_magic(Reader& r) {
  const std::byte* magic = r.take(sizeof GMapSerializer::kMagic, "the magic 'MORPHOGM'");
  if (std::memcmp(magic, GMapSerializer::kMagic, sizeof GMapSerializer::kMagic) == 0) return;
  std::string found;
  for (std::size_t k = 0; k < sizeof GMapSerializer::kMagic; ++k) {
    const auto c = static_cast<unsigned char>(magic[k]);
    found += c >= 32 && c < 127 ? static_cast<char>(c) : '?';
  }
  r.fail("not a MorphoMap G-map file: expected the magic 'MORPHOGM', found '" + found + "'", 0);
}

Header read_header(Reader& r) {
  read_magic(r);
  const std::uint32_t version = r.u32("the format version");
  if (version < GMapSerializer::kOldestFormatVersion || version > GMapSerializer::kFormatVersion)
    r.fail("format version " + std::to_string(version) +
               " is not supported; this build reads versions " +
               std::to_string(GMapSerializer::kOldestFormatVersion) + " to " +
               std::to_string(GMapSerializer::kFormatVersion),
           8);
  Header h;
  h.version = version;
  h.dimension = r.u32("the dimension");
  if (h.dimension < 1 || h.dimension > kMaxDimension)
    r.fail("dimension " + std::to_string(h.dimension) + " is out of range: expected 1.." +
               std::to_string(kMaxDimension),
           12);
  h.capacity = r.u64("the dart capacity");
  if (h.capacity >= kNoDart)
    r.fail("capacity " + std::to_string(h.capacity) + ": expected fewer than 2^32 - 1 darts", 16);
  h.live = r.u64("the live dart count");
  if (h.live > h.capacity)
    r.fail(std::to_string(h.live) + " live darts: expected at most the capacity, " +
               std::to_string(h.capacity),
           24);
  return h;
}

/// alpha_i of every dart slot, each a dart below the capacity (or, for alpha_0, the deleted mark).
std::vector<std::uint32_t> read_involution(Reader& r, unsigned i, std::uint64_t capacity) {
  const std::uint64_t at = r.offset();
  auto alpha =
      r.u32s(capacity, "alpha_" + std::to_string(i) + " of " + std::to_string(capacity) + " darts");
  for (std::size_t d = 0; d < alpha.size(); ++d)
    if (alpha[d] >= capacity && !(i == 0 && alpha[d] == kNoDart))
      r.fail("alpha_" + std::to_string(i) + "(" + std::to_string(d) +
                 ") = " + std::to_string(alpha[d]) + ": expected a dart below the capacity " +
                 std::to_string(capacity),
             at + 4 * d);
  return alpha;
}

void check_deleted_count(Reader& r, std::span<const Dart> alpha0, const Header& h) {
  const auto dead = static_cast<std::uint64_t>(std::count(alpha0.begin(), alpha0.end(), kNoDart));
  if (dead != h.capacity - h.live)
    r.fail("the header counts " + std::to_string(h.live) + " live darts but alpha_0 marks " +
               std::to_string(dead) + " of the " + std::to_string(h.capacity) + " as deleted",
           24);
}

/// The free list: distinct darts that alpha_0 marks as deleted.
std::vector<std::uint32_t> read_free_darts(Reader& r, std::span<const Dart> alpha0,
                                           const Header& h) {
  const std::uint64_t at = r.offset();
  const std::uint64_t count = h.capacity - h.live;
  auto free_darts = r.u32s(count, "the free list of " + std::to_string(count) + " darts");
  std::size_t bad = 0;
  if (!unique_below(free_darts, h.capacity, bad))
    r.fail(
        "free list entry " + std::to_string(free_darts[bad]) + ": expected a distinct deleted dart",
        at + 4 * bad);
  for (std::size_t k = 0; k < free_darts.size(); ++k)
    if (alpha0[free_darts[k]] != kNoDart)
      r.fail("free list entry " + std::to_string(free_darts[k]) +
                 " is a live dart: expected a deleted one",
             at + 4 * k);
  return free_darts;
}

/// A numbered level's id capacity, the id of every dart slot (deleted darts carry none) and the
/// recycled ids.
void read_cell_ids(Reader& r, detail::CellLevel& l, const std::string& where,
                   std::span<const Dart> alpha0, std::uint64_t capacity) {
  const std::uint64_t capacity_at = r.offset();
  l.id_capacity = r.u32("the id capacity of the " + where);
  const std::uint64_t free_at = r.offset();
  const std::uint64_t free_count = r.u64("the free id count of the " + where);
  if (free_count > l.id_capacity)
    r.fail(std::to_string(free_count) + " free ids for the " + where +
               ": expected at most the id capacity " + std::to_string(l.id_capacity),
           free_at);
  // Every id is a cell's (of a dart or more) or free, so a valid map's id capacity is at most the
  // darts plus the free ids, both backed by bytes of the file: checked before anything the size
  // of the id capacity is allocated (4 bytes of file could otherwise claim 2^32 ids).
  if (l.id_capacity > capacity + free_count)
    r.fail("id capacity " + std::to_string(l.id_capacity) + " of the " + where +
               ": expected at most the " + std::to_string(capacity) + " dart slots plus the " +
               std::to_string(free_count) + " free ids (every id belongs to a cell or is free)",
           capacity_at);
  const std::uint64_t ids_at = r.offset();
  l.cell_of = r.u32s(capacity, "the " + where + " ids of " + std::to_string(capacity) + " darts");
  for (std::size_t d = 0; d < l.cell_of.size(); ++d) {
    const bool alive = alpha0[d] != kNoDart;
    if (l.cell_of[d] >= l.id_capacity && (alive || l.cell_of[d] != kUnnumbered))
      r.fail("dart " + std::to_string(d) + " has " + where + " id " + std::to_string(l.cell_of[d]) +
                 ": expected an id below " + std::to_string(l.id_capacity),
             ids_at + 4 * d);
  }
  const std::uint64_t list_at = r.offset();
  l.free_ids = r.u32s(free_count, "the free " + where + " ids");
  std::size_t bad = 0;
  if (!unique_below(l.free_ids, l.id_capacity, bad))
    r.fail("free " + where + " id " + std::to_string(l.free_ids[bad]) +
               ": expected distinct ids below " + std::to_string(l.id_capacity),
           list_at + 4 * bad);
}

/// One attribute column of a level: a new name, a known type with its value size, a merge policy
/// and at least one value per cell id (per dart slot at the dart level).
void read_column(Reader& r, detail::CellLevel& l, const std::string& where, std::uint32_t c,
                 std::uint64_t expected_values, bool dart_level) {
  const std::uint64_t name_at = r.offset();
  const std::string name = r.str("the name of column " + std::to_string(c) + " of the " + where);
  for (const auto& existing : l.columns)
    if (existing->name() == name)
      r.fail("attribute '" + name + "' appears twice on the " + where + ": expected distinct names",
             name_at);
  const std::uint64_t type_at = r.offset();
  const std::string type = r.str("the type of attribute '" + name + "'");
  const ColumnType* t = find_type(type);
  if (!t)
    r.fail("attribute '" + name + "' on the " + where + " has the unknown type '" + type +
               "': expected one of " + known_types(),
           type_at);
  const std::uint64_t policy_at = r.offset();
  const std::uint8_t policy = r.u8("the merge policy of attribute '" + name + "'");
  if (policy > static_cast<std::uint8_t>(MergePolicy::custom))
    r.fail("merge policy " + std::to_string(policy) + " of attribute '" + name + "': expected 0..3",
           policy_at);
  const std::uint64_t size_at = r.offset();
  const std::uint32_t value_size = r.u32("the value size of attribute '" + name + "'");
  if (value_size != t->value_size)
    r.fail("attribute '" + name + "' of type " + type + " has " + std::to_string(value_size) +
               "-byte values: expected " + std::to_string(t->value_size),
           size_at);
  const std::uint64_t values_at = r.offset();
  const std::uint64_t count = r.u64("the value count of attribute '" + name + "'");
  if (count < expected_values)
    r.fail("attribute '" + name + "' has " + std::to_string(count) + " values: expected at least " +
               std::to_string(expected_values) + ", one per " +
               (dart_level ? "dart slot" : "cell id"),
           values_at);
  const std::string what = std::to_string(count) + " values of attribute '" + name + "'";
  r.need_items(count, value_size, what);
  const std::byte* data = r.take(count * value_size, what);
  try {
    l.columns.push_back(t->make(name, static_cast<MergePolicy>(policy), data, count));
  } catch (const std::invalid_argument& e) {
    r.fail(std::string("merge policy of attribute '") + name + "': " + e.what(), policy_at);
  }
}

/// Level k (cells of dimension k, or the darts for k = n + 1): whether it is numbered, its cell
/// ids if so, then its attribute columns.
void read_level(Reader& r, detail::CellLevel& l, unsigned k, unsigned n,
                std::span<const Dart> alpha0, std::uint64_t capacity) {
  const std::string where = level_name(k, n);
  const bool dart_level = k == n + 1;
  const std::uint64_t numbered_at = r.offset();
  const std::uint8_t numbered = r.u8("the numbered flag of the " + where);
  if (numbered > 1 || (numbered && dart_level))
    r.fail("numbered flag " + std::to_string(numbered) + " for the " + where + ": expected " +
               (dart_level ? "0" : "0 or 1"),
           numbered_at);
  l.numbered = numbered == 1;
  if (l.numbered) read_cell_ids(r, l, where, alpha0, capacity);
  const std::uint64_t count_at = r.offset();
  const std::uint32_t columns = r.u32("the column count of the " + where);
  if (columns != 0 && !dart_level && !l.numbered)
    r.fail(std::to_string(columns) + " columns on the " + where +
               ", which have no cell ids: expected 0",
           count_at);
  const std::uint64_t expected_values = dart_level ? capacity : l.id_capacity;
  for (std::uint32_t c = 0; c < columns; ++c)
    read_column(r, l, where, c, expected_values, dart_level);
}

/// A map that decodes must also be a G-map; the offset named is that of the first broken dart.
void check_valid(const GMap& map, const std::string& source) {
  const Validity v = map.validate();
  if (v.ok) return;
  const std::uint64_t at =
      v.dart == kNoDart ? kHeaderBytes : kHeaderBytes + 4 * std::uint64_t{v.dart};
  throw SerializationError(source + ": byte " + std::to_string(at) +
                               ": the data decodes but is not a valid G-map (" + v.rule +
                               "): " + v.message,
                           at);
}

}  // namespace

void GMapSerializer::save(const GMap& map, std::ostream& out) {
  const unsigned n = map.dimension_;
  // refuse before writing anything
  for (unsigned k = 0; k <= n + 1; ++k)
    for (const auto& c : map.levels_[k]->columns) {
      const std::string where =
          "attribute '" + c->name() + "' on " + level_name(k, n) + " (type " + c->type_name() + ")";
      if (!c->is_trivially_serializable())
        throw std::invalid_argument("cannot save " + where +
                                    ": its values are not trivially copyable");
      if (!find_type(c->type_name()))
        throw std::invalid_argument("cannot save " + where + ": the loader knows only the types " +
                                    known_types());
    }
  Writer w(out);
  w.bytes(kMagic, sizeof kMagic);
  w.u32(kFormatVersion);
  w.u32(n);
  w.u64(map.capacity());
  w.u64(map.dart_count());
  for (unsigned i = 0; i <= n; ++i) w.u32s(map.alpha_[i]);
  w.u32s(map.free_darts_);
  for (unsigned k = 0; k <= n + 1; ++k) {
    const detail::CellLevel& l = *map.levels_[k];
    const bool numbered = k <= n && l.numbered;
    w.u8(numbered ? 1 : 0);
    if (numbered) {
      w.u32(l.id_capacity);
      w.u64(l.free_ids.size());
      // cell ids are kept for every dart slot; deleted darts carry no id
      std::vector<std::uint32_t> ids(map.capacity(), kUnnumbered);
      std::copy_n(l.cell_of.begin(), std::min(l.cell_of.size(), ids.size()), ids.begin());
      w.u32s(ids);
      w.u32s(l.free_ids);
    }
    w.u32(static_cast<std::uint32_t>(l.columns.size()));
    for (const auto& c : l.columns) {
      w.str(c->name());
      w.str(c->type_name());
      w.u8(static_cast<std::uint8_t>(c->merge_policy()));
      const ColumnType* type = find_type(c->type_name());  // known: checked above
      w.u32(type ? type->value_size : 0);
      w.u64(c->size());
      c->write(out);
    }
  }
  w.u32(static_cast<std::uint32_t>(map.material_names_.size()));
  for (const auto& name : map.material_names_) w.str(name);
  w.str(map.material_library_);
  if (!out) throw std::runtime_error("G-map save: the output stream failed");
}

GMap GMapSerializer::load(std::span<const std::byte> bytes, const std::string& source) {
  Reader r(bytes, source);
  const Header h = read_header(r);
  GMap map(h.dimension);
  for (unsigned i = 0; i <= h.dimension; ++i) {
    const auto alpha = read_involution(r, i, h.capacity);
    map.alpha_[i].assign(alpha.begin(), alpha.end());
  }
  const std::span<const Dart> alpha0 = map.alpha_[0];
  check_deleted_count(r, alpha0, h);
  map.free_darts_ = read_free_darts(r, alpha0, h);
  for (unsigned k = 0; k <= h.dimension + 1; ++k)
    read_level(r, *map.levels_[k], k, h.dimension, alpha0, h.capacity);
  if (h.version >= 2) {
    // each name takes at least its 4-byte length, so the count is bounded by the file's size
    const std::uint32_t names = r.u32("the material name count");
    for (std::uint32_t m = 0; m < names; ++m)
      map.material_names_.push_back(r.str("material name " + std::to_string(m)));
    map.material_library_ = r.str("the material library");
  }
  if (r.left() != 0)
    r.fail("unexpected data after the end of the map: " + std::to_string(r.left()) + " more bytes",
           r.offset());
  check_valid(map, source);
  return map;
}

GMap GMapSerializer::load(std::istream& in, const std::string& source) {
  std::vector<char> data{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  return load(std::as_bytes(std::span<const char>(data)), source);
}

void save_gmap(const GMap& map, const std::filesystem::path& file) {
  write_atomically(file, [&](std::ostream& out) { GMapSerializer::save(map, out); });
}

GMap load_gmap(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw SerializationError(file.string() + ": cannot open the file", 0);
  return GMapSerializer::load(in, file.string());
}

}  // namespace morphomap
