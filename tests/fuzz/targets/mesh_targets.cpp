// The mesh importers (MorphoMap's OBJ reader, OpenMesh's for the others, into a polygon soup, then
// the 2-map builder), one target per format: an accepted mesh is a valid G-map with a face or more.
#include "fuzz_target.hpp"
#include "morphomap/geometry/mesh_import.hpp"

namespace morphomap::fuzz {
namespace {

Verdict import_mesh(Bytes bytes, const char* name) {
  const auto file = write_scratch(name, bytes);
  return refused_on<MeshImportError>([&] {
    const GMap map = import_surface_mesh(file);
    const auto validity = map.validate();
    require(validity.ok, "the imported map is not valid: " + validity.message);
    require(map.dart_count() > 0, "an accepted mesh without darts");
  });
}

MORPHOMAP_FUZZ_TARGET(mesh_obj, [](Bytes b) { return import_mesh(b, "input.obj"); });
MORPHOMAP_FUZZ_TARGET(mesh_off, [](Bytes b) { return import_mesh(b, "input.off"); });
MORPHOMAP_FUZZ_TARGET(mesh_ply, [](Bytes b) { return import_mesh(b, "input.ply"); });
MORPHOMAP_FUZZ_TARGET(mesh_stl, [](Bytes b) { return import_mesh(b, "input.stl"); });

}  // namespace
}  // namespace morphomap::fuzz
