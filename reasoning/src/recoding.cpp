#include "augur/reasoning/recoding.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "augur/number_text.h"

namespace augur::reasoning {

Result<Recoding> Recoding::Create(int levels, std::vector<double> inner_landmarks, double lower_limit,
                                  double upper_limit) {
  if (levels < 2 || levels > kMaxLevels)
    return Status::InvalidArgument("a recoding needs 2.." + std::to_string(kMaxLevels) + " levels, got " +
                                   std::to_string(levels));
  if (static_cast<int>(inner_landmarks.size()) != levels - 1)
    return Status::InvalidArgument(std::to_string(levels) + " levels need " + std::to_string(levels - 1) +
                                   " inner landmarks, got " + std::to_string(inner_landmarks.size()));
  if (!std::isfinite(lower_limit) || !std::isfinite(upper_limit))
    return Status::InvalidArgument("the outer limits of a recoding must be finite");
  for (std::size_t k = 0; k < inner_landmarks.size(); ++k) {
    if (!std::isfinite(inner_landmarks[k]))
      return Status::InvalidArgument("inner landmark " + std::to_string(k + 1) + " is not finite");
    if (k > 0 && !(inner_landmarks[k] > inner_landmarks[k - 1]))
      return Status::InvalidArgument("landmarks not increasing: inner landmark " + std::to_string(k + 1) + " (" +
                                     FormatSignificant(inner_landmarks[k], 17) + ") <= landmark " + std::to_string(k) +
                                     " (" + FormatSignificant(inner_landmarks[k - 1], 17) + ")");
  }
  if (lower_limit > inner_landmarks.front())
    return Status::InvalidArgument("landmarks not increasing: the lower limit " + FormatSignificant(lower_limit, 17) +
                                   " is above the first inner landmark " +
                                   FormatSignificant(inner_landmarks.front(), 17));
  if (upper_limit < inner_landmarks.back())
    return Status::InvalidArgument("landmarks not increasing: the upper limit " + FormatSignificant(upper_limit, 17) +
                                   " is below the last inner landmark " +
                                   FormatSignificant(inner_landmarks.back(), 17));
  return Recoding(levels, std::move(inner_landmarks), lower_limit, upper_limit);
}

Result<int> Recoding::LevelOf(double value) const {
  if (std::isnan(value)) return Status::InvalidArgument("cannot recode NaN");
  if (value < lower_ || value > upper_) {
    if (!saturation_)
      return Status::InvalidArgument("value " + FormatSignificant(value, 17) + " is outside the recoding range [" +
                                     FormatSignificant(lower_, 17) + ", " + FormatSignificant(upper_, 17) +
                                     "] and there are no saturation levels");
    return value < lower_ ? 0 : levels_ + 1;
  }
  // The first level whose upper boundary is not below the value: shared boundaries go
  // to the lower level, as SAPS-II's 'domain' recoding scans the levels in order.
  const auto it = std::lower_bound(inner_.begin(), inner_.end(), value);
  return static_cast<int>(it - inner_.begin()) + 1;
}

Result<std::vector<Level>> Recoding::Recode(std::span<const double> values) const {
  std::vector<Level> out;
  out.reserve(values.size());
  for (std::size_t i = 0; i < values.size(); ++i) {
    auto level = LevelOf(values[i]);
    if (!level.ok()) return level.status().WithContext("row " + std::to_string(i));
    out.push_back(static_cast<Level>(*level));
  }
  return out;
}

std::vector<LevelRange> Recoding::from_matrix() const {
  std::vector<LevelRange> out;
  if (saturation_) out.push_back({saturation_->data_min, lower_});
  double low = lower_;
  for (double landmark : inner_) {
    out.push_back({low, landmark});
    low = landmark;
  }
  out.push_back({low, upper_});
  if (saturation_) out.push_back({upper_, saturation_->data_max});
  return out;
}

Result<Recoding> Rekode(std::span<const double> values, int levels) {
  if (levels < 2 || levels > kMaxLevels)
    return Status::InvalidArgument("rekode needs 2.." + std::to_string(kMaxLevels) + " levels, got " +
                                   std::to_string(levels));
  if (values.empty()) return Status::InvalidArgument("rekode of an empty series");
  if (static_cast<int>(values.size()) < levels)
    return Status::InvalidArgument("rekode into " + std::to_string(levels) + " levels needs at least " +
                                   std::to_string(levels) + " values, got " + std::to_string(values.size()));
  for (std::size_t i = 0; i < values.size(); ++i)
    if (!std::isfinite(values[i]))
      return Status::InvalidArgument("rekode: value at row " + std::to_string(i) + " is not finite");
  std::vector<double> d(values.begin(), values.end());
  std::sort(d.begin(), d.end());
  const long long n_rec = static_cast<long long>(d.size());
  std::vector<double> inner;
  for (int k = 1; k < levels; ++k) {
    // r(k·N/n) with round half away from zero, computed exactly in integers; N >= n
    // keeps the 1-based index r and r+1 inside 1..N.
    const long long r = (2LL * k * n_rec + levels) / (2LL * levels);
    inner.push_back(0.5 * (d[r - 1] + d[r]));
  }
  auto recoding = Recoding::Create(levels, std::move(inner), d.front(), d.back());
  if (!recoding.ok()) return recoding.status().WithContext("rekode (too many equal values?)");
  return recoding;
}

std::optional<Recoding> RecodingOfFewValues(std::span<const double> values, int levels) {
  if (levels < 2 || !std::all_of(values.begin(), values.end(), [](double v) { return std::isfinite(v); }))
    return std::nullopt;
  std::vector<double> distinct(values.begin(), values.end());
  std::sort(distinct.begin(), distinct.end());
  distinct.erase(std::unique(distinct.begin(), distinct.end()), distinct.end());
  if (static_cast<int>(distinct.size()) != levels) return std::nullopt;
  std::vector<double> inner;
  for (std::size_t k = 1; k < distinct.size(); ++k) inner.push_back(0.5 * (distinct[k - 1] + distinct[k]));
  auto recoding = Recoding::Create(levels, std::move(inner), distinct.front(), distinct.back());
  if (!recoding.ok()) return std::nullopt;
  return *recoding;
}

Result<Recoding> WithSaturationLevels(const Recoding& recoding, std::span<const double> data) {
  Recoding out = recoding;
  double low = recoding.lower_limit(), high = recoding.upper_limit();
  for (std::size_t i = 0; i < data.size(); ++i) {
    if (!std::isfinite(data[i]))
      return Status::InvalidArgument("fadjust: value at row " + std::to_string(i) + " is not finite");
    low = std::min(low, data[i]);
    high = std::max(high, data[i]);
  }
  out.saturation_ = Recoding::Saturation{low, high};
  return out;
}

Result<Deviations> DeviationsFromMean(std::span<const double> values, std::optional<int> mean_rows) {
  if (values.empty()) return Status::InvalidArgument("deviations from the mean of an empty series");
  const std::size_t m = mean_rows ? static_cast<std::size_t>(std::max(0, *mean_rows)) : values.size();
  if (m == 0 || m > values.size())
    return Status::InvalidArgument("the mean over the first " + std::to_string(*mean_rows) + " rows of a series of " +
                                   std::to_string(values.size()));
  for (std::size_t i = 0; i < values.size(); ++i)
    if (!std::isfinite(values[i]))
      return Status::InvalidArgument("deviations: value at row " + std::to_string(i) + " is not finite");
  const double mean =
      std::accumulate(values.begin(), values.begin() + static_cast<long>(m), 0.0) / static_cast<double>(m);
  Deviations out{mean, {}};
  out.values.reserve(values.size());
  for (double v : values) out.values.push_back(v - mean);
  return out;
}

Result<std::vector<Level>> LevelsFromNumbers(std::span<const double> values, int levels) {
  if (values.empty()) return Status::InvalidArgument("levels from an empty series");
  std::vector<Level> out;
  out.reserve(values.size());
  for (std::size_t i = 0; i < values.size(); ++i) {
    const double v = values[i];
    if (!std::isfinite(v) || v != std::floor(v) || v < 0 || v > levels + 1)
      return Status::InvalidArgument("value " + FormatSignificant(v, 17) + " at row " + std::to_string(i) +
                                     " is not a level in 0.." + std::to_string(levels + 1));
    out.push_back(static_cast<Level>(v));
  }
  return out;
}

std::int64_t SuggestedRecordings(std::span<const int> sampling_variable_levels) {
  std::int64_t n = 5;
  for (int levels : sampling_variable_levels) n *= levels;
  return n;
}

std::optional<std::string> DataSizeWarning(std::int64_t rows, std::span<const int> sampling_variable_levels) {
  const std::int64_t suggested = SuggestedRecordings(sampling_variable_levels);
  if (rows >= suggested) return std::nullopt;
  return "eq. 4.1: " + std::to_string(rows) + " recordings are fewer than the suggested " + std::to_string(suggested) +
         " (5 times the states of the sampling variables)";
}

}  // namespace augur::reasoning
