#include "augur/service/telemetry.h"

#include <cmath>
#include <vector>

namespace augur::service {
namespace {

constexpr auto kChannels = TelemetryMembers<TelemetrySample, &TelemetrySample::time_s>();

}  // namespace

std::span<const TelemetryChannel> TelemetryChannels() { return kChannels; }

std::optional<double TelemetrySample::*> FindChannel(std::string_view name) {
  for (const auto& channel : kChannels)
    if (channel.name == name) return channel.member;
  return std::nullopt;
}

std::optional<std::string_view> FirstNonFiniteChannel(const TelemetrySample& sample) {
  for (const auto& channel : kChannels)
    if (!std::isfinite(sample.*(channel.member))) return channel.name;
  return std::nullopt;
}

std::span<const TelemetryChannel> MeasuredChannels() {
  static const std::vector<TelemetryChannel> measured = [] {
    std::vector<TelemetryChannel> channels;
    for (const auto& channel : TelemetryChannels())
      if (const auto* spec = FindTelemetryChannel(channel.name);
          spec && spec->kind == TelemetryChannelKind::kMeasurement)
        channels.push_back(channel);
    return channels;
  }();
  return measured;
}

}  // namespace augur::service
