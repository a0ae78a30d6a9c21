// Printable (augur/printable.h): what a terminal would act on, from a library, the wire
// or a user's file, is shown instead; text in any script is kept.
#include "augur/printable.h"

#include <gtest/gtest.h>

namespace augur {
namespace {

TEST(Printable, EscapeSequencesAreShownInsteadOfActing) {
  EXPECT_EQ(Printable("\x1b]0;pwned\x07"), "\\x1b]0;pwned\\x07") << "OSC: set the window title";
  EXPECT_EQ(Printable("\x1b[2J\x1b[H"), "\\x1b[2J\\x1b[H") << "CSI: clear the screen, cursor home";
  EXPECT_EQ(Printable("\x1bP1$r\x1b\\"), "\\x1bP1$r\\x1b\\") << "DCS ... ST";
  EXPECT_EQ(Printable("\xc2\x9b"
                      "2J"),
            "\\u009b2J")
      << "the one-code-point C1 CSI in UTF-8";
  EXPECT_EQ(Printable("\xc2\x9d"
                      "0;t\xc2\x9c"),
            "\\u009d0;t\\u009c")
      << "C1 OSC ... ST";
  EXPECT_EQ(Printable("\xc2\x85"), "\\u0085") << "NEL, a C1 line break";
}

TEST(Printable, ControlsThatOverwriteAreShown) {
  EXPECT_EQ(Printable("safe\rEVIL"), "safe\\rEVIL") << "a bare CR would overwrite the line";
  EXPECT_EQ(Printable("abc\b\b\bxyz"), "abc\\x08\\x08\\x08xyz");
  EXPECT_EQ(Printable(std::string_view("a\0b\x7f", 4)), "a\\x00b\\x7f");
}

TEST(Printable, NewlinesAndTabsAreKeptOnlyInMultiLineText) {
  EXPECT_EQ(Printable("one\ntwo\tthree"), "one\\ntwo\\tthree") << "a field stays one line";
  EXPECT_EQ(Printable("one\ntwo\tthree", TextShape::kMultiLine), "one\ntwo\tthree");
  EXPECT_EQ(Printable("one\r\ntwo", TextShape::kMultiLine), "one\\r\ntwo") << "CR is never kept";
}

TEST(Printable, CharactersThatReorderOrHideTextAreShown) {
  EXPECT_EQ(Printable("abc\xe2\x80\xae"
                      "fed"),
            "abc\\u202efed")
      << "RIGHT-TO-LEFT OVERRIDE";
  EXPECT_EQ(Printable("\xe2\x81\xa6x\xe2\x81\xa9"), "\\u2066x\\u2069") << "an isolate";
  EXPECT_EQ(Printable("a\xe2\x80\x8b"
                      "b"),
            "a\\u200bb")
      << "ZERO WIDTH SPACE";
  EXPECT_EQ(Printable("a\xe2\x80\xa8"
                      "b"),
            "a\\u2028b")
      << "LINE SEPARATOR";
  EXPECT_EQ(Printable("\xef\xbb\xbfx"), "\\ufeffx") << "a byte order mark";
  EXPECT_EQ(Printable("\xf3\xa0\x80\x81"), "\\U000e0001") << "an invisible tag";
}

TEST(Printable, ValidUtf8InAnyScriptIsKeptByteForByte) {
  for (const char* text :
       {"Réduire la vitesse à 250 kt", "Скорость 250 узлов", "速度を250ノットに", "خفض السرعة", "▁▂▃ ±0.5° → ∞",
        "ZWNJ in Persian: می\u200cخواهم", "👩\u200d✈️", "a\\x1b stays a backslash"})
    EXPECT_EQ(Printable(text), text);
}

TEST(Printable, BytesThatAreNotUtf8AreShownOneByOne) {
  EXPECT_EQ(Printable("caf\xe9"), "caf\\xe9") << "Latin-1";
  EXPECT_EQ(Printable("\xff\xfe"), "\\xff\\xfe");
  EXPECT_EQ(Printable("\xc0\x9b"
                      "2J"),
            "\\xc0\\x9b2J")
      << "an overlong ESC CSI does not pass as C1";
  EXPECT_EQ(Printable("\xed\xa0\x80"), "\\xed\\xa0\\x80") << "a surrogate";
  EXPECT_EQ(Printable("\xe2\x80"), "\\xe2\\x80") << "cut short";
}

TEST(Printable, ItsResultPrintsAsItself) {
  const std::string hostile = "t\x1b]0;x\x07 \xc2\x9b\xe2\x80\xae\xff\n\r\t\\";
  const std::string once = Printable(hostile);
  EXPECT_EQ(Printable(once), once);
  EXPECT_EQ(Printable(once, TextShape::kMultiLine), once);
}

TEST(Printable, TheDangerousCodePointsAreTheControlsAndTheHidingCharacters) {
  for (char32_t c : {U'\0', U'\x1b', U'\x7f', U'\x80', U'\x9f', U'\x061c', U'\x200e', U'\x202a', U'\x2069', U'\xfeff',
                     U'\xfffb', U'\U000e007f'})
    EXPECT_TRUE(NeedsEscape(c)) << std::hex << static_cast<unsigned>(c);
  for (char32_t c : {U' ', U'~', U'\xa0', U'\xe9', U'\x200c', U'\x200d', U'\x202f', U'\x4e2d', U'\U0001f600'})
    EXPECT_FALSE(NeedsEscape(c)) << std::hex << static_cast<unsigned>(c);
}

}  // namespace
}  // namespace augur
