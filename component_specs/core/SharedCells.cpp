// @members
std::vector<morphomap::ClusterPair> wanted_;  // cluster pairs of the sensed point pairs, sorted
std::vector<std::uint32_t> stamp_;            // per (d-1)-cell id: the run that selected it
std::uint32_t run_ = 0;

// @process
out.cells.dimension = static_cast<unsigned>(param.dimension);
out.cells.darts.clear();
if (in.pairs.empty() || clusters.empty()) return;
const unsigned d = clusters.cell_dimension();
if (d == 0 || static_cast<unsigned>(param.dimension) + 1 != d)
  throw ComponentError("dimension " + std::to_string(param.dimension) + ": the clusters hold " +
                       std::to_string(d) + "-cells, so the shared cells are of dimension " +
                       std::to_string(d == 0 ? 0 : d - 1));
const unsigned k = d - 1;
wanted_.clear();
for (const PointPair& p : in.pairs)
  for (const std::uint32_t a : clusters.clusters_of_point(p.a))
    for (const std::uint32_t b : clusters.clusters_of_point(p.b))
      if (a != b) wanted_.push_back(a < b ? ClusterPair{a, b} : ClusterPair{b, a});
if (wanted_.empty()) return;
std::sort(wanted_.begin(), wanted_.end());
wanted_.erase(std::unique(wanted_.begin(), wanted_.end()), wanted_.end());
gmap.enable_cell_ids(k);
stamp_.resize(gmap.cell_id_capacity(k), 0);
if (++run_ == 0) {  // wrapped: start the stamps afresh
  std::fill(stamp_.begin(), stamp_.end(), 0);
  run_ = 1;
}
const std::size_t n = gmap.capacity();
for (Dart x = 0; x < n; ++x) {
  if (!gmap.is_alive(x)) continue;
  const Dart y = gmap.alpha(d, x);
  if (y == x) continue;
  const std::uint32_t edge = gmap.cell_id(k, x);
  if (stamp_[edge] == run_) continue;
  bool shared = false;
  for (const std::uint32_t a : clusters.clusters_of_cell(gmap.cell_id(d, x))) {
    for (const std::uint32_t b : clusters.clusters_of_cell(gmap.cell_id(d, y))) {
      if (a == b) continue;
      if (std::binary_search(wanted_.begin(), wanted_.end(),
                             a < b ? ClusterPair{a, b} : ClusterPair{b, a})) {
        shared = true;
        break;
      }
    }
    if (shared) break;
  }
  if (!shared) continue;
  stamp_[edge] = run_;
  out.cells.darts.push_back(x);  // x is the smallest dart of its cell that is sewn along alpha_d
}
