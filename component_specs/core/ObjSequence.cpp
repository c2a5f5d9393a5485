#include "ObjSequence.generated.hpp"

#include <cstdio>
#include <string>
#include <vector>

#include "morphomap/io/number_text.hpp"

namespace morphomap_pack_core {

class ObjSequence final : public ObjSequenceBase {
 public:
  // The members are scratch buffers rewritten every frame: a fresh instance writes the same file.
  static constexpr Persistence persistence_kind = Persistence::stateless;

 private:
  void execute(const Params& param, const Inlets& in, Outlets& out) override;

  std::string text_;                  // the frame's file, formatted before one write; reused
  std::vector<std::uint32_t> index_;  // vertex cell -> its 1-based line in the file
};

void ObjSequence::execute(const Params& param, const Inlets& /*in*/, Outlets& /*out*/) {
  auto position = gmap().attribute<glm::vec3>(kVertex, kPositionAttribute);
  char number[32];
  std::snprintf(number, sizeof number, "_%04lld.obj", frame().current);
  const auto path = context().output_dir() / (param.prefix + number);
  // vertices numbered in cell order: the file lists live vertex cells only
  const auto& p = position.column().values();
  index_.assign(gmap().cell_id_capacity(kVertex), 0);
  text_.clear();
  std::uint32_t next = 0;
  foreach_cell(gmap(), kVertex, [&](Dart v) {
    const std::uint32_t c = position.slot(v);
    index_[c] = ++next;
    text_ += "v ";
    append_number(text_, p[c].x);
    text_ += ' ';
    append_number(text_, p[c].y);
    text_ += ' ';
    append_number(text_, p[c].z);
    text_ += '\n';
  });
  foreach_cell(gmap(), kFace, [&](Dart f) {
    text_ += 'f';
    Dart d = f;
    do {
      text_ += ' ';
      append_number(text_, index_[position.slot(d)]);
      d = gmap().alpha(1, gmap().alpha(0, d));
    } while (d != f);
    text_ += '\n';
  });
  context().write_file(path, text_);  // now, or on the run's background writer
}

}  // namespace morphomap_pack_core

MORPHOMAP_COMPONENT(morphomap_pack_core::ObjSequence)
