#include "morphomap/topology/gmap.hpp"

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <numeric>
#include <sstream>
#include <unordered_map>

#if defined(__linux__)
#include <sys/mman.h>
#endif

#include "dart_name.hpp"
#include "morphomap/topology/traversal.hpp"

namespace morphomap {

using detail::dart_name;

namespace {
constexpr std::uint32_t kNoId = std::numeric_limits<std::uint32_t>::max();

// Asks for transparent huge pages on the 2 MiB-aligned part of a large array before it is first
// written: a builder's first touch of fresh memory is then one fault per 2 MiB instead of per
// 4 KiB (the faults, not the writes, dominate building a large map in memory the process has not
// used yet). Memory already in use is left as it is; a refusal (no THP) changes nothing.
void advise_huge_pages([[maybe_unused]] void* data, [[maybe_unused]] std::size_t bytes) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  constexpr std::uintptr_t kHuge = std::uintptr_t{1} << 21;
  if (bytes < 4 * kHuge) return;
  const auto begin = (reinterpret_cast<std::uintptr_t>(data) + kHuge - 1) & ~(kHuge - 1);
  const auto end = (reinterpret_cast<std::uintptr_t>(data) + bytes) & ~(kHuge - 1);
  if (end > begin) madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
#endif
}
}  // namespace

template class AttributeColumn<float>;
template class AttributeColumn<double>;
template class AttributeColumn<std::int32_t>;
template class AttributeColumn<std::uint32_t>;
template class AttributeColumn<std::int64_t>;
template class AttributeColumn<std::uint8_t>;
template class AttributeColumn<glm::vec2>;
template class AttributeColumn<glm::vec3>;
template class AttributeColumn<glm::vec4>;
template class AttributeColumn<glm::dvec3>;

const char* to_string(MergePolicy policy) {
  switch (policy) {
    case MergePolicy::keep_first:
      return "keep_first";
    case MergePolicy::keep_second:
      return "keep_second";
    case MergePolicy::average:
      return "average";
    case MergePolicy::custom:
      return "custom";
  }
  return "?";
}

void AttributeColumnBase::set_merge_policy(MergePolicy policy) {
  if (policy == MergePolicy::average && !supports_average())
    throw std::invalid_argument("attribute '" + name_ + "' of type " + type_name_ +
                                " cannot be averaged; choose keep_first, keep_second or custom");
  if (policy == MergePolicy::custom && !has_custom_merge())
    throw std::invalid_argument(
        "attribute '" + name_ +
        "': set a merge function (set_merge_function) to use the custom policy");
  policy_ = policy;
}

detail::CellLevel::CellLevel(const CellLevel& other)
    : numbered(other.numbered),
      cell_of(other.cell_of),
      free_ids(other.free_ids),
      id_capacity(other.id_capacity) {
  columns.reserve(other.columns.size());
  for (const auto& c : other.columns) columns.push_back(c->clone());
}

// --- construction -------------------------------------------------------------------

GMap::GMap(unsigned dimension)
    : dimension_(dimension), marker_pool_(std::make_unique<detail::MarkerPool>()) {
  if (dimension < 1 || dimension > kMaxDimension)
    throw std::invalid_argument("a G-map has a dimension between 1 and " +
                                std::to_string(kMaxDimension) + ", not " +
                                std::to_string(dimension));
  alpha_.resize(dimension + 1);
  levels_.resize(dimension + 2);
  for (auto& l : levels_) l = std::make_unique<Level>();
  restart_journal();
}

GMap::GMap(const GMap& other)
    : dimension_(other.dimension_),
      alpha_(other.alpha_),
      free_darts_(other.free_darts_),
      marker_pool_(std::make_unique<detail::MarkerPool>()),
      events_(other.events_),
      material_names_(other.material_names_),
      material_library_(other.material_library_) {
  levels_.reserve(other.levels_.size());
  for (const auto& l : other.levels_) levels_.push_back(std::make_unique<Level>(*l));
  restart_journal();  // a copy has a history of its own
}

GMap& GMap::operator=(const GMap& other) {
  if (this != &other) {
    GMap copy(other);
    *this = std::move(copy);
  }
  return *this;
}

GMap::GMap(GMap&&) noexcept = default;

std::uint32_t GMap::material_value(std::string_view name) {
  const auto it = std::find(material_names_.begin(), material_names_.end(), name);
  if (it == material_names_.end()) {
    material_names_.emplace_back(name);
    return static_cast<std::uint32_t>(material_names_.size());
  }
  return static_cast<std::uint32_t>(it - material_names_.begin()) + 1;
}
GMap& GMap::operator=(GMap&&) noexcept = default;
GMap::~GMap() = default;

// --- levels and cell ids ----------------------------------------------------------------

