#include "augur/service/detector.h"

namespace augur::service {

const char* DecisionModeName(DecisionMode mode) { return wire_names::Name(mode).data(); }

Result<Detector> Detector::Create(const library::LoadedModel& model, const DetectorConfig& config) {
  Detector d;
  if (config.mode == DecisionMode::kThesis) {
    AUGUR_ASSIGN_OR_RETURN(auto watch, NominalWatch::Create(model, config.thesis));
    d.thesis_.emplace(std::move(watch));
  } else {
    AUGUR_ASSIGN_OR_RETURN(auto watch, LikelihoodWatch::Create(model, config.augur));
    d.augur_.emplace(std::move(watch));
  }
  return d;
}

Result<std::optional<Judgement>> Detector::Observe(const GridRow& row) {
  if (thesis_) {
    AUGUR_ASSIGN_OR_RETURN(auto step, thesis_->Observe(row));
    if (!step) return std::optional<Judgement>();
    WatchStep& s = *step;  // ours to take apart: the judgement moves its evidence
    Judgement j{s.time_s,
                s.alarm.alarm(),
                std::move(s.levels),
                std::move(s.forecast.saturation),
                std::move(s.forecast.error),
                {},
                {},
                s.alarm.moving_average,
                s.alarm.saturation_alarm && !s.alarm.forecast_alarm};
    j.guessed.reserve(s.forecast.forecasts.size());
    for (const auto& f : s.forecast.forecasts) j.guessed.push_back(f.guessed);
    return std::optional<Judgement>(std::move(j));
  }
  AUGUR_ASSIGN_OR_RETURN(auto step, augur_->Observe(row));
  if (!step) return std::optional<Judgement>();
  LikelihoodStep& s = *step;  // ours to take apart: the judgement moves its evidence
  return std::optional<Judgement>(Judgement{s.time_s,
                                            s.alarm,
                                            std::move(s.levels),
                                            std::move(s.saturation),
                                            {},
                                            {},
                                            std::move(s.surprise_bits),
                                            s.evidence_bits,
                                            false});
}

}  // namespace augur::service
