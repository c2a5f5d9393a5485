// Spec reading and code generation: the XML and JSON forms mean the same thing, malformed specs
// name the place, the generated base class has exactly the declared state, and an old-form snippet
// is refused with how to convert it (docs/design/0018-snippets-as-cpp.md).
#include <unistd.h>

#include <fstream>
#include <tuple>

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
    EXPECT_EQ(a.params[i].choices, b.params[i].choices);
  }
  for (const auto& [pa, pb] :
       {std::pair{&a.inlets, &b.inlets}, std::pair{&a.outlets, &b.outlets}}) {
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
  SpecFile x = read_spec_xml(kXml, "PairDistance.xml");
  SpecFile j = read_spec_json(kJson, "PairDistance.json");
  x.file = j.file = "PairDistance.spec";  // the header comment names the file
  const auto gx = generate_component(x, "core");
  const auto gj = generate_component(j, "core");
  EXPECT_EQ(gx.header, gj.header);
  EXPECT_EQ(gx.source, gj.source);
  EXPECT_THAT(gx.header, HasSubstr("const morphomap::PointPairs& candidates;"));
  EXPECT_THAT(gx.header, HasSubstr("double threshold;"));
}

TEST(Generator, TheBaseClassHasTheDeclaredStateOnly) {
  const SpecFile x =
      read_spec_xml(kXml, "PairDistance.xml");  // reads motion frame, writes clusters
  const auto g = generate_component(x, "core");
  EXPECT_THAT(g.header, HasSubstr("class PairDistanceBase : public morphomap::Component {"));
  EXPECT_THAT(g.header, HasSubstr("using namespace morphomap;"));
  EXPECT_THAT(
      g.header,
      HasSubstr("virtual void execute(const Params& param, const Inlets& in, Outlets& out) = 0;"));
  EXPECT_THAT(g.header, HasSubstr("static std::unique_ptr<morphomap::Component> create();"));
  EXPECT_THAT(g.header, HasSubstr("const morphomap::MotionSource& motion() const"));
  EXPECT_THAT(g.header, HasSubstr("const morphomap::FrameClock& frame() const"));
  EXPECT_THAT(g.header, HasSubstr("morphomap::Clusters& clusters() const"));  // written counts too
  EXPECT_THAT(g.header, HasSubstr("morphomap::Context& context() const"));
  EXPECT_EQ(g.header.find("gmap()"),
            std::string::npos);  // not declared: no accessor, a compile error
  EXPECT_THAT(g.source, HasSubstr("void PairDistanceBase::process(morphomap::Context& context) {"));
  EXPECT_THAT(g.source, HasSubstr("  execute(param, in, out);\n"));
  EXPECT_EQ(g.source.find("execute("), g.source.rfind("execute("));  // one call per step

  // written clusters are mutable, only read ones const; a map only written still has gmap()
  EXPECT_EQ(g.header.find("const morphomap::Clusters& clusters()"), std::string::npos);
  const SpecFile reader = read_spec_json(
      R"({"component": "R", "family": "sensor", "state": {"reads": ["clusters"]}})", "R.json");
  EXPECT_THAT(generate_component(reader, "p").header,
              HasSubstr("const morphomap::Clusters& clusters() const"));
  const SpecFile builder = read_spec_json(
      R"({"component": "B", "family": "io", "state": {"writes": ["gmap"]}})", "B.json");
  EXPECT_THAT(generate_component(builder, "p").header, HasSubstr("morphomap::GMap& gmap() const"));

  const SpecFile bare = read_spec_json(R"({"component": "A", "family": "io"})", "A.json");
  const auto b = generate_component(bare, "p");
  for (const char* absent : {"gmap()", "motion()", "clusters()", "frame()"})
    EXPECT_EQ(b.header.find(absent), std::string::npos) << absent;
}

TEST(Generator, ThePackRegistersEachComponentThroughItsCreate) {
  const SpecFile a = read_spec_json(R"({"component": "A", "family": "io"})", "A.json");
  const std::string pack = generate_pack("p", "1.0.0", {a});
  EXPECT_THAT(pack, HasSubstr("#include \"A.generated.hpp\""));
  EXPECT_THAT(pack, HasSubstr("morphomap_pack_p::ABase::spec(), &morphomap_pack_p::ABase::create"));
  EXPECT_EQ(pack.find("A.cpp"), std::string::npos);  // only generated headers
}

