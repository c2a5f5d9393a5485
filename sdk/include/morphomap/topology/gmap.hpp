#pragma once
// The n-dimensional generalized map (Lienhardt 1994). The dimension is a run-time value so that
// a single type crosses the plugin boundary.
//
// Storage is structure-of-arrays: alpha_i is one array of 32-bit dart indices per i. A free dart
// is a fixed point (alpha_i(d) == d). A deleted dart has alpha_0 == kNoDart and waits in a free
// list to be recycled; compact() closes the holes.
//
// Two levels of operations:
// - link/unlink touch one pair of alpha_i and keep nothing else: builders and importers use them,
//   then call rebuild_cell_ids(); validate() tells whether the result is a G-map.
// - sew/unsew act on whole orbits, keep alpha_i alpha_j an involution for j >= i + 2 by
//   construction, and keep cell ids and attributes consistent (split = copy, merge = policy).

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "morphomap/topology/attributes.hpp"
#include "morphomap/topology/dart.hpp"
#include "morphomap/topology/marker.hpp"

namespace morphomap {

/// Where attributes live: on darts, or on the cells of one dimension.
inline constexpr unsigned kDartLevel = kMaxDimension + 1;

namespace detail {
/// Leaves new elements uninitialised on resize(n): builders overwrite every involution entry, so
/// zeroing 4 bytes per dart per alpha first would be wasted memory traffic.
template <class T>
struct UninitializedAllocator : std::allocator<T> {
  template <class U>
  struct rebind {
    using other = UninitializedAllocator<U>;
  };
  UninitializedAllocator() = default;
  template <class U>
  UninitializedAllocator(const UninitializedAllocator<U>&) noexcept {}
  template <class U, class... Args>
  void construct(U* p, Args&&... args) {
    if constexpr (sizeof...(Args) == 0) {
      ::new (static_cast<void*>(p)) U;
    } else {
      ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
    }
  }
};
using DartArray = std::vector<Dart, UninitializedAllocator<Dart>>;

/// The cell ids and attribute columns of one cell dimension (or of the darts themselves).
struct CellLevel {
  bool numbered = false;                // cell ids exist for this dimension
  std::vector<std::uint32_t> cell_of;   // per dart: its cell id (unused at the dart level)
  std::vector<std::uint32_t> free_ids;  // recycled ids
  std::uint32_t id_capacity = 0;        // one past the largest id ever handed out
  std::vector<std::unique_ptr<AttributeColumnBase>> columns;

  CellLevel() = default;
  CellLevel(const CellLevel& other);
};
}  // namespace detail

/// A typed handle on one attribute column. Cheap to copy; valid while the column exists.
template <class T>
class Attribute {
 public:
  Attribute() = default;
  Attribute(AttributeColumn<T>* column, const std::vector<std::uint32_t>* cell_of)
      : column_(column), cell_of_(cell_of) {}

  /// The value of the cell (or the dart) that d belongs to.
  T& operator[](Dart d) { return (*column_)[slot(d)]; }
  const T& operator[](Dart d) const { return (*column_)[slot(d)]; }
  /// Direct access by cell id, for data-parallel loops over cells.
  T& at_slot(std::uint32_t s) { return (*column_)[s]; }
  std::uint32_t slot(Dart d) const { return cell_of_ ? (*cell_of_)[d] : d; }
  AttributeColumn<T>& column() { return *column_; }
  explicit operator bool() const { return column_ != nullptr; }

