// The Telemetry channels, once: the fields of the DDS Telemetry sample (idl/augur.idl),
// which are also the columns of a recording (augur/recording.h), in that order, the time
// first. AUGUR_TELEMETRY_CHANNELS is the one list of them in C++: every struct that
// carries the channels declares them from it (the plant's Record, the service's
// TelemetrySample; the IDL type has the same names), its table of member pointers is
// generated from it (TelemetryMembers: the plant's recording columns, the service's
// channels, the wire's columns in augur/wire_columns.h), copies go through it
// (CopyTelemetryChannels), the console's Channel enum and the library's checks of a
// model's telemetry fields (kTelemetryChannels) come from it. A test
// (tests/dds/telemetry_channels_test.cpp) checks it against the type idlc generates.
//
// Adding a channel is one line in AUGUR_TELEMETRY_CHANNELS plus its field in augur.idl
// (the plant and the publishers then send it as 0 until they measure it).
//
// Header-only and free of DDS types, so the library and the engine can use it without
// the wire.
//
// Thread safety: constants and pure functions.
#pragma once

#include <array>
#include <cstddef>
#include <string_view>

// X(name, unit, kind, thesis_name), one line per channel after the time, in the wire's
// and the recording's order: `name` is the field's and the column's name, its unit in
// it; `unit` that unit; `kind` kLevels (whole perturbation levels 0..n+1) or
// kMeasurement; `thesis_name` the thesis's short name for the variable ("l" for the
// lift), which a learned model calls it by, or "" when the thesis has none. The comment
// gives the ACSL listing's name.
#define AUGUR_TELEMETRY_CHANNELS(X) \
  X(pde, "", kLevels, "pde")                      /* PDE */ \
  X(ptr, "", kLevels, "ptr")                      /* PTR */ \
  X(elevator_rad, "rad", kMeasurement, "")        /* DE */ \
  X(elevator_trim_rad, "rad", kMeasurement, "")   /* DETRIM */ \
  X(thrust_lbf, "lbf", kMeasurement, "")          /* TR */ \
  X(thrust_trim_lbf, "lbf", kMeasurement, "")     /* TRTRIM */ \
  X(lift_lbf, "lbf", kMeasurement, "l")           /* L */ \
  X(drag_lbf, "lbf", kMeasurement, "d")           /* D */ \
  X(airspeed_ft_s, "ft/s", kMeasurement, "v")     /* V */ \
  X(flight_path_rad, "rad", kMeasurement, "ga")   /* GA */ \
  X(pitch_rad, "rad", kMeasurement, "th")         /* TH */ \
  X(pitch_rate_rad_s, "rad/s", kMeasurement, "q") /* Q */ \
  X(alpha_rad, "rad", kMeasurement, "al")         /* AL */ \
  X(altitude_ft, "ft", kMeasurement, "")          /* H */ \
  X(range_ft, "ft", kMeasurement, "")             /* X */

// `double pde = 0.0; double ptr = 0.0; ...`: the channels after the time as the members
// of a struct, named as the channels.
#define AUGUR_TELEMETRY_CHANNEL_MEMBER_(name, ...) double name = 0.0;
#define AUGUR_TELEMETRY_CHANNEL_MEMBERS AUGUR_TELEMETRY_CHANNELS(AUGUR_TELEMETRY_CHANNEL_MEMBER_)

namespace augur {

enum class TelemetryChannelKind {
  kTime,         // the sample time: a channel of the recording, never a model's variable
  kLevels,       // whole perturbation levels 0..n+1 (pde, ptr)
  kMeasurement,  // a measured value in the unit its name ends with
};

struct TelemetryChannelSpec {
  std::string_view name;  // with its unit: lift_lbf, airspeed_ft_s
  std::string_view unit;  // "lbf", "ft/s"; "" for levels
  TelemetryChannelKind kind;
  std::string_view thesis_name;  // "l", "ga"; "" when the thesis has none

  constexpr bool levels() const { return kind == TelemetryChannelKind::kLevels; }
};

// The sample time: a channel of the recording, never a model's variable.
inline constexpr std::string_view kTelemetryTimeChannel = "t_s";

// t_s first, then the channels in recording order.
inline constexpr std::array kTelemetryChannels = {
    TelemetryChannelSpec{kTelemetryTimeChannel, "s", TelemetryChannelKind::kTime, ""},
#define AUGUR_TELEMETRY_CHANNEL_SPEC_(name, unit, kind, thesis_name) \
  TelemetryChannelSpec{#name, unit, TelemetryChannelKind::kind, thesis_name},
    AUGUR_TELEMETRY_CHANNELS(AUGUR_TELEMETRY_CHANNEL_SPEC_)
#undef AUGUR_TELEMETRY_CHANNEL_SPEC_
};

// The channel called `name`, the time included; nullptr for any other name.
constexpr const TelemetryChannelSpec* FindTelemetryChannel(std::string_view name) {
  for (const auto& channel : kTelemetryChannels)
    if (channel.name == name) return &channel;
  return nullptr;
}

// A channel of a struct that carries them: its name and its member.
template <class Struct>
struct TelemetryMember {
  std::string_view name;
  double Struct::*member;
};

// The member pointers of a struct whose members are named as the channels, in
// kTelemetryChannels' order: kTime (its time, whatever its name: t_s, time_s) first.
//   constexpr auto kColumns = TelemetryMembers<Record, &Record::t_s>();
template <class Struct, double Struct::*kTime>
constexpr std::array<TelemetryMember<Struct>, kTelemetryChannels.size()> TelemetryMembers() {
  return {{{kTelemetryTimeChannel, kTime},
#define AUGUR_TELEMETRY_MEMBER_(name, ...) {#name, &Struct::name},
           AUGUR_TELEMETRY_CHANNELS(AUGUR_TELEMETRY_MEMBER_)
#undef AUGUR_TELEMETRY_MEMBER_
  }};
}

// Copies every channel after the time from `from` to `to`, two structs whose members are
// named as the channels (the plant's Record, the wire's Telemetry, the service's sample).
// The time and the aircraft's key have names of their own: the caller copies those.
template <class From, class To>
constexpr void CopyTelemetryChannels(const From& from, To& to) {
#define AUGUR_COPY_TELEMETRY_CHANNEL_(name, ...) to.name = from.name;
  AUGUR_TELEMETRY_CHANNELS(AUGUR_COPY_TELEMETRY_CHANNEL_)
#undef AUGUR_COPY_TELEMETRY_CHANNEL_
}

}  // namespace augur