// Writes `text` to a snippet file named `name` and checks it.
void check_text(const std::string& name, const std::string& text) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("snippet_check_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto file = dir / (name + ".cpp");
  std::ofstream(file) << text;
  try {
    check_snippet(file, name);
  } catch (...) {
    std::filesystem::remove_all(dir);
    throw;
  }
  std::filesystem::remove_all(dir);
}

const char* kNewForm = R"(#include "Probe.generated.hpp"

#include <cmath>

namespace morphomap_pack_p {
class Probe final : public ProbeBase {
  void execute(const Params& param, const Inlets& in, Outlets& out) override;
};
void Probe::execute(const Params&, const Inlets&, Outlets&) {}
}  // namespace morphomap_pack_p

MORPHOMAP_COMPONENT(morphomap_pack_p::Probe)
)";

TEST(Snippet, TheCurrentFormIsAccepted) {
  EXPECT_NO_THROW(check_text("Probe", kNewForm));
}

TEST(Snippet, TheOldFormIsRefusedWithHowToConvertIt) {
  for (const char* marker : {"members", "helpers", "process", "save", "load", "stateless"}) {
    try {
      check_text("Probe", std::string("// a comment\nint x = 0;\n  // @") + marker + "\n++x;\n");
      ADD_FAILURE() << "accepted // @" << marker;
    } catch (const SpecError& e) {
      EXPECT_EQ(e.where(), "3") << e.what();  // file:line of the marker
      EXPECT_THAT(e.what(), HasSubstr("Probe.cpp:3: '// @" + std::string(marker) +
                                      "' marks a section of the old snippet form"));
      EXPECT_THAT(e.what(), HasSubstr("#include \"Probe.generated.hpp\""));
      EXPECT_THAT(e.what(), HasSubstr("class Probe final : public ProbeBase"));
      EXPECT_THAT(e.what(), HasSubstr("MORPHOMAP_COMPONENT(morphomap_pack_<pack>::Probe)"));
      EXPECT_THAT(e.what(), HasSubstr("docs/components/writing-a-component.md"));
      EXPECT_THAT(e.what(), HasSubstr("gmap()"));
      EXPECT_THAT(e.what(), HasSubstr("Persistence::stateless"));
    }
  }
  // a body without sections (the old form's shortest snippet) does not include its header
  try {
    check_text("Probe", "out.count = 1;\n");
    ADD_FAILURE() << "accepted a bare body";
  } catch (const SpecError& e) {
    EXPECT_EQ(e.where(), "1");
    EXPECT_THAT(e.what(), HasSubstr("does not include \"Probe.generated.hpp\""));
    EXPECT_THAT(e.what(), HasSubstr("docs/components/writing-a-component.md"));
  }
  // a file for another component, or one without its registration line
  EXPECT_THROW(check_text("Other", kNewForm), SpecError);
  std::string unregistered = kNewForm;
  unregistered.erase(unregistered.find("MORPHOMAP_COMPONENT"));
  try {
    check_text("Probe", unregistered);
    ADD_FAILURE();
  } catch (const SpecError& e) {
    EXPECT_THAT(e.what(), HasSubstr("no MORPHOMAP_COMPONENT(morphomap_pack_<pack>::Probe) line"));
  }
}

// A class of kNewForm's with `members` before execute.
std::string snippet_with(const std::string& members) {
  std::string text = kNewForm;
  const std::string at = "  void execute(";
  return text.insert(text.find(at), members);
}

TEST(Snippet, SaveStateWithoutLoadStateIsRefusedAtItsLine) {
  // line 7 is the first member's; a comment naming both functions does not count
  const std::string comment =
      "  // save_state(StateWriter&) and load_state(StateReader&)\n  /* or\n  load_state( */\n";
  const std::string save =
      " public:\n  void save_state(StateWriter& a) const override { a.write(n_); }\n";
  const std::string load = " public:\n  void load_state(StateReader& a) override { a.read(n_); }\n";
  const std::string member = "  int n_ = 0;\n";
  for (const auto& [members, line, has, lacks] :
       {std::tuple{save + member, "8", "save_state", "load_state"},
        std::tuple{comment + load + member, "11", "load_state", "save_state"}}) {
    try {
      check_text("Probe", snippet_with(members));
      ADD_FAILURE() << "accepted " << has << " without " << lacks;
    } catch (const SpecError& e) {
      EXPECT_EQ(e.where(), line) << e.what();
      EXPECT_THAT(e.what(), HasSubstr("Probe.cpp:" + std::string(line) +
                                      ": the component defines " + has + " but not " + lacks));
      EXPECT_THAT(e.what(), HasSubstr("void load_state(StateReader& archive) override"));
      EXPECT_THAT(e.what(), HasSubstr("Persistence::stateless"));
    }
  }
  EXPECT_NO_THROW(check_text("Probe", snippet_with(comment + save + load + member)));
  // declared in the class, defined out of it: both are there
  EXPECT_NO_THROW(
      check_text("Probe", snippet_with(" public:\n  void save_state(StateWriter&) const override;\n"
                                       "  void load_state (StateReader&) override;\n")));
  EXPECT_NO_THROW(check_text("Probe", snippet_with("  int my_save_state(int);\n")));
}

