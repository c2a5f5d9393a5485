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

constexpr std::uint32_t kNoId = std::numeric_limits<std::uint32_t>::max();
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
    if (count > left() / 4) need(count * 4, what);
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
      std::vector<std::uint32_t> ids(map.capacity(), kNoId);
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
  if (!out) throw std::runtime_error("G-map save: the output stream failed");
}

GMap GMapSerializer::load(std::span<const std::byte> bytes, const std::string& source) {
  Reader r(bytes, source);
  const std::byte* magic = r.take(sizeof kMagic, "the magic 'MORPHOGM'");
  if (std::memcmp(magic, kMagic, sizeof kMagic) != 0) {
    std::string found;
    for (std::size_t k = 0; k < sizeof kMagic; ++k) {
      const auto c = static_cast<unsigned char>(magic[k]);
      found += c >= 32 && c < 127 ? static_cast<char>(c) : '?';
    }
    r.fail("not a MorphoMap G-map file: expected the magic 'MORPHOGM', found '" + found + "'", 0);
  }
  const std::uint32_t version = r.u32("the format version");
  if (version != kFormatVersion)
    r.fail("format version " + std::to_string(version) +
               " is not supported; this build reads version " + std::to_string(kFormatVersion),
           8);
  const std::uint32_t n = r.u32("the dimension");
  if (n < 1 || n > kMaxDimension)
    r.fail("dimension " + std::to_string(n) + " is out of range: expected 1.." +
               std::to_string(kMaxDimension),
           12);
  const std::uint64_t capacity = r.u64("the dart capacity");
  if (capacity >= kNoDart)
    r.fail("capacity " + std::to_string(capacity) + ": expected fewer than 2^32 - 1 darts", 16);
  const std::uint64_t live = r.u64("the live dart count");
  if (live > capacity)
    r.fail(std::to_string(live) + " live darts: expected at most the capacity, " +
               std::to_string(capacity),
           24);

  GMap map(n);
  for (unsigned i = 0; i <= n; ++i) {
    const std::uint64_t at = r.offset();
    auto alpha = r.u32s(
        capacity, "alpha_" + std::to_string(i) + " of " + std::to_string(capacity) + " darts");
    for (std::size_t d = 0; d < alpha.size(); ++d)
      if (alpha[d] >= capacity && !(i == 0 && alpha[d] == kNoDart))
        r.fail("alpha_" + std::to_string(i) + "(" + std::to_string(d) +
                   ") = " + std::to_string(alpha[d]) + ": expected a dart below the capacity " +
                   std::to_string(capacity),
               at + 4 * d);
    map.alpha_[i].assign(alpha.begin(), alpha.end());
  }
  const auto dead =
      static_cast<std::uint64_t>(std::count(map.alpha_[0].begin(), map.alpha_[0].end(), kNoDart));
  if (dead != capacity - live)
    r.fail("the header counts " + std::to_string(live) + " live darts but alpha_0 marks " +
               std::to_string(dead) + " of the " + std::to_string(capacity) + " as deleted",
           24);
  {
    const std::uint64_t at = r.offset();
    auto free_darts =
        r.u32s(capacity - live, "the free list of " + std::to_string(capacity - live) + " darts");
    std::size_t bad = 0;
    if (!unique_below(free_darts, capacity, bad))
      r.fail("free list entry " + std::to_string(free_darts[bad]) +
                 ": expected a distinct deleted dart",
             at + 4 * bad);
    for (std::size_t k = 0; k < free_darts.size(); ++k)
      if (map.alpha_[0][free_darts[k]] != kNoDart)
        r.fail("free list entry " + std::to_string(free_darts[k]) +
                   " is a live dart: expected a deleted one",
               at + 4 * k);
    map.free_darts_ = std::move(free_darts);
  }

  for (unsigned k = 0; k <= n + 1; ++k) {
    detail::CellLevel& l = *map.levels_[k];
    const std::string where = level_name(k, n);
    const std::uint64_t numbered_at = r.offset();
    const std::uint8_t numbered = r.u8("the numbered flag of the " + where);
    if (numbered > 1 || (numbered && k == n + 1))
      r.fail("numbered flag " + std::to_string(numbered) + " for the " + where + ": expected " +
                 (k == n + 1 ? "0" : "0 or 1"),
             numbered_at);
    l.numbered = numbered == 1;
    if (l.numbered) {
      l.id_capacity = r.u32("the id capacity of the " + where);
      const std::uint64_t free_at = r.offset();
      const std::uint64_t free_count = r.u64("the free id count of the " + where);
      if (free_count > l.id_capacity)
        r.fail(std::to_string(free_count) + " free ids for the " + where +
                   ": expected at most the id capacity " + std::to_string(l.id_capacity),
               free_at);
      const std::uint64_t ids_at = r.offset();
      l.cell_of =
          r.u32s(capacity, "the " + where + " ids of " + std::to_string(capacity) + " darts");
      for (std::size_t d = 0; d < l.cell_of.size(); ++d) {
        const bool alive = map.alpha_[0][d] != kNoDart;
        if (l.cell_of[d] >= l.id_capacity && (alive || l.cell_of[d] != kNoId))
          r.fail("dart " + std::to_string(d) + " has " + where + " id " +
                     std::to_string(l.cell_of[d]) + ": expected an id below " +
                     std::to_string(l.id_capacity),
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
    const std::uint64_t count_at = r.offset();
    const std::uint32_t columns = r.u32("the column count of the " + where);
    if (columns != 0 && k <= n && !l.numbered)
      r.fail(std::to_string(columns) + " columns on the " + where +
                 ", which have no cell ids: expected 0",
             count_at);
    const std::uint64_t expected_values = k == n + 1 ? capacity : l.id_capacity;
    for (std::uint32_t c = 0; c < columns; ++c) {
      const std::uint64_t name_at = r.offset();
      const std::string name =
          r.str("the name of column " + std::to_string(c) + " of the " + where);
      for (const auto& existing : l.columns)
        if (existing->name() == name)
          r.fail("attribute '" + name + "' appears twice on the " + where +
                     ": expected distinct names",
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
        r.fail("merge policy " + std::to_string(policy) + " of attribute '" + name +
                   "': expected 0..3",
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
        r.fail("attribute '" + name + "' has " + std::to_string(count) +
                   " values: expected at least " + std::to_string(expected_values) + ", one per " +
                   (k == n + 1 ? "dart slot" : "cell id"),
               values_at);
      const std::string what = std::to_string(count) + " values of attribute '" + name + "'";
      if (count > r.left() / value_size) r.need(count * value_size, what);
      const std::byte* data = r.take(count * value_size, what);
      try {
        l.columns.push_back(t->make(name, static_cast<MergePolicy>(policy), data, count));
      } catch (const std::invalid_argument& e) {
        r.fail(std::string("merge policy of attribute '") + name + "': " + e.what(), policy_at);
      }
    }
  }
  if (r.left() != 0)
    r.fail("unexpected data after the end of the map: " + std::to_string(r.left()) + " more bytes",
           r.offset());

  const Validity v = map.validate();
  if (!v.ok) {
    const std::uint64_t at =
        v.dart == kNoDart ? kHeaderBytes : kHeaderBytes + 4 * std::uint64_t{v.dart};
    throw SerializationError(source + ": byte " + std::to_string(at) +
                                 ": the data decodes but is not a valid G-map (" + v.rule +
                                 "): " + v.message,
                             at);
  }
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
