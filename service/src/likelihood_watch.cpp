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
  auto past = reader_.RecodeRows(warmup_, mean_);
  if (!past.ok()) return past.status();
  past_.emplace(std::move(past).value());
  warmup_.clear();
  expected_bits_ = 0;
  for (std::size_t i = 0; i < model.model.masks().size(); ++i) {
    auto t = TransitionModel::Create(model, i, *past_, config_.prior_weight, config_.floor);
    if (!t.ok()) return t.status();
    depth_ = std::max(depth_, t->depth());
    expected_bits_ += t->training_entropy_bits();
    outputs_.push_back(std::move(t).value());
  }
  started_ = true;
  return Status::Ok();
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
    auto state = t.StateFor(*past_, *levels);
    if (!state.ok()) return state.status();
    const int level = (*levels)[static_cast<std::size_t>(t.output_column())];
    const double bits = -std::log2(t.Probability(*state, level));
    step.surprise_bits.push_back(bits);
    step.saturation.push_back(level == 0 ? -1 : level == t.output_levels() + 1 ? 1 : 0);
    surprise += bits;
  }
  AUGUR_RETURN_IF_ERROR(past_->Append(*levels));
  for (auto& t : outputs_) AUGUR_RETURN_IF_ERROR(t.Extend(*past_));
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
