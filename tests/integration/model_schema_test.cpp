// The model file's JSON Schema (host/schema/model.schema.json) as the loader uses it: every example
// model validates, and each kind of structural problem comes back once, at its JSON pointer, in
// the same report as the problems only the packs can find.

#include <fstream>
#include <sstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "model_schema.hpp"
#include "morphomap/host/model.hpp"
#include "morphomap/host/pack_registry.hpp"

namespace morphomap::host {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using ::testing::HasSubstr;
using ::testing::Not;

std::string read_text(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

fs::path write_model(const std::string& name, const std::string& text) {
  const auto dir = fs::temp_directory_path() /
                   ("morphomap_schema_test_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "model.json") << text;
  return dir / "model.json";
}

PackRegistry core_packs() {
  PackRegistry r;
  r.add_directory(MORPHOMAP_TEST_PACK_DIR);
  return r;
}

/// The problems load_model reports for a model text (none when it loads).
std::vector<Diagnostic> problems_of(const std::string& name, const std::string& text) {
  try {
    load_model(write_model(name, text), core_packs());
  } catch (const ModelError& e) {
    return e.diagnostics();
  }
  return {};
}

std::string listed(const std::vector<Diagnostic>& problems) {
  std::string out;
  for (const auto& d : problems) out += "\n  " + d.pointer + ": " + d.message;
  return out;
}

std::vector<std::string> messages_at(const std::vector<Diagnostic>& problems,
                                     const std::string& pointer) {
  std::vector<std::string> out;
  for (const auto& d : problems)
    if (d.pointer == pointer) out.push_back(d.message);
  return out;
}

TEST(ModelSchema, TheCompiledInSchemaIsTheSourceFileAndTheInstalledCopy) {
  const std::string source = read_text(MORPHOMAP_TEST_SCHEMA_FILE);
  ASSERT_FALSE(source.empty());
  EXPECT_EQ(std::string(model_schema_text()), source);
  EXPECT_EQ(read_text(MORPHOMAP_TEST_BUILD_SCHEMA_FILE), source);
  const json schema = json::parse(source);
  EXPECT_EQ(schema["properties"]["morphomap"]["const"], kModelSchemaVersion);
  for (const auto& line : kInitialLines)
    EXPECT_TRUE(schema["properties"]["lines"]["properties"].contains(line)) << line;
  for (const auto& line : kFrameLines)
    EXPECT_TRUE(schema["properties"]["lines"]["properties"].contains(line)) << line;
}

TEST(ModelSchema, EveryExampleModelValidates) {
  std::size_t models = 0;
  for (const auto& entry : fs::recursive_directory_iterator(MORPHOMAP_TEST_EXAMPLES_DIR)) {
    const std::string name = entry.path().filename().string();
    if (entry.path().string().find("node_modules") != std::string::npos) continue;
    if (name != "model.json" && !name.ends_with(".model.json")) continue;
    ++models;
    const json doc = json::parse(read_text(entry.path()));
    EXPECT_TRUE(doc.contains("morphomap")) << entry.path();
    const auto problems = check_model_schema(doc);
    EXPECT_TRUE(problems.empty()) << entry.path() << listed(problems);
  }
  EXPECT_GE(models, 10u);  // the examples hold 13 models today: the glob must find them
}

TEST(ModelSchema, AMisspeltKeyIsNamedWithTheKeyItResembles) {
  const auto problems = check_model_schema(json::parse(R"({
    "morphomap": 1, "packs": [], "lines": {},
    "components": { "grid": { "type": "core.QuadGrid", "parmas": { "width": 3 } } }
  })"));
  ASSERT_EQ(problems.size(), 1u) << listed(problems);
  EXPECT_EQ(problems[0].pointer, "/components/grid/parmas");
  EXPECT_THAT(problems[0].message,
              HasSubstr("unknown key in this component: 'parmas', did you mean 'params'?"));
}

TEST(ModelSchema, EveryUnknownKeyOfAnObjectIsNamed) {
  // valijson names only the first stray key of an object; the report names each
  const auto problems = check_model_schema(json::parse(R"({
    "morphomap": 1, "pakcs": [], "components": {}, "lines": {}, "colour": 1, "zzz": 2
  })"));
  ASSERT_EQ(problems.size(), 4u) << listed(problems);  // and "packs" is missing
  EXPECT_THAT(messages_at(problems, "/pakcs"),
              testing::ElementsAre(HasSubstr("did you mean 'packs'?")));
  EXPECT_THAT(messages_at(problems, "/packs"),
              testing::ElementsAre(HasSubstr("missing required key 'packs'")));
  EXPECT_THAT(
      messages_at(problems, "/colour"),
      testing::ElementsAre(HasSubstr("unknown key in this model: 'colour' (expected one of")));
  EXPECT_THAT(messages_at(problems, "/zzz"), testing::ElementsAre(Not(HasSubstr("did you mean"))));
}

TEST(ModelSchema, AWrongTypeSaysWhatWasExpectedAndWhatCame) {
  const auto problems = check_model_schema(json::parse(R"({
    "morphomap": 1, "packs": "core", "components": {}, "lines": {}, "frames": { "first": "zero" }
  })"));
  ASSERT_EQ(problems.size(), 2u) << listed(problems);
  EXPECT_THAT(messages_at(problems, "/packs"),
              testing::ElementsAre(HasSubstr("expected an array")));
  EXPECT_THAT(messages_at(problems, "/frames/first"),
              testing::ElementsAre(testing::AllOf(HasSubstr("expected an integer"),
                                                  HasSubstr("got a string \"zero\""))));
}

TEST(ModelSchema, AMissingRequiredKeyIsReportedWhereItBelongs) {
  const auto problems = check_model_schema(json::parse(R"({
    "packs": [], "components": { "grid": { "params": {} } }, "lines": {}
  })"));
  ASSERT_EQ(problems.size(), 2u) << listed(problems);
  EXPECT_THAT(messages_at(problems, "/morphomap"),
              testing::ElementsAre(HasSubstr("missing required key 'morphomap'")));
  EXPECT_THAT(messages_at(problems, "/components/grid/type"),
              testing::ElementsAre(HasSubstr("missing required key 'type'")));
}

TEST(ModelSchema, MalformedBlocksPointAtTheirFault) {
  const auto problems = check_model_schema(json::parse(R"({
    "morphomap": 1, "packs": [], "components": {},
    "lines": { "modification": [
      { "iff": "a.b" },
      { "if": "a.b", "then": [], "els": [] },
      { "do_while": "a.b", "do": [] },
      { "foreach": "a", "as": "x", "do": [] },
      7
    ] }
  })"));
  EXPECT_EQ(problems.size(), 5u) << listed(problems);
  EXPECT_THAT(messages_at(problems, "/lines/modification/0"),
              testing::ElementsAre(HasSubstr("a block with if, while, do_while or foreach")));
  EXPECT_THAT(
      messages_at(problems, "/lines/modification/1/els"),
      testing::ElementsAre(HasSubstr("unknown key in this block: 'els', did you mean 'else'?")));
  EXPECT_THAT(messages_at(problems, "/lines/modification/2/do"),
              testing::ElementsAre(HasSubstr("at least 1")));
  EXPECT_THAT(messages_at(problems, "/lines/modification/3/foreach"),
              testing::ElementsAre(HasSubstr("\"instance.outlet\"")));
  EXPECT_THAT(messages_at(problems, "/lines/modification/4"),
              testing::ElementsAre(HasSubstr("got an integer 7")));
}

TEST(ModelSchema, ThreeErrorsAreReportedInOnePass) {
  const auto problems = problems_of("three", R"({
    "morphomap": 1, "packs": ["core"], "frames": { "first": "zero" },
    "components": {
      "grid": { "type": "core.QuadGrid", "parmas": { "width": 3 } },
      "other": { "params": {} }
    },
    "lines": { "initial_geometry": ["grid"] }
  })");
  ASSERT_EQ(problems.size(), 3u) << listed(problems);
  EXPECT_EQ(messages_at(problems, "/frames/first").size(), 1u);
  EXPECT_EQ(messages_at(problems, "/components/grid/parmas").size(), 1u);
  EXPECT_EQ(messages_at(problems, "/components/other/type").size(), 1u);
}

TEST(ModelSchema, SchemaAndPackProblemsShareOneReportWithoutRepeats) {
  // a wrong pack (only the registry knows) beside a malformed connection (the schema's): both,
  // each once, the schema's first; the loader's own "expected instance.outlet" is not repeated
  const auto problems = problems_of("merged", R"({
    "morphomap": 1, "packs": ["core", "ghost"],
    "components": {
      "grid": { "type": "core.QuadGrid" },
      "tear": { "type": "core.Unsew", "inputs": { "cells": 5 } }
    },
    "lines": { "initial_geometry": ["grid"], "modification": ["tear"] }
  })");
  ASSERT_EQ(problems.size(), 2u) << listed(problems);
  EXPECT_EQ(problems[0].pointer, "/components/tear/inputs/cells");
  EXPECT_THAT(problems[0].message, HasSubstr("expected a string"));
  EXPECT_EQ(problems[1].pointer, "/packs/1");
  EXPECT_THAT(problems[1].message, HasSubstr("pack 'ghost'"));
}

TEST(ModelSchema, ASchemaKeyForEditorsIsAccepted) {
  const auto problems = problems_of("dollar_schema", R"({
    "$schema": "../../host/schema/model.schema.json",
    "morphomap": 1, "packs": ["core"],
    "components": { "grid": { "type": "core.QuadGrid", "params": { "width": 2, "height": 2 } } },
    "lines": { "initial_geometry": ["grid"] }
  })");
  EXPECT_TRUE(problems.empty()) << listed(problems);
}

