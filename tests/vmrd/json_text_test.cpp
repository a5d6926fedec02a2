#include "vmrd/json_text.hpp"

#include <gtest/gtest.h>

namespace vmrd {
namespace {

TEST(JsonText, StringsEscapeQuotesBackslashesControlsAndBytesThatAreNotUtf8) {
  EXPECT_EQ(json_string("pen"), "\"pen\"");
  EXPECT_EQ(json_string("a\"b\\c"), "\"a\\\"b\\\\c\"");
  EXPECT_EQ(json_string("\b\t\n\f\r"), "\"\\b\\t\\n\\f\\r\"");
  EXPECT_EQ(json_string(std::string("\x01\x1f\x7f", 3)), "\"\\u0001\\u001f\x7f\"");
  EXPECT_EQ(json_string(std::string("\0", 1)), "\"\\u0000\"");
  // A byte that is not UTF-8 is written \xFF first, and its backslash then escaped.
  EXPECT_EQ(json_string("pen\xFF"), "\"pen\\\\xFF\"");
  EXPECT_EQ(json_string("caf\xC3\xA9"), "\"caf\xC3\xA9\"");
}

TEST(JsonText, ArraysAndObjectsAreLaidOutTwoSpacesALevel) {
  EXPECT_EQ(json_array({}), "[]");
  EXPECT_EQ(JsonObject().text(), "{}");
  JsonObject inner;
  inner.set("a", "1").set("b", json_array({"2", "null"}));
  JsonObject outer;
  outer.set("list", json_array({inner.text(), "{}"})).set("empty", json_array({}));
  EXPECT_EQ(outer.text(),
            "{\n"
            "  \"list\": [\n"
            "    {\n"
            "      \"a\": 1,\n"
            "      \"b\": [\n"
            "        2,\n"
            "        null\n"
            "      ]\n"
            "    },\n"
            "    {}\n"
            "  ],\n"
            "  \"empty\": []\n"
            "}");
}

TEST(JsonText, AKeySetAgainKeepsItsPlaceAndTakesTheNewValue) {
  JsonObject o;
  o.set("x", "1").set("y", "2").set("x", "3");
  EXPECT_EQ(o.text(), "{\n  \"x\": 3,\n  \"y\": 2\n}");
  // "a\xFF" escapes to the text of "a\\xFF": one key, in the first one's place, the last value.
  JsonObject same;
  same.set("a\xFF", "1").set("b", "2").set("a\\xFF", "3");
  EXPECT_EQ(same.text(), "{\n  \"a\\\\xFF\": 3,\n  \"b\": 2\n}");
}

}  // namespace
}  // namespace vmrd
