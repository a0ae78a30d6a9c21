// The Augur mode's detector: how surprising each row is to the model, accumulated so
// that only evidence that persists raises the alarm.
//
// For each output the probability of the measured level comes from the mask's
// behaviour on the flight so far with the model's training behaviour as prior
// knowledge (TransitionModel). The row's surprise is Σ_outputs −log2 p(measured); minus what
// a fitting model is expected to show (its surprise on its own normal flight) and a drift, it feeds a
// one-sided CUSUM: S = max(0, S + surprise − expected − drift), alarm when S exceeds the
// threshold (noisy_threshold_bits on rows read as noisy). The expected surprise is the
// higher of the model's on its normal flight and the feed's own over the second half of
// the warm-up (each row judged by the rows before it): noisy sensors cost more than the
// exact flight the library measured. A watch whose warm-up ended on rows read as noisy
// takes its prior and its normal flight from the model's sensed tables (the training and
// normal flights as noisy instruments report them, idl/library.proto), where it has
// them: with the exact ones the noise itself surprised it into false alarms. An accident
// that saturates the recoding alarms on its first row; the isolated surprises of a
// normal flight are absorbed by the drift.
//
// Thread safety: a value owned by one thread.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "augur/library/snapshot.h"
#include "augur/reasoning/behaviour_table.h"
#include "augur/service/excitation.h"
#include "augur/service/grid_resampler.h"
#include "augur/service/model_reader.h"
#include "augur/service/transition_model.h"
#include "augur/status.h"

namespace augur::service {

// The defaults were chosen with augur-eval over 100 seeds per case (library learned
// from the plant with seed 555): 0.06 false alarm episodes per hour over 120 h of
// normal flight (0.07 over 300 h with the excitation scaling of 50 rows, which takes
// augur-eval campaign's flights, whose pilot changes amplitude, from 0.22 to 0.08 an
// hour with typical sensors, tune seeds 1-40); B747, B5, B13 detected a median of 1 row
// (6 s) after the accident, B14 2 rows, none later than 4 rows. The expected surprise is the model's own on its
// normal flight (the library's normal counts), not the training H_m: a model whose
// normal flight costs more than H_m (B5, adopted after its accident) raised 1.8 alarm
// episodes an hour against H_m with drift 3.5, and 0.46 now.
struct LikelihoodConfig {
  int warmup_rows = 200;         // the flight's own past before judging starts
  double prior_weight = 20.0;    // pseudo-windows of training behaviour per input state
  double floor = 0.01;           // share of probability spread evenly over all levels
  double drift_bits = 2.0;       // per row, beyond the expected surprise
  double threshold_bits = 20.0;  // accumulated surprise that raises the alarm
  // The same on rows read as noisy (GridRow::noisy): the noise's surprise comes in
  // bursts the exact flights never show. Judged by the exact tables, a threshold of 20
  // gave 0.10 false alarm episodes an hour with typical sensors, 26 gave 0.028; by the
  // sensed tables 18 gives 0.088, 22 0.035, 26 0.004 (augur-eval campaign, tune seeds
  // 1-100; B14's median delay 18, 22, 23 s).
  double noisy_threshold_bits = 26.0;
  // Rows over which the pilot's input excitation is measured to scale the outputs to
  // the training excitation (excitation.h); 0: unscaled.
  int excitation_rows = 50;
};

struct LikelihoodStep {
  std::int64_t row_index;
  double time_s;
  std::vector<int> levels;            // the recoded row
  std::vector<double> surprise_bits;  // per output
  std::vector<int> saturation;        // −1 / 0 / +1 per output
  double evidence_bits;               // the CUSUM after this row
  bool alarm;                         // evidence_bits >= threshold (then it restarts)
};

class LikelihoodWatch {
 public:
  static Result<LikelihoodWatch> Create(const library::LoadedModel& model, const LikelihoodConfig& config);
  // `model` must outlive the watch (ModelReader).
  static Result<LikelihoodWatch> Create(const library::LoadedModel&& model, const LikelihoodConfig& config) = delete;

  // One row at the model's interval; nothing while warming up or right after a gap.
  Result<std::optional<LikelihoodStep>> Observe(const GridRow& row);

  bool warming_up() const { return !started_; }
  // Whether the rows judged are also counted into the flight's behaviour (the default).
  // After an alarm the watch judges on without learning, so an accident's behaviour
  // never becomes its normal and a false alarm shows as rows without surprise.
  void set_adapting(bool adapting) { adapting_ = adapting; }
  double expected_bits() const { return expected_bits_; }
  // The tables it judges by, chosen when the warm-up ends.
  Tables tables() const { return tables_; }

 private:
  LikelihoodWatch(ModelReader reader, LikelihoodConfig config)
      : reader_(std::move(reader)), config_(config), excitation_(reader_.model().stored, config.excitation_rows) {}
  Status Start();
  Result<double> WarmupSurprise(const reasoning::QualitativeSeries& warmup) const;

  ModelReader reader_;
  LikelihoodConfig config_;
  ExcitationTracker excitation_;
  std::vector<std::vector<double>> warmup_;
  std::vector<double> warmup_factors_;  // the excitation factor at each warm-up row
  std::vector<double> mean_;
  std::optional<reasoning::QualitativeSeries> past_;           // once started, only the rows the masks read
  std::vector<TransitionModel> outputs_;                       // one per mask, in output-column order
  std::vector<double> values_;                                 // the row being judged, reused row after row
  std::vector<reasoning::BehaviourTable::InputState> states_;  // per mask, the row's input state
  bool started_ = false;
  bool adapting_ = true;
  bool warmup_noisy_ = false;  // the last warm-up row was read as noisy
  Tables tables_ = Tables::kExact;
  double expected_bits_ = 0.0;
  double evidence_bits_ = 0.0;
  int unjudged_rows_ = 0;
  int depth_ = 0;
};

}  // namespace augur::service
