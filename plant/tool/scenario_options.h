// The options every augur-plant command shares to describe a flight, and their
// translation into a Scenario.
#pragma once

#include <string_view>
#include <vector>

#include "augur/cli.h"
#include "augur/plant/flight.h"
#include "augur/plant/sensors.h"

namespace augur::plant::tool {

std::vector<cli::Option> ScenarioOptions();

// The options of the commands that record or publish what is measured of a flight
// (simulate, publish): --sensors (a scenario option: a --fleet entry may give its own)
// and --no-pilot-levels.
std::vector<cli::Option> MeasurementOptions();

// `broken_option` is the option that names the broken model ("broken" for simulate,
// "after-accident" for linearize). The names of the sets are kept for messages.
struct NamedScenario {
  Scenario scenario;
  std::string aircraft_name;
  std::string broken_name;   // empty without an accident
  SensorProfile sensors;     // exact unless --sensors names one
  bool pilot_levels = true;  // false: pde and ptr are sent as 0, unknown (--no-pilot-levels)

  // What is recorded or published of `truth`: the sensors' reading, without the pilot's
  // levels unless they are sent; nothing when the sample is lost.
  std::optional<Record> Reading(Sensors& sensors, const Record& truth) const;
};
Result<NamedScenario> ScenarioFromArguments(const cli::Arguments& args, std::string_view broken_option = "broken");

}  // namespace augur::plant::tool
