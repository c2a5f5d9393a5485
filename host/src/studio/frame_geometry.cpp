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
  patch_base_ = topology_revision_;
  ++colour_revision_;
  view_ = {};
  offsets_ = corners_ = {};
  face_darts_ = {};
  patch_slots_.clear();
  in_patch_.clear();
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

void FrameGeometry::update(const State& state, long long frame, std::span<const Dart> highlight) {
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
  const bool connectivity_changed = update_faces(map, changed);
  if (connectivity_changed) compute_pieces();
  if (connectivity_changed || state.clusters.revision() != clusters_revision_)
    compute_clusters(map, state.clusters);
  built_ = faces_ = true;
  dimension_ = map.dimension();
  capacity_ = map.capacity();
  darts_ = map.dart_count();
  events_ = map.events();
  clusters_revision_ = state.clusters.revision();
  collect_highlight(map, highlight);
}

// Unsews that only moved corners travel as a corner patch; faces an alpha_3 unsew exposed are
// appended by FlatMesh, which a patch cannot describe, so those frames send the connectivity in
// full (a new base).
bool FrameGeometry::update_faces(const GMap& map, bool changed) {
  bool connectivity_changed = false;
  if (!changed) {
    flat_.refresh_positions(map);
  } else if (built_ && flat_.update(map)) {  // unsews only: the corners they moved
    if (flat_.first_appended_face() < flat_.face_count()) {
      start_base();
      connectivity_changed = true;
    } else {
      connectivity_changed = !flat_.updated_corners().empty();
      if (connectivity_changed) add_to_patch(flat_.updated_corners());
    }
  } else {  // update() rebuilt, or nothing was built
    if (!built_) flat_.rebuild(map);
    start_base();
    connectivity_changed = true;
  }
  view_ = flat_.positions();  // encoded from FlatMesh's own arrays: no copy
  offsets_ = flat_.face_offsets();
  corners_ = flat_.corners();
  face_darts_ = flat_.face_darts();
  if (offsets_.empty()) {
    empty_offsets_.assign(1, 0);
    offsets_ = empty_offsets_;
  }
  return connectivity_changed;
}

// A new connectivity that patches cannot describe: every receiver gets it in full.
void FrameGeometry::start_base() {
  patch_base_ = ++topology_revision_;
  patch_slots_.clear();
  in_patch_.clear();
}

// The patch is cumulative since the base; past a sixteenth of the corners a full connectivity
// is cheaper to send and to apply, so it becomes the new base.
void FrameGeometry::add_to_patch(std::span<const std::uint32_t> slots) {
  ++topology_revision_;
  in_patch_.resize(flat_.corners().size(), 0);
  for (const std::uint32_t s : slots) {
    if (in_patch_[s]) continue;
    in_patch_[s] = 1;
    patch_slots_.push_back(s);
  }
  if (patch_slots_.size() > flat_.corners().size() / 16) {
    patch_base_ = topology_revision_;
    patch_slots_.clear();
    in_patch_.clear();
  }
}

FrameContent FrameGeometry::needed(std::uint32_t revision, std::uint32_t colours) const {
  FrameContent c;
  if (!faces_) return c;
  using Connectivity = FrameContent::Connectivity;
  if (revision != topology_revision_)
    c.connectivity =
        revision != kNothing && revision >= patch_base_ && revision < topology_revision_
            ? Connectivity::patch
            : Connectivity::full;
  c.colours = colours != colour_revision_;
  return c;
}

