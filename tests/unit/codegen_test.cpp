// Spec reading and code generation: the XML and JSON forms mean the same thing, malformed specs
// name the place, and the snippet's sections land where they belong.
#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "morphomap/codegen/generator.hpp"
#include "morphomap/codegen/spec_reader.hpp"

namespace morphomap::codegen {
namespace {

using ::testing::HasSubstr;

const char* kXml = R"(<component name="PairDistance" family="sensor">
  <doc>Pairs of animation points that have stretched past a threshold.</doc>
  <param name="threshold" type="real" default="1.5" min="0" doc="ratio to the rest distance"/>
  <param name="relative" type="bool" default="true" doc="relative to the rest length"/>
  <param name="window" type="int" default="3" min="1" max="64" doc="frames"/>
  <param name="label" type="string" default="a &quot;b&quot;" doc="free text"/>
  <param name="axis" type="vec3" default="0 0 1" doc="an axis"/>
  <inlet name="candidates" type="point_pairs" doc="pairs to watch"/>
  <inlet name="mask" type="ints" doc="optional mask" optional="true"/>
  <outlet name="pairs" type="point_pairs" doc="pairs over the threshold this frame"/>
  <state reads="motion frame" writes="clusters"/>
</component>)";

const char* kJson = R"({
  "component": "PairDistance", "family": "sensor",
  "doc": "Pairs of animation points that have stretched past a threshold.",
  "params": [
    { "name": "threshold", "type": "real", "default": 1.5, "min": 0, "doc": "ratio to the rest distance" },
    { "name": "relative", "type": "bool", "default": true, "doc": "relative to the rest length" },
    { "name": "window", "type": "int", "default": 3, "min": 1, "max": 64, "doc": "frames" },
    { "name": "label", "type": "string", "default": "a \"b\"", "doc": "free text" },
    { "name": "axis", "type": "vec3", "default": [0, 0, 1], "doc": "an axis" }
  ],
  "inlets": [
    { "name": "candidates", "type": "point_pairs", "doc": "pairs to watch" },
    { "name": "mask", "type": "ints", "doc": "optional mask", "optional": true }
  ],
  "outlets": [ { "name": "pairs", "type": "point_pairs", "doc": "pairs over the threshold this frame" } ],
  "state": { "reads": ["motion", "frame"], "writes": ["clusters"] }
})";

void expect_same(const ComponentSpec& a, const ComponentSpec& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.family, b.family);
  EXPECT_EQ(a.doc, b.doc);
  ASSERT_EQ(a.params.size(), b.params.size());
  for (std::size_t i = 0; i < a.params.size(); ++i) {
    EXPECT_EQ(a.params[i].name, b.params[i].name);
    EXPECT_EQ(a.params[i].type, b.params[i].type);
    EXPECT_EQ(a.params[i].default_value, b.params[i].default_value) << a.params[i].name;
    EXPECT_EQ(a.params[i].min, b.params[i].min);
    EXPECT_EQ(a.params[i].max, b.params[i].max);
    EXPECT_EQ(a.params[i].doc, b.params[i].doc);
  }
  for (const auto& [pa, pb] : {std::pair{&a.inlets, &b.inlets}, std::pair{&a.outlets, &b.outlets}}) {
    ASSERT_EQ(pa->size(), pb->size());
    for (std::size_t i = 0; i < pa->size(); ++i) {
      EXPECT_EQ((*pa)[i].name, (*pb)[i].name);
      EXPECT_EQ((*pa)[i].type, (*pb)[i].type);
      EXPECT_EQ((*pa)[i].doc, (*pb)[i].doc);
      EXPECT_EQ((*pa)[i].optional, (*pb)[i].optional);
    }
  }
  EXPECT_EQ(a.reads, b.reads);
  EXPECT_EQ(a.writes, b.writes);
}

TEST(SpecReader, XmlAndJsonFormsAreEquivalent) {
  const SpecFile x = read_spec_xml(kXml, "PairDistance.xml");
  const SpecFile j = read_spec_json(kJson, "PairDistance.json");
  expect_same(x.spec, j.spec);
  EXPECT_EQ(x.spec.reads, kStateMotion | kStateFrame);
  EXPECT_EQ(std::get<std::string>(x.spec.params[3].default_value), "a \"b\"");
  EXPECT_TRUE(x.spec.inlets[1].optional);
}

