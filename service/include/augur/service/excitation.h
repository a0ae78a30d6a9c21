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

#include <cstdint>
#include <span>
#include <string>
#include <vector>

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

// The same factor for a watch, row after row: each input channel's rms deviation over
// the last `window_rows` rows, around its mean over every row seen, so a pilot who
// starts flying harder or softer is seen at the training excitation within a window.
class ExcitationTracker {
 public:
  ExcitationTracker(const library::v1::Model& model, int window_rows);
  // The row's sample; the factor after it (1 while no channel is excited).
  double Observe(const TelemetrySample& sample);

 private:
  struct Channel {
    double TelemetrySample::*member;
    double training_rms;
    double total = 0;  // every row seen
    double window_sum = 0, window_squares = 0;
    std::vector<double> window;  // the last window_rows values, a ring
  };
  std::vector<Channel> channels_;
  std::size_t window_rows_;
  std::size_t next_ = 0;  // the ring's slot of the next row
  std::int64_t rows_ = 0;
};

}  // namespace augur::service
