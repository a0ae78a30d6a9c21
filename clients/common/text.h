// Text helpers of the console: numbers and times as the operator reads them, values as
// --follow writes them, and UTF-8 text cut into screen cells.
//
// Screen cells: every code point the console shows takes one column. Text from the
// wire (model names, reasons, errors) is untrusted: control characters, the characters
// that reorder or hide text and invalid UTF-8 are shown in the visible form of every
// Augur tool (augur/printable.h: ESC as the four cells \x1b, U+202E as \u202e); code
// points that a terminal may draw wider or narrower than one column (CJK, combining
// marks) become '?', and with `unicode` false (a non-UTF-8 locale) so does everything
// outside printable ASCII. So a line's width is its number of cells, and nothing the
// service sends can move the cursor.
//
// Thread safety: pure functions.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "records.h"

namespace augur::console {

// `text` as screen cells, each one code point in UTF-8.
std::vector<std::string> Cells(std::string_view text, bool unicode);
// The number of cells of `text`.
std::size_t CellCount(std::string_view text, bool unicode);
// `text` cut to `width` cells (ending with "~" when cut), then padded with blanks to
// `width` when `pad`.
std::string Fit(std::string_view text, std::size_t width, bool unicode, bool pad = true);
// `text` padded on the left to `width` cells (cut like Fit when longer).
std::string FitRight(std::string_view text, std::size_t width, bool unicode);
// `text` broken at blanks into lines of at most `width` cells; a word longer than a
// line is cut.
std::vector<std::string> Wrap(std::string_view text, std::size_t width, bool unicode);

// A number with `significant` digits, without trailing zeros or exponent for the
// console's ranges: 23.1, 0.21, 6012, 4.97e+05 (FormatSignificant, augur/number_text.h,
// but NaN is "nan" and -0 is "0" whatever their sign).
std::string Number(double value, int significant = 4);
// Sample time in seconds as the views show it: "6012 s", "6012.5 s".
std::string SampleSeconds(double t_s);
// A duration for people: "0.4s", "12s", "3m12s", "2h03m", "5d02h".
std::string Age(double seconds);
// Wall time as --follow and the event log write it: "2024-05-01T12:00:01.234Z" (UTC).
std::string IsoTime(WallTime t);
// "12:00:01Z" (UTC), for the views.
std::string ClockTime(WallTime t);
// Seconds since 1970 UTC (a wire `*_utc_s` field) as a WallTime.
WallTime FromUtcSeconds(double utc_s);

// A --follow value: bare when it is a non-empty run of printable ASCII without blanks,
// '"', '\\' or '='; otherwise in double quotes with '"' and '\\' escaped, and controls,
// hiding characters and invalid UTF-8 in their visible form (augur/printable.h: \x1b,
// \n, \u202e), which the escaped backslash keeps unambiguous.
std::string FollowValue(std::string_view value);

// People's words for the enums: "warming up", "put aside", ... (augur/wire_names.h).
using wire_names::Words;

}  // namespace augur::console
