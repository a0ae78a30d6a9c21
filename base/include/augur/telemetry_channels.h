// The Telemetry channels by name: the fields of the DDS Telemetry sample (augur.idl),
// which are also the plant recording's columns, in that order, the time first. The one
// table every component checks its own channel list against (the service's sample in
// service/src/telemetry.cpp, the wire's columns in wire_columns.h, the console's
// records) and the library validates a model's telemetry fields with. Header-only and
// free of DDS types, so the library can use it without the wire.
//
// Thread safety: constants.
#pragma once

#include <array>
#include <string_view>

namespace augur {

struct TelemetryChannelName {
  std::string_view name;  // with its unit: lift_lbf, airspeed_ft_s
  bool levels;            // carries whole perturbation levels 0..n+1 (pde, ptr), not a measurement
};

// The sample time: a channel of the recording, never a model's variable.
inline constexpr std::string_view kTelemetryTimeChannel = "t_s";

// t_s first, then the channels in recording order.
inline constexpr std::array<TelemetryChannelName, 16> kTelemetryChannels = {{
    {kTelemetryTimeChannel, false},
    {"pde", true},
    {"ptr", true},
    {"elevator_rad", false},
    {"elevator_trim_rad", false},
    {"thrust_lbf", false},
    {"thrust_trim_lbf", false},
    {"lift_lbf", false},
    {"drag_lbf", false},
    {"airspeed_ft_s", false},
    {"flight_path_rad", false},
    {"pitch_rad", false},
    {"pitch_rate_rad_s", false},
    {"alpha_rad", false},
    {"altitude_ft", false},
    {"range_ft", false},
}};

// The channel called `name`, the time included; nullptr for any other name.
constexpr const TelemetryChannelName* FindTelemetryChannel(std::string_view name) {
  for (const auto& channel : kTelemetryChannels)
    if (channel.name == name) return &channel;
  return nullptr;
}

// Whether `names` (each element's `.name` when `Project` is used) lists the channels of
// kTelemetryChannels from `first` on, in order: for the static_asserts of the tables that
// name the channels for their own types.
template <class Table, class Project>
constexpr bool NamesTelemetryChannels(const Table& names, std::size_t first, Project project) {
  if (std::size(names) != kTelemetryChannels.size() - first) return false;
  std::size_t k = first;
  for (const auto& entry : names)
    if (project(entry) != kTelemetryChannels[k++].name) return false;
  return true;
}

}  // namespace augur
