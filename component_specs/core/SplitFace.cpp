#include "SplitFace.generated.hpp"

#include "morphomap/topology/split.hpp"

namespace morphomap_pack_core {

class SplitFace final : public SplitFaceBase {
 public:
  // face_existed_ is scratch, refilled by every run.
  static constexpr Persistence persistence_kind = Persistence::stateless;

 private:
  void execute(const Params& param, const Inlets& in, Outlets& out) override;

  std::vector<std::uint8_t> face_existed_;  // per face id: in use before the batch
};

void SplitFace::execute(const Params& /*param*/, const Inlets& in, Outlets& out) {
  out.edges.dimension = kEdge;
  out.edges.darts.clear();
  out.faces.dimension = kFace;
  out.faces.darts.clear();
  if (gmap().dimension() < 2 || gmap().dimension() > 3)
    throw ComponentError("faces are split in 2-maps and 3-maps; this map has dimension " +
                         std::to_string(gmap().dimension()));
  if (in.pairs.size() % 2 != 0)
    throw ComponentError(
        "pairs holds " + std::to_string(in.pairs.size()) +
        " darts: expected pairs (d1, d2), two darts of one face at two vertices, one pair per cut");
  if (in.pairs.empty()) return;
  gmap().enable_cell_ids(kFace);
  face_existed_.assign(gmap().cell_id_capacity(kFace), 0);
  foreach_cell(gmap(), kFace, [&](Dart x) { face_existed_[gmap().cell_id(kFace, x)] = 1; });
  for (std::size_t i = 0; i < in.pairs.size(); i += 2) {
    try {
      out.edges.darts.push_back(split_face(gmap(), in.pairs[i], in.pairs[i + 1]).edge.dart);
    } catch (const TopologyError& e) {
      throw ComponentError("cut " + std::to_string(i / 2) + ": " + e.what());
    }
  }
  face_existed_.resize(gmap().cell_id_capacity(kFace), 0);
  foreach_cell(gmap(), kFace, [&](Dart x) {
    const std::uint32_t c = gmap().cell_id(kFace, x);
    if (face_existed_[c]) return;
    face_existed_[c] = 1;
    out.faces.darts.push_back(x);
  });
}

}  // namespace morphomap_pack_core

MORPHOMAP_COMPONENT(morphomap_pack_core::SplitFace)
