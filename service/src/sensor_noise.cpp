#include "augur/service/sensor_noise.h"

#include <algorithm>
#include <cmath>

#include "augur/service/model_reader.h"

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

double NoiseLevels::of(Channel channel) const {
  for (const auto& [c, value] : sigma)
    if (c == channel) return value;
  return 0;
}

std::vector<Channel> NoiseChannels(std::span<const library::LoadedModel> models) {
  std::vector<Channel> channels;
  for (const auto& model : models)
    ForEachDeviationOutput(model, [&](int, const auto&, Channel channel, double) {
      if (std::find(channels.begin(), channels.end(), channel) == channels.end()) channels.push_back(channel);
    });
  return channels;
}

NoiseLevels NoiseOf(std::span<const TelemetrySample> samples, const std::vector<Channel>& channels) {
  constexpr std::size_t kSamples = 512;
  if (samples.size() > kSamples) samples = samples.subspan(samples.size() - kSamples);
  NoiseLevels noise;
  std::vector<double> values(samples.size());
  for (const Channel channel : channels) {
    for (std::size_t i = 0; i < samples.size(); ++i) values[i] = samples[i].*channel;
    noise.sigma.emplace_back(channel, RobustNoiseSigma(values));
  }
  return noise;
}

NoiseMeter::NoiseMeter(std::vector<Channel> channels) : channels_(std::move(channels)), window_(channels_.size()) {
  for (const Channel channel : channels_) levels_.sigma.emplace_back(channel, 0.0);
  for (auto& w : window_) w.reserve(kWindow);
}

bool NoiseMeter::Observe(const TelemetrySample& sample) {
  for (std::size_t c = 0; c < channels_.size(); ++c) window_[c].push_back(sample.*channels_[c]);
  if (window_.empty() || window_.front().size() < kWindow) return false;
  for (std::size_t c = 0; c < channels_.size(); ++c) {
    levels_.sigma[c].second = RobustNoiseSigma(window_[c]);
    window_[c].clear();
  }
  return true;
}

bool ReadsAsNoisy(const library::LoadedModel& model, const NoiseLevels& noise) {
  bool noisy = false;
  ForEachDeviationOutput(model, [&](int, const auto&, Channel channel, double width) {
    noisy = noisy || noise.of(channel) > kNoisyShare * width;
  });
  return noisy;
}

}  // namespace augur::service
