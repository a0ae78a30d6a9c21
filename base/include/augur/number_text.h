// Numbers as text, in the few forms Augur writes and reads them, so that every tool
// prints a value the same way and a name says which way: Format* and Append* make text,
// ParseNumber reads it back. None of them makes a duration (a std::chrono duration is
// made where the clock is, e.g. service/node).
//
//   FormatNumber(0.1)            "0.1"       the shortest text that parses back to exactly
//   FormatNumber(1e-5)           "1e-05"     the value: recordings, errors, anything read again
//   FormatPlainNumber(100000)    "100000"    the same digits without an exponent for
//                                            everyday sizes, -0 as "0": reports and plots
//   FormatSignificant(6012.5, 4) "6012"      printf %.*g: at most that many significant digits
//   FormatFixed(-0.60341, 4)     "-0.6034"   printf %.*f: that many decimals
//   FormatSeconds(6012.4, 0)     "6012 s"    printf "%.*f s": a time or a span in seconds
//
// The printf forms round as printf does (to the nearest, ties of the binary value to
// even) and spell non-finite values as printf does ("inf", "-nan").
//
// Thread safety: pure functions.
#pragma once

#include <string>
#include <string_view>

#include "augur/status.h"

namespace augur {

// Parses a finite number, the whole text: blanks and tabs around it and one leading '+'
// are allowed; trailing characters, NaN and infinities are errors.
Result<double> ParseNumber(std::string_view text);

// The shortest text that parses back to exactly `value` ("0.1", "33005.5", "1e-05"),
// std::to_chars' form; -0 is "-0".
void AppendNumber(std::string& out, double value);
std::string FormatNumber(double value);

// The shortest decimal that reads back as `value` ("20", "0.2", "-1.5", "100000"), with
// an exponent only below 1e-6 or from 1e15 on; -0 is "0".
std::string FormatPlainNumber(double value);

// printf("%.*g", digits, value): "23.1", "4.97e+05"; FormatSignificant(x) is %g.
std::string FormatSignificant(double value, int digits = 6);

// printf("%.*f", decimals, value): "0.0236", "11.76".
std::string FormatFixed(double value, int decimals);

// printf("%.*f s", decimals, value_s): "6012 s", "0.3 s".
std::string FormatSeconds(double value_s, int decimals);

}  // namespace augur