GMap::Level& GMap::level(unsigned dim) {
  if (dim == kDartLevel) return *levels_[dimension_ + 1];
  if (dim > dimension_)
    throw std::out_of_range("no cells of dimension " + std::to_string(dim) + " in a " +
                            std::to_string(dimension_) + "-map");
  return *levels_[dim];
}

const GMap::Level* GMap::level_if(unsigned dim) const {
  if (dim == kDartLevel) return levels_[dimension_ + 1].get();
  return dim <= dimension_ ? levels_[dim].get() : nullptr;
}

bool GMap::has_cell_ids(unsigned dim) const {
  const Level* l = level_if(dim);
  return l && dim != kDartLevel && l->numbered;
}

std::size_t GMap::cell_id_count(unsigned dim) const {
  const Level* l = level_if(dim);
  return l && l->numbered ? l->id_capacity - l->free_ids.size() : 0;
}

std::size_t GMap::cell_id_capacity(unsigned dim) const {
  const Level* l = level_if(dim);
  return l && l->numbered ? l->id_capacity : 0;
}

std::uint32_t GMap::new_cell_id(unsigned dim) {
  Level& l = level(dim);
  std::uint32_t id;
  if (!l.free_ids.empty()) {
    id = l.free_ids.back();
    l.free_ids.pop_back();
    for (auto& c : l.columns) c->reset(id);
  } else {
    id = l.id_capacity++;
    for (auto& c : l.columns) c->resize(l.id_capacity);
  }
  return id;
}

void GMap::free_cell_id(unsigned dim, std::uint32_t id) {
  level(dim).free_ids.push_back(id);
}

void GMap::number_cells(unsigned dim) {
  restart_journal();
  Level& l = level(dim);
  l.cell_of.assign(capacity(), kNoId);
  l.free_ids.clear();
  std::uint32_t next = 0;
  const OrbitMask mask = cell_mask(dimension_, dim);
  foreach_orbit(*this, mask, [&](Dart d) {
    foreach_dart_of_orbit(*this, d, mask, [&](Dart x) { l.cell_of[x] = next; });
    ++next;
  });
  l.id_capacity = next;
  l.numbered = true;
  for (auto& c : l.columns) {
    c->resize(0);
    c->resize(next);
  }
}

void GMap::enable_cell_ids(unsigned dim) {
  if (dim > dimension_) throw std::out_of_range("no cells of dimension " + std::to_string(dim));
  if (!levels_[dim]->numbered) number_cells(dim);
}

void GMap::rebuild_cell_ids() {
  for (unsigned dim = 0; dim <= dimension_; ++dim)
    if (levels_[dim]->numbered) number_cells(dim);
}

std::vector<std::uint32_t>& GMap::cell_ids_for_building(unsigned dim) {
  restart_journal();
  Level& l = level(dim);
  if (l.cell_of.capacity() < capacity()) {
    l.cell_of.reserve(std::max(capacity(), 2 * l.cell_of.capacity()));
    advise_huge_pages(l.cell_of.data(), l.cell_of.capacity() * sizeof(std::uint32_t));
  }
  l.cell_of.resize(capacity(), kNoId);
  return l.cell_of;
}

void GMap::adopt_cell_ids(unsigned dim, std::size_t count) {
  restart_journal();
  Level& l = level(dim);
  l.numbered = true;
  l.free_ids.clear();
  l.id_capacity = static_cast<std::uint32_t>(count);
  for (auto& c : l.columns) c->resize(count);
}

// --- attributes -------------------------------------------------------------------------

void GMap::install_column(unsigned dim, std::unique_ptr<AttributeColumnBase> column) {
  Level& l = level(dim);
  if (find_column(dim, column->name()))
    throw std::invalid_argument(
        "attribute '" + column->name() + "' already exists on " +
        (dim == kDartLevel ? std::string("darts") : std::to_string(dim) + "-cells"));
  if (dim == kDartLevel) {
    column->resize(capacity());
  } else {
    enable_cell_ids(dim);
    column->resize(l.id_capacity);
  }
  l.columns.push_back(std::move(column));
}

AttributeColumnBase* GMap::find_column(unsigned dim, const std::string& name) const {
  const Level* l = level_if(dim);
  if (!l) return nullptr;
  for (const auto& c : l->columns)
    if (c->name() == name) return c.get();
  return nullptr;
}

void GMap::check_column_type(unsigned dim, const std::string& name,
                             const AttributeColumnBase* column, const std::string& wanted) const {
  const std::string where = dim == kDartLevel ? "darts" : std::to_string(dim) + "-cells";
  if (!column) throw std::out_of_range("no attribute '" + name + "' on " + where);
  if (column->type_name() != wanted)
    throw std::invalid_argument("attribute '" + name + "' on " + where + " holds " +
                                column->type_name() + ", not " + wanted);
}

bool GMap::has_attribute(unsigned dim, const std::string& name) const {
  return find_column(dim, name) != nullptr;
}

