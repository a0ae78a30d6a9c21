// How hard the pilot's inputs excite the aircraft in the collected data, against the
// excitation of the model's normal flight (the library's Excitation: the rms deviation
// of each input channel). Around a trimmed flight the aircraft is close to linear, so
// the outputs' deviations grow in proportion to the inputs'; scaling them by
// training rms / observed rms shows a model the data as if they were flown with its
// training inputs, and its landmarks mean what they meant in training. With several
// input channels the factor is the geometric mean of their ratios.
//
// Thread safety: pure functions.
#pragma once

#include <span>
#include <string>

#include "augur/idl/library.pb.h"
#include "augur/service/telemetry.h"

namespace augur::service {

struct ExcitationScale {
  double factor = 1.0;      // multiplies the outputs' deviations from their mean
  std::string explanation;  // one line for the evidence
};

// Beyond these the data are too far from the training flights to be made comparable:
// the factor is clamped and the explanation says so.
inline constexpr double kMinExcitationFactor = 0.25, kMaxExcitationFactor = 4.0;

// Factor 1 when the model stores no excitation or the samples show none.
ExcitationScale MeasureExcitation(const library::v1::Model& model, std::span<const TelemetrySample> samples);

}  // namespace augur::service
