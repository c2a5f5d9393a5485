// Writes the seeds of tests/fuzz/corpus that only the library can make: serialised G-maps and a
// checkpoint of tests/fuzz/small_model.json. Not run by the tests; rerun it after a format change:
//   cmake --build build --target fuzz_make_seeds && build/bin/fuzz_make_seeds tests/fuzz/corpus
#include <filesystem>
#include <fstream>
#include <iostream>

#include "host_fixture.hpp"
#include "morphomap/host/engine.hpp"
#include "morphomap/host/model.hpp"
#include "morphomap/topology/grid_builders.hpp"
#include "morphomap/topology/serialize.hpp"

namespace fs = std::filesystem;
using namespace morphomap;

namespace {

void write_gmaps(const fs::path& dir) {
  fs::create_directories(dir);
  save_gmap(make_quad_grid(2, 1), dir / "quad_grid_2x1.mmgm");
  save_gmap(make_hex_grid(1, 1, 1), dir / "hex_grid_1x1x1.mmgm");
  // Attributes on vertices, faces and darts, and deleted darts with a free list.
  GMap map = make_quad_grid(2, 2);
  auto colour = map.add_attribute<glm::vec4>(2, "color");
  for (Dart d = 0; d < map.capacity(); ++d) colour[d] = glm::vec4(0.5f, 0.25f, 1.0f, 1.0f);
  auto weight = map.add_attribute<float>(kDartLevel, "weight", MergePolicy::keep_first);
  for (Dart d = 0; d < map.capacity(); ++d) weight[d] = static_cast<float>(d);
  map.remove_connected_component(0);
  const Dart lone = map.add_dart();
  (void)lone;
  save_gmap(map, dir / "attributes_and_deleted_darts.mmgm");
}

void write_checkpoint(const fs::path& dir) {
  fs::create_directories(dir);
  const fs::path run = fs::temp_directory_path() / "morphomap_fuzz_make_seeds";
  fs::remove_all(run);
  const host::Model model = host::load_model(fuzz::small_model_file(), fuzz::core_packs());
  host::RunOptions options(run);
  host::Engine engine(model, options);
  engine.step();
  engine.step();  // after frame 1, the tear has begun
  engine.write_checkpoint();
  fs::copy_file(run / "checkpoint.mmck", dir / "after_frame_1.mmck",
                fs::copy_options::overwrite_existing);
  fs::remove_all(run);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: fuzz_make_seeds CORPUS_DIR (tests/fuzz/corpus)\n";
    return 2;
  }
  const fs::path corpus = argv[1];
  write_gmaps(corpus / "gmap");
  write_checkpoint(corpus / "checkpoint");
  std::cout << "seeds written under " << corpus << "\n";
}