void FrameGeometry::compute_pieces() {
  const auto vertices = static_cast<std::uint32_t>(view_.size());
  parent_.resize(vertices);
  for (std::uint32_t v = 0; v < vertices; ++v) parent_[v] = v;
  const std::size_t faces = offsets_.size() - 1;
  for (std::size_t f = 0; f < faces; ++f)
    for (std::uint32_t k = offsets_[f] + 1; k < offsets_[f + 1]; ++k) {
      const std::uint32_t a = find_root(parent_, corners_[offsets_[f]]);
      const std::uint32_t b = find_root(parent_, corners_[k]);
      if (a != b) parent_[std::max(a, b)] = std::min(a, b);
    }
  label_.assign(vertices, kNoCluster);
  colour_scratch_.resize(faces);
  std::uint32_t pieces = 0;
  for (std::size_t f = 0; f < faces; ++f) {
    if (offsets_[f] == offsets_[f + 1]) {
      colour_scratch_[f] = kNoCluster;
      continue;
    }
    std::uint32_t& label = label_[find_root(parent_, corners_[offsets_[f]])];
    if (label == kNoCluster) label = pieces++;
    colour_scratch_[f] = label;
  }
  pieces_ = pieces;
  if (colour_scratch_ != face_piece_) {
    face_piece_.swap(colour_scratch_);
    ++colour_revision_;
  }
}

void FrameGeometry::compute_clusters(const GMap& map, const Clusters& clusters) {
  const std::size_t faces = offsets_.size() - 1;
  colour_scratch_.assign(faces, kNoCluster);
  const unsigned dim = clusters.cell_dimension();
  if (!clusters.empty() && dim <= map.dimension() && map.has_cell_ids(dim))
    for (std::size_t f = 0; f < faces && f < face_darts_.size(); ++f) {
      const auto of = clusters.clusters_of_cell(map.cell_id(dim, face_darts_[f]));
      if (!of.empty()) colour_scratch_[f] = *std::min_element(of.begin(), of.end());
    }
  if (colour_scratch_ != face_cluster_) {
    face_cluster_.swap(colour_scratch_);
    ++colour_revision_;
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
  return cell < view_.size() ? cell : kNoCluster;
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

void FrameGeometry::encode(FrameContent content, std::string& out) const {
  using Connectivity = FrameContent::Connectivity;
  const bool full = faces_ && content.connectivity == Connectivity::full;
  const bool patch = faces_ && content.connectivity == Connectivity::patch;
  const bool colours = faces_ && content.colours;
  const auto V = static_cast<std::uint32_t>(view_.size());
  const auto F = static_cast<std::uint32_t>(full || patch || colours ? offsets_.size() - 1 : 0);
  const auto C = static_cast<std::uint32_t>(full    ? corners_.size()
                                            : patch ? patch_slots_.size()
                                                    : 0);
  const auto P = static_cast<std::uint32_t>(has_points_ ? points_.size() : 0);
  const auto H = static_cast<std::uint32_t>(highlight_.size());
  std::uint32_t flags = 0;
  if (full) flags |= kHasConnectivity;
  if (patch) flags |= kHasCornerPatch;
  if (colours) flags |= kHasColours;
  if (has_points_) flags |= kHasPoints;
  if (H) flags |= kHasHighlight;
  std::size_t bytes = kHeaderBytes + 12 * std::size_t{V} + 12 * std::size_t{P} + 4 * std::size_t{H};
  if (full) bytes += 4 * (std::size_t{F} + 1) + 4 * std::size_t{C};
  if (patch) bytes += 4 + 8 * std::size_t{C};
  if (colours) bytes += 8 * std::size_t{F};
  out.resize(bytes);  // no shrink: the capacity stays for the next frame
  std::size_t at = 0;
  put(out, at, kFrameMagic);
  put(out, at, flags);
  put(out, at, static_cast<std::int64_t>(frame_));
  for (const std::uint32_t n : {V, F, C, P, H, topology_revision_}) put(out, at, n);
  put_array(out, at, view_);
  if (full) {
    put_array(out, at, offsets_);
    put_array(out, at, corners_);
  }
  if (patch) {
    put(out, at, patch_base_);
    for (const std::uint32_t s : patch_slots_) {
      put(out, at, s);
      put(out, at, corners_[s]);
    }
  }
  if (colours) {
    put_array(out, at, std::span<const std::uint32_t>(face_cluster_));
    put_array(out, at, std::span<const std::uint32_t>(face_piece_));
  }
  if (has_points_) put_array(out, at, std::span<const glm::vec3>(points_));
  put_array(out, at, std::span<const std::uint32_t>(highlight_));
}

}  // namespace morphomap::host::studio
