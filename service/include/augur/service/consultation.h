// Library consultation (DESIGN §5 step 5, thesis 5.7): every library model, in the
// order the priority rules give, is tried on the data collected after the accident and
// judged; the hypotheses are ranked with the evidence behind each rank.
//
// Thesis mode follows 5.7 literally. Each model reads the collected samples at its own
// interval; the first past_rows + future_rows rows are its data model: deviations from
// their mean, recoded with the model's landmarks plus saturation levels; `ennustus`
// forecasts the future rows from the past ones; the errors go through the alarm
// filter. A model is rejected when its recoding saturates or an output is
// overdimensioned (the central level holds too much of the data, 5.7's "non-varying"
// variables); otherwise it is accepted when the alarm fires on at most
// `max_alarms_accepted` of the future rows and put aside (worth trying again) up to
// `max_alarms_put_aside`. The best accepted model - fewest alarms, then smallest error
// - is the recognised condition; with none accepted the condition is unrecognised.
//
// Thread safety: pure functions.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "augur/library/library_reader.h"
#include "augur/library/priority_rules.h"
#include "augur/service/telemetry.h"
#include "augur/status.h"

namespace augur::service {

struct ConsultationConfig {
  int past_rows = 200;               // thesis 5.7: "a minimum data model size of 200"
  int future_rows = 10;              // "a continuous forecasting process over 10 steps"
  double max_saturated_share = 0.0;  // any saturation rejects (5.7: fmb5 on B13 data)
  double max_central_share = 0.5;    // above it an output is overdimensioned (5.7: 62-77 %)
  int max_alarms_accepted = 2;       // fmb747 on its own data: 2 alarms of 10
  int max_alarms_put_aside = 4;      // fmb5 on B14 data: 3 alarms, put aside
  double max_gap_s = 6.0;            // samples further apart break a model's rows
  std::uint64_t seed = 1;            // invented states
};

// Augur's scoring: how well a model explains the post-accident data, in bits per row.
//   score = (mean surprise of the measured output levels − the masks' training H_m)
//         + level_weight · Σ_outputs KL(levels seen ‖ levels of the model's normal flight)
// The surprise uses each mask's behaviour on the data so far with the model's training
// behaviour as prior (TransitionModel), so a short data model is judged by what the
// model learned, not only by what it has seen. The best model is recognised when its
// score is at most `accept_bits`; otherwise the condition is unrecognised.
//
// Measured with augur-eval (library learned with seed 555, flights 1-100): the right
// model on top in 100 % of B747, B5, B13 flights and 99 % of B14 flights at the
// library's excitation. Not yet: other pilot-input amplitudes (0.67x, 1.5x break the
// level distributions) and accidents outside the library (mostly named B4).
struct AugurScoringConfig {
  double prior_weight = 20.0;
  double floor = 0.01;
  double level_weight = 20.0;   // B5 and B13 forecast each other's data; their levels differ
  double entropy_weight = 1.0;  // how much of the training H_m is subtracted (0: raw surprise)
  double accept_bits = 5.0;
};

enum class Verdict { kAccepted, kPutAside, kRejected, kNotTried };
const char* VerdictName(Verdict verdict);

struct OutputEvidence {
  std::string output;
  double saturated_share;              // of the past + future rows in levels 0 and n+1
  std::optional<double> central_share; // of the rows in the central level
  int guessed_forecasts;
  int error_sum;                       // Σ|error| over the future rows
};

struct ModelEvidence {
  std::string model;
  int priority_position;               // 1-based, in the rules' list
  Verdict verdict;
  std::vector<std::string> reasons;
  int alarms = 0;                      // future rows on which the alarm fired
  int error_sum = 0;                   // Σ|error| over outputs and future rows
  std::vector<OutputEvidence> outputs;
  std::vector<int> alarm_vector;       // per future row, as the thesis prints it
  // Augur mode: the score and its parts, bits per row (lower explains the data better).
  double score_bits = 0;
  double excess_surprise_bits = 0;
  double level_divergence_bits = 0;
  double excitation_factor = 1;        // the outputs' scaling to the training excitation
};

struct ConsultationResult {
  std::vector<ModelEvidence> ranked;   // accepted, put aside, rejected, not tried
  std::optional<std::string> recognised;
  double confidence = 0.0;             // 0..1
};

// How long the collected samples must span for every model to get its rows at its own
// interval, whatever the phase of its grid: interval · (past + future rows).
double RequiredSpan_s(const library::LibrarySnapshot& library, const ConsultationConfig& config);

Result<ConsultationResult> ConsultThesis(std::span<const TelemetrySample> collected,
                                         const library::LibrarySnapshot& library,
                                         const library::ConsultationContext& context,
                                         const ConsultationConfig& config);

// The same consultation with Augur's scoring over the same rows (past + future rows of
// each model at its own interval).
Result<ConsultationResult> ConsultAugur(std::span<const TelemetrySample> collected,
                                        const library::LibrarySnapshot& library,
                                        const library::ConsultationContext& context,
                                        const ConsultationConfig& config, const AugurScoringConfig& scoring);

}  // namespace augur::service
