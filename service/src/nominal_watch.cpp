#include "augur/service/nominal_watch.h"

#include <algorithm>
#include <cmath>

namespace augur::service {

NominalWatch::NominalWatch(ModelReader reader, WatchConfig config)
    : reader_(std::move(reader)), config_(config), mean_(static_cast<std::size_t>(reader_.variables()), 0.0) {
  for (const auto& mask : reader_.model().model.masks()) depth_ = std::max(depth_, mask.depth());
}

Result<NominalWatch> NominalWatch::Create(const library::LoadedModel& model, const WatchConfig& config) {
  if (config.warmup_rows < 1) return Status::InvalidArgument("the warm-up needs at least one row");
  AUGUR_ASSIGN_OR_RETURN(auto reader, ModelReader::Create(model));
  return NominalWatch(std::move(reader), config);
}

Status NominalWatch::FinishWarmup() {
  mean_ = reader_.MeanOf(warmup_);
  const auto& generative = reader_.model().model;
  AUGUR_ASSIGN_OR_RETURN(auto past, reader_.RecodeRows(warmup_, mean_));
  std::vector<reasoning::Mask> masks(generative.masks().begin(), generative.masks().end());
  AUGUR_ASSIGN_OR_RETURN(auto forecaster, reasoning::Forecaster::Create(generative.source_model(), std::move(masks),
                                                                        std::move(past), config_.seed));
  forecaster_.emplace(std::move(forecaster));
  warmup_.clear();
  return Status::Ok();
}

Result<std::optional<WatchStep>> NominalWatch::Observe(const GridRow& row) {
  std::vector<double> values = reader_.Values(row.sample);
  if (!forecaster_) {
    warmup_.push_back(std::move(values));
    if (static_cast<int>(warmup_.size()) >= config_.warmup_rows) AUGUR_RETURN_IF_ERROR(FinishWarmup());
    return std::optional<WatchStep>();
  }
  AUGUR_ASSIGN_OR_RETURN(auto levels, reader_.Recode(values, mean_));
  if (row.after_gap) unjudged_rows_ = depth_;
  AUGUR_ASSIGN_OR_RETURN(auto forecast, forecaster_->Ennustus(levels));
  if (unjudged_rows_ > 0) {
    --unjudged_rows_;
    return std::optional<WatchStep>();
  }
  AUGUR_ASSIGN_OR_RETURN(auto alarm, filter_.Push(forecast.error, forecast.saturation));
  return std::optional<WatchStep>(WatchStep{row.index, row.time_s, std::move(levels), std::move(forecast), alarm});
}

}  // namespace augur::service