 private:
  AttributeColumn<T>* column_ = nullptr;
  const std::vector<std::uint32_t>* cell_of_ = nullptr;
};

/// The result of validate(): the first broken rule, the dart where it breaks, and a sentence.
struct Validity {
  bool ok = true;
  std::string rule;  // "range", "involution", "commutation", "cell-id", "cell-count", ...
  Dart dart = kNoDart;
  std::string message;
  explicit operator bool() const { return ok; }
};

/// One link that sew or unsew made (linked) or broke: a and b are, or were, alpha_i partners.
struct LinkChange {
  Dart a = kNoDart;
  Dart b = kNoDart;
  std::uint8_t alpha = 0;
  bool linked = false;
};

/// A cell an unsew split off: at `dimension`, the piece holding `dart` became the new cell `id`,
/// and the piece holding `from_dart` kept the id `from` of the cell it was part of.
struct CellSplit {
  std::uint32_t dimension = 0;
  std::uint32_t from = 0, id = 0;
  Dart from_dart = kNoDart, dart = kNoDart;
};

/// Cells a sew merged: at `dimension`, the cell `gone` joined the cell `kept` (which holds
/// `dart`); `gone`'s id was freed.
struct CellMerge {
  std::uint32_t dimension = 0;
  std::uint32_t kept = 0, gone = 0;
  Dart dart = kNoDart;
};

/// A place in a map's change journal (GMap::journal_mark()). The epoch names one history of one
/// map: no two maps, and no two histories of a map broken by an untracked change, share it.
struct JournalMark {
  std::uint64_t epoch = 0;
  std::size_t position = 0;
  friend bool operator==(const JournalMark&, const JournalMark&) = default;
};

/// Running totals of the topological operations applied to a map, for run reports.
struct TopologyEvents {
  std::uint64_t sews = 0;
  std::uint64_t unsews = 0;
  std::uint64_t removed_darts = 0;
};

/// The dart attribute (std::uint32_t) naming the material of the dart's face: see
/// GMap::material_names().
inline const std::string kMaterialAttribute = "material";

class GMap {
 public:
  explicit GMap(unsigned dimension);
  GMap(const GMap& other);
  GMap& operator=(const GMap& other);
  GMap(GMap&&) noexcept;
  GMap& operator=(GMap&&) noexcept;
  ~GMap();

  unsigned dimension() const { return dimension_; }

  // --- darts ------------------------------------------------------------------
  /// One past the largest dart index in use (live or deleted): the bound of every dart loop.
  std::size_t capacity() const { return alpha_[0].size(); }
  std::size_t dart_count() const { return capacity() - free_darts_.size(); }
  bool is_alive(Dart d) const { return d < capacity() && alpha_[0][d] != kNoDart; }

  /// A new dart, free for every alpha, in a cell of its own for every embedded dimension
  /// (attributes default-initialised). Deleted darts are recycled first.
  Dart add_dart();
  /// Appends `count` new free darts at the end and returns the first: builders fill them directly.
  /// Cell ids are not assigned; call rebuild_cell_ids() after linking them. With
  /// `free_darts = false` the new involution entries are left unwritten: the caller must write
  /// every alpha_i of every new dart before anything reads the map.
  Dart append_darts(std::size_t count, bool free_darts = true);
  void reserve(std::size_t darts);

  /// Removes a dart that is free for every alpha (an isolated dart).
  void remove_isolated_dart(Dart d);
  /// Removes the connected component of d with its cells and attribute values.
  void remove_connected_component(Dart d);
  /// Removes the n-cell (volume of a 3-map, face of a 2-map) of d: its alpha_n links are unsewn
  /// first, splitting the neighbours' cells as needed.
  void remove_top_cell(Dart d);

  /// Moves the live darts to [0, dart_count()) keeping their order, renumbers the cell ids the
  /// same way, and returns old index -> new index (kNoDart for deleted darts).
  std::vector<Dart> compact();

  // --- involutions --------------------------------------------------------------
  Dart alpha(unsigned i, Dart d) const { return alpha_[i][d]; }
  bool is_free(unsigned i, Dart d) const { return alpha_[i][d] == d; }
  /// The raw array of alpha_i, for data-parallel loops (read only).
  std::span<const Dart> alpha_array(unsigned i) const { return alpha_[i]; }
  /// Builders only: the writable array of alpha_i (starts a new journal epoch).
  std::span<Dart> alpha_array_for_building(unsigned i) {
    restart_journal();
    return alpha_[i];
  }

  /// Low level: alpha_i(d) = e and alpha_i(e) = d, nothing else checked or updated (starts a new
  /// journal epoch).
  void link(unsigned i, Dart d, Dart e);
  /// Low level: makes d and its alpha_i partner free for alpha_i (starts a new journal epoch).
  void unlink(unsigned i, Dart d);