void GMap::remove_attribute(unsigned dim, const std::string& name) {
  auto& cols = level(dim).columns;
  std::erase_if(cols, [&](const auto& c) { return c->name() == name; });
}

std::vector<const AttributeColumnBase*> GMap::columns(unsigned dim) const {
  std::vector<const AttributeColumnBase*> out;
  if (const Level* l = level_if(dim))
    for (const auto& c : l->columns) out.push_back(c.get());
  return out;
}

void GMap::grow_dart_columns() {
  for (auto& c : levels_[dimension_ + 1]->columns)
    if (c->size() < capacity()) c->resize(capacity());
}

// --- darts ------------------------------------------------------------------------------

void GMap::reserve(std::size_t darts) {
  for (auto& a : alpha_) a.reserve(darts);
}

Dart GMap::append_darts(std::size_t count, bool free_darts) {
  restart_journal();
  const std::size_t first = capacity();
  if (first + count >= kNoDart) throw std::length_error("a G-map holds fewer than 2^32 - 1 darts");
  for (auto& a : alpha_) {
    if (a.capacity() < first + count) {  // growing geometrically, as resize() would
      a.reserve(std::max(first + count, 2 * a.capacity()));
      advise_huge_pages(a.data(), a.capacity() * sizeof(Dart));
    }
    a.resize(first + count);
    if (free_darts)
      std::iota(a.begin() + static_cast<std::ptrdiff_t>(first), a.end(), static_cast<Dart>(first));
  }
  for (unsigned dim = 0; dim <= dimension_; ++dim)
    if (levels_[dim]->numbered) levels_[dim]->cell_of.resize(capacity(), kNoId);
  grow_dart_columns();
  return static_cast<Dart>(first);
}

Dart GMap::add_dart() {
  restart_journal();
  Dart d;
  if (!free_darts_.empty()) {
    d = free_darts_.back();
    free_darts_.pop_back();
    for (auto& a : alpha_) a[d] = d;
    for (auto& c : levels_[dimension_ + 1]->columns) c->reset(d);
  } else {
    d = append_darts(1);
  }
  for (unsigned dim = 0; dim <= dimension_; ++dim)
    if (levels_[dim]->numbered) levels_[dim]->cell_of[d] = new_cell_id(dim);
  return d;
}

void GMap::remove_isolated_dart(Dart d) {
  if (!is_alive(d))
    throw TopologyError("remove_isolated_dart: " + dart_name(d) + " is not a live dart");
  for (unsigned i = 0; i <= dimension_; ++i)
    if (!is_free(i, d))
      throw TopologyError("remove_isolated_dart: " + dart_name(d) + " is still linked by alpha_" +
                          std::to_string(i) + " (to dart " + std::to_string(alpha_[i][d]) + ")");
  release_component_cells({d});
}

void GMap::release_component_cells(const std::vector<Dart>& darts) {
  restart_journal();
  for (unsigned dim = 0; dim <= dimension_; ++dim) {
    Level& l = *levels_[dim];
    if (!l.numbered) continue;
    std::vector<std::uint32_t> ids;
    ids.reserve(darts.size());
    for (const Dart d : darts) ids.push_back(l.cell_of[d]);
    std::sort(ids.begin(), ids.end());
    ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
    for (const auto id : ids)
      if (id != kNoId) l.free_ids.push_back(id);
    for (const Dart d : darts) l.cell_of[d] = kNoId;
  }
  events_.removed_darts += darts.size();
  for (const Dart d : darts) {
    alpha_[0][d] = kNoDart;
    for (unsigned i = 1; i <= dimension_; ++i) alpha_[i][d] = d;
    free_darts_.push_back(d);
  }
}

void GMap::remove_connected_component(Dart d) {
  if (!is_alive(d))
    throw TopologyError("remove_connected_component: " + dart_name(d) + " is not a live dart");
  std::vector<Dart> darts;
  foreach_dart_of_orbit(*this, d, all_alphas(dimension_), [&](Dart x) { darts.push_back(x); });
  release_component_cells(darts);
}

void GMap::remove_top_cell(Dart d) {
  if (!is_alive(d)) throw TopologyError("remove_top_cell: " + dart_name(d) + " is not a live dart");
  const unsigned n = dimension_;
  std::vector<Dart> darts;
  foreach_dart_of_orbit(*this, d, cell_mask(n, n), [&](Dart x) { darts.push_back(x); });
  for (const Dart x : darts)
    if (!is_free(n, x)) unsew(n, x);
  remove_connected_component(d);
}

