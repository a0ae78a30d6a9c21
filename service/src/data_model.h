// A model's data model of collected samples (thesis 5.7): the rows at the model's own
// interval, recoded as the model reads them. Shared by the thesis's consultation and
// Augur's scoring.
//
// Thread safety: pure functions.
#pragma once

#include <optional>
#include <span>
#include <vector>

#include "augur/library/snapshot.h"
#include "augur/reasoning/source_model.h"
#include "augur/service/consultation.h"
#include "augur/service/sensor_noise.h"
#include "augur/service/telemetry.h"
#include "augur/status.h"

namespace augur::service {

struct RowRange {
  int min_rows, max_rows;
};

// The model's data model of the collected samples: its first consecutive rows at its
// own interval (on samples that `noise` shows noisy for the model, each row's measured
// channels the mean of the samples within a quarter interval of it: σ/√(interval/2)
// at 1 Hz, the motion barely smoothed; the nearest sample otherwise, as the library
// was learned; `noise` null: always the nearest) (at least `min_rows`, at most `max_rows`), deviations from their mean
// (thesis 5.7: the post-accident mean), recoded with its landmarks and saturation
// levels. With `scale_excitation` the deviations of the outputs recoded as deviations
// are first scaled to the model's training excitation. None, with the reason in `evidence`, when the samples
// do not give enough rows. `mean`, when given, receives the variables' mean.
Result<std::optional<reasoning::QualitativeSeries>> DataModel(
    const library::LoadedModel& model, std::span<const TelemetrySample> collected, RowRange range, double max_gap_s,
    const NoiseLevels* noise, bool scale_excitation, ModelEvidence& evidence, std::vector<double>* mean_out = nullptr);

}  // namespace augur::service
