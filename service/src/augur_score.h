// Augur's score of one model on collected samples (consultation.h: AugurScoringConfig
// says what the score is and why). The sequential decision over the scores is
// ConsultAugur's.
//
// Thread safety: pure functions.
#pragma once

#include <optional>
#include <span>

#include "augur/library/snapshot.h"
#include "augur/service/consultation.h"
#include "augur/service/sensor_noise.h"
#include "augur/service/telemetry.h"
#include "augur/status.h"

namespace augur::service {

// The model's evidence: its score and parts, verdict and reasons; not tried when the
// samples hold fewer than scoring.min_rows of its rows. `noise`: the samples' sensor
// noise (NoiseOf), which decides how the rows are read (DataModel).
Result<ModelEvidence> ScoreModel(const library::LoadedModel& model, std::span<const TelemetrySample> collected,
                                 const ConsultationConfig& config, const AugurScoringConfig& scoring,
                                 const std::optional<OperatingPoint>& watched, const NoiseLevels& noise);

}  // namespace augur::service
