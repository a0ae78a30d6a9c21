// The JSON writer (augur/json.h) escapes every character a terminal would act on, so a
// --json document printed on a terminal is as harmless as the text output.
#include "augur/json.h"

#include <gtest/gtest.h>

namespace augur {
namespace {

std::string JsonString(std::string_view text) { return json::Writer().String(text).str(); }

TEST(JsonWriter, StringsEscapeEveryControlAndTheCharactersThatReorderOrHideText) {
  EXPECT_EQ(JsonString("\x1b]0;pwned\x07\x1b[2J"), "\"\\u001b]0;pwned\\u0007\\u001b[2J\"");
  EXPECT_EQ(JsonString("a\"b\\c\nd\te\rf"), "\"a\\\"b\\\\c\\nd\\te\\rf\"");
  EXPECT_EQ(JsonString("\x7f\xc2\x9b\xe2\x80\xae"), "\"\\u007f\\u009b\\u202e\"") << "DEL, C1 CSI, RLO";
  EXPECT_EQ(JsonString("\xf3\xa0\x80\x81"), "\"\\udb40\\udc01\"") << "beyond U+FFFF: a surrogate pair";
}

TEST(JsonWriter, TextInAnyScriptIsKeptAndBytesThatAreNotUtf8BecomeTheReplacementCharacter) {
  EXPECT_EQ(JsonString("Réduire 速度 ±0.5°"), "\"Réduire 速度 ±0.5°\"");
  EXPECT_EQ(JsonString("caf\xe9!"), "\"caf\\ufffd!\"") << "the document stays valid UTF-8";
}

}  // namespace
}  // namespace augur