std::vector<Dart> GMap::compact() {
  restart_journal();
  const std::size_t cap = capacity();
  std::vector<Dart> remap(cap, kNoDart);
  std::vector<std::uint32_t> order;  // new index -> old index
  order.reserve(dart_count());
  for (Dart d = 0; d < cap; ++d)
    if (is_alive(d)) {
      remap[d] = static_cast<Dart>(order.size());
      order.push_back(d);
    }
  for (auto& a : alpha_) {
    detail::DartArray moved(order.size());
    for (std::size_t k = 0; k < order.size(); ++k) moved[k] = remap[a[order[k]]];
    a = std::move(moved);
  }
  for (unsigned dim = 0; dim <= dimension_; ++dim) {
    Level& l = *levels_[dim];
    if (!l.numbered) continue;
    std::vector<std::uint32_t> id_remap(l.id_capacity, kNoId);
    for (const Dart old : order) id_remap[l.cell_of[old]] = 0;
    std::vector<std::uint32_t> id_order;
    for (std::uint32_t id = 0; id < l.id_capacity; ++id)
      if (id_remap[id] != kNoId) {
        id_remap[id] = static_cast<std::uint32_t>(id_order.size());
        id_order.push_back(id);
      }
    std::vector<std::uint32_t> cells(order.size());
    for (std::size_t k = 0; k < order.size(); ++k) cells[k] = id_remap[l.cell_of[order[k]]];
    l.cell_of = std::move(cells);
    for (auto& c : l.columns) c->permute(id_order);
    l.id_capacity = static_cast<std::uint32_t>(id_order.size());
    l.free_ids.clear();
  }
  for (auto& c : levels_[dimension_ + 1]->columns) c->permute(order);
  free_darts_.clear();
  return remap;
}

// --- involutions ---------------------------------------------------------------------------

void GMap::link(unsigned i, Dart d, Dart e) {
  restart_journal();
  raw_link(i, d, e);
}

void GMap::unlink(unsigned i, Dart d) {
  restart_journal();
  raw_unlink(i, d);
}

void GMap::raw_link(unsigned i, Dart d, Dart e) {
  alpha_[i][d] = e;
  alpha_[i][e] = d;
}

Dart GMap::raw_unlink(unsigned i, Dart d) {
  const Dart e = alpha_[i][d];
  alpha_[i][e] = e;
  alpha_[i][d] = d;
  return e;
}

// --- change journal ------------------------------------------------------------------------

namespace {
std::atomic<std::uint64_t> next_epoch{1};
}  // namespace

void GMap::restart_journal() {
  epoch_ = next_epoch.fetch_add(1, std::memory_order_relaxed);
  journal_.clear();
  journal_base_ = 0;
}

void GMap::record(const LinkChange& change) {
  // Bounded by the darts: the oldest half goes, so only a consumer that fell that far behind
  // recomputes, which costs about as much as reading that many changes would.
  if (journal_.size() >= std::max<std::size_t>(4096, capacity())) {
    const std::size_t dropped = journal_.size() / 2;
    journal_.erase(journal_.begin(), journal_.begin() + static_cast<std::ptrdiff_t>(dropped));
    journal_base_ += dropped;
  }
  journal_.push_back(change);
}

std::size_t GMap::memory_bytes() const {
  std::size_t bytes =
      free_darts_.capacity() * sizeof(Dart) + journal_.capacity() * sizeof(LinkChange);
  for (const auto& a : alpha_) bytes += a.capacity() * sizeof(Dart);
  for (const auto& l : levels_) {
    bytes += l->cell_of.capacity() * sizeof(std::uint32_t) +
             l->free_ids.capacity() * sizeof(std::uint32_t);
    for (const auto& c : l->columns) bytes += c->memory_bytes();
  }
  return bytes;
}

// --- counting ------------------------------------------------------------------------------------

std::vector<std::size_t> cell_counts(const GMap& m) {
  std::vector<std::size_t> counts;
  for (unsigned dim = 0; dim <= m.dimension() + 1; ++dim) counts.push_back(count_cells(m, dim));
  return counts;
}

std::vector<ComponentEuler> euler_characteristics(const GMap& m) {
  const unsigned n = m.dimension();
  std::vector<std::uint32_t> component_of(m.capacity(), kNoId);
  std::vector<ComponentEuler> out;
  foreach_cell(m, n + 1, [&](Dart d) {
    const auto c = static_cast<std::uint32_t>(out.size());
    foreach_dart_of_cell(m, n + 1, d, [&](Dart x) { component_of[x] = c; });
    out.push_back({d, std::vector<std::size_t>(n + 1, 0), 0});
  });
  for (unsigned k = 0; k <= n; ++k)
    foreach_cell(m, k, [&](Dart d) { ++out[component_of[d]].cells[k]; });
  for (auto& c : out) {
    long long chi = 0;
    for (unsigned k = 0; k <= n; ++k) chi += (k % 2 ? -1 : 1) * static_cast<long long>(c.cells[k]);
    c.characteristic = chi;
  }
  return out;
}

}  // namespace morphomap
