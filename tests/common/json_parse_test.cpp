// parse_json: nesting depth counted by hand on small texts, brackets inside strings ignored,
// and nlohmann's errors passed on without their prefix.
#include <gfo/common/json_parse.hpp>

#include <gtest/gtest.h>

#include <string>

namespace gfo {
namespace {

TEST(JsonDepth, CountsArraysAndObjectsOutsideStrings) {
  constexpr auto npos = std::string_view::npos;
  EXPECT_EQ(json_depth_exceeded_at("[[1]]", 2), npos);
  EXPECT_EQ(json_depth_exceeded_at("[[[1]]]", 2), 2u);                 // the third '['
  EXPECT_EQ(json_depth_exceeded_at("{\"a\": {\"b\": [1]}}", 2), 12u);  // the '[' at depth 3
  EXPECT_EQ(json_depth_exceeded_at("[1], [2], [3]", 1), npos);         // depth goes back down
  EXPECT_EQ(json_depth_exceeded_at("[\"[[[[{{{{\"]", 1), npos);        // inside a string
  EXPECT_EQ(json_depth_exceeded_at("[\"\\\"[[[[\"]", 1), npos);        // after an escaped quote
  EXPECT_EQ(json_depth_exceeded_at("[\"\\\\\", [[1]]]", 2), 8u);       // an escaped backslash
}

TEST(JsonDepth, ParseJsonRefusesDeepInputAndNamesWhere) {
  const std::string ok = std::string(kMaxJsonDepth, '[') + std::string(kMaxJsonDepth, ']');
  EXPECT_TRUE(parse_json(ok).is_array());
  const std::string deep = "[" + ok + "]";
  try {
    parse_json(deep);
    ADD_FAILURE() << "no error";
  } catch (const JsonParseError& error) {
    EXPECT_STREQ(error.what(),
                 "nested deeper than 64 arrays or objects (at byte 65); expected at most 64 "
                 "levels");
  }
}

TEST(JsonDepth, ParseErrorsLoseNlohmannsPrefix) {
  try {
    parse_json("{ not json");
    ADD_FAILURE() << "no error";
  } catch (const JsonParseError& error) {
    EXPECT_EQ(std::string(error.what()).rfind("parse error at line 1", 0), 0u) << error.what();
  }
  EXPECT_THROW(parse_json("[1e999]"), JsonParseError);  // beyond a double: out_of_range
}

}  // namespace
}  // namespace gfo
