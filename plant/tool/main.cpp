// augur-plant: the quantitative aircraft of the thesis as a command-line tool.
#include <exception>
#include <iostream>
#include <string>

#include "augur/atomic_file.h"
#include "augur/cli.h"
#include "augur/json.h"
#include "augur/number_text.h"
#include "augur/plant/aircraft_catalog.h"
#include "augur/plant/linearization.h"
#include "augur/plant/recording.h"
#include "augur/plant/sensors.h"
#include "augur/printable.h"
#include "publish_command.h"
#include "scenario_options.h"

namespace augur::plant::tool {
namespace {

constexpr std::string_view kUsage = R"(augur-plant: the aircraft of the thesis's ACSL listing

usage: augur-plant COMMAND [options]

commands:
  simulate    fly a scenario and write its recording (CSV, one row per CINT)
  publish     fly a scenario, or a fleet (--fleet), and publish each record as a DDS Telemetry sample
  linearize   Jacobian of (GA, Q, TH, V), eigenvalues, time constants, sampling interval
  trim        print the trim iteration that runs before every flight
  params      print a complete aircraft parameter set, to start a file of your own from
  aircraft    list the shipped aircraft parameter sets
  sensors     list the shipped sensor profiles (--sensors of simulate and publish)

`augur-plant COMMAND --help` lists the options of a command.
Exit codes: 0 done, 1 the work failed (e.g. the flight diverged), 2 bad input.
)";

std::string Version() { return "augur-plant 0.1.0"; }

// A command: its summary, its options, and what it does with the parsed arguments.
struct Command {
  std::string_view name;
  std::string_view summary;
  std::vector<cli::Option> options;
  int (*run)(const cli::Arguments&);
};

// An error quotes a .params file's names and values or a flag's: shown Printable.
int Fail(const Status& status, int code) {
  std::cerr << "augur-plant: " << Printable(status.message()) << "\n";
  return code;
}
int BadInput(const Status& status) { return Fail(status, cli::kExitBadInput); }

void NoteLateAccident(const NamedScenario& named, const std::string& who = "") {
  const auto& s = named.scenario.settings;
  if (named.scenario.broken && s.accident_time_s > s.duration_s)
    std::cerr << "augur-plant: note: " << who << (who.empty() ? "" : ": ")
              << "the accident at TBREAK=" << FormatNumber(s.accident_time_s)
              << " s comes after the end of the flight (TMX=" << FormatNumber(s.duration_s) << " s); give --tbreak\n";
}

int RunSimulate(const cli::Arguments& args) {
  auto named = ScenarioFromArguments(args);
  if (!named.ok()) return BadInput(named.status());
  NoteLateAccident(*named);
  auto truth = Simulate(named->scenario);
  if (!truth.ok()) return Fail(truth.status(), cli::kExitFailure);
  std::vector<Record> records;
  Sensors sensors(named->sensors, named->scenario.settings.seed);
  for (const auto& record : *truth)
    if (auto reading = named->Reading(sensors, record)) records.push_back(*reading);
  const std::string csv = FormatCsv(records);
  if (auto path = args.Value("output"); path && *path != "-") {
    if (Status s = WriteFileAtomically(*path, csv); !s.ok()) return Fail(s, cli::kExitFailure);
    std::cerr << "augur-plant: wrote " << records.size() << " records to " << *path << "\n";
  } else {
    std::cout << csv;
    if (Status s = FlushStandardOutput(); !s.ok()) return Fail(s, cli::kExitFailure);
  }
  return cli::kExitOk;
}

int RunPublish(const cli::Arguments& args) {
  auto settings = PublishSettingsFromArguments(args);
  if (!settings.ok()) return BadInput(settings.status());
  for (const auto& aircraft : settings->fleet)
    NoteLateAccident(aircraft.named, aircraft.entry.empty() ? "" : aircraft.Name());
  if (Status s = Publish(*settings, std::cerr); !s.ok()) return Fail(s, cli::kExitFailure);
  return cli::kExitOk;
}

void PrintLinearizationText(const Linearization& lin, const std::string& where) {
  std::cout << "linearization " << where << "\n"
            << "states (GA, Q, TH, V); H and X frozen\nA =\n";
  for (int i = 0; i < 4; ++i) {
    std::cout << " ";
    for (int j = 0; j < 4; ++j) {
      const std::string cell = FormatFixed(lin.a(i, j), 4);
      std::cout << std::string(10 - std::min<std::size_t>(cell.size(), 10), ' ') << cell;
    }
    std::cout << "\n";
  }
  std::cout << "eigenvalues:\n";
  for (const auto& l : lin.eigenvalues)
    std::cout << "  " << FormatFixed(l.real(), 4) << (l.imag() < 0 ? " - " : " + ")
              << FormatFixed(std::abs(l.imag()), 4) << "i\n";
  std::cout << "time constants:";
  for (double tau : lin.time_constants_s) std::cout << " " << FormatFixed(tau, 2) << " s";
  std::cout << "\n";
  if (lin.sampling_interval_s)
    std::cout << "suggested sampling interval: " << FormatNumber(*lin.sampling_interval_s)
              << " s (half the slowest time constant)\n";
  else
    std::cout << "no sampling interval: the linearized model is not stable\n";
}

void PrintLinearizationJson(const Linearization& lin, const std::string& where) {
  json::Writer w;
  w.BeginObject().Key("point").String(where).Key("states").BeginArray();
  for (const char* state : {"GA", "Q", "TH", "V"}) w.String(state);
  w.EndArray().Key("a_matrix").BeginArray();
  for (int i = 0; i < 4; ++i) {
    w.BeginArray();
    for (int j = 0; j < 4; ++j) w.Number(lin.a(i, j));
    w.EndArray();
  }
  w.EndArray().Key("eigenvalues").BeginArray();
  for (const auto& l : lin.eigenvalues) w.BeginArray().Number(l.real()).Number(l.imag()).EndArray();
  w.EndArray().Key("time_constants_s").BeginArray();
  for (double tau : lin.time_constants_s) w.Number(tau);
  w.EndArray().Key("sampling_interval_s");
  if (lin.sampling_interval_s)
    w.Number(*lin.sampling_interval_s);
  else
    w.Null();
  w.EndObject();
  std::cout << w.str() << "\n";
}

int RunLinearize(const cli::Arguments& args) {
  auto named = ScenarioFromArguments(args, "after-accident");
  if (!named.ok()) return BadInput(named.status());
  Linearization lin;
  std::string where;
  if (named->scenario.broken) {
    auto point = SettleAfterAccident(named->scenario);
    if (!point.ok()) return Fail(point.status(), cli::kExitFailure);
    lin = Linearize(point->model, point->references, point->state);
    where = "of " + named->broken_name + " at its settled post-accident equilibrium";
  } else {
    auto flight = Flight::Start(named->scenario);
    if (!flight.ok()) return Fail(flight.status(), cli::kExitFailure);
    lin = Linearize(flight->model(), flight->references(), flight->state());
    where = "of " + named->aircraft_name + " at t = 0 s";
  }
  if (args.Has("json"))
    PrintLinearizationJson(lin, where);
  else
    PrintLinearizationText(lin, where);
  return cli::kExitOk;
}

int RunTrim(const cli::Arguments& args) {
  auto named = ScenarioFromArguments(args);
  if (!named.ok()) return BadInput(named.status());
  auto flight = Flight::Start(named->scenario);
  if (!flight.ok()) return Fail(flight.status(), cli::kExitFailure);
  const double ermx = named->scenario.settings.trim_error_max;
  int pass = 0;
  for (const auto& p : flight->trim().passes) {
    std::cout << "pass " << ++pass << ": VD " << FormatNumber(p.airspeed_rate_ft_s2) << " QD "
              << FormatNumber(p.pitch_accel_rad_s2) << " GAD " << FormatNumber(p.flight_path_rate_rad_s)
              << "  weighted error " << FormatNumber(p.weighted_error) << (p.accepted ? " <= " : " > ") << "ERMX "
              << FormatNumber(ermx) << "\n";
    std::cout << (p.accepted ? "  trimmed:" : "  corrected:") << " GAZ " << FormatNumber(p.flight_path_rad) << " THZ "
              << FormatNumber(p.pitch_rad) << " DEZ " << FormatNumber(p.elevator_rad) << " TRZ "
              << FormatNumber(p.thrust_lbf) << "\n";
  }
  const auto& refs = flight->references();
  std::cout << "references: THTRIM " << FormatNumber(refs.pitch_trim_rad) << " UTRIM "
            << FormatNumber(refs.speed_trim_ft_s) << "\n";
  return cli::kExitOk;
}

int RunParams(const cli::Arguments& args) {
  auto named = ScenarioFromArguments(args);
  if (!named.ok()) return BadInput(named.status());
  std::cout << FormatAircraft(named->scenario.aircraft, "aircraft parameters: " + named->aircraft_name +
                                                            (args.Has("set") ? " with --set changes" : ""));
  return cli::kExitOk;
}

// The first line of a shipped file, without its "# ": the set's title.
std::string_view TitleOf(std::string_view text) {
  std::string_view title = text.substr(0, text.find('\n'));
  if (title.starts_with("# ")) title.remove_prefix(2);
  return title;
}

int RunAircraft(const cli::Arguments&) {
  for (auto name : ShippedAircraftNames())
    std::cout << name << std::string(14 - std::min<std::size_t>(name.size(), 13), ' ')
              << TitleOf(*ShippedAircraftText(name)) << "\n";
  return cli::kExitOk;
}

int RunSensors(const cli::Arguments&) {
  for (auto name : ShippedSensorNames())
    std::cout << name << std::string(10 - std::min<std::size_t>(name.size(), 9), ' ')
              << TitleOf(*ShippedSensorText(name)) << "\n";
  std::cout << "\nchannels a profile may name (CHANNEL.sigma, CHANNEL.bias, CHANNEL.step):\n ";
  for (const auto& channel : kTelemetryChannels)
    if (channel.kind == TelemetryChannelKind::kMeasurement) std::cout << " " << channel.name;
  std::cout << "\nand for every sample: dropout (a probability), jitter_s (seconds).\n"
               "The format is in plant/data/sensors/typical.sensors.\n";
  return cli::kExitOk;
}

std::vector<cli::Option> Joined(std::vector<cli::Option> a, const std::vector<cli::Option>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

std::vector<Command> Commands() {
  const std::vector<cli::Option> help = {{"help", "", "show this help"}};
  auto with = [&](std::vector<cli::Option> base, std::vector<cli::Option> extra) {
    base.insert(base.end(), extra.begin(), extra.end());
    base.insert(base.end(), help.begin(), help.end());
    return base;
  };
  auto without_broken = ScenarioOptions();
  std::erase_if(without_broken, [](const cli::Option& o) { return o.name == "broken"; });
  return {
      {"simulate", "fly a scenario and write its recording",
       with(ScenarioOptions(),
            Joined(MeasurementOptions(), {{"output", "FILE", "write the CSV here (default: stdout)"}})),
       RunSimulate},
      {"publish",
       "fly a scenario, or a fleet on one writer (--fleet, repeated), and publish each record as a DDS Telemetry\n"
       "sample, the aircraft interleaved in sample-time order (SIGINT or SIGTERM ends it early)\n\n"
       "  augur-plant publish --inpt 4 --tmx 8000 --cint 1 --aircraft-id 7 --speed 100\n"
       "  augur-plant publish --inpt 4 --tmx 8000 --cint 1 --tbreak 6000 --speed 100 \\\n"
       "      --fleet 1:broken=B747 --fleet 2:seed=7 --fleet 3:broken=B13,seed=9,inpt=2\n\n"
       "In a --fleet entry, NAME=VALUE items are separated by commas (a value cannot hold one) and\n"
       "named as the scenario flags; an item replaces the flag's default, or adds to it for set,\n"
       "set-broken and step. A shared --tbreak or --set-broken applies to the aircraft that have a\n"
       "broken model. Errors name the entry.",
       with(ScenarioOptions(), Joined(MeasurementOptions(), PublishOptions())), RunPublish},
      {"linearize", "linearize at t = 0 or after an accident",
       with(without_broken, {{"after-accident", "NAME|FILE", "linearize this broken model at its settled equilibrium"},
                             {"json", "", "print JSON: a_matrix, eigenvalues, time_constants_s, sampling_interval_s"}}),
       RunLinearize},
      {"trim", "print the trim iteration", with(ScenarioOptions(), {}), RunTrim},
      {"params", "print a complete aircraft parameter set",
       with({{"aircraft", "NAME|FILE", "the set to print (default B4)"},
             {"set", "NAME=VALUE", "change a constant before printing", true}},
            {}),
       RunParams},
      {"aircraft", "list the shipped aircraft parameter sets", with({}, {}), RunAircraft},
      {"sensors", "list the shipped sensor profiles and the channels a profile may name", with({}, {}), RunSensors},
  };
}

int Main(int argc, char** argv) {
  const std::string_view first = argc > 1 ? argv[1] : "";
  if (first.empty() || first == "--help" || first == "-h" || first == "help") {
    std::cout << kUsage;
    return first.empty() ? cli::kExitBadInput : cli::kExitOk;
  }
  if (first == "--version") {
    std::cout << Version() << "\n";
    return cli::kExitOk;
  }
  for (const auto& command : Commands()) {
    if (command.name != first) continue;
    auto args = cli::Arguments::Parse(command.options, argc, argv, 2);
    if (!args.ok()) return BadInput(args.status().WithContext(command.name));
    if (args->Has("help")) {
      std::cout << "usage: augur-plant " << command.name << " [options]\n"
                << command.summary << "\n\noptions:\n"
                << cli::FormatOptions(command.options);
      return cli::kExitOk;
    }
    if (!args->positional().empty())
      return BadInput(Status::InvalidArgument(std::string(command.name) + ": unexpected argument '" +
                                              args->positional().front() + "'"));
    const int code = command.run(*args);
    if (Status s = FlushStandardOutput(); !s.ok() && code == cli::kExitOk) return Fail(s, cli::kExitFailure);
    return code;
  }
  return BadInput(Status::InvalidArgument("unknown command '" + std::string(first) + "' (see augur-plant --help)"));
}

}  // namespace
}  // namespace augur::plant::tool

int main(int argc, char** argv) {
  try {
    return augur::plant::tool::Main(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "augur-plant: internal error: " << e.what() << "\n";
    return augur::cli::kExitFailure;
  }
}
