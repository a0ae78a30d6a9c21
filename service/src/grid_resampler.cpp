#include "augur/service/grid_resampler.h"

#include <cmath>
#include <string>

namespace augur::service {
namespace {

// Grid instants and sample times are compared with this slack, so a sample stamped
// 6.0000000001 s still counts as the one at 6 s.
constexpr double kTimeSlack_s = 1e-9;

}  // namespace

Result<GridResampler> GridResampler::Create(double interval_s, double max_gap_s) {
  if (!(interval_s > 0) || !std::isfinite(interval_s))
    return Status::InvalidArgument("the sampling interval must be positive, got " + std::to_string(interval_s));
  if (!(max_gap_s > 0) || !std::isfinite(max_gap_s))
    return Status::InvalidArgument("the largest gap must be positive, got " + std::to_string(max_gap_s));
  return GridResampler(interval_s, max_gap_s);
}

std::vector<GridRow> GridResampler::Push(const TelemetrySample& sample) {
  std::vector<GridRow> rows;
  if (!previous_) {
    // The first grid instant at or after the first sample.
    next_index_ = static_cast<std::int64_t>(std::ceil(sample.time_s / interval_s_ - kTimeSlack_s));
    previous_ = sample;
    if (std::abs(GridTime(next_index_) - sample.time_s) <= kTimeSlack_s) {
      rows.push_back({next_index_, GridTime(next_index_), sample, false});
      ++next_index_;
    }
    return rows;
  }
  const TelemetrySample& before = *previous_;  // becomes `sample` once its rows are out
  const bool gap = sample.time_s - before.time_s > max_gap_s_ + kTimeSlack_s;
  for (; GridTime(next_index_) <= sample.time_s + kTimeSlack_s; ++next_index_) {
    const double g = GridTime(next_index_);
    // Inside a gap only an instant the new sample falls on has a trustworthy value.
    if (gap && std::abs(sample.time_s - g) > kTimeSlack_s) {
      if (!pending_gap_) ++gaps_;
      pending_gap_ = true;
      continue;
    }
    const bool nearer_before = g - before.time_s < sample.time_s - g;
    rows.push_back({next_index_, g, nearer_before ? before : sample, pending_gap_});
    pending_gap_ = false;
  }
  previous_ = sample;
  return rows;
}

}  // namespace augur::service
