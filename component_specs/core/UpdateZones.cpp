// @helpers
#include "morphomap/clusters/zones.hpp"

// @process
out.dropped = 0;
if (in.created.darts.empty() || clusters.empty()) return;
clusters.adopt_split_cells(gmap);
out.dropped = static_cast<std::int64_t>(prune_detached_zone_cells(gmap, clusters));
clusters.rebuild_neighbours(gmap);
