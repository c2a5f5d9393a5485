#pragma once
// Whether a cache built from a map (a mesh extraction, a flat mesh) still holds that map's
// topology: the same map object, the same dart capacity, and no sew, unsew or dart removal since.
// Positions and other attributes may have changed; those a cache refreshes every frame.

#include <cstddef>

#include "morphomap/topology/gmap.hpp"

namespace morphomap {

class TopologyStamp {
 public:
  TopologyStamp() = default;  // matches no map: a cache starts by building
  explicit TopologyStamp(const GMap& map)
      : map_(&map), capacity_(map.capacity()), events_(map.events()) {}

  bool matches(const GMap& map) const {
    const TopologyEvents& now = map.events();
    return map_ == &map && capacity_ == map.capacity() && now.sews == events_.sews &&
           now.unsews == events_.unsews && now.removed_darts == events_.removed_darts;
  }

 private:
  const GMap* map_ = nullptr;
  std::size_t capacity_ = 0;
  TopologyEvents events_{};
};

}  // namespace morphomap
