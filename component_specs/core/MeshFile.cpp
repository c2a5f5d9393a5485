#include "MeshFile.generated.hpp"

#include "morphomap/geometry/mesh_import.hpp"

namespace morphomap_pack_core {

class MeshFile final : public MeshFileBase {
  void execute(const Params& param, const Inlets& in, Outlets& out) override;
};

void MeshFile::execute(const Params& param, const Inlets& /*in*/, Outlets& /*out*/) {
  const auto& inputs = context().state().input_files;
  const auto file = inputs.find(param.input);
  if (file == inputs.end())
    throw ComponentError("the model has no input '" + param.input + "': add \"inputs\": {\"" +
                         param.input + "\": \"mesh.obj\"} (OBJ, PLY, OFF or STL)");
  SurfaceBuildOptions options;
  options.split_nonmanifold_vertices = param.split_nonmanifold_vertices;
  options.weld_equal_positions = param.weld_equal_positions;
  try {
    context().set_gmap(import_surface_mesh(file->second, options));
  } catch (const MeshImportError& e) {
    // the SDK's message names the file, the element and the rule; say what the options can do
    throw ComponentError(std::string(e.what()) +
                         (param.split_nonmanifold_vertices
                              ? ""
                              : " (a vertex with several fans is accepted with "
                                "split_nonmanifold_vertices; an edge with more than two faces "
                                "never is)"));
  }
}

}  // namespace morphomap_pack_core

MORPHOMAP_COMPONENT(morphomap_pack_core::MeshFile)
