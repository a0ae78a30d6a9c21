// How noisy a feed's measurements are, from the data alone. The aircraft moves
// smoothly from sample to sample, sensor noise does not: the second difference of
// consecutive samples, x[i+1] − 2·x[i] + x[i−1], is almost pure noise of variance 6σ²,
// and its median magnitude ignores the few samples where a pilot's step moves the
// aircraft fast:
//
//   σ̂ = median |x[i+1] − 2·x[i] + x[i−1]| / (0.6745 · √6)
//
// (0.6745: the median of |N(0, 1)|). A model reads a feed as noisy when some output's
// σ̂ exceeds a share of its central level's width: then the monitor reads the mean of
// each interval's samples, otherwise the nearest sample, as the library was learned.
//
// Thread safety: pure functions; a NoiseMeter is a value owned by one thread.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "augur/library/snapshot.h"
#include "augur/service/telemetry.h"

namespace augur::service {

// σ̂ of the values (3 at least; 0 with fewer).
double RobustNoiseSigma(std::span<const double> values);

// σ̂ of every measured channel (MeasuredChannels() order).
struct NoiseLevels {
  std::vector<double> sigma;
  double of(double TelemetrySample::*channel) const;  // 0 for a channel not measured
};

// σ̂ of every measured channel over the samples (in time order; the last 512 of
// them, enough for a few % of accuracy).
NoiseLevels NoiseOf(std::span<const TelemetrySample> samples);

// σ̂ of every measured channel over the last kWindow samples, brought up to date every
// kEvery samples (a median per channel: a few µs every kEvery samples).
class NoiseMeter {
 public:
  static constexpr std::size_t kWindow = 128, kEvery = 32;
  NoiseMeter();
  // The sample's measured channels; true when the estimates were just brought up to date.
  bool Observe(const TelemetrySample& sample);
  // Every channel's σ̂ in its unit; 0 until kWindow samples were seen.
  const NoiseLevels& levels() const { return levels_; }

 private:
  std::vector<std::vector<double>> recent_;  // per measured channel, a ring of kWindow values
  NoiseLevels levels_;
  std::size_t next_ = 0, seen_ = 0;
};

// Exact telemetry shows σ̂ below 1 % of a thesis model's central-level width (what the
// aircraft's own motion leaves in the second differences), the `typical` sensors about
// 45 % for the lift: a share between them tells them apart.
inline constexpr double kNoisyShare = 0.1;

// Whether `model` should read a feed of this noise as noisy: some output it recodes as a
// deviation has σ̂ above kNoisyShare of its central level's width (for 3 levels the
// width between the two landmarks).
bool ReadsAsNoisy(const library::LoadedModel& model, const NoiseLevels& noise);

}  // namespace augur::service
