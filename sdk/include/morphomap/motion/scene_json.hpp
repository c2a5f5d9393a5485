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
//        "break_elongation": 0.25, "speed": 1, "name": "tetrahedra"},
//       {"type": "thick_plate", "size": [8, 8, 2], "spacing": 0.1, "origin": [0, 0, 0],
//        "mass": 0.01, "soft": {"stiffness": 50, "damping": 0.01, "break_elongation": 0},
//        "hard": {"stiffness": 500, "damping": 0.02, "break_elongation": 0},
//        "hard_region": [[0, 0, 0], [4, 8, 2]], "diagonals": true, "pin": ["x-", "x+"],
//        "velocity": [0, 0, 0], "flaws": {"spread": 0.3, "seed": 1}, "name": "plate"},
//       {"type": "deformable_box", "size": [4, 4, 4], "spacing": 0.1, "origin": [0, 0, 0],
//        "mass": 0.01, "stiffness": 200, "damping": 0.05, "break_elongation": 0,
//        "diagonals": true, "fix_bottom": true, "press_velocity": [0, -0.05, 0],
//        "velocity": [0, 0, 0], "name": "box"}
//     ],
//
//   A cloth also takes "placement": "quad_centres" (default: columns x rows quads, one mass at
//   each centre) or "vertices"; "pin" as an array of borders ("left", "right", "bottom", "top");
//   "pull": [borders] moved at "pull_velocity": [vx, vy, vz]; and "frailty": {"axis": "x" | "y",
//   "at": 0.5, "width": 0, "break_elongation": 0.01, "stiffness_scale": 1}, a weak band whose
//   links break first (see FrailtyBand).
//   A thick plate's "flaws" scale each cohesive link's break elongation by a factor in
//   [1 - spread, 1 + spread] drawn from the seed (see scatter_break_elongations): cracks wander.
//     "masses": [{"position": [0, 1, 0], "mass": 1, "velocity": [0, 0, 0], "fixed": false,
//                 "driven": false}],
//     "links": [
//       {"type": "spring", "masses": [0, 1], "stiffness": 10, "rest_length": 1},
//       {"type": "damper", "masses": [0, 1], "damping": 0.1},
//       {"type": "spring_damper", "masses": [0, 1], "stiffness": 10, "damping": 0.1},
//       {"type": "nonlinear", "masses": [0, 1], "curve": [[-0.1, -2], [0, 0], [0.1, 5]]},
//       {"type": "cohesive", "masses": [0, 1], "stiffness": 10, "break_elongation": 0.2},
//       {"type": "contact", "masses": [0, 1], "stiffness": 100, "damping": 0, "rest_length": 0.5}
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

/// The sidecar of a simulated cache (`morphomap simulate` writes it as OUT.json beside OUT):
///
///   {"morphomap_simulation": 1, "cache": "out.pc2", "masses": N, "links": L, "frames": F,
///    "frame_rate": 24, "substeps": 10, "time_step": dt, "steps": S,
///    "groups": {"cloth": [0, 1, ...], "cloth.pinned": [...]},
///    "layout": [{"builder": "cloth", "name": "cloth", "placement": "quad_centres",
///                "first_mass": 0, "masses": 64, "first_link": 0, "links": 210,
///                "cells": [8, 8, 0], "spacing": 0.1, "origin": [0, 0, 0]}],
///    "breaks": [{"link": 12, "masses": [3, 4], "step": 65, "frame": 7, "time": 0.27,
///                "elongation": 0.0101}]}
std::string simulation_sidecar(const MassInteractionScene& scene, const SimulationResult& result,
                               const std::string& cache_name);
void write_simulation_sidecar(const std::filesystem::path& file, const MassInteractionScene& scene,
                              const SimulationResult& result, const std::string& cache_name);

}  // namespace morphomap
