#pragma once
// The geometry a studio page draws for one frame, kept from frame to frame, and its binary
// message (docs/design/0016-studio.md, "Geometry is binary").
//
// A 2-map, or a 3-map's boundary, is flattened by FlatMesh (mesh vertex i is vertex cell i; after
// unsews only the corners they moved are rewritten, and collected into the cumulative corner patch
// that pages holding an older connectivity receive instead of all of it; the faces an alpha_3
// unsew exposes are appended, and sent with the whole connectivity). Face clusters and pieces
// (connected components, a union-find over the corners) are recomputed only when the topology or
// the clusters changed; positions are copied every frame. Every array is reused: no allocation per
// element, none per frame once the sizes have settled.

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "morphomap/component/component.hpp"
#include "morphomap/geometry/flat_mesh.hpp"

namespace morphomap::host::studio {

inline constexpr std::uint32_t kFrameMagic = 0x314D4D46;  // "FMM1" read as bytes F M M 1
inline constexpr std::uint32_t kNoCluster = 0xFFFFFFFF;

enum FrameFlags : std::uint32_t {
  kHasConnectivity = 1,
  kHasColours = 2,
  kHasPoints = 4,
  kHasHighlight = 8,
  kHasCornerPatch = 16,
};

/// What one frame message carries beside the positions, for one receiver.
struct FrameContent {
  enum class Connectivity : std::uint8_t { none, patch, full };
  Connectivity connectivity = Connectivity::none;
  bool colours = false;
  friend bool operator==(const FrameContent&, const FrameContent&) = default;
};

class FrameGeometry {
 public:
  /// A receiver that has no connectivity, or no colours, yet.
  static constexpr std::uint32_t kNothing = ~std::uint32_t{0};

  /// Brings the geometry up to date with the state after a frame; `highlight`: darts whose
  /// vertices are highlighted (what the frame selected or created).
  void update(const State& state, long long frame, std::span<const Dart> highlight);
  /// Forgets everything (a new engine: a new map).
  void reset();

  /// The connectivity's revision: changes whenever a face or a corner does.
  std::uint32_t topology_revision() const { return topology_revision_; }
  /// The first revision the current corner patch applies to (the last full rebuild).
  std::uint32_t patch_base() const { return patch_base_; }
  /// Changes whenever the face clusters or pieces do.
  std::uint32_t colour_revision() const { return colour_revision_; }
  /// What a receiver holding connectivity of `revision` and colours of `colours` (kNothing:
  /// none) needs with this frame.
  FrameContent needed(std::uint32_t revision, std::uint32_t colours) const;

  std::size_t vertex_count() const { return view_.size(); }
  std::size_t face_count() const { return faces_ ? offsets_.size() - 1 : 0; }
  std::size_t patch_size() const { return patch_slots_.size(); }
  /// Pieces: connected components of the faces (vertex-connected).
  std::uint32_t piece_count() const { return pieces_; }
  std::span<const glm::vec3> positions() const { return view_; }

  /// The binary message into `out` (resized; its capacity is reused).
  void encode(FrameContent content, std::string& out) const;

 private:
  bool topology_changed(const GMap& map) const;
  /// True when the connectivity changed.
  bool update_faces(const GMap& map, bool changed);
  void start_base();
  void add_to_patch(std::span<const std::uint32_t> slots);
  void compute_pieces();
  void compute_clusters(const GMap& map, const Clusters& clusters);
  void collect_points(const State& state, long long frame);
  void collect_highlight(const GMap& map, std::span<const Dart> darts);
  std::uint32_t mesh_vertex(const GMap& map, Dart d) const;

  FlatMesh flat_;
  bool built_ = false;
  bool faces_ = false;
  unsigned dimension_ = 0;
  TopologyEvents events_{};
  std::size_t capacity_ = 0, darts_ = 0;
  std::uint64_t clusters_revision_ = ~std::uint64_t{0};
  std::uint32_t topology_revision_ = 0, patch_base_ = 0, colour_revision_ = 0;
  long long frame_ = 0;

  std::span<const glm::vec3> view_;  // this frame's positions
  // the faces: FlatMesh's arrays (no copy)
  std::span<const std::uint32_t> offsets_, corners_;
  std::span<const Dart> face_darts_;
  std::vector<std::uint32_t> empty_offsets_;  // {0}, for a mesh not built
  std::vector<std::uint32_t> patch_slots_;    // corners changed since the base, each once
  std::vector<std::uint8_t> in_patch_;        // per corner
  std::vector<std::uint32_t> face_cluster_, face_piece_, colour_scratch_;
  std::vector<glm::vec3> points_;
  bool has_points_ = false;
  std::vector<std::uint32_t> highlight_, stamp_;
  std::uint32_t stamp_generation_ = 0;
  std::vector<std::uint32_t> parent_, label_;  // union-find scratch
  std::uint32_t pieces_ = 0;
};

}  // namespace morphomap::host::studio
