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

#include "augur/library/priority_rules.h"
#include "augur/library/snapshot.h"
#include "augur/service/telemetry.h"
#include "augur/status.h"
#include "augur/wire_names.h"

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
  double stabilisation_s = 600.0;    // thesis 5.6: transients over 600 s after the accident
};

// Augur's scoring: how badly a model explains the post-accident data, in bits per row
// (0: as well as it explains its own normal flight).
//
//   score = mean surprise of the measured output levels − the model's normal surprise
//         + level_weight · Σ_outputs KL(levels seen ‖ levels of the model's normal flight)
//
// The surprise is −log2 p(level | input state) under the masks' training behaviour
// alone (the library's training counts, not adapted to the data, so a wrong model
// cannot learn the data away); the baseline is the same surprise over the model's own
// normal flight (the library's normal counts). The KL is bias-corrected for the rows it
// has ((k − 1) / (2 N ln 2) for k levels seen), so short data are not penalised. Before
// recoding, the outputs are scaled to the model's training excitation (excitation.h).
//
// The model that watched the aircraft when the alarm came is also checked against its
// own operating point before the alarm: if an output's mean moved by more than
// `max_operating_shift` central-level widths, the alarm stands and that model is
// rejected, however well it explains the deviations (a jammed flap leaves B4's
// dynamics, not its trim). Every other model is checked against where its condition
// puts the aircraft: the operating point before the alarm moved by the difference of
// the two models' normal flights (learned from the same trim references); an output
// whose mean since the alarm is more than `max_operating_mismatch` of that model's
// central-level widths from it rules the model out (each accident moves the trim its
// own way: B5 speeds the aircraft up by some 30 central widths of airspeed, B14 slows
// it by 7, an iced wing by 18).
//
// Consultations are sequential: each model is scored on its first rows at its own
// interval (at least `min_rows`, at most past + future rows); the best model is
// recognised early once every model is scored, the best scores at most
// `early_accept_bits` and it leads the runner-up by `decisive_margin_bits` (or, accepted,
// leads every other model tried, the ruled-out one too, by `clear_lead_bits`: noise
// raises the right model's score above the early bar, not its lead), or when
// every model has all its rows (complete) and the best is accepted; with none
// accepted on complete data the condition is unrecognised. The early bar is the
// stricter one because short data let an accident outside the library look like a
// near neighbour in it. An accepted model is also recognised early when it is the only
// one still in question and the watched model's operating point moved by more than
// `max_operating_mismatch`: no other condition of the library puts the aircraft where
// it flies. The condition is unrecognised early when the watched model, ruled out for
// its moved operating point, explains the data better than every model still in
// question by `outside_lead_bits` (the aircraft still flies with its normal dynamics at
// a new trim, which no accident of the library does: each changes the dynamics as
// well), or when no model is in question and the watched one moved by more than
// `max_operating_mismatch`: the change is outside the library. The watched model's
// levels are weighed with `watched_level_weight`, more than the others': putting it
// back calls the alarm false, and a subtle accident (an aft centre of gravity) changes
// how often the levels occur more than how well they are forecast.
struct AugurScoringConfig {
  double floor = 0.01;                  // share of probability spread evenly over all levels
  double level_weight = 5.0;            // how far the levels may stray with the pilot's amplitude and noise
  double watched_level_weight = 20.0;   // the same for the watched model: putting it back calls the alarm false
  double accept_bits = 2.0;             // a model's score at most this is accepted
  double early_accept_bits = 0.5;       // the best model's score that can end a consultation early
  double decisive_margin_bits = 1.5;    // lead over the runner-up that ends a consultation early
  double outside_lead_bits = 1.0;       // the ruled-out watched model's lead that says "unrecognised" early
  double clear_lead_bits = 4.0;         // an accepted model's lead over every other that adopts it early
  int min_rows = 30;                    // rows a model needs before it is scored
  double max_operating_shift = 1.0;     // central-level widths the watched model's trim may move
  double max_operating_mismatch = 3.0;  // central-level widths between another model's trim and the data's
  double stabilisation_s = 180.0;       // after the alarm, before collecting
  double consult_every_s = 60.0;        // between the sequential consultations
  bool scale_excitation = true;         // scale the outputs to the training excitation