  /// Why sew(i, d, e) is impossible (darts, rule), or nothing when it is possible.
  std::optional<std::string> why_not_sewable(unsigned i, Dart d, Dart e) const;
  /// Links alpha_i over the orbits of d and e for every alpha but alpha_{i-1}, alpha_i,
  /// alpha_{i+1}, matched by the isomorphism that sends d to e; merges the cells this joins
  /// (attribute values by each column's MergePolicy: the merged cell that holds d keeps the id of
  /// d's cell, "second" is e's cell; any other merged cell is the first pair of darts reaching it,
  /// and a sew that folds more than two cells into one merges them all, see merge_all). Throws
  /// TopologyError, touching nothing, when the sew is impossible. Returns the merges it made in
  /// the numbered dimensions (a view valid until the map's next sew or unsew; may be ignored).
  std::span<const CellMerge> sew(unsigned i, Dart d, Dart e);
  /// Same as sew, but returns false with the reason instead of throwing; its merges are then
  /// last_merges().
  bool try_sew(unsigned i, Dart d, Dart e, std::string* why = nullptr);
  /// Unlinks alpha_i over the orbit of d (the same involutions as sew) and splits the cells this
  /// disconnects: every new cell receives a copy of the attribute values of the cell it came from.
  /// Throws TopologyError if d is free for alpha_i. Returns the cells it split off in the
  /// numbered dimensions (a view valid until the map's next sew or unsew; may be ignored).
  std::span<const CellSplit> unsew(unsigned i, Dart d);
  /// What the last sew merged, the last unsew split (empty after the other operation).
  std::span<const CellMerge> last_merges() const { return last_merges_; }
  std::span<const CellSplit> last_splits() const { return last_splits_; }

  /// The involutions sew/unsew(i, ...) act over: every alpha but alpha_{i-1}, alpha_i, alpha_{i+1}.
  OrbitMask sew_mask(unsigned i) const;

  // --- cells and attributes ----------------------------------------------------
  /// Cell ids of a dimension exist once an attribute lives there (or on request).
  bool has_cell_ids(unsigned dim) const;
  /// Numbers the cells of `dim` (one id per orbit, in dart order) if they are not numbered yet.
  void enable_cell_ids(unsigned dim);
  /// Renumbers every numbered dimension from the orbits (after link/unlink based building).
  /// Attribute values are reset to their defaults.
  void rebuild_cell_ids();
  std::uint32_t cell_id(unsigned dim, Dart d) const { return levels_[dim]->cell_of[d]; }
  /// The per-dart cell ids of a numbered dimension, for loops that read many (no copy).
  std::span<const std::uint32_t> cell_id_array(unsigned dim) const { return levels_[dim]->cell_of; }
  /// Number of ids in use at `dim` (equals the number of cells when the map is consistent).
  std::size_t cell_id_count(unsigned dim) const;
  /// One past the largest cell id: the size of the attribute columns of `dim`.
  std::size_t cell_id_capacity(unsigned dim) const;
  /// Builders only: the per-dart cell id array of `dim`, resized to capacity(); set ids with it,
  /// then call adopt_cell_ids(dim, count) to declare ids [0, count) in use.
  std::vector<std::uint32_t>& cell_ids_for_building(unsigned dim);
  void adopt_cell_ids(unsigned dim, std::size_t count);

  /// Adds a column on `dim` (a cell dimension, or kDartLevel). Throws if the name is taken.
  template <class T>
  Attribute<T> add_attribute(unsigned dim, const std::string& name,
                             MergePolicy policy = MergePolicy::keep_first) {
    auto column = std::make_unique<AttributeColumn<T>>(name, MergePolicy::keep_first);
    column->set_merge_policy(policy);  // refuses a policy the type cannot apply
    auto* raw = column.get();
    install_column(dim, std::move(column));
    return handle<T>(dim, raw);
  }
  /// The column `name` on `dim`; throws naming the types when T does not match, or when missing.
  template <class T>
  Attribute<T> attribute(unsigned dim, const std::string& name) {
    auto* base = find_column(dim, name);
    check_column_type(dim, name, base, attribute_type_name<T>());
    return handle<T>(dim, static_cast<AttributeColumn<T>*>(base));
  }
  bool has_attribute(unsigned dim, const std::string& name) const;
  void remove_attribute(unsigned dim, const std::string& name);
  /// Every column on `dim`, for exporters and serialisers.
  std::vector<const AttributeColumnBase*> columns(unsigned dim) const;

  // --- materials (docs/meshes.md) ------------------------------------------------------------
  // A face's material is a name, as in a mesh file's `usemtl`: the dart attribute "material"
  // (std::uint32_t, so an unsew copies it to both lips and no split loses it) holds 0 for none
  // or m for material_names()[m - 1]. The names live here, with the map, so that copies,
  // checkpoints and appended maps keep them.
  std::span<const std::string> material_names() const { return material_names_; }
  /// The "material" value that names `name`; a new name is appended to material_names().
  std::uint32_t material_value(std::string_view name);
  /// The material library the names come from (an OBJ's mtllib, as an absolute path), or "".
  const std::string& material_library() const { return material_library_; }
  void set_material_library(std::string path) { material_library_ = std::move(path); }

