// The rows a watch reads, at its model's interval: in Augur mode the mean of each
// interval's samples when the feed is noisy for the model (sensor_noise.h), the
// nearest sample when it is not (the data the library was learned from); in thesis
// mode always the nearest sample (thesis 5.6 samples every sint seconds). The monitor
// and augur-eval's detection read through it, so both see the same rows.
//
// Thread safety: a value owned by one thread.
#pragma once

#include <vector>

#include "augur/library/snapshot.h"
#include "augur/service/grid_resampler.h"
#include "augur/service/sensor_noise.h"
#include "augur/status.h"
#include "augur/wire_names.h"

namespace augur::service {

class WatchRows {
 public:
  // `model` must outlive the rows. `max_gap_s`: samples further apart break the rows
  // (at least the model's interval).
  static Result<WatchRows> Create(const library::LoadedModel& model, double max_gap_s, wire_names::DecisionMode mode);
  static Result<WatchRows> Create(const library::LoadedModel&& model, double, wire_names::DecisionMode) = delete;

  // The rows completed by this sample (GridResampler::Push).
  std::vector<GridRow> Push(const TelemetrySample& sample);
  void Restart() { resampler_.Restart(); }

  double max_gap_s() const { return resampler_.max_gap_s(); }
  bool noisy() const { return noisy_; }

 private:
  WatchRows(const library::LoadedModel& model, GridResampler resampler, bool averages)
      : model_(&model), resampler_(std::move(resampler)), noise_(NoiseChannels({&model, 1})), averages_(averages) {}

  const library::LoadedModel* model_;
  GridResampler resampler_;
  NoiseMeter noise_;
  bool averages_;  // Augur mode: the means when noisy
  bool noisy_ = false;
};

}  // namespace augur::service
