#include "augur/reasoning/behaviour_table.h"

#include <string>

namespace augur::reasoning {
namespace {

// A behaviour table larger than this is a mistake (too many levels or inputs), not a
// model: refuse rather than allocate gigabytes.
constexpr std::uint64_t kMaxTableEntries = std::uint64_t{1} << 26;

Status CheckMaskFits(const Mask& mask, const QualitativeSeries& series) {
  if (mask.columns() != series.columns())
    return Status::InvalidArgument("mask has the wrong shape: " + std::to_string(mask.columns()) +
                                   " columns for a series of " + std::to_string(series.columns()) + " variables");
  return Status::Ok();
}

}  // namespace

Result<Eigen::MatrixXi> BehaviourModel(const Mask& mask, const QualitativeSeries& series) {
  AUGUR_RETURN_IF_ERROR(CheckMaskFits(mask, series));
  const int windows = std::max(0, series.rows() - mask.depth());
  Eigen::MatrixXi out(windows, mask.complexity());
  for (int w = 0; w < windows; ++w) {
    int k = 0;
    for (const auto& cell : mask.inputs()) out(w, k++) = series.at(w + cell.row, cell.column);
    out(w, k) = series.at(w + mask.output().row, mask.output().column);
  }
  return out;
}

BehaviourTable::BehaviourTable(Mask mask, std::vector<int> input_radix, int output_radix, int series_columns)
    : mask_(std::move(mask)),
      input_radix_(std::move(input_radix)),
      output_radix_(output_radix),
      series_columns_(series_columns) {}

Result<BehaviourTable> BehaviourTable::Build(const Mask& mask, const QualitativeSeries& series) {
  AUGUR_RETURN_IF_ERROR(CheckMaskFits(mask, series));
  std::vector<int> radix;
  std::uint64_t states = 1;
  for (const auto& cell : mask.inputs()) {
    radix.push_back(series.levels(cell.column) + 2);
    states *= static_cast<std::uint64_t>(radix.back());
    if (states > kMaxTableEntries)
      return Status::InvalidArgument("behaviour table of mask with " + std::to_string(mask.inputs().size()) +
                                     " inputs is too large (too many levels or inputs)");
  }
  const int output_radix = series.levels(mask.output().column) + 2;
  if (states * static_cast<std::uint64_t>(output_radix) > kMaxTableEntries)
    return Status::InvalidArgument("behaviour table is too large (too many levels or inputs)");
  BehaviourTable table(mask, std::move(radix), output_radix, series.columns());
  table.row_of_.assign(states, -1);
  table.zeros_.assign(static_cast<std::size_t>(output_radix), 0);
  AUGUR_RETURN_IF_ERROR(table.Extend(series));
  return table;
}

BehaviourTable::InputState BehaviourTable::StateEndingAt(const QualitativeSeries& series, int last_row) const {
  const int first = last_row - mask_.depth();
  InputState state = 0;
  for (std::size_t k = 0; k < input_radix_.size(); ++k) {
    const auto& cell = mask_.inputs()[k];
    state = state * static_cast<InputState>(input_radix_[k]) + series.at(first + cell.row, cell.column);
  }
  return state;
}

Status BehaviourTable::Extend(const QualitativeSeries& series) {
  if (series.columns() != series_columns_ || series.rows() < rows_counted_)
    return Status::FailedPrecondition("behaviour table extended with a different series");
  for (int last = std::max(rows_counted_, mask_.depth()); last < series.rows(); ++last) {
    const InputState state = StateEndingAt(series, last);
    const Level out = series.at(last, mask_.output().column);
    Add(state, static_cast<std::size_t>(out));
    ++windows_;
  }
  rows_counted_ = series.rows();
  return Status::Ok();
}

Status BehaviourTable::Count(InputState state, int output) {
  if (state >= row_of_.size() || output < 0 || output >= output_radix_)
    return Status::InvalidArgument("window with input state " + std::to_string(state) + " and output level " +
                                   std::to_string(output) + " is outside the table");
  Add(state, static_cast<std::size_t>(output));
  ++windows_;
  return Status::Ok();
}

void BehaviourTable::Add(InputState state, std::size_t output) {
  std::int32_t& row = row_of_[state];
  if (row < 0) {
    row = static_cast<std::int32_t>(input_counts_.size());
    input_counts_.push_back(0);
    counts_.resize(counts_.size() + static_cast<std::size_t>(output_radix_), 0);
  }
  ++counts_[static_cast<std::size_t>(row) * static_cast<std::size_t>(output_radix_) + output];
  ++input_counts_[static_cast<std::size_t>(row)];
}

Result<BehaviourTable::InputState> BehaviourTable::InputStateFor(const QualitativeSeries& past,
                                                                 std::span<const int> present) const {
  if (past.columns() != series_columns_ || static_cast<int>(present.size()) != series_columns_)
    return Status::InvalidArgument("a forecast row has " + std::to_string(present.size()) + " values, expected " +
                                   std::to_string(series_columns_));
  if (past.rows() < mask_.depth())
    return Status::FailedPrecondition("the past has " + std::to_string(past.rows()) + " rows; the mask needs " +
                                      std::to_string(mask_.depth()));
  const int first = past.rows() - mask_.depth();  // row index of the mask's top row
  InputState state = 0;
  for (std::size_t k = 0; k < input_radix_.size(); ++k) {
    const auto& cell = mask_.inputs()[k];
    int level;
    if (cell.row == mask_.depth()) {
      level = present[cell.column];
      if (level < 0 || level >= input_radix_[k])
        return Status::InvalidArgument("level " + std::to_string(level) + " of column " + std::to_string(cell.column) +
                                       " is outside 0.." + std::to_string(input_radix_[k] - 1));
    } else {
      level = past.at(first + cell.row, cell.column);
    }
    state = state * static_cast<InputState>(input_radix_[k]) + static_cast<InputState>(level);
  }
  return state;
}

std::vector<int> BehaviourTable::DecodeInput(InputState state) const {
  std::vector<int> levels(input_radix_.size());
  for (std::size_t k = input_radix_.size(); k-- > 0;) {
    levels[k] = static_cast<int>(state % static_cast<InputState>(input_radix_[k]));
    state /= static_cast<InputState>(input_radix_[k]);
  }
  return levels;
}

std::vector<StateTransition> BehaviourTable::Transitions() const {
  std::vector<StateTransition> out;
  for (std::size_t s = 0; s < row_of_.size(); ++s) {
    if (row_of_[s] < 0) continue;
    const auto state = static_cast<InputState>(s);
    const auto counts = OutputCounts(state);
    const std::uint32_t seen = InputCount(state);
    for (int o = 0; o < output_radix_; ++o) {
      if (counts[o] == 0) continue;
      out.push_back(
          {DecodeInput(state), o, counts[o], seen, static_cast<double>(counts[o]) / static_cast<double>(seen)});
    }
  }
  return out;
}

}  // namespace augur::reasoning
