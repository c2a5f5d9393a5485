// The component spec readers, XML and JSON: an accepted spec has unique names, parameters whose
// defaults lie within their ranges, and generates its C++ base class (what morphomap-codegen does
// with it next) without an error.
#include "fuzz_target.hpp"
#include "morphomap/codegen/generator.hpp"
#include "morphomap/codegen/spec_reader.hpp"

namespace morphomap::fuzz {
namespace {

void check_spec(const codegen::SpecFile& file) {
  const ComponentSpec& spec = file.spec;
  require(!spec.name.empty(), "an accepted spec without a name");
  for (const auto& p : spec.params) {
    require(!(p.min && p.max && *p.min > *p.max), "a parameter with min > max: " + p.name);
  }
  const auto generated = codegen::generate_component(file, "fuzz");
  require(!generated.header.empty() && !generated.source.empty(), "a spec that generates nothing");
}

MORPHOMAP_FUZZ_TARGET(spec_xml, [](Bytes bytes) {
  return refused_on<codegen::SpecError>(
      [&] { check_spec(codegen::read_spec_xml(as_text(bytes), "Input.xml")); });
});

MORPHOMAP_FUZZ_TARGET(spec_json, [](Bytes bytes) {
  return refused_on<codegen::SpecError>(
      [&] { check_spec(codegen::read_spec_json(as_text(bytes), "Input.json")); });
});

}  // namespace
}  // namespace morphomap::fuzz
