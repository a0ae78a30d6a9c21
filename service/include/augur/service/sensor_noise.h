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
#include <utility>
#include <vector>

#include "augur/library/snapshot.h"
#include "augur/service/telemetry.h"

namespace augur::service {

// σ̂ of the values (3 at least; 0 with fewer).
double RobustNoiseSigma(std::span<const double> values);

using Channel = double TelemetrySample::*;

// σ̂ of some channels.
struct NoiseLevels {
  std::vector<std::pair<Channel, double>> sigma;
  double of(Channel channel) const;  // 0 for a channel not measured
};

// The channels whose noise decides how the models read a feed: the outputs they
// recode as deviations (the thesis's lift, airspeed, flight path).
std::vector<Channel> NoiseChannels(std::span<const library::LoadedModel> models);

// σ̂ of the channels over the samples (in time order; the last 512 of them, enough
// for a few % of accuracy).
NoiseLevels NoiseOf(std::span<const TelemetrySample> samples, const std::vector<Channel>& channels);

// σ̂ of the channels over their last kWindow samples, brought up to date every kWindow
// samples (a median per channel, a µs or two: a few ns per sample).
class NoiseMeter {
 public:
  static constexpr std::size_t kWindow = 128;
  explicit NoiseMeter(std::vector<Channel> channels);
  // The sample's channels; true when the estimates were just brought up to date.
  bool Observe(const TelemetrySample& sample);
  // 0 until kWindow samples were seen.
  const NoiseLevels& levels() const { return levels_; }

 private:
  std::vector<Channel> channels_;
  std::vector<std::vector<double>> window_;  // per channel, the samples since the last update
  NoiseLevels levels_;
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
