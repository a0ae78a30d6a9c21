// augur-eval: how good the monitor's decisions are, over many seeded flights of the
// plant flown in-process.
#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <exception>
#include <iostream>
#include <map>
#include <sstream>
#include <tuple>

#include "augur/atomic_file.h"
#include "augur/cli.h"
#include "augur/json.h"
#include "augur/library/learning.h"
#include "augur/library/library_reader.h"
#include "augur/library/model_validation.h"
#include "augur/number_text.h"
#include "augur/plant/aircraft_catalog.h"
#include "augur/printable.h"
#include "augur/service/monitor_settings.h"
#include "campaign.h"
#include "commands.h"

namespace augur::service::eval {
namespace {

constexpr std::string_view kUsage = R"(augur-eval: measure the monitor's decisions over seeded flights of the plant

usage: augur-eval detect --true B747|B5|B13|B14|normal|FILE [options]
       augur-eval recognize --true CONDITION[,CONDITION...] [--compare] [options]
       augur-eval trace --true B747|B5|B13|B14|normal|FILE [--seeds N] [options]
       augur-eval campaign [--conditions CONDITION,...] [--seeds A-B] [options]

  detect     the delay from the accident to the first alarm, per flight; with
             --true normal, alarm episodes per hour of normal flight
  recognize  the whole monitor from just before the accident to its decision: a
             confusion row per condition (an "unrecognised" column; right for an
             accident outside the library, e.g. ICING, AFTCG, FLAPJAM) and the time
             from the accident to the right decision
  trace      one flight through the whole monitor: every state change, the alarm
             with its evidence, the ranked hypotheses with theirs
  campaign   whole flights from their first sample, as the service sees them (6 h
             by default, the accident at a seeded time in --accident-window, the
             pilot's pulses changing size at seeded times): per condition the outcome
             of every flight (right_in_time, right_late, false_alarm_before, wrong,
             unrecognised, missed, undecided; healthy_ok, healthy_misjudged), detection
             delays, times to the right decision, false alarms per hour, blind time.
             One flight per seed of --seeds for every condition.

Flights: B4 in normal flight (INPT=4, CINT=1 s), seeded; the accident at --at
(campaign: at a seeded time in --accident-window).
The library: --db FILE, or the thesis's library learned from the plant in-process.
Exit codes: 0 done, 1 the evaluation failed, 2 bad input.
)";

std::vector<cli::Option> Options() {
  return {
      {"true", "CONDITION", "the aircraft's true condition after --at: a broken model, or normal"},
      {"at", "SECONDS", "time of the accident (default 6000, thesis 5.6)"},
      {"seeds", "A-B", "the seeds of the flights (default 1-20)"},
      {"mode", "thesis|augur", "decision rules: augur (the default) or thesis (chapter 5 literally)"},
      {"tune", "KNOB=VALUE", "a monitor setting; the knobs are listed below", true},
      {"db", "FILE", "the library (default: learn the thesis's from the plant)"},
      {"threads", "N", "flights flown at once (default 2)"},
      {"duration", "SECONDS", "length of each flight (default: as long as the evaluation needs)"},
      {"set", "NAME=VALUE", "a constant of the aircraft before the accident", true},
      {"set-broken", "NAME=VALUE", "a constant of the broken aircraft (e.g. DDE=0.0015)", true},
      {"sensors", "NAME|FILE",
       "the instruments between the aircraft and the monitor: exact (default), typical, poor, "
       "or a .sensors file (augur-plant sensors lists them)"},
      {"no-pilot-levels", "", "the monitor gets pde = ptr = 0 (unknown), as from a publisher without pilot levels"},
      {"compare", "", "recognize: also the thesis's rules and Augur's variants, side by side"},
      {"conditions", "LIST",
       "campaign: the conditions, comma separated (default the library's four accidents, normal and the six outside it)"},
      {"accident-window", "A-B", "campaign: the accident's seconds are drawn in A..B (default 5400-16200)"},
      {"amplitude", "LOW-HIGH", "campaign: the pilot's pulses change to LOW..HIGH times their size (default 0.67-1.5)"},
      {"report", "DIR", "also write DIR/report.md with SVG figures"},
      {"json", "", "print the results as JSON"},
      {"help", "", "show this help"},
  };
}

Result<std::pair<std::uint64_t, std::uint64_t>> SeedRange(const std::string& text) {
  const auto dash = text.find('-');
  const std::string a = text.substr(0, dash), b = dash == std::string::npos ? a : text.substr(dash + 1);
  std::uint64_t first = 0, last = 0;
  const auto parse = [](const std::string& s, std::uint64_t& v) {
    const auto [end, error] = std::from_chars(s.data(), s.data() + s.size(), v);
    return !s.empty() && error == std::errc() && end == s.data() + s.size();
  };
  if (!parse(a, first) || !parse(b, last) || last < first)
    return Status::InvalidArgument("--seeds '" + text + "' is not A-B with A <= B");
  if (last - first >= 1000000) return Status::InvalidArgument("--seeds '" + text + "': at most 1,000,000 flights");
  return std::pair{first, last};
}

Result<double> SecondsOption(const cli::Arguments& args, const char* option, double fallback) {
  const auto text = args.Value(option);
  if (!text) return fallback;
  auto value = ParseNumber(*text);
  if (!value.ok()) return value.status().WithContext(std::string("--") + option);
  if (*value < 0) return Status::InvalidArgument(std::string("--") + option + " must not be negative");
  return *value;
}

Status ApplySets(const cli::Arguments& args, const char* option, plant::AircraftParameters& set) {
  for (const auto& text : args.Values(option)) {
    auto assignment = plant::ParseAssignment(text);
    if (!assignment.ok()) return assignment.status().WithContext(std::string("--") + option);
    AUGUR_RETURN_IF_ERROR(
        plant::SetAircraftParameter(set, assignment->name, assignment->value).WithContext(std::string("--") + option));
  }
  return Status::Ok();
}

Result<library::LibrarySnapshot> LoadLibrary(const cli::Arguments& args) {
  if (auto db = args.Value("db")) {
    AUGUR_ASSIGN_OR_RETURN(auto reader, library::LibraryReader::Open(*db));
    return *reader.snapshot();
  }
  std::cerr << "augur-eval: learning the thesis's library from the plant\n";
  AUGUR_ASSIGN_OR_RETURN(auto models, library::LearnThesisLibrary({}));
  library::LibrarySnapshot snapshot;
  for (const auto& model : models) {
    AUGUR_ASSIGN_OR_RETURN(auto runnable, library::ToGenerativeModel(model));
    snapshot.all.push_back(model);
    snapshot.models.push_back({model, std::move(runnable)});
  }
  return snapshot;
}

// The library's models learn from flights of their provenance's seeds (the normal
// flight of a seed is the one augur-eval flies): figures on those seeds are in sample.
void WarnOfTrainingSeeds(const library::LibrarySnapshot& library, const EvalOptions& options) {
  std::map<std::uint64_t, std::string> models_of_seed;
  for (const auto& model : library.models)
    for (const std::uint64_t seed : model.stored.provenance().seeds())
      if (seed >= options.first_seed && seed <= options.last_seed)
        models_of_seed[seed] += (models_of_seed[seed].empty() ? "" : ", ") + model.stored.name();
  for (const auto& [seed, models] : models_of_seed)
    std::cerr << "augur-eval: warning: seed " << seed << " is a training seed of the library (" << Printable(models)
              << "): its figures are in sample; report on seeds the library was not trained on\n";
}

int RunDetect(const cli::Arguments& args, const EvalFlight& flight, const library::LibrarySnapshot& library,
              const EvalOptions& options) {
  auto report = EvaluateDetection(flight, library, options, ProgressLine("detect " + flight.truth));
  if (!report.ok()) return Fail(report.status(), cli::kExitFailure);
  std::vector<double> delays;
  int missed = 0;
  for (const auto& d : report->delay_s) d ? delays.push_back(*d) : void(++missed);
  const library::LoadedModel* cruise = library.Find(options.monitor.initial_model);
  if (!cruise) return Fail(Status::NotFound("the library has no model '" + options.monitor.initial_model + "'"), 1);
  const double interval = cruise->model.sampling_interval_s();
  if (auto directory = args.Value("report")) {
    ReportData data;
    data.title = "augur-eval detect --true " + flight.truth + ", seeds " + std::to_string(options.first_seed) + "-" +
                 std::to_string(options.last_seed);
    data.mode = DecisionModeName(options.monitor.detector.mode);
    char line[160];
    std::snprintf(line, sizeof line, "%d false alarm episodes in %.1f h of normal flight: %.2f per hour",
                  report->alarm_episodes, report->watched_hours, report->false_alarms_per_hour());
    data.summary.emplace_back(line);
    if (flight.broken) data.detection_delay_s = report->delay_s;
    data.sample_interval_s = interval;
    if (Status s = AddExampleFlight(flight, library, options.first_seed, options.monitor, data); !s.ok())
      return Fail(s, cli::kExitFailure);
    if (Status s = WriteReport(*directory, data); !s.ok()) return Fail(s, cli::kExitFailure);
    std::cerr << "augur-eval: report written to " << *directory << "/report.md\n";
  }
  if (args.Has("json")) {
    json::Writer w;
    w.BeginObject()
        .Key("true")
        .String(flight.truth)
        .Key("mode")
        .String(DecisionModeName(options.monitor.detector.mode));
    if (flight.broken) {
      w.Key("detection_delay_s").BeginArray();
      for (const auto& d : report->delay_s) d ? w.Number(*d) : w.Null();
      w.EndArray().Key("missed").Int(missed);
    }
    w.Key("false_alarms_per_hour").Number(report->false_alarms_per_hour());
    w.Key("alarm_episodes").Int(report->alarm_episodes).Key("watched_hours").Number(report->watched_hours);
    w.EndObject();
    std::cout << w.str() << "\n";
    return cli::kExitOk;
  }
  std::printf("condition %s, %zu flights, %s mode\n", flight.truth.c_str(), report->delay_s.size(),
              DecisionModeName(options.monitor.detector.mode));
  if (flight.broken) {
    if (!delays.empty()) {
      const Stats s = Summarise(delays);
      std::printf("detection delay: median %.0f s (%.1f samples of %.0f s), 95th percentile %.0f s, max %.0f s\n",
                  s.median, s.median / interval, interval, s.p95, s.max);
    }
    std::printf("missed: %d\n", missed);
  }
  std::printf("false alarm episodes: %d in %.1f h of watched normal flight = %.2f per hour\n", report->alarm_episodes,
              report->watched_hours, report->false_alarms_per_hour());
  return cli::kExitOk;
}

std::string Levels(const std::vector<int>& values) {
  std::string out;
  for (int v : values) out += (out.empty() ? "" : " ") + std::to_string(v);
  return out;
}

int RunTrace(const EvalFlight& flight, const library::LibrarySnapshot& library, const EvalOptions& options) {
  auto events = TraceFlight(flight, library, options.first_seed, options.monitor);
  if (!events.ok()) return Fail(events.status(), cli::kExitFailure);
  std::printf(
      "B4 in normal flight (INPT=4, CINT=1 s, seed %llu)%s\n", static_cast<unsigned long long>(options.first_seed),
      flight.broken ? (", becoming " + flight.truth + " at " + FormatNumber(flight.accident_s) + " s").c_str() : "");
  for (const auto& e : *events) {
    switch (e.kind) {
      case MonitorEvent::Kind::kStateChanged:
        std::printf("%8.0f s  %-12s %s\n", e.time_s, MonitorStateName(e.state), e.detail.c_str());
        break;
      case MonitorEvent::Kind::kAlarm:
        std::printf(
            "%8.0f s  ALARM        %s: saturation [%s], %s\n", e.time_s, e.detail.c_str(),
            Levels(e.alarm->saturation).c_str(),
            e.alarm->errors.empty()
                ? ("evidence " + FormatNumber(std::round(e.alarm->evidence * 10) / 10) + " bits").c_str()
                : ("errors [" + Levels(e.alarm->errors) + "], filter " + FormatNumber(e.alarm->evidence)).c_str());
        break;
      case MonitorEvent::Kind::kHypotheses: {
        const auto& h = *e.hypotheses;
        if (!h.recognised && !h.complete) {  // a provisional ranking: one line
          std::printf("%8.0f s  provisional ", e.time_s);
          for (const auto& m : h.ranked)
            if (m.verdict != Verdict::kNotTried) std::printf(" %s %.2f", m.model.c_str(), m.score_bits);
          std::printf(" (bits/row)\n");
          break;
        }
        std::printf("%8.0f s  HYPOTHESES   %s (confidence %.2f)\n", e.time_s, e.detail.c_str(), h.confidence);
        int rank = 0;
        for (const auto& m : h.ranked) {
          if (options.monitor.detector.mode == DecisionMode::kThesis)
            std::printf("             %d. %-6s %-10s alarms %d/10, |error| %d:", ++rank, m.model.c_str(),
                        VerdictName(m.verdict), m.alarms, m.error_sum);
          else
            std::printf("             %d. %-6s %-10s", ++rank, m.model.c_str(), VerdictName(m.verdict));
          // A reason names the model's variables, which a library (--db) may spell with any text.
          for (const auto& r : m.reasons) std::printf(" %s;", Printable(r).c_str());
          std::printf("\n");
        }
        break;
      }
      case MonitorEvent::Kind::kSampleRejected:
        std::printf("%8.0f s  rejected     %s\n", e.time_s, e.detail.c_str());
        break;
      case MonitorEvent::Kind::kTimeBaseRestarted:
        std::printf("%8.0f s  time base    %s\n", e.time_s, e.detail.c_str());
        break;
    }
  }
  return cli::kExitOk;
}

void PrintHelp() {
  std::cout << kUsage << "\noptions:\n"
            << cli::FormatOptions(Options()) << "\nknobs of --tune (KNOB=VALUE):\n"
            << MonitorKnobHelp();
}

// The seeds, the decision rules and their knobs, the threads.
Result<EvalOptions> EvalOptionsFrom(const cli::Arguments& args, const std::string& mode,
                                    const std::string& default_seeds) {
  EvalOptions options;
  AUGUR_ASSIGN_OR_RETURN(auto seeds, SeedRange(args.Value("seeds").value_or(default_seeds)));
  options.first_seed = seeds.first;
  options.last_seed = seeds.second;
  options.monitor.detector.mode = mode == "augur" ? DecisionMode::kAugur : DecisionMode::kThesis;
  for (const auto& text : args.Values("tune"))
    AUGUR_RETURN_IF_ERROR(TuneMonitor(options.monitor, text).WithContext("--tune"));
  if (auto threads = args.Value("threads")) {
    auto n = ParseNumber(*threads);
    if (!n.ok() || *n < 1 || *n > 256 || *n != std::floor(*n))
      return Status::InvalidArgument("--threads must be an integer 1..256");
    options.threads = static_cast<int>(*n);
  }
  AUGUR_RETURN_IF_ERROR(options.monitor.Validate().WithContext("--tune"));
  return options;
}

// "A-B" as two numbers A <= B.
Result<std::pair<double, double>> NumberRange(const cli::Arguments& args, const char* option,
                                              std::pair<double, double> fallback) {
  const auto text = args.Value(option);
  if (!text) return fallback;
  const auto dash = text->find('-', 1);
  auto a = ParseNumber(text->substr(0, dash));
  auto b = dash == std::string::npos ? a : ParseNumber(text->substr(dash + 1));
  if (!a.ok() || !b.ok() || *b < *a)
    return Status::InvalidArgument(std::string("--") + option + " '" + *text + "' is not A-B with A <= B");
  return std::pair{*a, *b};
}

constexpr std::string_view kCampaignConditions = "B747,B5,B13,B14,normal,ICING,AFTCG,FLAPJAM,TAILDMG,WINGTIP,LEDAMAGE";

Result<CampaignSettings> CampaignFrom(const cli::Arguments& args, const EvalOptions& options,
                                      const plant::SensorProfile& sensors) {
  CampaignSettings settings;
  AUGUR_ASSIGN_OR_RETURN(auto aircraft, plant::LoadAircraft("B4"));
  settings.aircraft = aircraft;
  AUGUR_RETURN_IF_ERROR(ApplySets(args, "set", settings.aircraft));
  const std::string names = args.Value("conditions").value_or(std::string(kCampaignConditions));
  for (std::size_t begin = 0; begin <= names.size();) {
    const std::size_t comma = std::min(names.find(',', begin), names.size());
    CampaignCondition condition{names.substr(begin, comma - begin), std::nullopt};
    begin = comma + 1;
    if (condition.name != "normal") {
      AUGUR_ASSIGN_OR_RETURN(auto broken, plant::LoadAircraft(condition.name).WithContext("--conditions"));
      AUGUR_RETURN_IF_ERROR(ApplySets(args, "set-broken", broken));
      condition.broken = broken;
    }
    settings.conditions.push_back(std::move(condition));
  }
  settings.first_seed = options.first_seed;
  settings.flights = static_cast<int>(options.last_seed - options.first_seed + 1);
  AUGUR_ASSIGN_OR_RETURN(settings.duration_s, SecondsOption(args, "duration", settings.duration_s));
  AUGUR_ASSIGN_OR_RETURN(
      auto window, NumberRange(args, "accident-window", {settings.accident_earliest_s, settings.accident_latest_s}));
  std::tie(settings.accident_earliest_s, settings.accident_latest_s) = window;
  if (settings.accident_latest_s >= settings.duration_s)
    return Status::InvalidArgument("--accident-window: the accident window must lie within the flight (--duration " +
                                   FormatNumber(settings.duration_s) + " s)");
  AUGUR_ASSIGN_OR_RETURN(auto amplitude,
                         NumberRange(args, "amplitude", {settings.amplitude_low, settings.amplitude_high}));
  if (!(amplitude.first > 0)) return Status::InvalidArgument("--amplitude must be positive");
  std::tie(settings.amplitude_low, settings.amplitude_high) = amplitude;
  settings.sensors = sensors;
  settings.pilot_levels = !args.Has("no-pilot-levels");
  settings.monitor = options.monitor;
  settings.threads = options.threads;
  return settings;
}

// The command line, for a report to say how it is made again.
std::string CommandLine(int argc, char** argv) {
  std::string line = "augur-eval";
  for (int i = 1; i < argc; ++i) line += " " + std::string(argv[i]);
  return line;
}

int Main(int argc, char** argv) {
  const std::string_view command = argc > 1 ? argv[1] : "";
  if (command.empty() || command == "--help" || command == "-h") {
    PrintHelp();
    return command.empty() ? cli::kExitBadInput : cli::kExitOk;
  }
  if (command != "detect" && command != "recognize" && command != "trace" && command != "campaign")
    return Fail(Status::InvalidArgument("unknown command '" + std::string(command) + "' (see augur-eval --help)"),
                cli::kExitBadInput);
  auto args = cli::Arguments::Parse(Options(), argc, argv, 2);
  if (!args.ok()) return Fail(args.status(), cli::kExitBadInput);
  if (args->Has("help")) {
    PrintHelp();
    return cli::kExitOk;
  }
  const std::string mode = args->Value("mode").value_or("augur");
  if (mode != "thesis" && mode != "augur")
    return Fail(Status::InvalidArgument("--mode must be thesis or augur"), cli::kExitBadInput);

  auto sensors = plant::LoadSensors(args->Value("sensors").value_or("exact"));
  if (!sensors.ok()) return Fail(sensors.status().WithContext("--sensors"), cli::kExitBadInput);
  auto options = EvalOptionsFrom(*args, mode, command == "campaign" ? "10001-10100" : "1-20");
  if (!options.ok()) return Fail(options.status(), cli::kExitBadInput);
  if (command == "campaign") {
    if (args->Has("true") || args->Has("at"))
      return Fail(Status::InvalidArgument("campaign takes --conditions and --accident-window, not --true and --at"),
                  cli::kExitBadInput);
    auto settings = CampaignFrom(*args, *options, *sensors);
    if (!settings.ok()) return Fail(settings.status(), cli::kExitBadInput);
    auto library = LoadLibrary(*args);
    if (!library.ok()) return Fail(library.status(), cli::kExitBadInput);
    WarnOfTrainingSeeds(*library, *options);
    const int code = RunCampaignCommand(*args, *settings, *library, CommandLine(argc, argv));
    if (Status s = FlushStandardOutput(); !s.ok() && code == cli::kExitOk) return Fail(s, cli::kExitFailure);
    return code;
  }
  const std::string truths = args->Value("true").value_or("");
  if (truths.empty()) return Fail(Status::InvalidArgument("give --true CONDITION"), cli::kExitBadInput);
  auto at = SecondsOption(*args, "at", 6000);
  auto duration = SecondsOption(*args, "duration", 0);
  if (!at.ok()) return Fail(at.status(), cli::kExitBadInput);
  if (!duration.ok()) return Fail(duration.status(), cli::kExitBadInput);
  std::vector<EvalFlight> flights;
  for (std::size_t begin = 0; begin <= truths.size();) {
    const std::size_t comma = std::min(truths.find(',', begin), truths.size());
    EvalFlight flight;
    flight.aircraft = *plant::LoadAircraft("B4");
    flight.truth = truths.substr(begin, comma - begin);
    begin = comma + 1;
    if (flight.truth != "normal") {
      auto broken = plant::LoadAircraft(flight.truth);
      if (!broken.ok()) return Fail(broken.status().WithContext("--true"), cli::kExitBadInput);
      flight.broken = *broken;
    } else if (command == "recognize") {
      return Fail(Status::InvalidArgument("recognize needs an accident: --true B747, B5, B13, B14 or a file"),
                  cli::kExitBadInput);
    }
    if (Status s = ApplySets(*args, "set", flight.aircraft); !s.ok()) return Fail(s, cli::kExitBadInput);
    if (flight.broken)
      if (Status s = ApplySets(*args, "set-broken", *flight.broken); !s.ok()) return Fail(s, cli::kExitBadInput);
    flight.accident_s = *at;
    flight.duration_s = *duration;
    flight.sensors = *sensors;
    flight.pilot_levels = !args->Has("no-pilot-levels");
    flights.push_back(std::move(flight));
  }
  if (command != "recognize" && flights.size() != 1)
    return Fail(Status::InvalidArgument(std::string(command) + " takes one --true condition"), cli::kExitBadInput);
  if (command != "recognize" && args->Has("compare"))
    return Fail(Status::InvalidArgument("--compare is an option of recognize"), cli::kExitBadInput);
  const EvalFlight& flight = flights.front();

  auto library = LoadLibrary(*args);
  if (!library.ok()) return Fail(library.status(), cli::kExitBadInput);
  WarnOfTrainingSeeds(*library, *options);
  const int code = command == "detect"  ? RunDetect(*args, flight, *library, *options)
                   : command == "trace" ? RunTrace(flight, *library, *options)
                                        : RunRecognize(*args, flights, *library, *options);
  if (Status s = FlushStandardOutput(); !s.ok() && code == cli::kExitOk) return Fail(s, cli::kExitFailure);
  return code;
}

}  // namespace
}  // namespace augur::service::eval

int main(int argc, char** argv) {
  try {
    return augur::service::eval::Main(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "augur-eval: internal error: " << e.what() << "\n";
    return augur::cli::kExitFailure;
  }
}