  // --- maintenance -----------------------------------------------------------------
  /// Checks every rule of a G-map and of the embeddings; reports the first broken one.
  Validity validate() const;
  bool is_valid() const { return validate().ok; }

  /// How many sews, unsews and dart removals the map has seen (copied with the map).
  const TopologyEvents& events() const { return events_; }

  // --- change journal (docs/design/0014-change-journal.md) -----------------------------------
  // sew and unsew record every link they make or break, so that caches over the map (one dart per
  // cell, neighbour pairs, per-vertex gathers) update only what a frame changed. Every other
  // change of links, darts or cell ids (building, link/unlink, add_dart, removals, compact,
  // renumbering, copies) starts a new epoch instead: whoever holds an older mark recomputes.

  JournalMark journal_mark() const { return {epoch_, journal_base_ + journal_.size()}; }
  /// The links changed since `mark`, oldest first, or nothing when the journal cannot tell: the
  /// mark is from another epoch, or so old that its changes were dropped (the journal keeps at
  /// most about as many changes as the map has darts, dropping the oldest half when full, so a
  /// consumer that reads every frame never misses).
  std::optional<std::span<const LinkChange>> changes_since(const JournalMark& mark) const {
    if (mark.epoch != epoch_ || mark.position < journal_base_ ||
        mark.position > journal_base_ + journal_.size())
      return std::nullopt;
    return std::span<const LinkChange>(journal_).subspan(mark.position - journal_base_);
  }

  /// Approximate heap bytes held by the map (involutions, cell ids, attributes).
  std::size_t memory_bytes() const;

  detail::MarkerPool& marker_pool() const { return *marker_pool_; }

 private:
  using Level = detail::CellLevel;
  friend class GMapSerializer;
  template <class T>
  Attribute<T> handle(unsigned dim, AttributeColumn<T>* column) {
    return Attribute<T>(column, dim == kDartLevel ? nullptr : &level(dim).cell_of);
  }
  void install_column(unsigned dim, std::unique_ptr<AttributeColumnBase> column);
  AttributeColumnBase* find_column(unsigned dim, const std::string& name) const;
  void check_column_type(unsigned dim, const std::string& name, const AttributeColumnBase* column,
                         const std::string& wanted) const;
  Level& level(unsigned dim);
  const Level* level_if(unsigned dim) const;
  std::uint32_t new_cell_id(unsigned dim);
  void free_cell_id(unsigned dim, std::uint32_t id);
  void number_cells(unsigned dim);
  std::vector<std::pair<Dart, Dart>> sew_pairs(unsigned i, Dart d, Dart e, std::string* why) const;
  void split_cells_after_unsew(unsigned i, const std::vector<std::pair<Dart, Dart>>& pairs);
  void merge_cells_after_sew(unsigned i, const std::vector<std::pair<Dart, Dart>>& pairs);
  void release_component_cells(const std::vector<Dart>& darts);
  void grow_dart_columns();
  void restart_journal();
  void record(const LinkChange& change);
  void raw_link(unsigned i, Dart d, Dart e);
  Dart raw_unlink(unsigned i, Dart d);
  bool passes_fast_checks() const;
  Validity find_first_broken_rule() const;

  unsigned dimension_;
  std::vector<detail::DartArray> alpha_;  // alpha_[i][dart]
  std::vector<Dart> free_darts_;
  // levels_[dim] for dim in [0, n], levels_[n + 1] for the darts (kDartLevel maps to it).
  std::vector<std::unique_ptr<Level>> levels_;
  std::unique_ptr<detail::MarkerPool> marker_pool_;
  TopologyEvents events_;
  std::uint64_t epoch_ = 0;
  std::vector<LinkChange> journal_;
  std::size_t journal_base_ = 0;  // the position of journal_[0]
  std::vector<std::string> material_names_;
  std::string material_library_;
  // unsew's scratch (not part of the map's value: copies start without it)
  std::vector<Dart> scratch_orbit_;
  std::vector<std::pair<Dart, Dart>> scratch_link_pairs_;
  std::vector<std::pair<std::uint32_t, Dart>> scratch_kept_;  // old id, a dart of its piece
  std::vector<CellSplit> last_splits_;
  std::vector<CellMerge> last_merges_;
};

}  // namespace morphomap
