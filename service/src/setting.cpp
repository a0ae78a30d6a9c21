#include "augur/service/setting.h"

#include <charconv>
#include <cmath>

namespace augur::service {

bool SettingRange::Contains(double value) const {
  if (zero_means_never && value == 0) return true;
  const bool above = low_open ? value > low : value >= low;
  const bool below = high_open ? value < high : value <= high;
  return above && below;  // NaN is neither
}

std::string SettingRange::Text(std::string_view unit) const {
  const std::string units = unit.empty() ? "" : " " + std::string(unit);
  const bool has_low = std::isfinite(low), has_high = std::isfinite(high);
  const std::string from = (low_open ? "more than " : "at least ") + SettingNumber(low);
  const std::string to = (high_open ? "less than " : "at most ") + SettingNumber(high);
  std::string text;
  if (has_low && has_high && !low_open && !high_open)
    text = SettingNumber(low) + ".." + SettingNumber(high) + units;
  else if (has_low && has_high)
    text = from + " and " + to + units;
  else if (has_low)
    text = from + units;
  else if (has_high)
    text = to + units;
  else
    text = unit.empty() ? "any finite number" : "any finite number of " + std::string(unit);
  return zero_means_never ? "0 (never) or " + text : text;
}

std::string SettingNumber(double value) {
  char buffer[32];
  const auto [end, error] = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, end);
}

Status CheckSettingValue(std::string_view subject, const SettingRange& range, std::string_view unit, double value) {
  if (range.Contains(value)) return Status::Ok();
  const std::string units = unit.empty() ? "" : " " + std::string(unit);
  if (!range.low_reason.empty() && value < range.low)
    return Status::InvalidArgument(std::string(subject) + " must be at least " + std::string(range.low_reason) + ", " +
                                   SettingNumber(range.low) + units + " (is " + SettingNumber(value) + ")");
  return Status::InvalidArgument(std::string(subject) + " must be " + range.Text(unit) + " (is " +
                                 SettingNumber(value) + ")");
}

}  // namespace augur::service
