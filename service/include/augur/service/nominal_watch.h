// Watching one aircraft with one generative model (DESIGN §5 step 1, thesis 5.6): the
// rows at the model's interval are turned into the model's variables (each reads its
// telemetry field), deviations from the mean of the normal flight, recoded with the
// model's landmarks plus the saturation levels; each output is forecast one step ahead
// with the flight's own past (`ennustus`) and the errors go through the alarm filter.
//
// The first `warmup_rows` rows only build the past and the normal mean (thesis: the
// mean of the rows before the accident, and a past of 990 rows); forecasting starts
// after them. After a gap in the rows the masks' windows would straddle it, so the next
// `depth` rows are appended without being judged.
//
// Thread safety: a value owned by one thread.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "augur/library/snapshot.h"
#include "augur/reasoning/alarm_filter.h"
#include "augur/reasoning/forecaster.h"
#include "augur/service/grid_resampler.h"
#include "augur/service/model_reader.h"
#include "augur/status.h"

namespace augur::service {

struct WatchConfig {
  int warmup_rows = 990;   // thesis 5.6: past = the first 990 rows
  std::uint64_t seed = 1;  // invented states
};

struct WatchStep {
  std::int64_t row_index;  // of the model's grid
  double time_s;
  std::vector<int> levels;           // the recoded row, one level per variable
  reasoning::EnnustusStep forecast;  // forecasts, error = forecast − measured, saturation
  reasoning::AlarmSample alarm;
};

class NominalWatch {
 public:
  static Result<NominalWatch> Create(const library::LoadedModel& model, const WatchConfig& config);
  // `model` must outlive the watch (ModelReader).
  static Result<NominalWatch> Create(const library::LoadedModel&& model, const WatchConfig& config) = delete;

  // One row at the model's interval. Nothing while warming up or right after a gap.
  Result<std::optional<WatchStep>> Observe(const GridRow& row);

  bool warming_up() const { return !forecaster_.has_value(); }
  const library::LoadedModel& model() const { return reader_.model(); }
  // Per variable: the mean removed (0 for variables without deviation).
  const std::vector<double>& normal_mean() const { return mean_; }

 private:
  NominalWatch(ModelReader reader, WatchConfig config);
  Status FinishWarmup();

  ModelReader reader_;
  WatchConfig config_;
  std::vector<std::vector<double>> warmup_;  // raw rows
  std::vector<double> mean_;
  std::optional<reasoning::Forecaster> forecaster_;
  reasoning::AlarmFilter filter_;
  int unjudged_rows_ = 0;  // rows still to append without judging, after a gap
  int depth_ = 0;
};

}  // namespace augur::service
