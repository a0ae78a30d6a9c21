// The options every augur-plant command shares to describe a flight, and their
// translation into a Scenario.
#pragma once

#include <string_view>
#include <vector>

#include "augur/cli.h"
#include "augur/plant/flight.h"

namespace augur::plant::tool {

std::vector<cli::Option> ScenarioOptions();

// `broken_option` is the option that names the broken model ("broken" for simulate,
// "after-accident" for linearize). The names of the sets are kept for messages.
struct NamedScenario {
  Scenario scenario;
  std::string aircraft_name;
  std::string broken_name;  // empty without an accident
};
Result<NamedScenario> ScenarioFromArguments(const cli::Arguments& args, std::string_view broken_option = "broken");

}  // namespace augur::plant::tool
