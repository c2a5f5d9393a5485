#pragma once
// A step of a process line: a created component instance with its ports, wired, and what it ran.
// The engine owns one per instance; lines (process_lines.hpp) and the cursor (line_cursor.hpp)
// point at them.

#include <memory>
#include <vector>

#include "morphomap/host/engine.hpp"

namespace morphomap::host {

/// A created component instance; it holds its pack so the library outlives the component.
struct LineStep {
  const Instance* instance;
  std::shared_ptr<const LoadedPack> pack;
  std::unique_ptr<Component> component;
  std::vector<PortSlot> outlets;         // created once; inlets point into them, so never resized
  std::vector<PortSlot> inlet_defaults;  // what an unwired optional inlet reads
  std::vector<std::uint8_t> outlets_required;  // per outlet, or empty: every outlet is
  std::vector<const PortSlot*> inlets;
  InstanceStats stats;          // runs_frame / ms_frame: of the last completed frame
  std::uint64_t runs_open = 0;  // in the frame in progress
  double ms_open = 0.0;
  bool bypassed = false;
};

}  // namespace morphomap::host
