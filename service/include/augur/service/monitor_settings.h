// The monitor's settings by name, for the tools that let people change them
// (augur-eval --tune, augur-service's `tune`): one table, so both reach the same knobs
// and list them alike.
//
// Thread safety: pure functions over the caller's config.
#pragma once

#include <string>
#include <string_view>

#include "augur/service/aircraft_monitor.h"
#include "augur/status.h"

namespace augur::service {

// Sets the knob `name` (e.g. "drift_bits", "past_rows") to `value`; integer knobs take
// integers of at most 1e9. The config is not validated here (MonitorConfig::Validate).
Status TuneMonitor(MonitorConfig& config, std::string_view name, double value);

// "KNOB=VALUE", as both tools take it.
Status TuneMonitor(MonitorConfig& config, std::string_view assignment);

// Every knob, grouped as "Detector: a, b. Scoring: c, d. Thesis: e", for --help.
std::string MonitorKnobList();

}  // namespace augur::service
