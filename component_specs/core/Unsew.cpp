// @members
std::vector<std::uint8_t> existed_;  // per cell id of created_dimension: in use before the batch

// @process
const auto i = static_cast<unsigned>(param.alpha);
const auto k = static_cast<unsigned>(param.created_dimension);
if (i > gmap.dimension() || k > gmap.dimension())
  throw ComponentError("alpha " + std::to_string(i) + " and created_dimension " +
                       std::to_string(k) + " must be at most the map's dimension, " +
                       std::to_string(gmap.dimension()));
out.created.dimension = k;
out.created.darts.clear();
out.unsewn.clear();
if (in.cells.darts.empty()) return;
gmap.enable_cell_ids(k);
existed_.assign(gmap.cell_id_capacity(k), 0);
const std::size_t before = gmap.capacity();
for (Dart x = 0; x < before; ++x)
  if (gmap.is_alive(x)) existed_[gmap.cell_id(k, x)] = 1;
for (const Dart x : in.cells.darts) {
  if (!gmap.is_alive(x)) throw ComponentError("dart " + std::to_string(x) + " is not in the map");
  if (gmap.is_free(i, x)) continue;
  gmap.unsew(i, x);
  out.unsewn.push_back(x);
}
if (out.unsewn.empty()) return;
existed_.resize(gmap.cell_id_capacity(k), 0);
const std::size_t n = gmap.capacity();
for (Dart x = 0; x < n; ++x) {
  if (!gmap.is_alive(x)) continue;
  const std::uint32_t c = gmap.cell_id(k, x);
  if (existed_[c]) continue;
  existed_[c] = 1;  // reported: its smallest dart
  out.created.darts.push_back(x);
}
