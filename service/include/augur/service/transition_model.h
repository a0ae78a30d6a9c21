// One mask's state-transition probabilities for the Augur mode: the behaviour table of
// the data seen so far, with the model's training behaviour (the library's training
// counts) as prior knowledge.
//
//   p(o | i) = (1 − floor)·(n(i, o) + w·q(o | i)) / (n(i) + w) + floor / (n + 2)
//
// n(i, o) counts the data's windows, q is the training flight's p(o | i) (uniform over
// the regular levels for an input state training never saw), w the prior's weight in
// windows, and the floor keeps every level possible. The training and normal flights'
// tables are the exact ones, or the sensed ones (the same flights as noisy instruments
// report them, idl/library.proto) for a watch on a noisy feed.
//
// Thread safety: a value owned by one thread.
#pragma once

#include <cstdint>
#include <vector>

#include "augur/library/snapshot.h"
#include "augur/reasoning/behaviour_table.h"
#include "augur/status.h"

namespace augur::service {

// Which of a model's tables of the training and normal flights a TransitionModel reads.
enum class Tables {
  kExact,
  kSensed,  // the sensed ones where the model has them, else the exact ones
};

class TransitionModel {
 public:
  // The model's mask for the output in `mask_index` (output-column order), over `data`.
  static Result<TransitionModel> Create(const library::LoadedModel& model, std::size_t mask_index,
                                        const reasoning::QualitativeSeries& data, double prior_weight, double floor,
                                        Tables tables = Tables::kExact);
  // Every mask of the model, in output-column order.
  static Result<std::vector<TransitionModel>> CreateAll(const library::LoadedModel& model,
                                                        const reasoning::QualitativeSeries& data, double prior_weight,
                                                        double floor, Tables tables = Tables::kExact);
  // Whether `model` has sensed tables.
  static bool HasSensedTables(const library::LoadedModel& model);

  // The input state of a new row after the rows of `past`.
  Result<reasoning::BehaviourTable::InputState> StateFor(const reasoning::QualitativeSeries& past,
                                                         std::span<const int> row) const {
    return table_.InputStateFor(past, row);
  }
  double Probability(reasoning::BehaviourTable::InputState state, int level) const;
  // Counts the windows of rows appended to `data` since the last call.
  Status Extend(const reasoning::QualitativeSeries& data) { return table_.Extend(data); }
  // Counts one window, its input state from StateFor and its output level: for a caller
  // that keeps only the rows the mask reads (not both this and Extend).
  Status Count(reasoning::BehaviourTable::InputState state, int level) { return table_.Count(state, level); }

  int output_column() const { return output_column_; }
  int output_levels() const { return output_levels_; }
  double training_entropy_bits() const { return training_entropy_bits_; }  // the mask's H_m
  // p(o | i) from training alone, as if no data had been counted.
  double PriorProbability(reasoning::BehaviourTable::InputState state, int level) const;
  // Mean −log2 PriorProbability over the model's normal flight (the library's normal
  // counts, exact or sensed as the tables read; H_m without them): what a fitting
  // model's data cost per row.
  double normal_surprise_bits() const { return normal_surprise_bits_; }
  int depth() const { return table_.mask().depth(); }

 private:
  TransitionModel(reasoning::BehaviourTable table, int output_column, int output_levels, double prior_weight,
                  double floor)
      : table_(std::move(table)),
        output_column_(output_column),
        output_levels_(output_levels),
        prior_weight_(prior_weight),
        floor_(floor) {}

  double TrainingPrior(reasoning::BehaviourTable::InputState state, int level) const;  // q(o | i)

  reasoning::BehaviourTable table_;
  int output_column_;
  int output_levels_;
  double prior_weight_;
  double floor_;
  double training_entropy_bits_ = 0.0;
  double normal_surprise_bits_ = 0.0;
  // q(o | i) of the input states training saw, flat: the row of state i starts at
  // prior_[prior_row_[i] · (n + 2)]; prior_row_[i] < 0 for a state training never saw.
  // Indexed rather than hashed: one lookup per output and row of a watch.
  std::vector<std::int32_t> prior_row_;  // per input state of the table
  std::vector<double> prior_;
};

// The rows of `series` (of `source`'s variables) in order, as a watch reads them:
// `judge(r, past, row)` for each row r after the `depth` rows every mask reads, `past`
// holding the rows before it.
template <class Judge>
Status WalkRows(const reasoning::SourceModel& source, const reasoning::QualitativeSeries& series, int depth,
                Judge judge) {
  auto past = reasoning::QualitativeSeries::Empty(source);
  std::vector<int> row(static_cast<std::size_t>(series.columns()));
  for (int r = 0; r < series.rows(); ++r) {
    for (int c = 0; c < series.columns(); ++c) row[static_cast<std::size_t>(c)] = series.at(r, c);
    if (past.rows() >= depth) AUGUR_RETURN_IF_ERROR(judge(r, past, row));
    AUGUR_RETURN_IF_ERROR(past.Append(row));
  }
  return Status::Ok();
}

}  // namespace augur::service
