// One component from "another author": counts the vertex cells of the map each frame and writes
// the numbers to <out>/vertex_counts.txt.
#include <fstream>

#include "morphomap/pack/define_pack.hpp"
#include "morphomap/topology/traversal.hpp"

namespace thirdparty {

class CountVertices final : public morphomap::Component {
 public:
  static morphomap::ComponentSpec spec() {
    return morphomap::ComponentSpecBuilder("CountVertices", morphomap::Family::io)
        .doc("Appends the number of vertex cells to <out>/vertex_counts.txt, one line per frame.")
        .reads(morphomap::kStateGMap | morphomap::kStateFrame);
  }
  void process(morphomap::Context& context) override {
    std::ofstream out(context.output_dir() / "vertex_counts.txt", std::ios::app);
    out << context.frame().current << ' ' << morphomap::count_cells(context.gmap(), morphomap::kVertex) << '\n';
  }
};

}  // namespace thirdparty

MORPHOMAP_DEFINE_PACK("1.2.3", {morphomap::component_entry<thirdparty::CountVertices>()})