struct Bad {
  const char* text;
  const char* where;
  const char* what;
};

/// Each case is refused by `read` with a SpecError at its place, saying what it says.
template <std::size_t N>
void expect_refused(const Bad (&cases)[N], SpecFile (*read)(const std::string&, const std::string&),
                    const std::string& file) {
  for (const auto& c : cases) {
    try {
      read(c.text, file);
      ADD_FAILURE() << "accepted: " << c.text;
    } catch (const SpecError& e) {
      EXPECT_EQ(e.where(), c.where) << e.what();
      EXPECT_THAT(e.what(), HasSubstr(c.what));
      EXPECT_THAT(e.what(), HasSubstr(file + ":"));
    }
  }
}

const char* kXmlChoices = R"(<component name="Picky" family="io">
  <param name="on_refused" type="enum" values="error skip" default="skip" doc="what to do"/>
  <param name="ids" type="ints" default="1 2 3" min="0" doc="ids"/>
  <param name="weights" type="reals" default="0.5 1" doc="weights"/>
  <param name="names" type="strings" default="left right" doc="names"/>
  <param name="pairs" type="pairs" default="0 1 2 3" doc="pairs"/>
  <param name="none" type="ints" default="" doc="empty"/>
</component>)";

const char* kJsonChoices = R"({"component": "Picky", "family": "io", "params": [
  {"name": "on_refused", "type": "enum", "values": ["error", "skip"], "default": "skip", "doc": "what to do"},
  {"name": "ids", "type": "ints", "default": [1, 2, 3], "min": 0, "doc": "ids"},
  {"name": "weights", "type": "reals", "default": [0.5, 1], "doc": "weights"},
  {"name": "names", "type": "strings", "default": ["left", "right"], "doc": "names"},
  {"name": "pairs", "type": "pairs", "default": [[0, 1], [2, 3]], "doc": "pairs"},
  {"name": "none", "type": "ints", "default": [], "doc": "empty"}]})";

TEST(SpecReader, EnumAndListParametersAreTheSameInBothForms) {
  SpecFile x = read_spec_xml(kXmlChoices, "Picky.xml");
  SpecFile j = read_spec_json(kJsonChoices, "Picky.json");
  expect_same(x.spec, j.spec);
  EXPECT_EQ(x.spec.params[0].choices, (std::vector<std::string>{"error", "skip"}));
  EXPECT_EQ(x.spec.params[0].choices, j.spec.params[0].choices);
  EXPECT_EQ(std::get<std::vector<IntPair>>(x.spec.params[4].default_value),
            (std::vector<IntPair>{{0, 1}, {2, 3}}));
  EXPECT_TRUE(std::get<std::vector<std::int64_t>>(x.spec.params[5].default_value).empty());
  x.file = j.file = "Picky.spec";
  const auto gx = generate_component(x, "core");
  EXPECT_EQ(gx.header, generate_component(j, "core").header);
  EXPECT_EQ(gx.source, generate_component(j, "core").source);
  // the enum is a C++ enum named after the parameter; the lists are references, no copies
  EXPECT_THAT(gx.header, HasSubstr("enum class OnRefused { error, skip };"));
  EXPECT_THAT(gx.header, HasSubstr("OnRefused on_refused;"));
  EXPECT_THAT(gx.header, HasSubstr("const std::vector<std::int64_t>& ids;"));
  EXPECT_THAT(gx.header, HasSubstr("const std::vector<morphomap::IntPair>& pairs;"));
  EXPECT_THAT(gx.source, HasSubstr("to_on_refused(context.param_string(\"on_refused\"))"));
  const auto scope = snippet_scope(x);
  EXPECT_EQ(scope[0].name, "param.on_refused");
  EXPECT_EQ(scope[0].cpp_type, "OnRefused");
}

