#include "studio/frame_geometry.hpp"

#include <algorithm>
#include <cstring>

#include "morphomap/topology/grid_builders.hpp"

namespace morphomap::host::studio {
namespace {

constexpr std::size_t kHeaderBytes = 40;
static_assert(sizeof(glm::vec3) == 12, "positions travel as packed float triples");

template <class T>
void put(std::string& out, std::size_t& at, const T& value) {
  std::memcpy(out.data() + at, &value, sizeof value);
  at += sizeof value;
}

template <class T>
void put_array(std::string& out, std::size_t& at, std::span<const T> values) {
  if (values.empty()) return;
  std::memcpy(out.data() + at, values.data(), values.size_bytes());
  at += values.size_bytes();
}

std::uint32_t find_root(std::vector<std::uint32_t>& parent, std::uint32_t x) {
  while (parent[x] != x) {
    parent[x] = parent[parent[x]];  // path halving: near-constant depth
    x = parent[x];
  }
  return x;
}

}  // namespace

void FrameGeometry::reset() {
  built_ = faces_ = has_points_ = false;
  flat_ = FlatMesh{};
  clusters_revision_ = ~std::uint64_t{0};
  ++topology_revision_;  // a receiver's connectivity is of the old map
  positions_.clear();
  view_ = {};
  face_offsets_.clear();
  corners_.clear();
  face_cluster_.clear();
  face_piece_.clear();
  highlight_.clear();
  pieces_ = 0;
}

bool FrameGeometry::topology_changed(const GMap& map) const {
  const TopologyEvents& e = map.events();
  return !built_ || map.dimension() != dimension_ || map.capacity() != capacity_ ||
         map.dart_count() != darts_ || e.sews != events_.sews || e.unsews != events_.unsews ||
         e.removed_darts != events_.removed_darts;
}

void FrameGeometry::update(const State& state, long long frame, bool patchable,
                           std::span<const Dart> created_vertices,
                           std::span<const Dart> highlight) {
  frame_ = frame;
  highlight_.clear();
  collect_points(state, frame);
  if (!state.gmap || !state.gmap->has_attribute(0, kPositionAttribute) ||
      state.gmap->dimension() < 2 || state.gmap->dimension() > 3) {
    if (faces_ || !view_.empty()) reset();
    return;
  }
  const GMap& map = *state.gmap;
  const bool changed = topology_changed(map);
  if (map.dimension() == 2)
    rebuild_2(map, patchable, created_vertices, changed);
  else
    rebuild_3(map, changed);
  const bool clusters_changed = state.clusters.revision() != clusters_revision_;
  if (changed) compute_pieces();
  if (changed || clusters_changed) {
    compute_clusters(map, state.clusters);
    ++topology_revision_;
  }
  built_ = faces_ = true;
  dimension_ = map.dimension();
  capacity_ = map.capacity();
  darts_ = map.dart_count();
  events_ = map.events();
  clusters_revision_ = state.clusters.revision();
  collect_highlight(map, highlight);
}

void FrameGeometry::rebuild_2(const GMap& map, bool patchable,
                              std::span<const Dart> created_vertices, bool changed) {
  if (!changed)
    flat_.refresh_positions(map);
  else if (patchable && built_ && dimension_ == 2)
    flat_.update(map, created_vertices);  // patches after unsews only, rebuilds otherwise
  else
    flat_.rebuild(map);
  positions_.clear();
  view_ = flat_.positions();  // encoded from FlatMesh's own array: no copy
  if (!changed) return;
  face_offsets_.assign(flat_.face_offsets().begin(), flat_.face_offsets().end());
  corners_.assign(flat_.corners().begin(), flat_.corners().end());
  face_darts_.assign(flat_.face_darts().begin(), flat_.face_darts().end());
  if (face_offsets_.empty()) face_offsets_.push_back(0);
}

void FrameGeometry::rebuild_3(const GMap& map, bool changed) {
  if (changed)
    extraction_.rebuild(map);
  else
    extraction_.refresh_positions(map);
  const SurfaceMesh& mesh = extraction_.mesh();
  const std::size_t n = mesh.n_vertices();
  positions_.resize(n);
  if (n) std::memcpy(positions_.data(), mesh.points(), n * sizeof(glm::vec3));
  view_ = positions_;
  if (!changed) return;
  face_offsets_.assign(1, 0);
  corners_.clear();
  for (const auto f : mesh.faces()) {
    for (const auto v : mesh.fv_range(f)) corners_.push_back(static_cast<std::uint32_t>(v.idx()));
    face_offsets_.push_back(static_cast<std::uint32_t>(corners_.size()));
  }
  face_darts_.assign(extraction_.face_darts().begin(), extraction_.face_darts().end());
  const auto cells = extraction_.vertex_cells();
  const std::uint32_t top = cells.empty() ? 0 : *std::max_element(cells.begin(), cells.end());
  mesh_vertex_of_cell_.assign(cells.empty() ? 0 : std::size_t{top} + 1, kNoCluster);
  for (std::size_t i = 0; i < cells.size(); ++i)
    mesh_vertex_of_cell_[cells[i]] = static_cast<std::uint32_t>(i);
}

void FrameGeometry::compute_pieces() {
  const auto vertices = static_cast<std::uint32_t>(view_.size());
  parent_.resize(vertices);
  for (std::uint32_t v = 0; v < vertices; ++v) parent_[v] = v;
  const std::size_t faces = face_offsets_.size() - 1;
  for (std::size_t f = 0; f < faces; ++f)
    for (std::uint32_t k = face_offsets_[f] + 1; k < face_offsets_[f + 1]; ++k) {
      const std::uint32_t a = find_root(parent_, corners_[face_offsets_[f]]);
      const std::uint32_t b = find_root(parent_, corners_[k]);
      if (a != b) parent_[std::max(a, b)] = std::min(a, b);
    }
  label_.assign(vertices, kNoCluster);
  face_piece_.resize(faces);
  pieces_ = 0;
  for (std::size_t f = 0; f < faces; ++f) {
    if (face_offsets_[f] == face_offsets_[f + 1]) {
      face_piece_[f] = kNoCluster;
      continue;
    }
    std::uint32_t& label = label_[find_root(parent_, corners_[face_offsets_[f]])];
    if (label == kNoCluster) label = pieces_++;
    face_piece_[f] = label;
  }
}

void FrameGeometry::compute_clusters(const GMap& map, const Clusters& clusters) {
  const std::size_t faces = face_offsets_.size() - 1;
  face_cluster_.assign(faces, kNoCluster);
  const unsigned dim = clusters.cell_dimension();
  if (clusters.empty() || dim > map.dimension() || !map.has_cell_ids(dim)) return;
  for (std::size_t f = 0; f < faces && f < face_darts_.size(); ++f) {
    const auto of = clusters.clusters_of_cell(map.cell_id(dim, face_darts_[f]));
    if (!of.empty()) face_cluster_[f] = *std::min_element(of.begin(), of.end());
  }
}

void FrameGeometry::collect_points(const State& state, long long frame) {
  has_points_ = false;
  points_.clear();
  if (!state.motion || frame < 0 || frame >= static_cast<long long>(state.motion->frames())) return;
  const FrameView view = state.motion->frame(static_cast<std::uint32_t>(frame));
  points_.resize(view.size());
  for (std::uint32_t i = 0; i < view.size(); ++i) points_[i] = view[i];
  has_points_ = true;
}

std::uint32_t FrameGeometry::mesh_vertex(const GMap& map, Dart d) const {
  if (!map.is_alive(d)) return kNoCluster;
  const std::uint32_t cell = map.cell_id(kVertex, d);
  if (dimension_ == 2) return cell < view_.size() ? cell : kNoCluster;
  return cell < mesh_vertex_of_cell_.size() ? mesh_vertex_of_cell_[cell] : kNoCluster;
}

void FrameGeometry::collect_highlight(const GMap& map, std::span<const Dart> darts) {
  if (darts.empty() || !map.has_cell_ids(kVertex)) return;
  if (stamp_.size() != view_.size() || ++stamp_generation_ == 0) {
    stamp_.assign(view_.size(), 0);
    stamp_generation_ = 1;
  }
  for (const Dart d : darts) {
    const std::uint32_t v = mesh_vertex(map, d);
    if (v == kNoCluster || stamp_[v] == stamp_generation_) continue;
    stamp_[v] = stamp_generation_;
    highlight_.push_back(v);
  }
}

void FrameGeometry::encode(bool connectivity, std::string& out) const {
  const bool with_faces = connectivity && faces_;
  const auto V = static_cast<std::uint32_t>(view_.size());
  const auto F = static_cast<std::uint32_t>(with_faces ? face_offsets_.size() - 1 : 0);
  const auto C = static_cast<std::uint32_t>(with_faces ? corners_.size() : 0);
  const auto P = static_cast<std::uint32_t>(has_points_ ? points_.size() : 0);
  const auto H = static_cast<std::uint32_t>(highlight_.size());
  std::uint32_t flags = 0;
  if (with_faces) flags |= kHasConnectivity | kHasColours;
  if (has_points_) flags |= kHasPoints;
  if (H) flags |= kHasHighlight;
  std::size_t bytes = kHeaderBytes + 12 * std::size_t{V} + 12 * std::size_t{P} + 4 * std::size_t{H};
  if (with_faces) bytes += 4 * (std::size_t{F} + 1) + 4 * std::size_t{C} + 8 * std::size_t{F};
  out.resize(bytes);  // no shrink: the capacity stays for the next frame
  std::size_t at = 0;
  put(out, at, kFrameMagic);
  put(out, at, flags);
  put(out, at, static_cast<std::int64_t>(frame_));
  for (const std::uint32_t n : {V, F, C, P, H, topology_revision_}) put(out, at, n);
  put_array(out, at, view_);
  if (with_faces) {
    put_array(out, at, std::span<const std::uint32_t>(face_offsets_));
    put_array(out, at, std::span<const std::uint32_t>(corners_));
    put_array(out, at, std::span<const std::uint32_t>(face_cluster_));
    put_array(out, at, std::span<const std::uint32_t>(face_piece_));
  }
  if (has_points_) put_array(out, at, std::span<const glm::vec3>(points_));
  put_array(out, at, std::span<const std::uint32_t>(highlight_));
}

}  // namespace morphomap::host::studio
