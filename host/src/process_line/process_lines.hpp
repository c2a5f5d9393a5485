#pragma once
// A model's process lines as the engine runs them: each line a flat vector of steps (its
// control-flow blocks already compiled to flow.* steps, line_compiler.hpp), the initial lines
// once, then the frame lines every frame, in the order of kInitialLines and kFrameLines
// (model.hpp).

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "line_step.hpp"
#include "morphomap/host/model.hpp"

namespace morphomap::host {

enum class LinePhase { initial, frames };

/// The lines of a phase, in the order they run.
const std::vector<std::string>& phase_lines(LinePhase phase);

class ProcessLines {
 public:
  /// Each of the model's lines as the steps it names, pointers into `steps`.
  ProcessLines(const Model& model, const std::vector<std::unique_ptr<LineStep>>& steps);
  /// The steps of `line` in order; none for a line the model leaves out.
  const std::vector<LineStep*>& steps(const std::string& line) const;

 private:
  std::map<std::string, std::vector<LineStep*>> steps_;
};

}  // namespace morphomap::host