TEST(SpecReader, BothFormsGenerateTheSameCode) {
  Snippet snippet;
  snippet.body = "out.pairs = in.candidates;\n";
  snippet.file = "/x/PairDistance.cpp";
  SpecFile x = read_spec_xml(kXml, "PairDistance.xml");
  SpecFile j = read_spec_json(kJson, "PairDistance.json");
  x.file = j.file = "PairDistance.spec";  // the header comment names the file
  const auto gx = generate_component(x, snippet, "core");
  const auto gj = generate_component(j, snippet, "core");
  EXPECT_EQ(gx.header, gj.header);
  EXPECT_EQ(gx.source, gj.source);
  EXPECT_THAT(gx.header, HasSubstr("const morphomap::PointPairs& candidates;"));
  EXPECT_THAT(gx.header, HasSubstr("double threshold;"));
  EXPECT_THAT(gx.source, HasSubstr("#line 1 \"/x/PairDistance.cpp\""));
}

struct Bad {
  const char* text;
  const char* where;
  const char* what;
};

TEST(SpecReader, MalformedXmlNamesTheLine) {
  const Bad cases[] = {
      {"<component name=\"A\" family=\"sensor\">\n  <param name=\"x\" type=\"real\"/>\n</component>", "2", "needs the attribute default"},
      {"<component name=\"A\" family=\"sensor\">\n\n  <param name=\"x\" type=\"float\" default=\"1\"/>\n</component>", "3", "unknown parameter type 'float'"},
      {"<component name=\"A\" family=\"sensor\">\n  <param name=\"x\" type=\"int\" default=\"1.5\"/>\n</component>", "2", "is not a int"},
      {"<component name=\"A\" family=\"sensor\">\n  <inlet name=\"p\" type=\"pairs\"/>\n</component>", "2", "unknown port type 'pairs'"},
      {"<component name=\"A\" family=\"sensors\">\n</component>", "1", "unknown family 'sensors'"},
      {"<component name=\"A\" family=\"io\">\n  <state reads=\"mesh\"/>\n</component>", "2", "unknown state variable 'mesh'"},
      {"<component name=\"A\" family=\"io\">\n  <param name=\"x\" type=\"real\" default=\"5\" max=\"1\"/>\n</component>", "2", "outside [min, max]"},
      {"<component name=\"A\" family=\"io\">\n  <param name=\"x\" type=\"real\" default=\"5\"/>\n  <param name=\"x\" type=\"int\" default=\"5\"/>\n</component>", "3", "used twice"},
      {"<component name=\"A\" family=\"io\">\n  <param name=\"x\"\n</component>", "3", "not well-formed XML"},
  };
  for (const auto& c : cases) {
    try {
      read_spec_xml(c.text, "A.xml");
      ADD_FAILURE() << "accepted: " << c.text;
    } catch (const SpecError& e) {
      EXPECT_EQ(e.where(), c.where) << e.what();
      EXPECT_THAT(e.what(), HasSubstr(c.what));
      EXPECT_THAT(e.what(), HasSubstr("A.xml:"));
    }
  }
}

TEST(SpecReader, MalformedJsonNamesThePointer) {
  const Bad cases[] = {
      {R"({"family": "io"})", "/component", "missing"},
      {R"({"component": "A", "family": "io", "params": [{"name": "x", "type": "real", "default": "one"}]})", "/params/0/default", "expected a real"},
      {R"({"component": "A", "family": "io", "inlets": [{"name": "p", "type": "blob"}]})", "/inlets/0/type", "unknown port type 'blob'"},
      {R"({"component": "A", "family": "io", "outlets": [{"name": "p", "type": "int", "optional": true}]})", "/outlets/0/optional", "only inlets"},
      {R"({"component": "A", "family": "io", "state": {"reads": ["gmap", "mesh"]}})", "/state/reads/1", "unknown state variable"},
      {R"({"component": "A", "family": "io", "colour": 1})", "/colour", "unknown key"},
  };
  for (const auto& c : cases) {
    try {
      read_spec_json(c.text, "A.json");
      ADD_FAILURE() << "accepted: " << c.text;
    } catch (const SpecError& e) {
      EXPECT_EQ(e.where(), c.where) << e.what();
      EXPECT_THAT(e.what(), HasSubstr(c.what));
    }
  }
}

