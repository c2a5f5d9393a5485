#pragma once
// Included by every generated base class (Foo.generated.hpp), so every snippet sees these SDK
// names and std types without including them (docs/components/writing-a-component.md).

#include <algorithm>
#include <any>
#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "morphomap/clusters/candidate_pairs.hpp"  // pair sensors
#include "morphomap/clusters/local_rbf.hpp"        // zone animators
#include "morphomap/clusters/vertex_zones.hpp"     // zone animators
#include "morphomap/component/animation_frames.hpp"
#include "morphomap/component/component.hpp"
#include "morphomap/component/ports.hpp"
#include "morphomap/component/spec.hpp"
#include "morphomap/topology/grid_builders.hpp"
#include "morphomap/topology/traversal.hpp"
