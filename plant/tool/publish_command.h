// `augur-plant publish`: the plant flies a scenario and publishes each record as a DDS
// Telemetry sample (telemetry_writer.h), paced on the monotonic clock or as fast as the
// readers acknowledge, until the flight ends or SIGINT / SIGTERM stops it.
//
// Thread safety: Publish() installs process-wide handlers for SIGINT and SIGTERM while
// it runs (and restores the previous ones): one call at a time per process.
#pragma once

#include <cstdint>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "augur/cli.h"
#include "augur/status.h"
#include "scenario_options.h"

namespace augur::plant::tool {

// The options of publish beyond ScenarioOptions().
std::vector<cli::Option> PublishOptions();

struct PublishSettings {
  NamedScenario named;
  std::int32_t aircraft_id = 1;          // the Telemetry key
  std::uint32_t domain = 0;              // DDS domain id, 0..kMaxDomain
  std::string partition;                 // "" = the default partition
  std::optional<double> speed;           // sample seconds per wall second; none = as fast as acknowledged
  double wait_for_service_s = 10.0;      // 0 = write without waiting for a reader
  double linger_s = 5.0;                 // 0 = do not wait for acknowledgements at the end
  bool progress = false;

  static constexpr std::uint32_t kMaxDomain = 232;
  static constexpr double kMaxWait_s = 1e6;
};

// The scenario and the publish options; an error names the flag (exit 2).
Result<PublishSettings> PublishSettingsFromArguments(const cli::Arguments& args);

// Flies and publishes; progress lines and the summary go to `log`. An error is a
// failure of the work (exit 1): a DDS call (named, with its return code), no reader
// within the wait, readers that did not acknowledge within the linger, a flight that
// diverged.
Status Publish(const PublishSettings& settings, std::ostream& log);

}  // namespace augur::plant::tool
