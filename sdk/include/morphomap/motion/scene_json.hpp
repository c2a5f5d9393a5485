#pragma once
// A mass-interaction scene as JSON. Masses are numbered in the order they are created: the builders
// first (in order), then "masses"; "links" and "groups" use those numbers. Every key is optional
// except that a scene must end up with at least one mass; an unknown key is an error (a typo must
// not silently drop a setting).
//
//   {
//     "morphomap_scene": 1,
//     "frames": 48, "frame_rate": 24, "substeps": 10, "gravity": [0, -9.81, 0],
//     "builders": [
//       {"type": "cloth", "columns": 8, "rows": 8, "spacing": 0.1, "origin": [0, 0, 0],
//        "mass": 0.01, "stiffness": 50, "shear_stiffness": 10, "damping": 0.005,
//        "break_elongation": 0, "pin": "top_row" | "top_corners" | "none", "name": "cloth"},
//       {"type": "lattice", "size": [4, 4, 4], "spacing": 0.1, "origin": [0, 0, 0], "mass": 0.01,
//        "stiffness": 100, "damping": 0.01, "diagonals": true, "break_elongation": 0,
//        "name": "lattice"},
//       {"type": "two_tetrahedra", "center": [0, 0, 0], "edge": 1, "gap": 0.5, "mass": 0.1,
//        "stiffness": 200, "damping": 0.05, "cohesive_stiffness": 5, "cohesive_damping": 0,
//        "break_elongation": 0.25, "speed": 1, "name": "tetrahedra"}
//     ],
//     "masses": [{"position": [0, 1, 0], "mass": 1, "velocity": [0, 0, 0], "fixed": false}],
//     "links": [
//       {"type": "spring", "masses": [0, 1], "stiffness": 10, "rest_length": 1},
//       {"type": "damper", "masses": [0, 1], "damping": 0.1},
//       {"type": "spring_damper", "masses": [0, 1], "stiffness": 10, "damping": 0.1},
//       {"type": "nonlinear", "masses": [0, 1], "curve": [[-0.1, -2], [0, 0], [0.1, 5]]},
//       {"type": "cohesive", "masses": [0, 1], "stiffness": 10, "break_elongation": 0.2}
//     ],
//     "groups": {"left": [0, 1]}
//   }
//
// Defaults are those of MassInteractionScene, LinkSpec and the builders' options. A malformed
// scene throws SceneError whose message starts with the file and the JSON pointer of the culprit.

#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>

#include "morphomap/motion/mass_interaction.hpp"

namespace morphomap {

class SceneError : public std::runtime_error {
 public:
  SceneError(const std::string& message, std::string pointer)
      : std::runtime_error(message), pointer_(std::move(pointer)) {}
  /// The JSON pointer of the value at fault ("" for the whole document).
  const std::string& pointer() const { return pointer_; }

 private:
  std::string pointer_;
};

MassInteractionScene parse_scene(std::string_view json, const std::string& source = "<scene>");
MassInteractionScene load_scene(const std::filesystem::path& file);

}  // namespace morphomap
