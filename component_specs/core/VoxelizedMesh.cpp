#include "VoxelizedMesh.generated.hpp"

#include "morphomap/geometry/mesh_import.hpp"
#include "morphomap/geometry/soup_voxelizer.hpp"
#include "morphomap/geometry/surface_fit.hpp"
#include "morphomap/geometry/voxelizer.hpp"

namespace morphomap_pack_core {

class VoxelizedMesh final : public VoxelizedMeshBase {
  void execute(const Params& param, const Inlets& in, Outlets& out) override;
};

void VoxelizedMesh::execute(const Params& param, const Inlets& /*in*/, Outlets& /*out*/) {
  const auto& inputs = context().state().input_files;
  const auto file = inputs.find(param.input);
  if (file == inputs.end())
    throw ComponentError("the model has no input '" + param.input + "': add \"inputs\": {\"" +
                         param.input + "\": \"closed_mesh.obj\"} (OBJ, PLY, OFF or STL)");
  VoxelizeOptions options;
  options.resolution = static_cast<unsigned>(param.resolution);
  options.voxel_size = static_cast<float>(param.voxel_size);
  options.largest_component_only = param.largest_component_only;
  // InsideTest here is the parameter's enum; the SDK's is morphomap::InsideTest
  options.test = param.inside_test == InsideTest::ray_parity
                     ? morphomap::InsideTest::ray_parity
                     : morphomap::InsideTest::winding_number;
  SurfaceBuildOptions build;
  build.weld_equal_positions = param.weld_equal_positions;
  try {
    PolygonSoup soup = read_polygon_soup(file->second);
    soup.source = file->second.string();
    GMap solid = param.method == Method::soup ? voxelize_soup(soup, options)
                                              : voxelize_mesh_file(file->second, options, build);
    if (param.fit_surface) fit_to_surface(solid, TriangleLocator(soup));
    context().set_gmap(std::move(solid));
  } catch (const VoxelizeError& e) {
    throw ComponentError(e.what());
  } catch (const MeshImportError& e) {
    throw ComponentError(e.what());
  } catch (const std::invalid_argument& e) {
    throw ComponentError(std::string(e.what()) + " (lower resolution or raise voxel_size)");
  } catch (const std::length_error& e) {
    throw ComponentError(std::string(e.what()) + " (lower resolution or raise voxel_size)");
  }
}

}  // namespace morphomap_pack_core

MORPHOMAP_COMPONENT(morphomap_pack_core::VoxelizedMesh)
