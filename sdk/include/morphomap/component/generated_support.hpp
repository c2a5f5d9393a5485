#pragma once
// Everything a generated component (spec + snippet) sees: the SDK types its snippet uses by name.

#include <algorithm>
#include <any>
#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "morphomap/clusters/candidate_pairs.hpp"  // members of pair sensors
#include "morphomap/clusters/local_rbf.hpp"        // members of zone animators
#include "morphomap/clusters/vertex_zones.hpp"     // members of zone animators
#include "morphomap/component/animation_frames.hpp"
#include "morphomap/component/component.hpp"
#include "morphomap/component/ports.hpp"
#include "morphomap/component/spec.hpp"
#include "morphomap/topology/grid_builders.hpp"
#include "morphomap/topology/traversal.hpp"
