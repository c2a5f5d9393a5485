#include <cstdio>
#include <fstream>
#include <vector>

#include "components.hpp"
#include "morphomap/topology/grid_builders.hpp"
#include "morphomap/topology/traversal.hpp"

namespace morphomap::core {

ComponentSpec ObjSequence::spec() {
  return ComponentSpecBuilder("ObjSequence", Family::io)
      .doc("Writes the map's faces as one Wavefront OBJ per frame, <out>/<prefix>_<frame>.obj, one vertex per "
           "vertex cell (the lips of a tear are separate vertices). Each file is written to a temporary name "
           "and renamed, so a file that exists is whole.")
      .param_string("prefix", "frame", "file name prefix")
      .reads(kStateGMap | kStateFrame | kStateGeometry);
}

void ObjSequence::process(Context& context) {
  GMap& m = context.gmap();
  auto position = m.attribute<glm::vec3>(kVertex, kPositionAttribute);
  char number[32];
  std::snprintf(number, sizeof number, "_%04lld.obj", context.frame().current);
  const auto path = context.output_dir() / (context.param_string("prefix") + number);
  const auto tmp = std::filesystem::path(path.string() + ".tmp");
  {
    std::ofstream out(tmp);
    if (!out) throw ComponentError("cannot write " + tmp.string());
    // vertices numbered in cell-id order: the file only lists live vertex cells
    const auto& p = position.column().values();
    std::vector<std::uint32_t> index(m.cell_id_capacity(kVertex), 0);
    std::uint32_t next = 0;
    foreach_cell(m, kVertex, [&](Dart v) {
      const std::uint32_t c = position.slot(v);
      index[c] = ++next;
      out << "v " << p[c].x << ' ' << p[c].y << ' ' << p[c].z << '\n';
    });
    foreach_cell(m, kFace, [&](Dart f) {
      out << 'f';
      Dart d = f;
      do {
        out << ' ' << index[position.slot(d)];
        d = m.alpha(1, m.alpha(0, d));
      } while (d != f);
      out << '\n';
    });
    if (!out.flush()) throw ComponentError("cannot write " + tmp.string());
  }
  std::filesystem::rename(tmp, path);
}

}  // namespace morphomap::core
