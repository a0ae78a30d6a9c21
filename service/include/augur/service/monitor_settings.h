// The monitor's knobs: the settings of MonitorConfig people may change (augur-eval
// --tune, augur-service's `tune`), one table of Settings (setting.h). Each knob's name,
// member, unit, range, default (the member's initialiser) and help are declared there
// once; both tools read KNOB=VALUE, validate, and list the knobs from it.
//
// Thread safety: an immutable table; pure functions over the caller's config.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "augur/service/aircraft_monitor.h"
#include "augur/service/setting.h"
#include "augur/status.h"

namespace augur::service {

// Every knob, grouped (Detector, Scoring, Thesis) in the order the help lists them.
const std::vector<Setting<MonitorConfig>>& MonitorKnobs();

// Sets the knob `name` (e.g. "drift_bits", "past_rows") to `value`; integer knobs take
// integers of at most 1e9. The range is checked with the whole config
// (MonitorConfig::Validate, CheckMonitorKnobs).
Status TuneMonitor(MonitorConfig& config, std::string_view name, double value);

// "KNOB=VALUE", as both tools take it.
Status TuneMonitor(MonitorConfig& config, std::string_view assignment);

// Every knob whose member lies within `within` ("scoring."; empty: every knob) in its
// range; the error names the knob, its member, its value, the range and the unit:
// "min_rows (scoring.min_rows) must be at least 3 rows (is 2)".
Status CheckMonitorKnobs(const MonitorConfig& config, std::string_view within = "");

// Every knob's name, grouped as "Detector: a, b. Scoring: c, d. Thesis: e", for an error.
std::string MonitorKnobList();

// --help: under each group a line per knob with its help, range, unit and default.
std::string MonitorKnobHelp();

// Each knob's value in `config` as KNOB=VALUE with its range and default, a line each
// after `line_prefix` (augur-service --check-config prints them as comments).
std::string MonitorKnobValues(const MonitorConfig& config, std::string_view line_prefix);

}  // namespace augur::service
