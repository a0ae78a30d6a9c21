// A sparkline: a row of values drawn as eight levels between their minimum and their
// maximum, ▁▂▃▄▅▆▇█ on a UTF-8 terminal and _.:-=+*# otherwise.
//
// Thread safety: pure functions.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace augur::console {

struct Sparkline {
  std::string glyphs;         // one cell per value drawn
  std::optional<double> min;  // of the values drawn; nullopt when none is finite
  std::optional<double> max;
};

// The last `width` of `values` (oldest first). A value that is not finite is a blank;
// values that are all equal are drawn at the middle level.
Sparkline MakeSparkline(const std::vector<double>& values, std::size_t width, bool unicode);

}  // namespace augur::console
