#include "process_lines.hpp"

namespace morphomap::host {

const std::vector<std::string>& phase_lines(LinePhase phase) {
  return phase == LinePhase::initial ? kInitialLines : kFrameLines;
}

ProcessLines::ProcessLines(const Model& model,
                           const std::vector<std::unique_ptr<LineStep>>& steps) {
  for (const auto& [line, names] : model.lines)
    for (const auto& name : names)
      for (const auto& step : steps)
        if (step->instance->name == name) steps_[line].push_back(step.get());
}

const std::vector<LineStep*>& ProcessLines::steps(const std::string& line) const {
  static const std::vector<LineStep*> kNoSteps;
  const auto it = steps_.find(line);
  return it == steps_.end() ? kNoSteps : it->second;
}

}  // namespace morphomap::host
