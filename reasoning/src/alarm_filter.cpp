#include "augur/reasoning/alarm_filter.h"

#include <cmath>
#include <cstdlib>
#include <string>

namespace augur::reasoning {
namespace {

// The thesis's normalisation: 4 is the largest 3-row |error| sum that must not raise
// the alarm; 1.49 makes it fire from 5 on (1.49·5/12 = 0.62 rounds to 1, 1.49·4/12 = 0.497
// to 0). The rounding is half away from zero, as Ctrl-C's round.
bool ForecastAlarm(double average) { return std::round(1.49 * average / 4.0) >= 1.0; }

}  // namespace

Result<std::vector<AlarmSample>> FilterAlarms(const Eigen::MatrixXi& error, const Eigen::MatrixXi& saturation) {
  const bool has_saturation = saturation.size() != 0;
  if (has_saturation && (saturation.rows() != error.rows() || saturation.cols() != error.cols()))
    return Status::InvalidArgument("the saturation matrix is " + std::to_string(saturation.rows()) + "x" +
                                   std::to_string(saturation.cols()) + ", the error matrix " +
                                   std::to_string(error.rows()) + "x" + std::to_string(error.cols()));
  const int n = static_cast<int>(error.rows());
  if (n < AlarmFilter::kWindow)
    return Status::InvalidArgument("the alarm filter needs at least 3 instants, got " + std::to_string(n));
  std::vector<double> sums(n);
  for (int i = 0; i < n; ++i) sums[i] = error.row(i).cwiseAbs().sum();
  std::vector<AlarmSample> out(n);
  for (int i = 0; i < n; ++i) {
    // The first two instants take the first full window's average (thesis `filter`).
    const int last = std::max(i, AlarmFilter::kWindow - 1);
    const double average = (sums[last] + sums[last - 1] + sums[last - 2]) / AlarmFilter::kWindow;
    const bool saturated = has_saturation && saturation.row(i).cwiseAbs().maxCoeff() > 0;
    out[i] = {average, ForecastAlarm(average), saturated};
  }
  return out;
}

std::vector<int> AlarmVector(std::span<const AlarmSample> samples) {
  std::vector<int> out;
  out.reserve(samples.size());
  for (const auto& s : samples) out.push_back(s.alarm() ? 1 : 0);
  return out;
}

Result<AlarmSample> AlarmFilter::Push(std::span<const int> errors, std::span<const int> saturation) {
  if (errors.size() != saturation.size())
    return Status::InvalidArgument("alarm filter: " + std::to_string(errors.size()) + " errors but " +
                                   std::to_string(saturation.size()) + " saturation flags");
  int sum = 0;
  bool saturated = false;
  for (std::size_t k = 0; k < errors.size(); ++k) {
    sum += std::abs(errors[k]);
    if (saturation[k] < -1 || saturation[k] > 1)
      return Status::InvalidArgument("saturation flag " + std::to_string(saturation[k]) + " is not -1, 0 or +1");
    saturated = saturated || saturation[k] != 0;
  }
  sums_[next_] = sum;
  next_ = (next_ + 1) % kWindow;
  const double average = static_cast<double>(sums_[0] + sums_[1] + sums_[2]) / kWindow;
  return AlarmSample{average, ForecastAlarm(average), saturated};
}

}  // namespace augur::reasoning
