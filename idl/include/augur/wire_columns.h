// The wire's Telemetry fields by the plant recording's column names (plant/ recording
// header: the same names, the time as t_s), for C++ code that maps a recording onto
// samples or compares the two: one table instead of one per tool and test.
//
// Thread safety: constants.
#pragma once

#include <string_view>

#include "augur.h"
#include "augur/telemetry_channels.h"

namespace augur::wire {

struct RecordingColumn {
  std::string_view name;                 // the recording's column
  double augur_wire_Telemetry::*field;   // the sample's field
};

// t_s (time_s) first, then the channels in recording order.
inline constexpr RecordingColumn kRecordingColumns[] = {
    {"t_s", &augur_wire_Telemetry::time_s},
    {"pde", &augur_wire_Telemetry::pde},
    {"ptr", &augur_wire_Telemetry::ptr},
    {"elevator_rad", &augur_wire_Telemetry::elevator_rad},
    {"elevator_trim_rad", &augur_wire_Telemetry::elevator_trim_rad},
    {"thrust_lbf", &augur_wire_Telemetry::thrust_lbf},
    {"thrust_trim_lbf", &augur_wire_Telemetry::thrust_trim_lbf},
    {"lift_lbf", &augur_wire_Telemetry::lift_lbf},
    {"drag_lbf", &augur_wire_Telemetry::drag_lbf},
    {"airspeed_ft_s", &augur_wire_Telemetry::airspeed_ft_s},
    {"flight_path_rad", &augur_wire_Telemetry::flight_path_rad},
    {"pitch_rad", &augur_wire_Telemetry::pitch_rad},
    {"pitch_rate_rad_s", &augur_wire_Telemetry::pitch_rate_rad_s},
    {"alpha_rad", &augur_wire_Telemetry::alpha_rad},
    {"altitude_ft", &augur_wire_Telemetry::altitude_ft},
    {"range_ft", &augur_wire_Telemetry::range_ft},
};
static_assert(NamesTelemetryChannels(kRecordingColumns, 0, [](const RecordingColumn& c) { return c.name; }),
              "the wire's columns are augur/telemetry_channels.h's, in its order");

}  // namespace augur::wire
