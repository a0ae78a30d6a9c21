#include "augur/service/sensor_noise.h"

#include <algorithm>
#include <cmath>

namespace augur::service {

double RobustNoiseSigma(std::span<const double> values) {
  if (values.size() < 3) return 0;
  std::vector<double> second(values.size() - 2);
  for (std::size_t i = 1; i + 1 < values.size(); ++i)
    second[i - 1] = std::abs(values[i + 1] - 2 * values[i] + values[i - 1]);
  const auto middle = second.begin() + static_cast<std::ptrdiff_t>(second.size() / 2);
  std::nth_element(second.begin(), middle, second.end());
  return *middle / (0.6745 * std::sqrt(6.0));
}

double NoiseLevels::of(double TelemetrySample::*channel) const {
  const auto channels = MeasuredChannels();
  for (std::size_t c = 0; c < channels.size() && c < sigma.size(); ++c)
    if (channels[c].member == channel) return sigma[c];
  return 0;
}

NoiseLevels NoiseOf(std::span<const TelemetrySample> samples) {
  constexpr std::size_t kSamples = 512;
  if (samples.size() > kSamples) samples = samples.subspan(samples.size() - kSamples);
  NoiseLevels noise;
  std::vector<double> values(samples.size());
  for (const auto& channel : MeasuredChannels()) {
    for (std::size_t i = 0; i < samples.size(); ++i) values[i] = samples[i].*channel.member;
    noise.sigma.push_back(RobustNoiseSigma(values));
  }
  return noise;
}

NoiseMeter::NoiseMeter()
    : recent_(MeasuredChannels().size(), std::vector<double>(kWindow)),
      levels_{std::vector<double>(MeasuredChannels().size(), 0.0)} {}

bool NoiseMeter::Observe(const TelemetrySample& sample) {
  const auto channels = MeasuredChannels();
  for (std::size_t c = 0; c < channels.size(); ++c) recent_[c][next_] = sample.*channels[c].member;
  next_ = (next_ + 1) % kWindow;
  ++seen_;
  if (seen_ < kWindow || seen_ % kEvery != 0) return false;
  std::vector<double> ordered(kWindow);
  for (std::size_t c = 0; c < channels.size(); ++c) {
    // The ring from its oldest value: the second differences need the samples in order.
    std::rotate_copy(recent_[c].begin(), recent_[c].begin() + static_cast<std::ptrdiff_t>(next_), recent_[c].end(),
                     ordered.begin());
    levels_.sigma[c] = RobustNoiseSigma(ordered);
  }
  return true;
}

bool ReadsAsNoisy(const library::LoadedModel& model, const NoiseLevels& noise) {
  for (const auto& v : model.stored.variables()) {
    if (v.role() != library::v1::ROLE_OUTPUT || v.preprocessing() != library::v1::PREPROCESSING_DEVIATION ||
        v.inner_landmarks_size() < 2)
      continue;
    const auto channel = FindChannel(v.telemetry_field());
    if (!channel) continue;
    const int middle = v.inner_landmarks_size() / 2;
    const double width = v.inner_landmarks(middle) - v.inner_landmarks(middle - 1);
    if (noise.of(*channel) > kNoisyShare * width) return true;
  }
  return false;
}

}  // namespace augur::service
