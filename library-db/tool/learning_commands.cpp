// analyze, learn, bootstrap: the optimal mask analysis and the learning of models.
#include <charconv>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "augur/library/learning.h"
#include "augur/library/model_validation.h"
#include "augur/number_text.h"
#include "augur/plant/aircraft_catalog.h"
#include "augur/plant/sensors.h"
#include "augur/recording.h"
#include "commands.h"

namespace augur::library::tool {
namespace {

std::vector<std::string> SplitList(const std::string& text) {
  std::vector<std::string> items;
  std::istringstream in(text);
  for (std::string item; std::getline(in, item, ',');)
    if (!item.empty()) items.push_back(item);
  return items;
}

Result<double> Number(const cli::Arguments& args, const char* option, double fallback) {
  const auto text = args.Value(option);
  if (!text) return fallback;
  double value = 0;
  const auto [end, error] = std::from_chars(text->data(), text->data() + text->size(), value);
  if (text->empty() || error != std::errc() || end != text->data() + text->size() || !std::isfinite(value))
    return Status::InvalidArgument(std::string("--") + option + ": '" + *text + "' is not a number");
  return value;
}

Result<int> Integer(const cli::Arguments& args, const char* option, int fallback, int low, int high) {
  AUGUR_ASSIGN_OR_RETURN(auto value, Number(args, option, fallback));
  if (value != std::floor(value) || value < low || value > high)
    return Status::InvalidArgument(std::string("--") + option + " must be an integer in " + std::to_string(low) + ".." +
                                   std::to_string(high));
  return static_cast<int>(value);
}

// The analysis options shared by analyze and learn.
Result<AnalysisRequest> AnalysisFromArguments(const cli::Arguments& args) {
  AnalysisRequest request;
  request.inputs = args.Has("inputs") ? SplitList(*args.Value("inputs")) : kThesisInputs;
  request.outputs = args.Has("outputs") ? SplitList(*args.Value("outputs")) : kThesisOutputs;
  request.deviation = args.Has("deviation");
  auto levels = Integer(args, "levels", 3, 2, 9);
  auto complexity = Integer(args, "max-complexity", 5, 2, 8);
  auto depth = Integer(args, "depth", 2, 1, 6);
  auto workers = Integer(args, "workers", 2, 1, 64);
  for (const auto* r : {&levels, &complexity, &depth, &workers})
    if (!r->ok()) return r->status();
  request.levels = *levels;
  request.max_complexity = *complexity;
  request.depth = *depth;
  request.workers = *workers;
  const std::string quality = args.Value("quality").value_or("tables");
  if (quality == "tables")
    request.quality = reasoning::QualityMeasure::kTableComplexity;
  else if (quality == "eq34")
    request.quality = reasoning::QualityMeasure::kFormula34;
  else if (quality == "ratio")
    request.quality = reasoning::QualityMeasure::kObservationRatio;
  else
    return Status::InvalidArgument("--quality must be tables, eq34 or ratio");
  return request;
}

// "FIELDS, comma separated (default a,b)": the help of --inputs and --outputs.
std::string FieldsHelp(std::string_view what, const std::vector<std::string>& fields) {
  std::string help = std::string(what) + " fields, comma separated (default ";
  for (std::size_t i = 0; i < fields.size(); ++i) help += (i ? "," : "") + fields[i];
  return help + ")";
}

std::vector<cli::Option> AnalysisOptions() {
  static const std::string inputs_help = FieldsHelp("input", kThesisInputs) + "; pde,ptr are the simulator's levels";
  static const std::string outputs_help = FieldsHelp("output", kThesisOutputs);
  return {
      {"inputs", "FIELDS", inputs_help},
      {"outputs", "FIELDS", outputs_help},
      {"levels", "N", "recoding levels (default 3, the thesis's rekode)"},
      {"max-complexity", "N", "largest mask complexity searched (default 5)"},
      {"depth", "N", "mask depth: rows - 1 (default 2)"},
      {"quality", "tables|eq34|ratio", "quality measure (default tables, thesis 4.4)"},
      {"workers", "N", "search threads (default 2)"},
  };
}

// Progress lines on stderr with the time since the start.
Progress ProgressFor(const std::string& name) {
  const auto start = std::chrono::steady_clock::now();
  return [name, start](std::string_view step) {
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    char stamp[16];
    std::snprintf(stamp, sizeof stamp, "%6.2f s", s);
    std::cerr << "augur-library: [" << name << " " << stamp << "] " << step << "\n";
  };
}

int RunAnalyze(const cli::Arguments& args) {
  if (args.positional().size() != 1) return Usage("analyze: give one recording (CSV)");
  auto request = AnalysisFromArguments(args);
  if (!request.ok()) return Fail(request.status());
  auto recording = ReadCsvFile(args.positional().front());
  if (!recording.ok()) return Fail(recording.status());
  if (args.Has("every")) {
    auto every = Number(args, "every", 0);
    if (!every.ok()) return Fail(every.status());
    auto sampled = recording->SampledEvery(*every);
    if (!sampled.ok()) return Fail(sampled.status());
    recording = std::move(sampled).value();
  }
  auto analysis = Analyze(*recording, *request);
  if (!analysis.ok()) return Fail(analysis.status().WithContext(args.positional().front()));
  std::cout << (args.Has("json") ? AnalysisJson(*analysis) : AnalysisText(*analysis));
  return cli::kExitOk;
}

Result<std::optional<plant::AircraftParameters>> OptionalAircraft(const cli::Arguments& args, const char* option) {
  const auto name = args.Value(option);
  if (!name) return std::optional<plant::AircraftParameters>();
  auto set = plant::LoadAircraft(*name);
  if (!set.ok()) return set.status().WithContext(std::string("--") + option);
  return std::optional<plant::AircraftParameters>(*set);
}

std::string ScenarioText(const std::string& aircraft, const std::string& broken, double interval, std::uint64_t seed) {
  std::string text = "--aircraft " + aircraft;
  if (!broken.empty()) text += " --broken " + broken;
  return text + " --sampling-interval " + FormatNumber(interval) + " --seed " + std::to_string(seed);
}

// The models, as one all-or-nothing import.
Status Store(const cli::Arguments& args, std::vector<v1::Model> models) {
  v1::LibraryFile file;
  file.set_format_version(kFormatVersion);
  for (auto& model : models) *file.add_models() = std::move(model);
  const auto mode = args.Has("replace") ? ImportMode::kReplace : ImportMode::kAddOnly;
  return WriteLibrary(args, [&](Library& library) { return library.Import(file, mode); });
}

// --sensors, checked before any flight is flown.
Result<std::string> SensorsArgument(const cli::Arguments& args) {
  const std::string sensors = args.Value("sensors").value_or("typical");
  AUGUR_RETURN_IF_ERROR(plant::LoadSensors(sensors).status().WithContext("--sensors"));
  return sensors;
}

constexpr const char* kSensorsHelp =
    "the instruments the sensed counts (a watch's tables on a noisy feed) are measured through: typical "
    "(default), poor, a .sensors file, or exact for none";

int RunLearn(const cli::Arguments& args) {
  if (args.positional().size() != 1) return Usage("learn: give the new model's name");
  auto analysis = AnalysisFromArguments(args);
  if (!analysis.ok()) return Fail(analysis.status());
  auto interval = Number(args, "sampling-interval", 0);
  auto seed = Integer(args, "seed", 555, 0, 2147483647);
  if (!interval.ok()) return Fail(interval.status());
  if (!seed.ok()) return Fail(seed.status());
  if (args.Has("sampling-interval") && !(*interval >= kMinSamplingInterval_s && *interval <= kMaxSamplingInterval_s))
    return Usage("learn: --sampling-interval must be " + FormatNumber(kMinSamplingInterval_s) + ".." +
                 FormatNumber(kMaxSamplingInterval_s) + " s, the intervals the monitor runs");
  const bool from_recordings = args.Has("shaken") || args.Has("normal");
  for (const char* scenario_only : {"aircraft", "broken", "seed", "sensors"})
    if (from_recordings && args.Has(scenario_only))
      return Usage(std::string("learn: --") + scenario_only + " is for learning from the plant, not from recordings");
  // Refuse what would fail at the end before the flights and the search run (without
  // creating the library: a failed learn leaves no file behind).
  {
    const std::string& name = args.positional().front();
    if (Status s = ValidateName(name, "model"); !s.ok()) return Fail(s);
    std::error_code none;
    if (std::filesystem::file_size(LibraryPath(args), none) > 0 && !none) {  // an empty file becomes the library
      auto library = OpenLibrary(args, /*create=*/false);
      if (!library.ok()) return Fail(library.status());
      if (!args.Has("replace") && library->Get(name).ok())
        return Fail(Status::InvalidArgument("model '" + name + "' is already in the library (use --replace)"));
    }
  }
  LearnRequest learn;
  learn.name = args.positional().front();
  learn.analysis = *analysis;
  learn.sampling_interval_s = *interval;
  learn.tags = args.Values("tag");
  learn.provenance.set_tool_version("augur-library 0.1.0");
  const Progress progress = ProgressFor(learn.name);

  Result<v1::Model> model = Status::Internal("unset");
  if (from_recordings) {
    if (!args.Has("shaken") || !args.Has("normal") || *interval <= 0)
      return Usage("learn: from recordings give --shaken FILE, --normal FILE and --sampling-interval S");
    auto shaken = ReadCsvFile(*args.Value("shaken"));
    if (!shaken.ok()) return Fail(shaken.status());
    auto normal = ReadCsvFile(*args.Value("normal"));
    if (!normal.ok()) return Fail(normal.status());
    // A recording made at a finer interval is read at the model's.
    auto shaken_rows = shaken->SampledEvery(*interval);
    auto normal_rows = normal->SampledEvery(*interval);
    if (!shaken_rows.ok()) return Fail(shaken_rows.status());
    if (!normal_rows.ok()) return Fail(normal_rows.status());
    learn.description = args.Value("description").value_or("learned from " + *args.Value("shaken"));
    learn.provenance.set_method("recordings");
    learn.provenance.add_recordings(*args.Value("shaken"));
    learn.provenance.add_recordings(*args.Value("normal"));
    model = LearnFromRecordings(*shaken_rows, *normal_rows, learn, progress);
  } else {
    ScenarioLearnRequest request;
    auto aircraft = plant::LoadAircraft(args.Value("aircraft").value_or("B4"));
    if (!aircraft.ok()) return Fail(aircraft.status().WithContext("--aircraft"));
    auto broken = OptionalAircraft(args, "broken");
    if (!broken.ok()) return Fail(broken.status());
    request.aircraft = *aircraft;
    request.broken = *broken;
    request.seed = static_cast<std::uint64_t>(*seed);
    auto sensors = SensorsArgument(args);
    if (!sensors.ok()) return Fail(sensors.status());
    request.sensors = *sensors;
    const std::string broken_name = args.Value("broken").value_or("");
    learn.description = args.Value("description")
                            .value_or(broken_name.empty() ? "the aircraft " + args.Value("aircraft").value_or("B4")
                                                          : "after the accident " + broken_name);
    request.learn = learn;
    if (request.learn.sampling_interval_s <= 0) {
      auto suggested = SuggestedSamplingInterval(request.aircraft, request.broken);
      if (!suggested.ok()) return Fail(suggested.status());
      request.learn.sampling_interval_s = *suggested;
      progress("sampling interval " + FormatNumber(*suggested) + " s, from the linearization");
    }
    request.learn.provenance.set_scenario(ScenarioText(args.Value("aircraft").value_or("B4"), broken_name,
                                                       request.learn.sampling_interval_s, request.seed));
    model = LearnFromScenario(request, progress);
  }
  if (!model.ok()) return Fail(model.status().WithContext("learn " + learn.name));
  if (Status s = Store(args, {std::move(model).value()}); !s.ok()) return Fail(s);
  progress("stored in " + LibraryPath(args));
  return cli::kExitOk;
}

int RunBootstrap(const cli::Arguments& args) {
  auto seed = Integer(args, "seed", 555, 0, 2147483647);
  if (!seed.ok()) return Fail(seed.status());
  auto analysis = AnalysisFromArguments(args);
  if (!analysis.ok()) return Fail(analysis.status());
  ThesisLibraryRequest request;
  request.analysis = *analysis;
  request.seed = static_cast<std::uint64_t>(*seed);
  request.derive_intervals = args.Has("derive-intervals");
  auto sensors = SensorsArgument(args);
  if (!sensors.ok()) return Fail(sensors.status());
  request.sensors = *sensors;
  request.tool_version = "augur-library 0.1.0 bootstrap";
  auto models = LearnThesisLibrary(request, ProgressFor);
  if (!models.ok()) return Fail(models.status().WithContext("bootstrap"));
  const std::size_t learned = models->size();
  if (Status s = Store(args, std::move(models).value()); !s.ok()) return Fail(s);
  std::cout << "bootstrapped " << learned << " models into " << LibraryPath(args) << "\n";
  return cli::kExitOk;
}

std::vector<cli::Option> With(std::vector<cli::Option> options, std::vector<cli::Option> more) {
  options.insert(options.end(), more.begin(), more.end());
  return options;
}

}  // namespace

std::vector<Command> LearningCommands() {
  return {
      {"analyze", "RECORDING.csv [options]", "optimal mask analysis of a recording, nothing stored",
       With(AnalysisOptions(), {{"deviation", "", "remove each recoded field's mean first (thesis 5.2)"},
                                {"every", "SECONDS", "read the recording every SECONDS (by t_s)"},
                                {"json", "", "print the landmarks, masks and histories as JSON"}}),
       RunAnalyze},
      {"learn", "NAME (--aircraft A [--broken B] | --shaken F --normal F --sampling-interval S)",
       "learn a model from a plant scenario or a recording pair, and store it",
       With(AnalysisOptions(), {{"aircraft", "NAME|FILE", "aircraft before the accident (default B4)"},
                                {"broken", "NAME|FILE", "the condition to learn (after the accident at 10 intervals)"},
                                {"shaken", "FILE", "recording of a shaken flight: masks and inner landmarks"},
                                {"normal", "FILE", "recording of a normal flight: outer limits, level distribution"},
                                {"sampling-interval", "SECONDS", "the model's interval (default: the linearization's)"},
                                {"seed", "N", "plant seed (default 555)"},
                                {"sensors", "NAME|FILE", kSensorsHelp},
                                {"description", "TEXT", "what the model is"},
                                {"tag", "TAG", "a tag (flight phase, aircraft type)", true},
                                {"replace", "", "replace a model of the same name"}}),
       RunLearn},
      {"bootstrap", "", "learn the thesis's library (B4, B747, B5, B13, B14) from the plant",
       With(AnalysisOptions(), {{"derive-intervals", "", "use the linearization's intervals, not 6/11/19/16/12 s"},
                                {"seed", "N", "plant seed (default 555)"},
                                {"sensors", "NAME|FILE", kSensorsHelp},
                                {"replace", "", "replace models of the same names"}}),
       RunBootstrap},
  };
}

}  // namespace augur::library::tool