TEST(SpecReader, EnumAndListMistakesNameTheirPlace) {
  const Bad xml[] = {
      {"<component name=\"A\" family=\"io\">\n  <param name=\"m\" type=\"enum\" "
       "default=\"a\"/>\n</component>",
       "2", "needs the attribute values"},
      {"<component name=\"A\" family=\"io\">\n  <param name=\"m\" type=\"enum\" values=\"a b\" "
       "default=\"c\"/>\n</component>",
       "2", "'c' is not one of a, b"},
      {"<component name=\"A\" family=\"io\">\n  <param name=\"m\" type=\"enum\" values=\"a or\" "
       "default=\"a\"/>\n</component>",
       "2", "'or' is not an identifier that C++ allows"},
      {"<component name=\"A\" family=\"io\">\n  <param name=\"m\" type=\"string\" values=\"a\" "
       "default=\"a\"/>\n</component>",
       "2", "for a parameter of type enum"},
      {"<component name=\"A\" family=\"io\">\n  <param name=\"p\" type=\"pairs\" "
       "default=\"0 1 2\"/>\n</component>",
       "2", "even count"},
      {"<component name=\"A\" family=\"io\">\n  <param name=\"p\" type=\"ints\" min=\"0\" "
       "default=\"1 -2\"/>\n</component>",
       "2", "an entry: -2 is outside [0, +inf]"},
  };
  expect_refused(xml, read_spec_xml, "A.xml");
  const Bad json[] = {
      {R"({"component": "A", "family": "io", "params": [{"name": "m", "type": "enum", "default": "a"}]})",
       "/params/0/values", "missing"},
      {R"({"component": "A", "family": "io", "params": [{"name": "p", "type": "pairs", "default": [[0, 1], [2]]}]})",
       "/params/0/default", "expected a pairs"},
  };
  expect_refused(json, read_spec_json, "A.json");
}

TEST(SpecReader, MalformedXmlNamesTheLine) {
  const Bad cases[] = {
      {"<component name=\"A\" family=\"sensor\">\n  <param name=\"x\" "
       "type=\"real\"/>\n</component>",
       "2", "needs the attribute default"},
      {"<component name=\"A\" family=\"sensor\">\n\n  <param name=\"x\" type=\"float\" "
       "default=\"1\"/>\n</component>",
       "3", "unknown parameter type 'float'"},
      {"<component name=\"A\" family=\"sensor\">\n  <param name=\"x\" type=\"int\" "
       "default=\"1.5\"/>\n</component>",
       "2", "is not a int"},
      {"<component name=\"A\" family=\"sensor\">\n  <inlet name=\"p\" "
       "type=\"pairs\"/>\n</component>",
       "2", "unknown port type 'pairs'"},
      {"<component name=\"A\" family=\"sensors\">\n</component>", "1", "unknown family 'sensors'"},
      {"<component name=\"A\" family=\"io\">\n  <state reads=\"mesh\"/>\n</component>", "2",
       "unknown state variable 'mesh'"},
      {"<component name=\"A\" family=\"io\">\n  <param name=\"x\" type=\"real\" default=\"5\" "
       "max=\"1\"/>\n</component>",
       "2", "outside [min, max]"},
      {"<component name=\"A\" family=\"io\">\n  <param name=\"x\" type=\"real\" default=\"5\"/>\n  "
       "<param name=\"x\" type=\"int\" default=\"5\"/>\n</component>",
       "3", "used twice"},
      {"<component name=\"A\" family=\"io\">\n  <param name=\"x\"\n</component>", "3",
       "not well-formed XML"},
  };
  expect_refused(cases, read_spec_xml, "A.xml");
}

TEST(SpecReader, MalformedJsonNamesThePointer) {
  const Bad cases[] = {
      {R"({"family": "io"})", "/component", "missing"},
      {R"({"component": "A", "family": "io", "params": [{"name": "x", "type": "real", "default": "one"}]})",
       "/params/0/default", "expected a real"},
      {R"({"component": "A", "family": "io", "inlets": [{"name": "p", "type": "blob"}]})",
       "/inlets/0/type", "unknown port type 'blob'"},
      {R"({"component": "A", "family": "io", "outlets": [{"name": "p", "type": "int", "optional": true}]})",
       "/outlets/0/optional", "only inlets"},
      {R"({"component": "A", "family": "io", "state": {"reads": ["gmap", "mesh"]}})",
       "/state/reads/1", "unknown state variable"},
      {R"({"component": "A", "family": "io", "colour": 1})", "/colour", "unknown key"},
  };
  expect_refused(cases, read_spec_json, "A.json");
}

}  // namespace
}  // namespace morphomap::codegen
