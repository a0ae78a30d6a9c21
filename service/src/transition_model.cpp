#include "augur/service/transition_model.h"

#include <algorithm>
#include <cmath>
#include <span>

namespace augur::service {

Result<std::vector<TransitionModel>> TransitionModel::CreateAll(const library::LoadedModel& model,
                                                                const reasoning::QualitativeSeries& data,
                                                                double prior_weight, double floor, Tables tables) {
  std::vector<TransitionModel> masks;
  for (std::size_t i = 0; i < model.model.masks().size(); ++i) {
    AUGUR_ASSIGN_OR_RETURN(auto t, Create(model, i, data, prior_weight, floor, tables));
    masks.push_back(std::move(t));
  }
  return masks;
}

Result<TransitionModel> TransitionModel::Create(const library::LoadedModel& model, std::size_t mask_index,
                                                const reasoning::QualitativeSeries& data, double prior_weight,
                                                double floor, Tables tables) {
  const auto& masks = model.model.masks();
  if (mask_index >= masks.size()) return Status::InvalidArgument("no mask " + std::to_string(mask_index));
  const reasoning::Mask& mask = masks[mask_index];
  const auto& source = model.model.source_model();
  AUGUR_ASSIGN_OR_RETURN(auto table, reasoning::BehaviourTable::Build(mask, data));
  const int column = mask.output().column;
  TransitionModel t(std::move(table), column, source.variable(column).levels, prior_weight, floor);
  std::vector<int> radix;
  for (const auto& cell : mask.inputs()) radix.push_back(source.variable(cell.column).levels + 2);
  const auto row_size = static_cast<std::size_t>(t.output_levels_) + 2;
  const auto state_of = [&](const library::v1::BehaviourCount& c) {
    reasoning::BehaviourTable::InputState state = 0;
    for (int k = 0; k < c.input_levels_size(); ++k)
      state = state * static_cast<reasoning::BehaviourTable::InputState>(radix[static_cast<std::size_t>(k)]) +
              c.input_levels(k);
    return state;
  };
  const bool sensed = tables == Tables::kSensed && HasSensedTables(model);
  t.prior_row_.assign(t.table_.input_states(), -1);
  for (const auto& stored : model.stored.masks()) {
    if (stored.output() != source.variable(column).name) continue;
    t.training_entropy_bits_ = stored.mask().entropy_hm();
    for (const auto& c : sensed ? stored.sensed_training_counts() : stored.training_counts()) {
      const auto state = state_of(c);
      if (state >= t.prior_row_.size()) continue;  // no row of the data can read it
      auto& slot = t.prior_row_[state];
      if (slot < 0) {
        slot = static_cast<std::int32_t>(t.prior_.size() / row_size);
        t.prior_.resize(t.prior_.size() + row_size, 0.0);
      }
      t.prior_[static_cast<std::size_t>(slot) * row_size + c.output_level()] += static_cast<double>(c.count());
    }
  }
  for (std::size_t first = 0; first < t.prior_.size(); first += row_size) {
    const auto row = std::span<double>(t.prior_).subspan(first, row_size);
    double total = 0;
    for (double x : row) total += x;
    for (double& x : row) x /= total;
  }
  // The model's own normal flight under the training behaviour alone: the surprise a
  // fitting model shows per row, the baseline a consultation measures data against.
  double bits = 0, windows = 0;
  for (const auto& stored : model.stored.masks()) {
    if (stored.output() != source.variable(column).name) continue;
    for (const auto& c : sensed ? stored.sensed_normal_counts() : stored.normal_counts()) {
      const auto state = state_of(c);
      if (state >= t.prior_row_.size()) continue;
      bits -= static_cast<double>(c.count()) * std::log2(t.PriorProbability(state, static_cast<int>(c.output_level())));
      windows += static_cast<double>(c.count());
    }
  }
  t.normal_surprise_bits_ = windows > 0 ? bits / windows : t.training_entropy_bits_;
  return t;
}

bool TransitionModel::HasSensedTables(const library::LoadedModel& model) {
  const auto& masks = model.stored.masks();
  return !masks.empty() && std::all_of(masks.begin(), masks.end(), [](const library::v1::OutputMasks& m) {
    return !m.sensed_training_counts().empty() && !m.sensed_normal_counts().empty();
  });
}

double TransitionModel::TrainingPrior(reasoning::BehaviourTable::InputState state, int level) const {
  const std::int32_t row = prior_row_[state];
  if (row < 0) return level >= 1 && level <= output_levels_ ? 1.0 / output_levels_ : 0.0;
  return prior_[static_cast<std::size_t>(row) * (static_cast<std::size_t>(output_levels_) + 2) +
                static_cast<std::size_t>(level)];
}

double TransitionModel::PriorProbability(reasoning::BehaviourTable::InputState state, int level) const {
  const double q = TrainingPrior(state, level);
  return (1.0 - floor_) * q + floor_ / (output_levels_ + 2);
}

double TransitionModel::Probability(reasoning::BehaviourTable::InputState state, int level) const {
  const auto counts = table_.OutputCounts(state);
  const double seen = table_.InputCount(state);
  const double q = TrainingPrior(state, level);
  const double w = prior_weight_;
  const double p = seen + w > 0 ? (counts[static_cast<std::size_t>(level)] + w * q) / (seen + w) : q;
  return (1.0 - floor_) * p + floor_ / (output_levels_ + 2);
}

}  // namespace augur::service