TEST(Snippet, SectionsKeepTheirLineNumbers) {
  const auto file = std::filesystem::temp_directory_path() / ("snippet_" + std::to_string(::getpid()) + ".cpp");
  std::ofstream(file) << "// @members\nint count_ = 0;\n\n// @helpers\n#include <cmath>\nint twice(int x) { return 2 * x; }\n"
                         "// @process\ncount_ = twice(count_);\n";
  const Snippet s = read_snippet(file);
  std::filesystem::remove(file);
  EXPECT_EQ(s.members, "int count_ = 0;\n\n");
  EXPECT_EQ(s.members_line, 2);
  EXPECT_EQ(s.helpers_line, 5);
  EXPECT_EQ(s.body, "count_ = twice(count_);\n");
  EXPECT_EQ(s.body_line, 8);
  SpecFile spec = read_spec_json(R"({"component": "A", "family": "io"})", "A.json");
  const auto g = generate_component(spec, s, "p");
  // the include is hoisted out of the pack's namespace, the helper stays inside it
  EXPECT_LT(g.source.find("#include <cmath>"), g.source.find("namespace morphomap_pack_p"));
  EXPECT_GT(g.source.find("int twice(int x)"), g.source.find("namespace morphomap_pack_p"));
  EXPECT_THAT(g.header, HasSubstr("int count_ = 0;"));
}

// Checkpoints (docs/design/0007-checkpoint-and-resume.md): what each snippet form generates.
Snippet snippet_of(const std::string& text) {
  const auto file = std::filesystem::temp_directory_path() / ("snippet_ck_" + std::to_string(::getpid()) + ".cpp");
  std::ofstream(file) << text;
  try {
    Snippet s = read_snippet(file);
    std::filesystem::remove(file);
    return s;
  } catch (...) {
    std::filesystem::remove(file);
    throw;
  }
}

TEST(Snippet, CheckpointSectionsBecomeSaveAndLoadOrAStatelessDeclaration) {
  const SpecFile spec = read_spec_json(R"({"component": "A", "family": "io"})", "A.json");
  const auto saved = generate_component(
      spec, snippet_of("// @members\nint n_ = 0;\n// @process\n++n_;\n// @save\narchive.write(n_);\n// @load\narchive.read(n_);\n"),
      "p");
  EXPECT_THAT(saved.header, HasSubstr("Persistence::saved"));
  EXPECT_THAT(saved.source, HasSubstr("save_state([[maybe_unused]] morphomap::StateWriter& archive) const {"));
  EXPECT_THAT(saved.source, HasSubstr("archive.read(n_);"));
  EXPECT_EQ(saved.source.find("archive.write(n_);"), saved.source.rfind("archive.write(n_);"));  // only in save

  const auto declared = generate_component(
      spec, snippet_of("// @members\nint n_ = 0;\n// @process\n++n_;\n// @stateless\n// n_ is scratch\n"), "p");
  EXPECT_THAT(declared.header, HasSubstr("Persistence::stateless"));
  EXPECT_EQ(declared.source.find("n_ is scratch"), std::string::npos);  // a comment, not code

  const auto no_members = generate_component(spec, snippet_of("// @process\nint x = 1; (void)x;\n"), "p");
  EXPECT_THAT(no_members.header, HasSubstr("Persistence::stateless"));

  const auto undeclared = generate_component(spec, snippet_of("// @members\nint n_ = 0;\n// @process\n++n_;\n"), "p");
  EXPECT_EQ(undeclared.header.find("persistence()"), std::string::npos);  // the base's: undeclared
}

TEST(Snippet, SaveWithoutLoadOrWithStatelessIsRefused) {
  try {
    snippet_of("// @members\nint n_ = 0;\n// @save\narchive.write(n_);\n");
    FAIL();
  } catch (const SpecError& e) {
    EXPECT_THAT(e.what(), HasSubstr("// @save section but no // @load"));
  }
  EXPECT_THROW(snippet_of("// @load\nint n_ = 0;\n"), SpecError);
  EXPECT_THROW(snippet_of("// @save\n// @load\n// @stateless\n"), SpecError);
}

}  // namespace
}  // namespace morphomap::codegen
