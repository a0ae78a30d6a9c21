#include "augur/service/grid_resampler.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

namespace augur::service {
namespace {

// Grid instants and sample times are compared with this slack, so a sample stamped
// 6.0000000001 s still counts as the one at 6 s.
constexpr double kTimeSlack_s = 1e-9;

}  // namespace

Result<GridResampler> GridResampler::Create(double interval_s, double max_gap_s, RowValue value) {
  if (!(interval_s > 0) || !std::isfinite(interval_s))
    return Status::InvalidArgument("the sampling interval must be positive, got " + std::to_string(interval_s));
  if (!(max_gap_s > 0) || !std::isfinite(max_gap_s))
    return Status::InvalidArgument("the largest gap must be positive, got " + std::to_string(max_gap_s));
  return GridResampler(interval_s, max_gap_s, value);
}

std::int64_t GridResampler::FirstIndexFrom(double time_s) const {
  return static_cast<std::int64_t>(std::ceil(time_s / interval_s_ - kTimeSlack_s));
}

std::int64_t GridResampler::BinOf(double time_s) const {
  return static_cast<std::int64_t>(std::floor(time_s / interval_s_ + kTimeSlack_s)) + 1;
}

std::vector<GridRow> GridResampler::Push(const TelemetrySample& sample) {
  if (value_ == RowValue::kNearest) return PushNearest(sample);
  // Samples come in time order, so the instant a sample belongs to only moves on: the
  // sum it leaves behind is complete.
  const std::int64_t k = BinOf(sample.time_s);
  std::optional<Bin> closed;
  if (open_bin_ && open_bin_->index != k) closed = std::exchange(open_bin_, std::nullopt);
  if (!open_bin_) open_bin_ = Bin{k, {}, 0};
  for (const auto& channel : MeasuredChannels()) open_bin_->sum.*channel.member += sample.*channel.member;
  ++open_bin_->count;
  for (auto& row : PushNearest(sample)) pending_.push_back(std::move(row));
  std::vector<GridRow> rows;
  std::size_t done = 0;
  for (; done < pending_.size() && pending_[done].index < k; ++done) {
    GridRow& row = pending_[done];
    if (closed && closed->index == row.index)  // else no sample fell near it: the nearest stands
      for (const auto& channel : MeasuredChannels())
        row.sample.*channel.member = closed->sum.*channel.member / closed->count;
    rows.push_back(std::move(row));
  }
  pending_.erase(pending_.begin(), pending_.begin() + static_cast<std::ptrdiff_t>(done));
  return rows;
}

std::vector<GridRow> GridResampler::PushNearest(const TelemetrySample& sample) {
  std::vector<GridRow> rows;
  if (!previous_) {  // the first sample, or the first after a restart
    next_index_ = FirstIndexFrom(sample.time_s);
    EmitIfOnGrid(sample, rows);
    previous_ = sample;
    return rows;
  }
  const TelemetrySample& before = *previous_;  // becomes `sample` once its rows are out
  if (sample.time_s - before.time_s > max_gap_s_ + kTimeSlack_s) {
    // Inside a gap only an instant the new sample falls on has a trustworthy value. The
    // instants before it are skipped at once, not one by one: a sample far ahead (a
    // publisher's clock jump) costs no more than any other.
    const std::int64_t first = std::max(next_index_, FirstIndexFrom(sample.time_s));
    if (first > next_index_ && !pending_gap_) {
      ++gaps_;
      pending_gap_ = true;
    }
    next_index_ = first;
    EmitIfOnGrid(sample, rows);
    previous_ = sample;
    return rows;
  }
  // No gap: at most max_gap_s / interval_s + 1 instants.
  for (; GridTime(next_index_) <= sample.time_s + kTimeSlack_s; ++next_index_) {
    const double g = GridTime(next_index_);
    const bool nearer_before = g - before.time_s < sample.time_s - g;
    const TelemetrySample& nearest = nearer_before ? before : sample;
    rows.push_back({next_index_, g, nearest, pending_gap_, nearest});
    pending_gap_ = false;
  }
  previous_ = sample;
  return rows;
}

// The sample's own row, when it falls on the next grid instant.
void GridResampler::EmitIfOnGrid(const TelemetrySample& sample, std::vector<GridRow>& rows) {
  if (std::abs(GridTime(next_index_) - sample.time_s) > kTimeSlack_s) return;
  rows.push_back({next_index_, GridTime(next_index_), sample, pending_gap_, sample});
  pending_gap_ = false;
  ++next_index_;
}

void GridResampler::Restart() {
  open_bin_.reset();
  pending_.clear();
  if (!previous_) return;
  previous_.reset();
  pending_gap_ = true;
  ++gaps_;
}

}  // namespace augur::service
