// `morphomap pack build` reads its problems out of what gcc, clang, morphomap-codegen and CMake
// print (host/src/build_diagnostics.cpp): sample lines of each, paths made relative to the pack.
#include "build_diagnostics.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace {

using morphomap::host::BuildDiagnostic;
using morphomap::host::parse_build_output;

TEST(BuildDiagnostics, GccErrorsAndWarningsWithTheirColumns) {
  const auto found = parse_build_output(
      "[ 50%] Building CXX object "
      "CMakeFiles/morphomap_pack_demo.dir/component_specs/demo/Probe.cpp.o\n"
      "/p/demo/component_specs/demo/Probe.cpp: In member function 'virtual void "
      "Probe::execute()':\n"
      "/p/demo/component_specs/demo/Probe.cpp:17:15: error: 'x' was not declared in this scope\n"
      "   17 |   out.count = x + 1;\n"
      "      |               ^\n"
      "/p/demo/component_specs/demo/Probe.cpp:9:7: warning: unused variable 'y' "
      "[-Wunused-variable]\n"
      "/p/demo/component_specs/demo/Probe.cpp:2:10: fatal error: nope.hpp: No such file or "
      "directory\n",
      "/p/demo");
  ASSERT_EQ(found.size(), 3u);
  EXPECT_EQ(found[0], (BuildDiagnostic{"component_specs/demo/Probe.cpp", 17, 15, "error",
                                       "'x' was not declared in this scope"}));
  EXPECT_EQ(found[1].severity, "warning");
  EXPECT_EQ(found[1].message, "unused variable 'y' [-Wunused-variable]");
  EXPECT_EQ(found[2], (BuildDiagnostic{"component_specs/demo/Probe.cpp", 2, 10, "error",
                                       "nope.hpp: No such file or directory"}));
}

TEST(BuildDiagnostics, ClangWithColoursAndNotesOutsideThePackLeftOut) {
  const auto found = parse_build_output(
      "\x1b[1m/p/demo/Probe.cpp:5:3: \x1b[0m\x1b[0;1;31merror: \x1b[0m\x1b[1mno member named 'z' "
      "in 'Foo'\x1b[0m\n"
      "/usr/include/c++/12/bits/stl_vector.h:1000:7: note: candidate function not viable\n"
      "/p/demo/Probe.cpp:4:1: note: declared here\n",
      "/p/demo/");
  ASSERT_EQ(found.size(), 2u);
  EXPECT_EQ(found[0],
            (BuildDiagnostic{"Probe.cpp", 5, 3, "error", "no member named 'z' in 'Foo'"}));
  EXPECT_EQ(found[1], (BuildDiagnostic{"Probe.cpp", 4, 1, "note", "declared here"}));
}

TEST(BuildDiagnostics, CodegenLinesHaveNoColumnAndRepeatsAreSaidOnce) {
  const std::string line =
      "morphomap-codegen: /p/demo/component_specs/demo/Probe.xml:3: default=\"one\" is not a "
      "real\n";
  const auto found = parse_build_output(
      line + "gmake[2]: *** [CMakeFiles/x.dir/build.make:77] Error 1\n" + line, "/p/demo");
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0], (BuildDiagnostic{"component_specs/demo/Probe.xml", 3, 0, "error",
                                       "default=\"one\" is not a real"}));
  EXPECT_EQ(morphomap::host::format_diagnostic(found[0]),
            "component_specs/demo/Probe.xml:3: error: default=\"one\" is not a real");
}

TEST(BuildDiagnostics, CMakeErrorsTakeTheirIndentedLines) {
  const auto found = parse_build_output(
      "CMake Error at CMakeLists.txt:5 (find_package):\n"
      "  Could not find a package configuration file provided by \"MorphoMap\"\n"
      "  with any of the following names:\n"
      "\n"
      "-- Configuring incomplete, errors occurred!\n",
      "/p/demo");
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].file, "CMakeLists.txt");
  EXPECT_EQ(found[0].line, 5);
  EXPECT_EQ(found[0].message,
            "find_package: Could not find a package configuration file provided by \"MorphoMap\" "
            "with any of the following names:");
}

TEST(BuildDiagnostics, PathsOutsideThePackStayAbsoluteAndJsonHasEveryKey) {
  const auto found = parse_build_output("/elsewhere/x.hpp:1:2: error: boom\n", "/p/demo");
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].file, "/elsewhere/x.hpp");
  const auto json = nlohmann::json::parse(morphomap::host::diagnostics_json(found));
  ASSERT_TRUE(json.is_array());
  EXPECT_EQ(json[0], (nlohmann::json{{"file", "/elsewhere/x.hpp"},
                                     {"line", 1},
                                     {"column", 2},
                                     {"severity", "error"},
                                     {"message", "boom"}}));
}

}  // namespace
