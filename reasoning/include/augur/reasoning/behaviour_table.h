// The behaviour model of a mask over a data model (thesis 3.4): slide the mask down
// the rows and read the sampling variables through its holes, inputs first (in their
// numbering order) then the output. A series of N rows gives N - depth readings.
//
// BehaviourTable keeps only what forecasting and the quality measures need: how often
// each input state was followed by each output state (the state-transition matrix).
// Each input state is a mixed-radix integer over the mask's inputs, every digit one
// level 0..n+1, so saturated data fit. The table is incremental: Extend() counts the
// windows of rows appended to the series since the last call, so one forecasting step
// costs O(1) per mask rather than a rebuild; Count() adds one window read elsewhere, so
// a watch that runs for days need not keep every row.
//
// Thread safety: a value; const methods may be called concurrently, Extend may not.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <span>
#include <vector>

#include "augur/reasoning/mask.h"
#include "augur/reasoning/source_model.h"
#include "augur/status.h"

namespace augur::reasoning {

// The behaviour model itself: one row per window, columns = inputs then output.
Result<Eigen::MatrixXi> BehaviourModel(const Mask& mask, const QualitativeSeries& series);

// One row of the state-transition analysis: p(output | input) with the counts.
struct StateTransition {
  std::vector<int> input_levels;  // in the mask's input numbering order
  int output_level;
  std::int64_t count;        // windows with this input and output state
  std::int64_t input_count;  // windows with this input state
  double probability;        // count / input_count
};

class BehaviourTable {
 public:
  using InputState = std::uint32_t;

  // The counts of every window of `series` (validates the mask against its columns).
  static Result<BehaviourTable> Build(const Mask& mask, const QualitativeSeries& series);

  // Counts the windows ending at the rows appended to `series` since the last
  // Build/Extend. `series` must be the same series, grown only at its end.
  Status Extend(const QualitativeSeries& series);

  // Counts one window read elsewhere: its input state (from InputStateFor) and its
  // output level. For a reader that keeps only the last depth rows of its past, which
  // Extend cannot follow; a table is grown either this way or by Extend, not both.
  Status Count(InputState state, int output);

  // The input state read by the mask when the upper rows are the last depth rows of
  // `past` and the bottom row is `present` (one level per column; the output columns of
  // the present row are not read).
  Result<InputState> InputStateFor(const QualitativeSeries& past, std::span<const int> present) const;

  // Counts per output level 0..n+1 for an input state.
  std::span<const std::uint32_t> OutputCounts(InputState state) const {
    const std::int32_t row = row_of_[state];
    return {row < 0 ? zeros_.data() : counts_.data() + static_cast<std::size_t>(row) * output_radix_,
            static_cast<std::size_t>(output_radix_)};
  }
  std::uint32_t InputCount(InputState state) const {
    const std::int32_t row = row_of_[state];
    return row < 0 ? 0 : input_counts_[static_cast<std::size_t>(row)];
  }
  std::int64_t windows() const { return windows_; }
  int output_radix() const { return output_radix_; }
  std::size_t input_states() const { return row_of_.size(); }
  std::vector<int> DecodeInput(InputState state) const;

  // Every observed (input, output) pair with its conditional probability, ordered by
  // input state then output level.
  std::vector<StateTransition> Transitions() const;

  const Mask& mask() const { return mask_; }

 private:
  BehaviourTable(Mask mask, std::vector<int> input_radix, int output_radix, int series_columns);
  InputState StateEndingAt(const QualitativeSeries& series, int last_row) const;
  void Add(InputState state, std::size_t output);

  Mask mask_;
  std::vector<int> input_radix_;  // per input: levels + 2
  int output_radix_;
  int series_columns_;
  // Rows only for the input states seen, in the order first seen: data visit few of the
  // states a mask can read, and the monitor keeps a table per mask and aircraft.
  std::vector<std::int32_t> row_of_;         // [input state]: its row, −1 when unseen
  std::vector<std::uint32_t> counts_;        // [row][output level]
  std::vector<std::uint32_t> input_counts_;  // [row]
  std::vector<std::uint32_t> zeros_;         // the counts of an unseen state
  std::int64_t windows_ = 0;
  int rows_counted_ = 0;  // rows of the series already seen by Build/Extend
};

}  // namespace augur::reasoning
