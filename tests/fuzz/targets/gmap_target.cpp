// G-map deserialisation: an accepted map passes validate(), and saving it gives bytes that load to
// a map saving to the same bytes again (the format round-trips whatever it accepted).
#include <sstream>

#include "fuzz_target.hpp"
#include "morphomap/topology/serialize.hpp"

namespace morphomap::fuzz {
namespace {

std::string saved(const GMap& map) {
  std::ostringstream out;
  GMapSerializer::save(map, out);
  return out.str();
}

MORPHOMAP_FUZZ_TARGET(gmap, [](Bytes bytes) {
  return refused_on<SerializationError>([&] {
    const GMap map = GMapSerializer::load(std::as_bytes(bytes), "input.mmgm");
    const auto validity = map.validate();
    require(validity.ok, "the loaded map is not valid: " + validity.message);
    const std::string once = saved(map);
    const GMap again =
        GMapSerializer::load(std::as_bytes(std::span(once.data(), once.size())), "saved again");
    require(saved(again) == once, "saving the loaded map and loading it again changes it");
  });
});

}  // namespace
}  // namespace morphomap::fuzz
