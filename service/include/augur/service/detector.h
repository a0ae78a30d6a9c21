// The detector of the monitor's nominal state, in either mode: the thesis's forecast
// errors through the alarm filter (NominalWatch), or Augur's accumulated surprise
// (LikelihoodWatch). One interface: feed rows at the model's interval, get a judgement
// per row with the evidence behind an alarm.
//
// Thread safety: a value owned by one thread.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "augur/library/snapshot.h"
#include "augur/service/grid_resampler.h"
#include "augur/service/likelihood_watch.h"
#include "augur/service/nominal_watch.h"
#include "augur/status.h"
#include "augur/wire_names.h"

namespace augur::service {

// Which decision rules the monitor follows: chapter 5 of the thesis literally, or
// Augur's (detection by accumulated surprise; recognition by the thesis's rules until
// Augur's scoring arrives). The wire's enum, with its names (augur/wire_names.h).
using DecisionMode = wire_names::DecisionMode;
const char* DecisionModeName(DecisionMode mode);  // "thesis", "augur"

struct DetectorConfig {
  DecisionMode mode = DecisionMode::kAugur;
  WatchConfig thesis;
  LikelihoodConfig augur;
};

// What a judged row showed, per output in output-column order.
struct Judgement {
  double time_s;
  bool alarm;
  std::vector<int> levels;            // the recoded row, one level per variable
  std::vector<int> saturation;        // −1 / 0 / +1
  std::vector<int> errors;            // thesis: forecast − measured; empty in Augur mode
  std::vector<bool> guessed;          // thesis: invented forecasts; empty in Augur mode
  std::vector<double> surprise_bits;  // Augur: −log2 p(measured); empty in thesis mode
  double evidence;                    // thesis: the filter's moving average; Augur: the CUSUM, bits
  bool saturation_alarm;              // thesis: the alarm came from saturation alone
};

class Detector {
 public:
  static Result<Detector> Create(const library::LoadedModel& model, const DetectorConfig& config);
  // `model` must outlive the watch (ModelReader).
  static Result<Detector> Create(const library::LoadedModel&& model, const DetectorConfig& config) = delete;
  // Nothing while warming up or right after a gap.
  Result<std::optional<Judgement>> Observe(const GridRow& row);
  bool warming_up() const { return thesis_ ? thesis_->warming_up() : augur_->warming_up(); }
  // Augur mode: the watch can judge on after its alarm without learning (LikelihoodWatch).
  bool can_follow() const { return augur_.has_value(); }
  void set_adapting(bool adapting) {
    if (augur_) augur_->set_adapting(adapting);
  }

 private:
  std::optional<NominalWatch> thesis_;
  std::optional<LikelihoodWatch> augur_;
};

}  // namespace augur::service
