// The wire's Telemetry fields by the recording's column names (augur/recording.h: the
// same names, the time as t_s), for C++ code that maps a recording onto samples or
// compares the two, generated from the one list of the channels
// (augur/telemetry_channels.h): a channel the IDL lacks does not compile.
//
// Thread safety: constants.
#pragma once

#include <string_view>

#include "augur.h"
#include "augur/telemetry_channels.h"

namespace augur::wire {

// A recording's column (`name`) and the sample's field that carries it (`member`).
using RecordingColumn = TelemetryMember<augur_wire_Telemetry>;

// t_s (time_s) first, then the channels in recording order.
inline constexpr auto kRecordingColumns = TelemetryMembers<augur_wire_Telemetry, &augur_wire_Telemetry::time_s>();

}  // namespace augur::wire
