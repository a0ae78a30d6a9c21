// One mask's state-transition probabilities for the Augur mode: the behaviour table of
// the data seen so far, with the model's training behaviour (the library's training
// counts) as prior knowledge.
//
//   p(o | i) = (1 − floor)·(n(i, o) + w·q(o | i)) / (n(i) + w) + floor / (n + 2)
//
// n(i, o) counts the data's windows, q is the training flight's p(o | i) (uniform over
// the regular levels for an input state training never saw), w the prior's weight in
// windows, and the floor keeps every level possible.
//
// Thread safety: a value owned by one thread.
#pragma once

#include <unordered_map>
#include <vector>

#include "augur/library/library_reader.h"
#include "augur/reasoning/behaviour_table.h"
#include "augur/status.h"

namespace augur::service {

class TransitionModel {
 public:
  // The model's mask for the output in `mask_index` (output-column order), over `data`.
  static Result<TransitionModel> Create(const library::LoadedModel& model, std::size_t mask_index,
                                        const reasoning::QualitativeSeries& data, double prior_weight,
                                        double floor);

  // The input state of a new row after the rows of `past`.
  Result<reasoning::BehaviourTable::InputState> StateFor(const reasoning::QualitativeSeries& past,
                                                         std::span<const int> row) const {
    return table_.InputStateFor(past, row);
  }
  double Probability(reasoning::BehaviourTable::InputState state, int level) const;
  // Counts the windows of rows appended to `data` since the last call.
  Status Extend(const reasoning::QualitativeSeries& data) { return table_.Extend(data); }

  int output_column() const { return output_column_; }
  int output_levels() const { return output_levels_; }
  double training_entropy_bits() const { return training_entropy_bits_; }  // the mask's H_m
  int depth() const { return table_.mask().depth(); }

 private:
  TransitionModel(reasoning::BehaviourTable table, int output_column, int output_levels, double prior_weight,
                  double floor)
      : table_(std::move(table)),
        output_column_(output_column),
        output_levels_(output_levels),
        prior_weight_(prior_weight),
        floor_(floor) {}

  reasoning::BehaviourTable table_;
  int output_column_;
  int output_levels_;
  double prior_weight_;
  double floor_;
  double training_entropy_bits_ = 0.0;
  std::unordered_map<reasoning::BehaviourTable::InputState, std::vector<double>> prior_;
};

}  // namespace augur::service
