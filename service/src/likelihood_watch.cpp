#include "augur/service/likelihood_watch.h"

#include <algorithm>
#include <cmath>

namespace augur::service {

Result<LikelihoodWatch> LikelihoodWatch::Create(const library::LoadedModel& model, const LikelihoodConfig& config) {
  if (config.warmup_rows < 3) return Status::InvalidArgument("the warm-up needs at least 3 rows");
  if (!(config.floor > 0 && config.floor < 1)) return Status::InvalidArgument("floor must be in (0, 1)");
  if (!(config.prior_weight >= 0)) return Status::InvalidArgument("prior_weight must not be negative");
  AUGUR_ASSIGN_OR_RETURN(auto reader, ModelReader::Create(model));
  return LikelihoodWatch(std::move(reader), config);
}

// The warm-up's mean surprise per row over its second half, each row judged as the
// watch judges, by the behaviour of the rows before it: what this feed costs the model
// while healthy. Noisy sensors cost more than the exact normal flight the library
// measured, and measuring against that alone alarmed on the noise in the first hours.
Result<double> LikelihoodWatch::WarmupSurprise(const reasoning::QualitativeSeries& warmup) const {
  const auto& model = reader_.model();
  AUGUR_ASSIGN_OR_RETURN(
      auto masks, TransitionModel::CreateAll(model, reasoning::QualitativeSeries::Empty(model.model.source_model()),
                                             config_.prior_weight, config_.floor, tables_));
  double bits = 0;
  int judged = 0;
  AUGUR_RETURN_IF_ERROR(WalkRows(model.model.source_model(), warmup, depth_,
                                 [&](int r, const reasoning::QualitativeSeries& past, std::span<const int> row) {
                                   const bool second_half = 2 * r >= warmup.rows();
                                   for (auto& t : masks) {
                                     AUGUR_ASSIGN_OR_RETURN(auto state, t.StateFor(past, row));
                                     const int level = row[static_cast<std::size_t>(t.output_column())];
                                     if (second_half) bits -= std::log2(t.Probability(state, level));
                                     AUGUR_RETURN_IF_ERROR(t.Count(state, level));
                                   }
                                   judged += second_half;
                                   return Status::Ok();
                                 }));
  return judged > 0 ? bits / judged : 0.0;
}

Status LikelihoodWatch::Start() {
  mean_ = reader_.MeanOf(warmup_);
  if (config_.excitation_rows > 0)
    for (std::size_t r = 0; r < warmup_.size(); ++r) reader_.ScaleOutputs(warmup_[r], mean_, warmup_factors_[r]);
  const auto& model = reader_.model();
  AUGUR_ASSIGN_OR_RETURN(auto past, reader_.RecodeRows(warmup_, mean_));
  warmup_.clear();
  warmup_factors_.clear();
  tables_ = warmup_noisy_ ? Tables::kSensed : Tables::kExact;
  AUGUR_ASSIGN_OR_RETURN(outputs_,
                         TransitionModel::CreateAll(model, past, config_.prior_weight, config_.floor, tables_));
  double normal_bits = 0;
  for (const auto& t : outputs_) {
    depth_ = std::max(depth_, t.depth());
    normal_bits += t.normal_surprise_bits();
  }
  AUGUR_ASSIGN_OR_RETURN(const double feed_bits, WarmupSurprise(past));
  expected_bits_ = std::max(normal_bits, feed_bits);
  // From here on the tables count each row as it comes, so the past need only hold the
  // rows the deepest mask reads (a nominal flight may last for days).
  const int kept = std::min(depth_, past.rows());
  AUGUR_ASSIGN_OR_RETURN(auto recent, past.Slice(past.rows() - kept, kept));
  past_.emplace(std::move(recent));
  values_.resize(static_cast<std::size_t>(reader_.variables()));
  states_.resize(outputs_.size());
  started_ = true;
  return Status::Ok();
}

Result<std::optional<LikelihoodStep>> LikelihoodWatch::Observe(const GridRow& row) {
  const double factor = config_.excitation_rows > 0 ? excitation_.Observe(row.sample) : 1.0;
  if (!started_) {
    warmup_.push_back(reader_.Values(row.sample));
    warmup_factors_.push_back(factor);
    warmup_noisy_ = row.noisy;
    if (static_cast<int>(warmup_.size()) >= config_.warmup_rows) AUGUR_RETURN_IF_ERROR(Start());
    return std::optional<LikelihoodStep>();
  }
  reader_.Values(row.sample, values_);
  if (config_.excitation_rows > 0) reader_.ScaleOutputs(values_, mean_, factor);
  LikelihoodStep step{row.index, row.time_s, std::vector<int>(values_.size()), {}, {}, 0.0, false};
  AUGUR_RETURN_IF_ERROR(reader_.Recode(values_, mean_, step.levels));
  const std::vector<int>& levels = step.levels;
  if (row.after_gap) unjudged_rows_ = depth_;
  step.surprise_bits.reserve(outputs_.size());
  step.saturation.reserve(outputs_.size());
  double surprise = 0;
  for (std::size_t k = 0; k < outputs_.size(); ++k) {
    const TransitionModel& t = outputs_[k];
    AUGUR_ASSIGN_OR_RETURN(auto state, t.StateFor(*past_, levels));
    states_[k] = state;
    const int level = levels[static_cast<std::size_t>(t.output_column())];
    const double bits = -std::log2(t.Probability(state, level));
    step.surprise_bits.push_back(bits);
    step.saturation.push_back(level == 0 ? -1 : level == t.output_levels() + 1 ? 1 : 0);
    surprise += bits;
  }
  // The window each mask just read, ending at this row, is the one it counts.
  AUGUR_RETURN_IF_ERROR(past_->Roll(levels));
  for (std::size_t k = 0; adapting_ && k < outputs_.size(); ++k)
    AUGUR_RETURN_IF_ERROR(outputs_[k].Count(states_[k], levels[static_cast<std::size_t>(outputs_[k].output_column())]));
  if (unjudged_rows_ > 0) {
    --unjudged_rows_;
    return std::optional<LikelihoodStep>();
  }
  evidence_bits_ = std::max(0.0, evidence_bits_ + surprise - expected_bits_ - config_.drift_bits);
  step.evidence_bits = evidence_bits_;
  step.alarm = evidence_bits_ >= (row.noisy ? config_.noisy_threshold_bits : config_.threshold_bits);
  if (step.alarm) evidence_bits_ = 0;  // the next alarm needs evidence of its own
  return std::optional<LikelihoodStep>(std::move(step));
}

}  // namespace augur::service
