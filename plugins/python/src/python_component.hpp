#pragma once
// A component written in Python: its spec (read by the pack, checked by the host like any other)
// and a module whose process(ctx) the engine calls once per step.

#include <filesystem>
#include <memory>
#include <string>

#include <pybind11/pybind11.h>

#include "context.hpp"
#include "morphomap/component/component.hpp"

namespace morphomap_python {

class PythonComponent final : public morphomap::Component {
 public:
  /// Runs `file` as a fresh module (one per instance: its globals are the instance's own); throws
  /// std::runtime_error naming the file and line when it does not compile, or has no process().
  PythonComponent(std::string type, const std::filesystem::path& file);
  ~PythonComponent() override;
  PythonComponent(const PythonComponent&) = delete;
  PythonComponent& operator=(const PythonComponent&) = delete;

  /// One call of process(ctx); a Python exception becomes a ComponentError with the last line
  /// of its traceback and where it was raised (the engine adds the frame and the instance).
  void process(morphomap::Context& context) override;
  /// `STATELESS = True` in the module says a fresh instance behaves the same (checkpoints may
  /// be taken); otherwise the component may keep state in its globals and a checkpoint is refused.
  morphomap::Persistence persistence() const override { return persistence_; }

 private:
  std::shared_ptr<CallState> state_ = std::make_shared<CallState>();
  pybind11::object module_, process_, ctx_;
  morphomap::Persistence persistence_ = morphomap::Persistence::undeclared;
};

}  // namespace morphomap_python
