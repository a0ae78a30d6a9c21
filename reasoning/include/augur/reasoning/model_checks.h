// The model checks of thesis section 5.7: evidence, besides the alarm, that a
// generative model does not fit the data it is tried on.
//
// - Saturated states: data recoded into levels 0 or n+1 means the model's recoding
//   does not cover the data ("strongly hints to the existence of problems").
// - Non-varying output: too many states in the central level (an overdimensioned
//   inner level) make any mask forecast that level, so clean errors prove nothing
//   (B13 on B747 data: 80 % of v in level 2; rejected at 62-77 %, hinted at > 50 %).
// - Guessed forecasts: invented states are not forecasts.
//
// Thread safety: pure functions.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "augur/reasoning/source_model.h"
#include "augur/status.h"

namespace augur::reasoning {

struct ModelCheckLimits {
  double max_saturated_share = 0.0;  // any saturation is a finding
  double max_central_share = 0.5;    // thesis 5.7: "more than 50 %" is overdimensioned
};

struct OutputCheck {
  int column;
  double saturated_share;               // levels 0 and n+1
  std::optional<double> central_share;  // level (n+1)/2; only for an odd n
  int guessed_forecasts;
  bool saturated;    // saturated_share > limit
  bool non_varying;  // central_share > limit
};

// One check per output of `model`, over the recoded data `recoded`; `guessed` is the
// forecasts' guessed flags (rows = instants, columns = outputs), or empty.
Result<std::vector<OutputCheck>> CheckOutputs(const SourceModel& model, const QualitativeSeries& recoded,
                                              const Eigen::Array<bool, Eigen::Dynamic, Eigen::Dynamic>& guessed,
                                              const ModelCheckLimits& limits = {});

}  // namespace augur::reasoning
