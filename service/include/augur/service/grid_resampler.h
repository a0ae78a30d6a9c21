// Reads a stream of samples, at any rate and with jitter, at a model's sampling
// interval: one row per grid instant k·interval (the grid is anchored at t = 0, so
// every model of every aircraft samples the same instants, as the thesis samples its
// CINT = 1 s data every sint seconds).
//
// The row of grid instant g is the sample nearest to g among the two that bracket it,
// so levels such as pde stay levels. With RowValue::kIntervalMean its measured channels
// are instead the mean of the samples of the interval up to g ([g − Δ, g)), when there
// are any: sensor noise shrinks by √(samples per interval) (a 1 Hz feed read every 6 s:
// 2.4×) while the aircraft's motion is slow against the interval (the thesis chooses it
// so); the levels stay the nearest sample's. Such a row is complete, and returned, at
// the first sample at or after g, as a nearest row is: nothing after g goes into it, so
// a decision on it is never earlier than the data that show it. A grid instant whose bracketing samples are more
// than `max_gap_s` apart has no row: the next row is marked as following a gap, and
// whoever forecasts from the rows must restart its windows there. A gap costs no more
// than any sample, however long: its instants are skipped at once.
//
// Sample times and the interval must keep time_s / interval_s well within int64 and
// double's exact integers (the monitor refuses |time_s| > kMaxTime_s; the library's
// intervals are at least 0.1 s).
//
// Thread safety: a value owned by one thread.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "augur/service/telemetry.h"
#include "augur/status.h"

namespace augur::service {

enum class RowValue {
  kNearest,       // the sample nearest the instant (the thesis's sampling every sint seconds)
  kIntervalMean,  // the mean of the samples of the interval up to it
};

struct GridRow {
  std::int64_t index;       // k: the row is at k·interval
  double time_s;            // k·interval
  TelemetrySample sample;   // the nearest sample, or with RowValue::kIntervalMean the interval's mean
  bool after_gap;           // grid instants before this one were skipped
  TelemetrySample nearest;  // the nearest sample, whatever the RowValue
  bool noisy = false;       // `sample` is the mean of a feed read as noisy (WatchRows)
};

class GridResampler {
 public:
  // interval_s > 0 and max_gap_s > 0.
  static Result<GridResampler> Create(double interval_s, double max_gap_s, RowValue value = RowValue::kNearest);

  // The rows completed by this sample (zero, one or several). Samples must come in
  // increasing time; the caller rejects the others before they get here.
  std::vector<GridRow> Push(const TelemetrySample& sample);
  // The feed's time base changed (e.g. its publisher restarted its clock): the next
  // sample starts the grid afresh, after a gap, even if it is earlier than the last.
  void Restart();

  double interval_s() const { return interval_s_; }
  double max_gap_s() const { return max_gap_s_; }
  std::int64_t gaps() const { return gaps_; }

 private:
  GridResampler(double interval_s, double max_gap_s, RowValue value)
      : interval_s_(interval_s), max_gap_s_(max_gap_s), value_(value) {}
  std::vector<GridRow> PushNearest(const TelemetrySample& sample);
  // The instant whose interval holds time_s.
  std::int64_t BinOf(double time_s) const;
  double GridTime(std::int64_t k) const { return static_cast<double>(k) * interval_s_; }
  std::int64_t FirstIndexFrom(double time_s) const;  // the first instant at or after time_s
  void EmitIfOnGrid(const TelemetrySample& sample, std::vector<GridRow>& rows);

  double interval_s_;
  double max_gap_s_;
  std::optional<TelemetrySample> previous_;
  std::int64_t next_index_ = 0;  // the first grid instant not yet emitted
  bool pending_gap_ = false;
  std::int64_t gaps_ = 0;
  RowValue value_;
  // kIntervalMean: the samples of the instant being summed, and the nearest rows
  // waiting for their instant's sum to complete.
  struct Bin {
    std::int64_t index;
    TelemetrySample sum;
    int count;
  };
  std::optional<Bin> open_bin_;
  std::vector<GridRow> pending_;
};

}  // namespace augur::service
