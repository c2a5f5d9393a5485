#pragma once
// Internal: the one counter every Clusters revision is drawn from.

#include <cstdint>

namespace morphomap::clusters_detail {

/// A value no Clusters revision had before (process-wide, thread-safe).
std::uint64_t next_revision();

}  // namespace morphomap::clusters_detail
