#include "Simulate.generated.hpp"

#include <memory>

#include "morphomap/motion/mass_interaction.hpp"
#include "morphomap/motion/point_cache.hpp"
#include "morphomap/motion/scene_json.hpp"

namespace morphomap_pack_physics {

class Simulate final : public SimulateBase {
  void execute(const Params& param, const Inlets& in, Outlets& out) override;
};

void Simulate::execute(const Params& param, const Inlets& /*in*/, Outlets& out) {
  const auto& inputs = context().state().input_files;
  const auto file = inputs.find(param.input);
  if (file == inputs.end())
    throw ComponentError("the model has no input '" + param.input + "': add \"inputs\": {\"" +
                         param.input + "\": \"scene.json\"}");
  SimulationOptions options;
  if (param.frames > 0) options.frames = static_cast<std::uint32_t>(param.frames);
  SimulationResult result = run_simulation(load_scene(file->second), options);
  out.breaks = static_cast<std::int64_t>(result.breaks.size());
  auto motion = std::make_shared<AnimationFunctionsSet>(std::move(result.motion));
  if (param.save) write_motion(*motion, context().output_dir() / "motion.pc2");
  context().set_motion(std::move(motion));
}

}  // namespace morphomap_pack_physics

MORPHOMAP_COMPONENT(morphomap_pack_physics::Simulate)
