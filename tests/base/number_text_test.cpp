// Numbers as text (augur/number_text.h): each form prints what the tools printed with
// their own helpers before, character for character, and the exact form reads back.
#include "augur/number_text.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace augur {
namespace {

TEST(NumberText, NumbersAreWrittenInTheirShortestExactForm) {
  EXPECT_EQ(FormatNumber(0.1), "0.1");
  EXPECT_EQ(FormatNumber(33005.5), "33005.5");
  const double third = 1.0 / 3.0;
  EXPECT_EQ(*ParseNumber(FormatNumber(third)), third);
}

TEST(NumberText, TheExactFormTakesAnExponentWhenItIsShorter) {
  EXPECT_EQ(FormatNumber(1e-5), "1e-05");
  EXPECT_EQ(FormatNumber(1e-300), "1e-300") << "a model's absurd sampling interval, as the validation names it";
  EXPECT_EQ(FormatNumber(1e6), "1e+06");
  EXPECT_EQ(FormatNumber(600), "600");
  EXPECT_EQ(FormatNumber(-0.0), "-0");
  std::string row = "t_s=";
  AppendNumber(row, 6012.5);
  EXPECT_EQ(row, "t_s=6012.5");
}

TEST(NumberText, EveryExactFormReadsBackToTheSameDouble) {
  for (double x : {0.027886, 500002.54737365636, -5.5e-05, 1e-300, 1.7976931348623157e308,
                   std::numeric_limits<double>::denorm_min()})
    EXPECT_EQ(*ParseNumber(FormatNumber(x)), x) << FormatNumber(x);
}

TEST(NumberText, ParsingTakesOneFiniteNumberAndNothingElse) {
  EXPECT_EQ(*ParseNumber("\t6012.5 "), 6012.5);
  EXPECT_EQ(*ParseNumber("+0.5"), 0.5);
  for (const char* bad : {"", " ", "nan", "inf", "1e999", "6 s", "0x10", "+-4", "1,5"})
    EXPECT_FALSE(ParseNumber(bad).ok()) << bad;
  EXPECT_EQ(ParseNumber("6 s").status().message(), "'6 s' is not a number");
  EXPECT_EQ(ParseNumber("1e999").status().message(), "'1e999' is not a number") << "out of range";
}

TEST(NumberText, PlainNumbersHaveNoExponentForEverydaySizes) {
  EXPECT_EQ(FormatPlainNumber(100000), "100000");
  EXPECT_EQ(FormatPlainNumber(0.2), "0.2");
  EXPECT_EQ(FormatPlainNumber(-1.5), "-1.5");
  EXPECT_EQ(FormatPlainNumber(-0.0), "0");
  EXPECT_EQ(FormatPlainNumber(1e-7), "1e-07");
  EXPECT_EQ(FormatPlainNumber(1e15), "1e+15");
}

TEST(NumberText, SignificantDigitsAreThoseOfPrintf) {
  EXPECT_EQ(FormatSignificant(6012.5, 4), "6012") << "printf rounds the tie to even";
  EXPECT_EQ(FormatSignificant(497594, 3), "4.98e+05");
  EXPECT_EQ(FormatSignificant(1e10), "1e+10") << "%g of kMaxTime_s";
  EXPECT_EQ(FormatSignificant(0.1, 6), "0.1");
  EXPECT_EQ(FormatSignificant(6012.125, 10), "6012.125");
  EXPECT_EQ(FormatSignificant(-0.0, 6), "-0");
  EXPECT_EQ(FormatSignificant(std::numeric_limits<double>::infinity(), 6), "inf");
}

TEST(NumberText, FixedDecimalsAreThoseOfPrintf) {
  EXPECT_EQ(FormatFixed(-0.60341, 4), "-0.6034");  // the B4 A matrix's first cell
  EXPECT_EQ(FormatFixed(11.764, 2), "11.76");
  EXPECT_EQ(FormatFixed(0.5, 0), "0");
  EXPECT_EQ(FormatFixed(1e300, 0).size(), 301u) << "long texts are not cut";
}

TEST(NumberText, SecondsCarryTheirUnit) {
  EXPECT_EQ(FormatSeconds(6012.4, 0), "6012 s");
  EXPECT_EQ(FormatSeconds(2.5, 0), "2 s") << "printf rounds the tie to even";
  EXPECT_EQ(FormatSeconds(0.3, 1), "0.3 s");
  EXPECT_EQ(FormatSeconds(600, 1), "600.0 s");
}

}  // namespace
}  // namespace augur
