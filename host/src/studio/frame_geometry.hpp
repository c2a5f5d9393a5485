#pragma once
// The geometry a studio page draws for one frame, kept from frame to frame, and its binary
// message (docs/design/0016-studio.md, "Geometry is binary").
//
// A 2-map is flattened by FlatMesh (mesh vertex i is vertex cell i; after unsews only the
// corners of the created vertex cells are rewritten); a 3-map by its boundary faces
// (MeshExtraction). Connectivity, face clusters and pieces (connected components, a union-find
// over the corners) are recomputed only when the topology or the clusters changed; positions are
// copied every frame. Every array is reused: no allocation per element, none per frame once the
// sizes have settled.

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "morphomap/component/component.hpp"
#include "morphomap/geometry/flat_mesh.hpp"
#include "morphomap/geometry/mesh_export.hpp"

namespace morphomap::host::studio {

inline constexpr std::uint32_t kFrameMagic = 0x314D4D46;  // "FMM1" read as bytes F M M 1
inline constexpr std::uint32_t kNoCluster = 0xFFFFFFFF;

enum FrameFlags : std::uint32_t {
  kHasConnectivity = 1,
  kHasColours = 2,
  kHasPoints = 4,
  kHasHighlight = 8,
};

class FrameGeometry {
 public:
  /// Brings the geometry up to date with the state after a frame. `patchable`: the frame's
  /// topological changes were unsews whose created vertex cells are `created_vertices` (one
  /// dart each), so FlatMesh may patch its corners instead of rebuilding; `highlight`: darts
  /// whose vertices are highlighted (what the frame selected or created).
  void update(const State& state, long long frame, bool patchable,
              std::span<const Dart> created_vertices, std::span<const Dart> highlight);
  /// Forgets everything (a new engine: a new map).
  void reset();

  /// Changes whenever connectivity or colours do (the topology or the clusters).
  std::uint32_t topology_revision() const { return topology_revision_; }
  std::size_t vertex_count() const { return view_.size(); }
  std::size_t face_count() const { return faces_ ? face_offsets_.size() - 1 : 0; }
  /// Pieces: connected components of the faces (vertex-connected).
  std::uint32_t piece_count() const { return pieces_; }
  std::span<const glm::vec3> positions() const { return view_; }

  /// The binary message into `out` (resized; its capacity is reused). `connectivity`: include
  /// the faces and their colours (the receiver's revision differs from topology_revision()).
  void encode(bool connectivity, std::string& out) const;

 private:
  bool topology_changed(const GMap& map) const;
  void rebuild_2(const GMap& map, bool patchable, std::span<const Dart> created_vertices,
                 bool changed);
  void rebuild_3(const GMap& map, bool changed);
  void compute_pieces();
  void compute_clusters(const GMap& map, const Clusters& clusters);
  void collect_points(const State& state, long long frame);
  void collect_highlight(const GMap& map, std::span<const Dart> darts);
  std::uint32_t mesh_vertex(const GMap& map, Dart d) const;

  FlatMesh flat_;
  MeshExtraction extraction_;
  bool built_ = false;
  bool faces_ = false;
  unsigned dimension_ = 0;
  TopologyEvents events_{};
  std::size_t capacity_ = 0, darts_ = 0;
  std::uint64_t clusters_revision_ = ~std::uint64_t{0};
  std::uint32_t topology_revision_ = 0;
  long long frame_ = 0;

  std::vector<glm::vec3> positions_;  // 3-maps (a 2-map's are FlatMesh's)
  std::span<const glm::vec3> view_;   // this frame's positions
  std::vector<std::uint32_t> face_offsets_, corners_, face_cluster_, face_piece_;
  std::vector<Dart> face_darts_;
  std::vector<std::uint32_t> mesh_vertex_of_cell_;  // 3-maps: vertex cell id -> mesh vertex
  std::vector<glm::vec3> points_;
  bool has_points_ = false;
  std::vector<std::uint32_t> highlight_, stamp_;
  std::uint32_t stamp_generation_ = 0;
  std::vector<std::uint32_t> parent_, label_;  // union-find scratch
  std::uint32_t pieces_ = 0;
};

}  // namespace morphomap::host::studio
