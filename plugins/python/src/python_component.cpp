#include "python_component.hpp"

#include "interpreter.hpp"

namespace morphomap_python {

PythonComponent::PythonComponent(std::string type, const std::filesystem::path& file) {
  ensure_interpreter();
  py::gil_scoped_acquire gil;
  state_->type = std::move(type);
  module_ = load_module(file);
  process_ = module_.attr("process");
  ctx_ = make_context(state_);
  const py::object stateless = py::getattr(module_, "STATELESS", py::bool_(false));
  if (py::cast<bool>(py::bool_(stateless))) persistence_ = morphomap::Persistence::stateless;
}

PythonComponent::~PythonComponent() {
  py::gil_scoped_acquire gil;
  ctx_ = py::object();
  process_ = py::object();
  module_ = py::object();
}

void PythonComponent::process(morphomap::Context& context) {
  py::gil_scoped_acquire gil;
  struct Bound {  // the ctx refuses to be used once the call is over
    CallState& state;
    ~Bound() { state.context = nullptr; }
  } bound{*state_};
  state_->context = &context;
  try {
    process_(ctx_);
  } catch (const py::error_already_set& e) {
    throw morphomap::ComponentError(describe(e));
  }
}

}  // namespace morphomap_python
