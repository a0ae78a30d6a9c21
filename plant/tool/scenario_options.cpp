#include "scenario_options.h"

#include "augur/number_text.h"
#include "augur/plant/aircraft_catalog.h"

namespace augur::plant::tool {
namespace {

// The dedicated flags for the most used flight settings.
struct FlagSetting {
  std::string_view flag;
  std::string_view setting;
};
constexpr FlagSetting kFlagSettings[] = {
    {"inpt", "INPT"}, {"tmx", "TMX"}, {"cint", "CINT"}, {"seed", "SEED"}, {"tbreak", "TBREAK"}};

Status ApplySet(NamedScenario& named, const std::string& text, std::string_view option) {
  auto assignment = ParseAssignment(text);
  if (!assignment.ok()) return assignment.status().WithContext("--" + std::string(option));
  auto resolved = ResolveParameterName(assignment->name);
  if (!resolved.ok()) return resolved.status().WithContext("--" + std::string(option));
  const std::string where = "--" + std::string(option) + " " + text;
  Scenario& s = named.scenario;
  const bool to_broken = option == "set-broken" || resolved->kind == ParameterKind::kBrokenAircraft;
  if (resolved->kind == ParameterKind::kFlight) {
    if (option == "set-broken")
      return Status::InvalidArgument(where + ": " + assignment->name +
                                     " is a flight setting, not an aircraft parameter");
    return SetFlightSetting(s.settings, resolved->name, assignment->value).WithContext(where);
  }
  if (option == "step")
    return Status::InvalidArgument(where + ": " + assignment->name + " is an aircraft parameter; give it with --set");
  if (to_broken) {
    if (!s.broken)
      return Status::InvalidArgument(where +
                                     ": there is no broken model to change; name one "
                                     "with --broken");
    return SetAircraftParameter(*s.broken, resolved->name, assignment->value).WithContext(where);
  }
  return SetAircraftParameter(s.aircraft, resolved->name, assignment->value).WithContext(where);
}

}  // namespace

std::vector<cli::Option> ScenarioOptions() {
  return {
      {"aircraft", "NAME|FILE", "aircraft before the accident (default B4)"},
      {"broken", "NAME|FILE", "aircraft after the accident at TBREAK: B747, B5, B13, B14, ..."},
      {"inpt", "N", "driving function: 0 undriven, 1 steps, 2 shaken, 3 harmonic, 4 normal steps"},
      {"tmx", "SECONDS", "length of the flight (TMX, default 12000)"},
      {"cint", "SECONDS", "communication interval, one record each (CINT, default 6)"},
      {"seed", "N", "seed of the random stream (SEED, default 555)"},
      {"tbreak", "SECONDS", "time of the accident (TBREAK, default 30000)"},
      {"h-max", "SECONDS", "largest RK4 step (default 0.1)"},
      {"set", "NAME=VALUE", "any listing constant by its name (CLAL=4.5, KTH=0.2, TMX=600)", true},
      {"set-broken", "NAME=VALUE", "a constant of the broken model (or --set CLALNW=...)", true},
      {"step", "NAME=VALUE", "a driving or trim constant (DDE1=-0.001, TTR1=10, DELTA=20)", true},
  };
}

std::vector<cli::Option> MeasurementOptions() {
  return {
      {"sensors", "NAME|FILE",
       "the instruments between the aircraft and what is sent: exact (default), typical, poor, or a .sensors file "
       "(augur-plant sensors lists them)"},
      {"no-pilot-levels", "", "send pde and ptr as 0 (unknown), as a publisher that knows no pilot levels does"},
  };
}

std::optional<Record> NamedScenario::Reading(Sensors& instruments, const Record& truth) const {
  auto reading = instruments.Measure(truth);
  if (reading && !pilot_levels) reading->pde = reading->ptr = 0.0;
  return reading;
}

Result<NamedScenario> ScenarioFromArguments(const cli::Arguments& args, std::string_view broken_option) {
  NamedScenario named;
  named.aircraft_name = args.Value("aircraft").value_or("B4");
  auto aircraft = LoadAircraft(named.aircraft_name);
  if (!aircraft.ok()) return aircraft.status().WithContext("--aircraft");
  named.scenario.aircraft = *aircraft;
  if (auto broken = args.Value(broken_option)) {
    auto set = LoadAircraft(*broken);
    if (!set.ok()) return set.status().WithContext("--" + std::string(broken_option));
    named.scenario.broken = *set;
    named.broken_name = *broken;
  }
  for (std::string_view option : {"set", "set-broken", "step"})
    for (const auto& text : args.Values(option)) AUGUR_RETURN_IF_ERROR(ApplySet(named, text, option));
  for (const auto& [flag, setting] : kFlagSettings) {
    if (auto text = args.Value(flag)) {
      auto value = ParseNumber(*text);
      if (!value.ok()) return value.status().WithContext("--" + std::string(flag));
      AUGUR_RETURN_IF_ERROR(
          SetFlightSetting(named.scenario.settings, setting, *value).WithContext("--" + std::string(flag)));
    }
  }
  if (auto text = args.Value("h-max")) {
    auto value = ParseNumber(*text);
    if (!value.ok()) return value.status().WithContext("--h-max");
    named.scenario.h_max_s = *value;
  }
  named.sensors.name = "exact";
  if (auto sensors = args.Value("sensors")) {
    AUGUR_ASSIGN_OR_RETURN(auto profile, LoadSensors(*sensors).WithContext("--sensors"));
    named.sensors = std::move(profile);
  }
  named.pilot_levels = !args.Has("no-pilot-levels");
  if (!named.scenario.broken && (args.Has("tbreak") || !args.Values("set-broken").empty()))
    return Status::InvalidArgument("--tbreak " + args.Value("tbreak").value_or("") +
                                   " is given but no broken model; name one with --" + std::string(broken_option));
  AUGUR_RETURN_IF_ERROR(named.scenario.Validate());
  return named;
}

}  // namespace augur::plant::tool
