#include "ObjSequence.generated.hpp"

#include <cstdio>
#include <ostream>

#include "morphomap/io/write_atomically.hpp"

namespace morphomap_pack_core {

class ObjSequence final : public ObjSequenceBase {
  void execute(const Params& param, const Inlets& in, Outlets& out) override;
};

void ObjSequence::execute(const Params& param, const Inlets& /*in*/, Outlets& /*out*/) {
  auto position = gmap().attribute<glm::vec3>(kVertex, kPositionAttribute);
  char number[32];
  std::snprintf(number, sizeof number, "_%04lld.obj", frame().current);
  const auto path = context().output_dir() / (param.prefix + number);
  write_atomically(path, [&](std::ostream& file) {
    // vertices numbered in cell order: the file lists live vertex cells only
    const auto& p = position.column().values();
    std::vector<std::uint32_t> index(gmap().cell_id_capacity(kVertex), 0);
    std::uint32_t next = 0;
    foreach_cell(gmap(), kVertex, [&](Dart v) {
      const std::uint32_t c = position.slot(v);
      index[c] = ++next;
      file << "v " << p[c].x << ' ' << p[c].y << ' ' << p[c].z << '\n';
    });
    foreach_cell(gmap(), kFace, [&](Dart f) {
      file << 'f';
      Dart d = f;
      do {
        file << ' ' << index[position.slot(d)];
        d = gmap().alpha(1, gmap().alpha(0, d));
      } while (d != f);
      file << '\n';
    });
  });
}

}  // namespace morphomap_pack_core

MORPHOMAP_COMPONENT(morphomap_pack_core::ObjSequence)
