#include "augur/service/nominal_watch.h"

#include <algorithm>
#include <cmath>

namespace augur::service {
namespace {

namespace v1 = ::augur::library::v1;

}  // namespace

NominalWatch::NominalWatch(library::LoadedModel model, WatchConfig config,
                           std::vector<double TelemetrySample::*> channels,
                           std::vector<std::optional<reasoning::Recoding>> recodings)
    : model_(std::move(model)),
      config_(config),
      channels_(std::move(channels)),
      recodings_(std::move(recodings)) {
  for (const auto& v : model_.stored.variables())
    deviation_.push_back(v.preprocessing() == v1::PREPROCESSING_DEVIATION);
  mean_.assign(channels_.size(), 0.0);
  for (const auto& mask : model_.model.masks()) depth_ = std::max(depth_, mask.depth());
}

Result<NominalWatch> NominalWatch::Create(const library::LoadedModel& model, const WatchConfig& config) {
  if (config.warmup_rows < 1)
    return Status::InvalidArgument("the warm-up needs at least one row");
  std::vector<double TelemetrySample::*> channels;
  std::vector<std::optional<reasoning::Recoding>> recodings;
  const auto& generative = model.model;
  for (int column = 0; column < generative.source_model().size(); ++column) {
    const auto& v = model.stored.variables(column);
    auto channel = FindChannel(v.telemetry_field());
    if (!channel)
      return Status::InvalidArgument("model '" + model.stored.name() + "': variable '" + v.name() +
                                     "' reads '" + v.telemetry_field() +
                                     "', which telemetry does not carry");
    channels.push_back(*channel);
    if (const auto& recoding = generative.recoding(column)) {
      auto saturated = reasoning::WithSaturationLevels(*recoding, {});
      if (!saturated.ok()) return saturated.status();
      recodings.push_back(*saturated);
    } else {
      recodings.push_back(std::nullopt);
    }
  }
  return NominalWatch(model, config, std::move(channels), std::move(recodings));
}

Result<std::vector<int>> NominalWatch::Recode(const std::vector<double>& values) const {
  std::vector<int> levels(values.size());
  for (std::size_t c = 0; c < values.size(); ++c) {
    const double x = deviation_[c] ? values[c] - mean_[c] : values[c];
    if (recodings_[c]) {
      auto level = recodings_[c]->LevelOf(x);
      if (!level.ok()) return level.status();
      levels[c] = *level;
      continue;
    }
    // A field that holds levels: an integer in 0..n+1 (0 when the publisher has none).
    const int n = model_.model.source_model().variable(static_cast<int>(c)).levels;
    if (x != std::floor(x) || x < 0 || x > n + 1)
      return Status::InvalidArgument("'" + model_.stored.variables(static_cast<int>(c)).telemetry_field() +
                                     "' = " + std::to_string(x) + " is not a level 0.." + std::to_string(n + 1));
    levels[c] = static_cast<int>(x);
  }
  return levels;
}

Status NominalWatch::FinishWarmup() {
  const double rows = static_cast<double>(warmup_.size());
  for (std::size_t c = 0; c < mean_.size(); ++c) {
    if (!deviation_[c]) continue;
    double sum = 0;
    for (const auto& row : warmup_) sum += row[c];
    mean_[c] = sum / rows;
  }
  auto past = reasoning::QualitativeSeries::Empty(model_.model.source_model());
  for (const auto& row : warmup_) {
    auto levels = Recode(row);
    if (!levels.ok()) return levels.status();
    AUGUR_RETURN_IF_ERROR(past.Append(*levels));
  }
  std::vector<reasoning::Mask> masks(model_.model.masks().begin(), model_.model.masks().end());
  auto forecaster = reasoning::Forecaster::Create(model_.model.source_model(), std::move(masks),
                                                  std::move(past), config_.seed);
  if (!forecaster.ok()) return forecaster.status();
  forecaster_.emplace(std::move(forecaster).value());
  warmup_.clear();
  return Status::Ok();
}

Result<std::optional<WatchStep>> NominalWatch::Observe(const GridRow& row) {
  std::vector<double> values;
  values.reserve(channels_.size());
  for (auto channel : channels_) values.push_back(row.sample.*channel);
  if (!forecaster_) {
    warmup_.push_back(std::move(values));
    if (static_cast<int>(warmup_.size()) >= config_.warmup_rows) AUGUR_RETURN_IF_ERROR(FinishWarmup());
    return std::optional<WatchStep>();
  }
  auto levels = Recode(values);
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
