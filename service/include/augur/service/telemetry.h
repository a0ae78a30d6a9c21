// One telemetry sample of one aircraft, as the monitor sees it: the sample time and the
// longitudinal channels of the plant's recording, each with its unit in its name, declared
// from the one list of them (augur/telemetry_channels.h). The DDS Telemetry type (idl/)
// carries the same fields; recordings map onto them by name.
//
// Time is simulation or publisher time in seconds, as carried by the sample: the
// monitor never reads a clock.
//
// Thread safety: plain values; the channel table is immutable.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string_view>

#include "augur/telemetry_channels.h"

namespace augur::service {

using AircraftId = std::int32_t;

// Sample times beyond ±kMaxTime_s are refused (REJECT_TIME_RANGE). 1e10 s is 317 years,
// room for any flight clock and for Unix time; at that size a double still resolves
// 2 µs, and a grid index at the smallest sampling interval (0.1 s) stays far inside
// int64 and double's exact integers.
inline constexpr double kMaxTime_s = 1e10;

// A sample further ahead of its aircraft's last accepted one than this is refused
// (REJECT_TIME_JUMP) unless the monitor is configured otherwise (max_time_jump_s).
inline constexpr double kDefaultMaxTimeJump_s = 3600.0;

struct TelemetrySample {
  AircraftId aircraft_id = 0;
  double time_s = 0.0;
  // pde, ptr (the perturbation levels, 0 when unknown), elevator_rad .. range_ft.
  AUGUR_TELEMETRY_CHANNEL_MEMBERS
};

// A channel by the name a model's variable gives it (telemetry_field), and its member.
using TelemetryChannel = TelemetryMember<TelemetrySample>;

// Every numeric channel, time included, in recording column order.
std::span<const TelemetryChannel> TelemetryChannels();
std::optional<double TelemetrySample::*> FindChannel(std::string_view name);
// The measured channels (not the time, not the levels): those a mean may replace.
std::span<const TelemetryChannel> MeasuredChannels();

// The first channel that is NaN or infinite, if any.
std::optional<std::string_view> FirstNonFiniteChannel(const TelemetrySample& sample);

}  // namespace augur::service