  // Its knobs in their ranges (monitor_settings.h), with the errors MonitorConfig::Validate gives.
  Status Validate() const;
};

// The model watching when the alarm came and the mean of every channel over the rows
// it read since it started watching (its warm-up included, the alarm's few rows after
// the accident too, negligible against hours): its operating point. With the means of
// its normal flight (LearnedMeans), where the library has them: the point every other
// model's normal flight is measured from.
struct OperatingPoint {
  std::string model;
  TelemetrySample mean;
  std::vector<std::pair<double TelemetrySample::*, double>> learned_means;
};

// The normal flight's mean of each channel `model` recodes, where the library has it
// (library.proto: Variable.normal_mean).
std::vector<std::pair<double TelemetrySample::*, double>> LearnedMeans(const library::LoadedModel& model);

// The wire's enum, with its names (augur/wire_names.h).
using Verdict = wire_names::Verdict;
const char* VerdictName(Verdict verdict);  // for people: "put aside"

struct OutputEvidence {
  std::string output;
  double saturated_share;               // of the past + future rows in levels 0 and n+1
  std::optional<double> central_share;  // of the rows in the central level
  int guessed_forecasts;
  int error_sum;  // Σ|error| over the future rows
};

struct ModelEvidence {
  std::string model;
  int priority_position;  // 1-based, in the rules' list
  Verdict verdict;
  std::vector<std::string> reasons;
  int alarms = 0;     // future rows on which the alarm fired
  int error_sum = 0;  // Σ|error| over outputs and future rows
  std::vector<OutputEvidence> outputs;
  std::vector<int> alarm_vector;  // per future row, as the thesis prints it
  // Augur mode: the score and its parts, bits per row (lower explains the data better).
  double score_bits = 0;
  double excess_surprise_bits = 0;
  double level_divergence_bits = 0;
  double excitation_factor = 1;  // the outputs' scaling to the training excitation
  int rows = 0;                  // rows of the data model
  bool ruled_out = false;        // out of the question whatever its score: its operating
                                 // point moved, or it did not load
  double operating_shift = 0;    // the watched model: its outputs' largest move since the
                                 // alarm, central-level widths
};

struct ConsultationResult {
  std::vector<ModelEvidence> ranked;  // accepted, put aside, rejected, not tried
  std::optional<std::string> recognised;
  double confidence = 0.0;           // 0..1
  bool complete = true;              // every model judged on all its rows: final
  std::string unrecognised_because;  // final and unrecognised before the data are complete: why
};

// How long the collected samples must span for every model to get its rows at its own
// interval, whatever the phase of its grid: interval · (past + future rows).
double RequiredSpan_s(const library::LibrarySnapshot& library, const ConsultationConfig& config);

Result<ConsultationResult> ConsultThesis(std::span<const TelemetrySample> collected,
                                         const library::LibrarySnapshot& library,
                                         const library::ConsultationContext& context, const ConsultationConfig& config);

// One sequential consultation with Augur's scoring on the samples collected so far.
// `watched`: the model that raised the alarm and its operating point, if known.
Result<ConsultationResult> ConsultAugur(std::span<const TelemetrySample> collected,
                                        const library::LibrarySnapshot& library,
                                        const library::ConsultationContext& context, const ConsultationConfig& config,
                                        const AugurScoringConfig& scoring,
                                        const std::optional<OperatingPoint>& watched = std::nullopt);

// The span the samples must cover for every model to get `rows` rows.
double SpanForRows(const library::LibrarySnapshot& library, int rows);

}  // namespace augur::service
