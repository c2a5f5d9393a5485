#pragma once
// The core pack's hand-written components (one class per file, listed in pack.cpp).

#include <vector>

#include <glm/vec3.hpp>

#include "morphomap/component/component.hpp"

namespace morphomap::core {

/// initial_geometry: a W x H quad grid 2-map with vertex positions.
class QuadGrid final : public Component {
 public:
  static ComponentSpec spec();
  void process(Context& context) override;
};

/// modification: a tear that runs along one row of edges, a given number of edges per frame.
class TearRow final : public Component {
 public:
  static ComponentSpec spec();
  void process(Context& context) override;

 private:
  long long torn_ = 0;
};

/// animation: a travelling wave on z, plus the two sides of the tear row drawn apart.
class Wave final : public Component {
 public:
  static ComponentSpec spec();
  void process(Context& context) override;

 private:
  std::vector<glm::vec3> rest_;
  std::vector<float> side_;  // -1 / +1 per vertex cell: which lip a vertex belongs to
};

/// export: one mesh file per frame (OBJ), written whole or not at all.
class ObjSequence final : public Component {
 public:
  static ComponentSpec spec();
  void process(Context& context) override;
};

}  // namespace morphomap::core
