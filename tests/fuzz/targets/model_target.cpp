// Model load (the JSON parse, the schema, then the checks against the core pack): an accepted
// model names resolved components only (the core and physics packs loaded), with every parameter of
// their spec, and lines of those.
#include "fuzz_target.hpp"
#include "host_fixture.hpp"
#include "morphomap/host/model.hpp"

namespace morphomap::fuzz {
namespace {

void check_model(const host::Model& model) {
  for (const auto& [name, instance] : model.instances) {
    require(instance.component.entry != nullptr, "instance '" + name + "' has no component");
    const auto& spec = instance.component.entry->spec;
    require(instance.params.size() == spec.params.size(),
            "instance '" + name + "' lacks some of its spec's parameters");
    require(instance.inputs.size() == spec.inlets.size(),
            "instance '" + name + "' has another number of inputs than inlets");
  }
  for (const auto& [line, names] : model.lines)
    for (const auto& n : names)
      require(model.instances.count(n) != 0,
              "line '" + line + "' names an instance the model does not have: " + n);
  require(model.first_frame <= model.last_frame, "an accepted model whose frames run backwards");
}

MORPHOMAP_FUZZ_TARGET(model, [](Bytes bytes) {
  return refused_on<host::ModelError>([&] {
    check_model(
        host::load_model_text(as_text(bytes), model_inputs_dir() / "model.json", core_packs()));
  });
});

}  // namespace
}  // namespace morphomap::fuzz
