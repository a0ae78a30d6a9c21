#include "augur/service/telemetry.h"

#include <cmath>

#include "augur/telemetry_channels.h"

namespace augur::service {
namespace {

using S = TelemetrySample;
constexpr TelemetryChannel kChannels[] = {
    {"t_s", &S::time_s},
    {"pde", &S::pde},
    {"ptr", &S::ptr},
    {"elevator_rad", &S::elevator_rad},
    {"elevator_trim_rad", &S::elevator_trim_rad},
    {"thrust_lbf", &S::thrust_lbf},
    {"thrust_trim_lbf", &S::thrust_trim_lbf},
    {"lift_lbf", &S::lift_lbf},
    {"drag_lbf", &S::drag_lbf},
    {"airspeed_ft_s", &S::airspeed_ft_s},
    {"flight_path_rad", &S::flight_path_rad},
    {"pitch_rad", &S::pitch_rad},
    {"pitch_rate_rad_s", &S::pitch_rate_rad_s},
    {"alpha_rad", &S::alpha_rad},
    {"altitude_ft", &S::altitude_ft},
    {"range_ft", &S::range_ft},
};
static_assert(NamesTelemetryChannels(kChannels, 0, [](const TelemetryChannel& c) { return c.name; }),
              "the sample's channels are augur/telemetry_channels.h's, in its order");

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

}  // namespace augur::service
