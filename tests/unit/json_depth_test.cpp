// The JSON nesting limit every reader applies before parsing (morphomap/io/json_depth.hpp).
#include <string>

#include <gtest/gtest.h>

#include "morphomap/io/json_depth.hpp"

namespace morphomap {
namespace {

std::string nested(std::size_t levels) {
  return std::string(levels, '[') + std::string(levels, ']');
}

TEST(JsonDepth, AtTheLimitPassesOneMoreIsRefusedAtItsOpeningBracket) {
  EXPECT_EQ(json_too_deep_at(nested(kMaxJsonDepth)), std::string_view::npos);
  EXPECT_EQ(json_too_deep_at(nested(kMaxJsonDepth + 1)), kMaxJsonDepth);
  EXPECT_EQ(json_too_deep_at(R"({"a": [{"b": 1}]})", 3), std::string_view::npos);
  EXPECT_EQ(json_too_deep_at(R"({"a": [{"b": 1}]})", 2), 7u);
}

TEST(JsonDepth, BracketsInsideStringsAndAfterEscapedQuotesDoNotCount) {
  EXPECT_EQ(json_too_deep_at(R"({"text": "[[[[{{{{"})", 1), std::string_view::npos);
  EXPECT_EQ(json_too_deep_at(R"({"text": "a \"[[[[\" b"})", 1), std::string_view::npos);
  EXPECT_EQ(json_too_deep_at(R"({"text": "\\", "x": [[]]})", 2), 21u);
}

TEST(JsonDepth, SiblingsDoNotAddUp) {
  std::string many = "[";
  for (int k = 0; k < 1000; ++k) many += "[[]],";
  many += "[]]";
  EXPECT_EQ(json_too_deep_at(many, 3), std::string_view::npos);
}

}  // namespace
}  // namespace morphomap
