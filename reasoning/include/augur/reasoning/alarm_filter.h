// The alarm filter of the thesis (`filter`, section 5.6; DESIGN §4).
//
// s_t = Σ_outputs |error|; the 3-sample trailing moving average of s; alarm =
// min(1, round(1.49·average/4)), or any output saturated (level 0 or n+1) at that
// instant. In effect: an alarm when the |error| sum over three rows is 5 or more, or on
// any saturation. In the thesis's batch form the first two instants, which have no
// full window, take the first average (that of instants 1..3).
//
// AlarmFilter is the streaming form for a monitor that is handed one instant at a
// time: it cannot look ahead, so for the first two instants the window holds only the
// instants seen so far (the missing ones count as zero error). From the third instant
// on it agrees with the batch form exactly.
//
// Thread safety: FilterAlarms is pure; an AlarmFilter is owned by one thread.
#pragma once

#include <Eigen/Core>
#include <array>
#include <span>
#include <vector>

#include "augur/status.h"

namespace augur::reasoning {

struct AlarmSample {
  double moving_average;  // of Σ|error| over the window
  bool forecast_alarm;    // round(1.49·average/4) >= 1
  bool saturation_alarm;  // an output was saturated at this instant
  bool alarm() const { return forecast_alarm || saturation_alarm; }
};

// The thesis's batch `filter(error, bounds)`: rows = instants, columns = outputs. An
// empty `saturation` matrix means "no saturation information" (the thesis calls
// `filter(error)` in 5.7); otherwise it must have the shape of `error`.
Result<std::vector<AlarmSample>> FilterAlarms(const Eigen::MatrixXi& error, const Eigen::MatrixXi& saturation);

// 0/1 per instant, as the thesis prints its alarm vectors.
std::vector<int> AlarmVector(std::span<const AlarmSample> samples);

class AlarmFilter {
 public:
  static constexpr int kWindow = 3;

  // One instant: its forecast errors and saturation flags (−1/0/+1), one per output.
  Result<AlarmSample> Push(std::span<const int> errors, std::span<const int> saturation);

 private:
  std::array<int, kWindow> sums_{};  // ring buffer of Σ|error|
  int next_ = 0;                     // the slot the next instant overwrites
};

}  // namespace augur::reasoning
