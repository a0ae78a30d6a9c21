#include "sparkline.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <string_view>

namespace augur::console {

Sparkline MakeSparkline(const std::vector<double>& values, std::size_t width, bool unicode) {
  static constexpr std::array<std::string_view, 8> kBlocks = {"▁", "▂", "▃", "▄", "▅", "▆", "▇", "█"};
  static constexpr std::array<std::string_view, 8> kAscii = {"_", ".", ":", "-", "=", "+", "*", "#"};
  const auto& glyphs = unicode ? kBlocks : kAscii;
  const std::size_t first = values.size() > width ? values.size() - width : 0;
  Sparkline line;
  for (std::size_t k = first; k < values.size(); ++k) {
    if (!std::isfinite(values[k])) continue;
    line.min = std::min(line.min.value_or(values[k]), values[k]);
    line.max = std::max(line.max.value_or(values[k]), values[k]);
  }
  for (std::size_t k = first; k < values.size(); ++k) {
    const double v = values[k];
    if (!std::isfinite(v)) {
      line.glyphs += ' ';
      continue;
    }
    const double span = *line.max - *line.min;
    const int level = span > 0 ? static_cast<int>(std::lround((v - *line.min) / span * 7)) : 3;
    line.glyphs += glyphs[static_cast<std::size_t>(std::clamp(level, 0, 7))];
  }
  return line;
}

}  // namespace augur::console
