#include "PartPieces.generated.hpp"

#include <algorithm>
#include <cstdint>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "morphomap/topology/topology_stamp.hpp"

namespace morphomap_pack_core {

class PartPieces final : public PartPiecesBase {
 public:
  void save_state(StateWriter& archive) const override;
  void load_state(StateReader& archive) override;

 private:
  void execute(const Params& param, const Inlets& in, Outlets& out) override;
  void find_pieces();

  static constexpr std::uint32_t kNoPiece = UINT32_MAX;
  std::vector<std::uint32_t> piece_of_vertex_;  // per vertex cell slot; kNoPiece for free slots
  std::uint32_t piece_count_ = 0;
  long long parted_at_ = -1;  // the first frame seen in several pieces (from_frame -1)
  TopologyStamp pieces_of_;   // the topology piece_of_vertex_ was found for
  std::vector<glm::dvec3> centre_;
  std::vector<std::uint32_t> vertices_;
};

void PartPieces::execute(const Params& param, const Inlets& /*in*/, Outlets& /*out*/) {
  if (param.distance <= 0.0) return;
  if (!pieces_of_.matches(gmap())) find_pieces();
  if (piece_count_ < 2) return;
  if (parted_at_ < 0) parted_at_ = frame().current;
  const long long since = frame().current - (param.from_frame >= 0 ? param.from_frame : parted_at_);
  if (since <= 0) return;
  auto position = gmap().attribute<glm::vec3>(kVertex, kPositionAttribute);
  auto& p = position.column().values();
  const std::size_t slots = std::min(p.size(), piece_of_vertex_.size());
  centre_.assign(piece_count_, glm::dvec3(0.0));
  vertices_.assign(piece_count_, 0u);
  glm::dvec3 whole(0.0);
  for (std::size_t c = 0; c < slots; ++c) {
    const std::uint32_t k = piece_of_vertex_[c];
    if (k == kNoPiece) continue;
    centre_[k] += glm::dvec3(p[c]);
    ++vertices_[k];
    whole += glm::dvec3(p[c]);
  }
  std::uint32_t total = 0;
  for (const std::uint32_t n : vertices_) total += n;
  whole /= static_cast<double>(std::max(total, 1u));
  // smoothstep: zero speed when the parting starts and when it ends
  const double s = std::min(1.0, static_cast<double>(since) / static_cast<double>(param.frames));
  const double shift = param.distance * s * s * (3.0 - 2.0 * s);
  for (std::uint32_t k = 0; k < piece_count_; ++k) {
    const glm::dvec3 away = centre_[k] / static_cast<double>(std::max(vertices_[k], 1u)) - whole;
    const double length = glm::length(away);
    centre_[k] = length > 1e-12 ? away * (shift / length) : glm::dvec3(0.0);  // now the offset
  }
  for (std::size_t c = 0; c < slots; ++c)
    if (piece_of_vertex_[c] != kNoPiece) p[c] += glm::vec3(centre_[piece_of_vertex_[c]]);
}

// Each connected component (cell of dimension n + 1) numbered in traversal order, and every vertex
// cell of it marked with that number: a walk over every dart, only after a topological change.
void PartPieces::find_pieces() {
  auto position = gmap().attribute<glm::vec3>(kVertex, kPositionAttribute);
  piece_of_vertex_.assign(position.column().values().size(), kNoPiece);
  piece_count_ = 0;
  const unsigned whole = gmap().dimension() + 1;
  foreach_cell(gmap(), whole, [&](Dart root) {
    foreach_dart_of_cell(gmap(), whole, root, [&](Dart d) {
      const std::uint32_t c = position.slot(d);
      if (c < piece_of_vertex_.size()) piece_of_vertex_[c] = piece_count_;
    });
    ++piece_count_;
  });
  pieces_of_ = TopologyStamp(gmap());
}

// The pieces are found again from the map; only the frame they first appeared is not.
void PartPieces::save_state(StateWriter& archive) const {
  archive.write(parted_at_);
}

void PartPieces::load_state(StateReader& archive) {
  archive.read(parted_at_);
}

}  // namespace morphomap_pack_core

MORPHOMAP_COMPONENT(morphomap_pack_core::PartPieces)
