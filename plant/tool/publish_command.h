// `augur-plant publish`: the plant flies one aircraft or a fleet and publishes each
// record as a DDS Telemetry sample, all aircraft on one writer (augur/publishing/
// telemetry_feed.h), the samples interleaved in sample-time order, paced on the
// monotonic clock or as fast as the readers acknowledge, until every flight ends or
// SIGINT / SIGTERM stops it.
//
// A fleet is given as `--fleet ID[:NAME=VALUE,...]` per aircraft: its Telemetry key and
// its own scenario options, named as the scenario flags without "--"
// (`--fleet 1:broken=B747,tbreak=6000 --fleet 2:seed=7,set=CLAL=4.5`). The scenario
// flags on the command line are every aircraft's defaults; an entry's value replaces
// the default of a single-valued option and adds to a repeatable one (set, set-broken,
// step). Without --fleet, the command line is one aircraft, keyed --aircraft-id.
//
// Thread safety: Publish() installs process-wide handlers for SIGINT and SIGTERM while
// it runs (and restores the previous ones): one call at a time per process.
#pragma once

#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

#include "augur/cli.h"
#include "augur/publishing/telemetry_feed.h"
#include "augur/status.h"
#include "scenario_options.h"

namespace augur::plant::tool {

// The options of publish beyond ScenarioOptions().
std::vector<cli::Option> PublishOptions();

// One aircraft of the fleet.
struct PublishedAircraft {
  std::int32_t aircraft_id = 1;  // the Telemetry key
  std::string entry;             // how it was given, for messages: "--fleet 2:seed=7", or "" for the command line
  NamedScenario named;

  // "aircraft 2 (--fleet 2:seed=7)", or "aircraft 1" without --fleet.
  std::string Name() const;
};

struct PublishSettings {
  std::vector<PublishedAircraft> fleet;  // one without --fleet; distinct ids
  publishing::FeedSettings feed;
  bool progress = false;
};

// The scenarios and the publish options; an error names the flag or the --fleet entry
// (exit 2).
Result<PublishSettings> PublishSettingsFromArguments(const cli::Arguments& args);

// Flies and publishes; progress lines and one summary line per aircraft go to `log`. An
// error is a failure of the work (exit 1): a DDS call (named, with its return code), no
// reader within the wait, readers that did not acknowledge within the linger, a flight
// that diverged (naming the aircraft; the others stop with it).
Status Publish(const PublishSettings& settings, std::ostream& log);

}  // namespace augur::plant::tool