TEST(ModelSchema, AnotherVersionIsRefusedAloneWithItsNumber) {
  for (const int version : {0, 2}) {
    const auto problems = problems_of("version", R"({"morphomap": )" + std::to_string(version) +
                                                     R"(, "packs": 3, "whatever": true})");
    ASSERT_EQ(problems.size(), 1u) << listed(problems);  // its other keys are another version's
    EXPECT_EQ(problems[0].pointer, "/morphomap");
    EXPECT_THAT(problems[0].message,
                HasSubstr("schema version " + std::to_string(version) + " is not supported"));
    EXPECT_THAT(problems[0].message,
                HasSubstr(version == 0 ? "no migration from version 0" : "newer MorphoMap"));
  }
  const auto problems = problems_of(
      "version_text", R"({"morphomap": "1", "packs": [], "components": {}, "lines": {}})");
  ASSERT_EQ(problems.size(), 1u) << listed(problems);
  EXPECT_EQ(problems[0].pointer, "/morphomap");
  EXPECT_THAT(problems[0].message, HasSubstr("expected an integer"));
}

TEST(ModelSchema, PointersEscapeSlashAndTildeInNames) {
  // RFC 6901: '~' is written ~0 and '/' ~1 inside a token, by the schema check and the loader alike
  const auto problems = problems_of("escaped", R"({
    "morphomap": 1, "packs": ["core"],
    "components": {
      "grid/a": { "type": "core.QuadGrid", "params": { "wid~th": 3 } },
      "tear": { "type": "core.Unsew", "colour~/": 1 }
    },
    "lines": { "initial_geometry": ["grid/a"], "modification": ["tear"] }
  })");
  EXPECT_FALSE(messages_at(problems, "/components/grid~1a/params/wid~0th").empty())
      << listed(problems);
  EXPECT_FALSE(messages_at(problems, "/components/tear/colour~0~1").empty()) << listed(problems);
}

}  // namespace
}  // namespace morphomap::host
