// The features a priority rule may test (`rules add --when FEATURE<N`, a FeatureTest in
// a library file). For every Telemetry channel except the time (augur/telemetry_channels.h):
//   mean_<channel>    the channel's mean over the data collected since the alarm;
//   change_<channel>  its change since the alarm: that mean minus the channel's mean
//                     before it;
// both in the channel's unit, which its name carries (mean_airspeed_ft_s). The
// consultation does not compute them yet (a later issue fills them from the flight), so
// a rule on a feature does not hold in the service today; a misspelt feature would
// never hold at all, which is why every other name is refused: by `rules add`, import,
// `verify`, `rules explain --context` and the service's load.
//
// Thread safety: the table is built once, on first use, and read-only after.
#pragma once

#include <span>
#include <string>
#include <string_view>

#include "augur/status.h"

namespace augur::library {

// Channel by channel in recording order, mean_ before change_.
std::span<const std::string> KnownRuleFeatures();

// Ok for a known feature; otherwise an error naming `feature` and every known one.
Status CheckRuleFeature(std::string_view feature);

}  // namespace augur::library
