#include "augur/number_text.h"

#include <charconv>
#include <cmath>
#include <cstdio>

namespace augur {
namespace {

// printf of one double, however long the text (a %f of 1e300 has 301 digits).
std::string PrintfDouble(const char* format, int precision, double value) {
  char buffer[64];
  const int size = std::snprintf(buffer, sizeof buffer, format, precision, value);
  if (size < static_cast<int>(sizeof buffer)) return buffer;
  std::string text(static_cast<std::size_t>(size) + 1, '\0');
  std::snprintf(text.data(), text.size(), format, precision, value);
  text.pop_back();
  return text;
}

}  // namespace

Result<double> ParseNumber(std::string_view text) {
  while (!text.empty() && (text.front() == ' ' || text.front() == '\t')) text.remove_prefix(1);
  while (!text.empty() && (text.back() == ' ' || text.back() == '\t')) text.remove_suffix(1);
  // from_chars takes no '+'; one is allowed, but not before another sign.
  if (text.size() > 1 && text.front() == '+' && text[1] != '-' && text[1] != '+') text.remove_prefix(1);
  double value = 0.0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || error != std::errc() || end != text.data() + text.size())
    return Status::InvalidArgument("'" + std::string(text) + "' is not a number");
  if (!std::isfinite(value)) return Status::InvalidArgument("'" + std::string(text) + "' is not a finite number");
  return value;
}

void AppendNumber(std::string& out, double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  out.append(buffer, result.ptr);
}

std::string FormatNumber(double value) {
  std::string out;
  AppendNumber(out, value);
  return out;
}

std::string FormatPlainNumber(double value) {
  if (value == 0) return "0";
  char buffer[64];
  // Plain digits for everyday sizes (100000, not 1e+05), exponents only beyond them.
  const bool everyday = std::abs(value) >= 1e-6 && std::abs(value) < 1e15;
  const auto end = everyday ? std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::fixed).ptr
                            : std::to_chars(buffer, buffer + sizeof buffer, value).ptr;
  return std::string(buffer, end);
}

std::string FormatSignificant(double value, int digits) { return PrintfDouble("%.*g", digits, value); }

std::string FormatFixed(double value, int decimals) { return PrintfDouble("%.*f", decimals, value); }

std::string FormatSeconds(double value_s, int decimals) { return FormatFixed(value_s, decimals) + " s"; }

}  // namespace augur
