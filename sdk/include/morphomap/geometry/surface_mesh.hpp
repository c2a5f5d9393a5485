#pragma once
// The OpenMesh mesh type the geometry layer exchanges: a polygon mesh with float points and RGBA
// float face colours (so a vec4 colour attribute survives the trip; files get 8-bit colours).

#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>

namespace morphomap {

struct SurfaceMeshTraits : OpenMesh::DefaultTraits {
  using Color = OpenMesh::Vec4f;
};

using SurfaceMesh = OpenMesh::PolyMesh_ArrayKernelT<SurfaceMeshTraits>;

}  // namespace morphomap
