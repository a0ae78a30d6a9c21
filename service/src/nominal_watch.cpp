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
  auto reader = ModelReader::Create(model);
  if (!reader.ok()) return reader.status();
  return NominalWatch(std::move(reader).value(), config);
}

Status NominalWatch::FinishWarmup() {
  mean_ = reader_.MeanOf(warmup_);
  const auto& generative = reader_.model().model;
  auto past = reader_.RecodeRows(warmup_, mean_);
  if (!past.ok()) return past.status();
  std::vector<reasoning::Mask> masks(generative.masks().begin(), generative.masks().end());
  auto forecaster = reasoning::Forecaster::Create(generative.source_model(), std::move(masks),
                                                  std::move(past).value(), config_.seed);
  if (!forecaster.ok()) return forecaster.status();
  forecaster_.emplace(std::move(forecaster).value());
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
  auto levels = reader_.Recode(values, mean_);
  if (!levels.ok()) return levels.status();
  if (row.after_gap) unjudged_rows_ = depth_;
  auto forecast = forecaster_->Ennustus(*levels);
  if (!forecast.ok()) return forecast.status();
  if (unjudged_rows_ > 0) {
    --unjudged_rows_;
    return std::optional<WatchStep>();
  }
  auto alarm = filter_.Push(forecast->error, forecast->saturation);
  if (!alarm.ok()) return alarm.status();
  return std::optional<WatchStep>(WatchStep{row.index, row.time_s, std::move(levels).value(),
                                            std::move(forecast).value(), *alarm});
}

}  // namespace augur::service
