#include "Unsew.generated.hpp"

#include "morphomap/topology/cell_changes.hpp"
#include "morphomap/topology/traversal.hpp"

namespace morphomap_pack_core {

class Unsew final : public UnsewBase {
 public:
  // splits_ is scratch, refilled by every run.
  static constexpr Persistence persistence_kind = Persistence::stateless;

 private:
  void execute(const Params& param, const Inlets& in, Outlets& out) override;
  void mark_exposed(const std::string& material);

  std::vector<morphomap::CellSplit> splits_;  // what the batch's unsews split, in order
  std::vector<Dart> lips_;                    // both darts of every link unsewn
};

void Unsew::execute(const Params& param, const Inlets& in, Outlets& out) {
  const auto i = static_cast<unsigned>(param.alpha);
  const auto k = static_cast<unsigned>(param.created_dimension);
  if (i > gmap().dimension() || k > gmap().dimension())
    throw ComponentError("alpha " + std::to_string(i) + " and created_dimension " +
                         std::to_string(k) + " must be at most the map's dimension, " +
                         std::to_string(gmap().dimension()));
  out.created.dimension = k;
  out.created.darts.clear();
  out.unsewn.clear();
  if (in.cells.darts.empty()) return;
  gmap().enable_cell_ids(k);  // so that the kernel reports the k-cells it splits
  splits_.clear();
  lips_.clear();
  for (const Dart x : in.cells.darts) {
    if (!gmap().is_alive(x))
      throw ComponentError("dart " + std::to_string(x) + " is not in the map");
    if (gmap().is_free(i, x)) continue;
    lips_.push_back(x);
    lips_.push_back(gmap().alpha(i, x));
    const auto split = gmap().unsew(i, x);
    splits_.insert(splits_.end(), split.begin(), split.end());
    out.unsewn.push_back(x);
  }
  cells_of_splits(gmap(), k, splits_, SplitPieces::split_off, out.created.darts);
  if (!param.exposed_material.empty()) mark_exposed(param.exposed_material);
}

// The faces (orbits <alpha_0, alpha_1>: a face of a 2-map, one side of a face of a 3-map) of both
// darts of every link unsewn take the material.
void Unsew::mark_exposed(const std::string& material) {
  if (lips_.empty()) return;
  if (!gmap().has_attribute(morphomap::kDartLevel, morphomap::kMaterialAttribute))
    gmap().add_attribute<std::uint32_t>(morphomap::kDartLevel, morphomap::kMaterialAttribute);
  const std::uint32_t value = gmap().material_value(material);
  auto of_dart =
      gmap().attribute<std::uint32_t>(morphomap::kDartLevel, morphomap::kMaterialAttribute);
  for (const Dart lip : lips_)
    morphomap::foreach_dart_of_orbit(gmap(), lip, morphomap::alpha_bit(0) | morphomap::alpha_bit(1),
                                     [&](Dart x) { of_dart[x] = value; });
}

}  // namespace morphomap_pack_core

MORPHOMAP_COMPONENT(morphomap_pack_core::Unsew)
