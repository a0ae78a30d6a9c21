#include "text.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <optional>

#include "augur/number_text.h"
#include "augur/printable.h"

namespace augur::console {
namespace {

// Code points drawn one column wide by every terminal the console expects: Latin,
// Greek, Cyrillic (without their combining marks), general punctuation, letterlike
// symbols, arrows, mathematical operators, box drawing, block elements, geometric
// shapes (without the emoji-wide ones).
bool OneColumn(char32_t c) {
  constexpr std::pair<char32_t, char32_t> kRanges[] = {
      {0x20, 0x7E},     {0xA0, 0x2FF},    {0x370, 0x3FF},   {0x400, 0x482},   {0x48A, 0x52F},
      {0x2010, 0x2027}, {0x2030, 0x205E}, {0x2070, 0x20CF}, {0x2100, 0x22FF}, {0x2500, 0x25FC}};
  return std::any_of(std::begin(kRanges), std::end(kRanges),
                     [c](const auto& r) { return c >= r.first && c <= r.second; });
}

}  // namespace

std::vector<std::string> Cells(std::string_view text, bool unicode) {
  std::vector<std::string> cells;
  cells.reserve(text.size());
  for (std::size_t at = 0; at < text.size();) {
    const std::size_t start = at;
    const std::optional<char32_t> c = DecodeUtf8(text, at);
    const std::string_view piece = text.substr(start, at - start);
    if (!c || NeedsEscape(*c)) {
      for (char visible : Printable(piece)) cells.emplace_back(1, visible);
      continue;
    }
    const bool shown = unicode ? OneColumn(*c) : *c <= 0x7E;
    cells.push_back(shown ? std::string(piece) : std::string("?"));
  }
  return cells;
}

std::size_t CellCount(std::string_view text, bool unicode) { return Cells(text, unicode).size(); }

std::string Fit(std::string_view text, std::size_t width, bool unicode, bool pad) {
  const std::vector<std::string> cells = Cells(text, unicode);
  std::string out;
  if (cells.size() > width) {
    for (std::size_t k = 0; k + 1 < width; ++k) out += cells[k];
    if (width > 0) out += '~';
    return out;
  }
  for (const auto& cell : cells) out += cell;
  if (pad) out.append(width - cells.size(), ' ');
  return out;
}

std::string FitRight(std::string_view text, std::size_t width, bool unicode) {
  const std::size_t n = CellCount(text, unicode);
  if (n >= width) return Fit(text, width, unicode);
  return std::string(width - n, ' ') + Fit(text, n, unicode);
}

std::vector<std::string> Wrap(std::string_view text, std::size_t width, bool unicode) {
  std::vector<std::string> lines;
  if (width == 0) return lines;
  std::string line;
  std::size_t line_cells = 0;
  std::size_t at = 0;
  while (at < text.size()) {
    while (at < text.size() && text[at] == ' ') ++at;
    const std::size_t end = std::min(text.find(' ', at), text.size());
    if (end == at) break;
    std::string word = Fit(text.substr(at, end - at), width, unicode, false);
    const std::size_t word_cells = CellCount(word, unicode);
    at = end;
    if (line_cells > 0 && line_cells + 1 + word_cells > width) {
      lines.push_back(line);
      line.clear();
      line_cells = 0;
    }
    if (line_cells > 0) {
      line += ' ';
      ++line_cells;
    }
    line += word;
    line_cells += word_cells;
  }
  if (line_cells > 0) lines.push_back(line);
  return lines;
}

std::string Number(double value, int significant) {
  if (!std::isfinite(value)) return std::isnan(value) ? "nan" : (value > 0 ? "inf" : "-inf");
  if (value == 0) return "0";
  return FormatSignificant(value, significant);
}

std::string SampleSeconds(double t_s) { return FormatSignificant(t_s, 10) + " s"; }

std::string Age(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) seconds = 0;
  char buffer[32];
  if (seconds < 10) {
    std::snprintf(buffer, sizeof buffer, "%.1fs", seconds);
  } else if (seconds < 60) {
    std::snprintf(buffer, sizeof buffer, "%.0fs", std::floor(seconds));
  } else {
    const auto s = static_cast<long long>(seconds);
    if (s < 3600)
      std::snprintf(buffer, sizeof buffer, "%lldm%02llds", s / 60, s % 60);
    else if (s < 86400)
      std::snprintf(buffer, sizeof buffer, "%lldh%02lldm", s / 3600, s % 3600 / 60);
    else
      std::snprintf(buffer, sizeof buffer, "%lldd%02lldh", s / 86400, s % 86400 / 3600);
  }
  return buffer;
}

std::string IsoTime(WallTime t) {
  const auto ms = std::chrono::duration_cast<std::chrono::milliseconds>(t.time_since_epoch()).count();
  const std::time_t seconds = static_cast<std::time_t>(ms / 1000 - (ms % 1000 < 0 ? 1 : 0));
  const long long millis = ((ms % 1000) + 1000) % 1000;
  std::tm utc{};
  gmtime_r(&seconds, &utc);
  char stamp[40];
  const std::size_t n = std::strftime(stamp, sizeof stamp, "%Y-%m-%dT%H:%M:%S", &utc);
  std::snprintf(stamp + n, sizeof stamp - n, ".%03lldZ", millis);
  return stamp;
}

std::string ClockTime(WallTime t) {
  const std::time_t seconds = std::chrono::system_clock::to_time_t(t);
  std::tm utc{};
  gmtime_r(&seconds, &utc);
  char stamp[16];
  std::strftime(stamp, sizeof stamp, "%H:%M:%SZ", &utc);
  return stamp;
}

WallTime FromUtcSeconds(double utc_s) {
  return WallTime(std::chrono::duration_cast<WallTime::duration>(std::chrono::duration<double>(utc_s)));
}

std::string FollowValue(std::string_view value) {
  const bool bare = !value.empty() && std::all_of(value.begin(), value.end(), [](char c) {
    return c > ' ' && c <= '~' && c != '"' && c != '\\' && c != '=';
  });
  if (bare) return std::string(value);
  std::string quoted;
  for (char c : value) {
    if (c == '"' || c == '\\') quoted += '\\';
    quoted += c;
  }
  return "\"" + Printable(quoted) + "\"";
}

}  // namespace augur::console
