#include "augur/service/transition_model.h"

namespace augur::service {

Result<TransitionModel> TransitionModel::Create(const library::LoadedModel& model, std::size_t mask_index,
                                                const reasoning::QualitativeSeries& data, double prior_weight,
                                                double floor) {
  const auto& masks = model.model.masks();
  if (mask_index >= masks.size()) return Status::InvalidArgument("no mask " + std::to_string(mask_index));
  const reasoning::Mask& mask = masks[mask_index];
  const auto& source = model.model.source_model();
  auto table = reasoning::BehaviourTable::Build(mask, data);
  if (!table.ok()) return table.status();
  const int column = mask.output().column;
  TransitionModel t(std::move(table).value(), column, source.variable(column).levels, prior_weight, floor);
  std::vector<int> radix;
  for (const auto& cell : mask.inputs()) radix.push_back(source.variable(cell.column).levels + 2);
  for (const auto& stored : model.stored.masks()) {
    if (stored.output() != source.variable(column).name) continue;
    t.training_entropy_bits_ = stored.mask().entropy_hm();
    for (const auto& c : stored.training_counts()) {
      reasoning::BehaviourTable::InputState state = 0;
      for (int k = 0; k < c.input_levels_size(); ++k)
        state = state * static_cast<reasoning::BehaviourTable::InputState>(radix[static_cast<std::size_t>(k)]) +
                c.input_levels(k);
      auto& row = t.prior_[state];
      row.resize(static_cast<std::size_t>(t.output_levels_) + 2, 0.0);
      row[c.output_level()] += static_cast<double>(c.count());
    }
  }
  for (auto& [state, row] : t.prior_) {
    double total = 0;
    for (double x : row) total += x;
    for (double& x : row) x /= total;
  }
  return t;
}

double TransitionModel::Probability(reasoning::BehaviourTable::InputState state, int level) const {
  const auto counts = table_.OutputCounts(state);
  const double seen = table_.InputCount(state);
  const auto prior = prior_.find(state);
  const double q = prior != prior_.end() ? prior->second[static_cast<std::size_t>(level)]
                   : (level >= 1 && level <= output_levels_) ? 1.0 / output_levels_
                                                             : 0.0;
  const double w = prior_weight_;
  const double p = seen + w > 0 ? (counts[static_cast<std::size_t>(level)] + w * q) / (seen + w) : q;
  return (1.0 - floor_) * p + floor_ / (output_levels_ + 2);
}

}  // namespace augur::service
