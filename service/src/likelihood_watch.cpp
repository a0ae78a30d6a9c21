#include "augur/service/likelihood_watch.h"

#include <algorithm>
#include <cmath>

namespace augur::service {

Result<LikelihoodWatch> LikelihoodWatch::Create(const library::LoadedModel& model, const LikelihoodConfig& config) {
  if (config.warmup_rows < 3) return Status::InvalidArgument("the warm-up needs at least 3 rows");
  if (!(config.floor > 0 && config.floor < 1)) return Status::InvalidArgument("floor must be in (0, 1)");
  if (!(config.prior_weight >= 0)) return Status::InvalidArgument("prior_weight must not be negative");
  auto reader = ModelReader::Create(model);
  if (!reader.ok()) return reader.status();
  return LikelihoodWatch(std::move(reader).value(), config);
}

Status LikelihoodWatch::Start() {
  mean_ = reader_.MeanOf(warmup_);
  const auto& model = reader_.model();
  const auto& source = model.model.source_model();
  auto past = reader_.RecodeRows(warmup_, mean_);
  if (!past.ok()) return past.status();
  past_.emplace(std::move(past).value());
  warmup_.clear();
  expected_bits_ = 0;
  for (const auto& mask : model.model.masks()) {
    auto table = reasoning::BehaviourTable::Build(mask, *past_);
    if (!table.ok()) return table.status();
    depth_ = std::max(depth_, mask.depth());
    OutputTable t{std::move(table).value(), {}, mask.output().column, source.variable(mask.output().column).levels, {}};
    for (const auto& cell : mask.inputs()) t.radix.push_back(source.variable(cell.column).levels + 2);
    const std::string& name = source.variable(t.output_column).name;
    for (const auto& stored : model.stored.masks()) {
      if (stored.output() != name) continue;
      expected_bits_ += stored.mask().entropy_hm();
      std::unordered_map<reasoning::BehaviourTable::InputState, std::vector<double>> counts;
      for (const auto& c : stored.training_counts()) {
        reasoning::BehaviourTable::InputState state = 0;
        for (int k = 0; k < c.input_levels_size(); ++k)
          state = state * static_cast<reasoning::BehaviourTable::InputState>(t.radix[static_cast<std::size_t>(k)]) +
                  c.input_levels(k);
        auto& row = counts[state];
        row.resize(static_cast<std::size_t>(t.output_levels) + 2, 0.0);
        row[c.output_level()] += static_cast<double>(c.count());
      }
      for (auto& [state, row] : counts) {
        double total = 0;
        for (double x : row) total += x;
        for (double& x : row) x /= total;
      }
      t.prior = std::move(counts);
    }
    outputs_.push_back(std::move(t));
  }
  started_ = true;
  return Status::Ok();
}

double LikelihoodWatch::Probability(const OutputTable& t, reasoning::BehaviourTable::InputState state,
                                    int level) const {
  const auto counts = t.table.OutputCounts(state);
  const double seen = t.table.InputCount(state);
  const auto prior = t.prior.find(state);
  const double q = prior != t.prior.end() ? prior->second[static_cast<std::size_t>(level)]
                   : (level >= 1 && level <= t.output_levels) ? 1.0 / t.output_levels
                                                              : 0.0;
  const double w = config_.prior_weight;
  const double p = seen + w > 0 ? (counts[static_cast<std::size_t>(level)] + w * q) / (seen + w) : q;
  return (1.0 - config_.floor) * p + config_.floor / (t.output_levels + 2);
}

Result<std::optional<LikelihoodStep>> LikelihoodWatch::Observe(const GridRow& row) {
  std::vector<double> values = reader_.Values(row.sample);
  if (!started_) {
    warmup_.push_back(std::move(values));
    if (static_cast<int>(warmup_.size()) >= config_.warmup_rows) AUGUR_RETURN_IF_ERROR(Start());
    return std::optional<LikelihoodStep>();
  }
  auto levels = reader_.Recode(values, mean_);
  if (!levels.ok()) return levels.status();
  if (row.after_gap) unjudged_rows_ = depth_;
  LikelihoodStep step{row.index, row.time_s, *levels, {}, {}, 0.0, false};
  double surprise = 0;
  for (const auto& t : outputs_) {
    auto state = t.table.InputStateFor(*past_, *levels);
    if (!state.ok()) return state.status();
    const int level = (*levels)[static_cast<std::size_t>(t.output_column)];
    const double bits = -std::log2(Probability(t, *state, level));
    step.surprise_bits.push_back(bits);
    step.saturation.push_back(level == 0 ? -1 : level == t.output_levels + 1 ? 1 : 0);
    surprise += bits;
  }
  AUGUR_RETURN_IF_ERROR(past_->Append(*levels));
  for (auto& t : outputs_) AUGUR_RETURN_IF_ERROR(t.table.Extend(*past_));
  if (unjudged_rows_ > 0) {
    --unjudged_rows_;
    return std::optional<LikelihoodStep>();
  }
  evidence_bits_ = std::max(0.0, evidence_bits_ + surprise - expected_bits_ - config_.drift_bits);
  step.evidence_bits = evidence_bits_;
  step.alarm = evidence_bits_ >= config_.threshold_bits;
  if (step.alarm) evidence_bits_ = 0;  // the next alarm needs evidence of its own
  return std::optional<LikelihoodStep>(std::move(step));
}

}  // namespace augur::service
