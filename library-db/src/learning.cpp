#include "augur/library/learning.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <sstream>

#include "augur/json.h"
#include "augur/library/model_reading.h"
#include "augur/library/model_validation.h"
#include "augur/number_text.h"
#include "augur/plant/aircraft_catalog.h"
#include "augur/plant/linearization.h"
#include "augur/plant/recording.h"
#include "augur/plant/sensors.h"
#include "augur/reasoning/behaviour_table.h"
#include "augur/telemetry_channels.h"

namespace augur::library {
namespace {

using reasoning::Role;

// Short names for the plant's channels, as the thesis writes them; the field's own name
// for a channel the thesis does not name and for any other column.
std::string VariableName(const std::string& field) {
  const TelemetryChannelSpec* channel = FindTelemetryChannel(field);
  return channel && !channel->thesis_name.empty() ? std::string(channel->thesis_name) : field;
}

bool AreLevels(std::span<const double> values, int levels) {
  return std::all_of(values.begin(), values.end(),
                     [levels](double x) { return x == std::floor(x) && x >= 1 && x <= levels; });
}

std::string NowUtc() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm utc{};
  gmtime_r(&now, &utc);
  char buffer[32];
  std::strftime(buffer, sizeof buffer, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return buffer;
}

void WriteMask(json::Writer& w, const reasoning::Mask& mask) {
  const auto matrix = mask.matrix();
  w.BeginArray();
  for (int r = 0; r < matrix.rows(); ++r) {
    w.BeginArray();
    for (int c = 0; c < matrix.cols(); ++c) w.Int(matrix(r, c));
    w.EndArray();
  }
  w.EndArray();
}

v1::RankedMask ToRanked(const reasoning::RankedMask& ranked) {
  v1::RankedMask out;
  *out.mutable_mask() = FromMask(ranked.mask);
  out.set_entropy_hm(ranked.quality.h_m);
  out.set_entropy_hr(ranked.quality.h_r);
  out.set_quality(ranked.quality.q);
  return out;
}

Result<std::vector<double>> Deviations(std::span<const double> values) {
  AUGUR_ASSIGN_OR_RETURN(auto deviations, reasoning::DeviationsFromMean(values));
  return std::move(deviations.values);
}

}  // namespace

Result<Analysis> Analyze(const RecordingTable& recording, const AnalysisRequest& request) {
  if (request.inputs.empty() || request.outputs.empty())
    return Status::InvalidArgument("the analysis needs at least one input and one output");
  std::vector<reasoning::Variable> variables;
  std::vector<AnalysedVariable> analysed;
  std::vector<std::vector<reasoning::Level>> columns;
  for (const auto* fields : {&request.inputs, &request.outputs}) {
    for (const auto& field : *fields) {
      AUGUR_ASSIGN_OR_RETURN(auto column, recording.Column(field));
      AnalysedVariable v{field, AreLevels(column, request.levels), std::nullopt, false, 0.0};
      if (v.already_levels) {
        auto levels = reasoning::LevelsFromNumbers(column, request.levels);
        if (!levels.ok()) return levels.status().WithContext(field);
        columns.push_back(std::move(levels).value());
      } else {
        std::vector<double> values(column.begin(), column.end());
        // A set point's levels are its values: a window's mean would shift them.
        auto set_point = reasoning::RecodingOfFewValues(values, request.levels);
        v.deviation = request.deviation && !set_point;
        if (v.deviation) {
          auto deviations = reasoning::DeviationsFromMean(values);
          if (!deviations.ok()) return deviations.status().WithContext(field);
          v.mean = deviations->mean;
          values = std::move(deviations->values);
        }
        auto recoding = set_point ? Result<reasoning::Recoding>(*set_point) : reasoning::Rekode(values, request.levels);
        if (!recoding.ok()) return recoding.status().WithContext(field);
        auto levels = recoding->Recode(values);
        if (!levels.ok()) return levels.status().WithContext(field);
        v.recoding = *recoding;
        columns.push_back(std::move(levels).value());
      }
      variables.push_back({field, fields == &request.inputs ? Role::kInput : Role::kOutput, request.levels});
      analysed.push_back(std::move(v));
    }
  }
  AUGUR_ASSIGN_OR_RETURN(auto source, reasoning::SourceModel::Create(variables));
  AUGUR_ASSIGN_OR_RETURN(auto series, reasoning::QualitativeSeries::FromColumns(
                                          std::vector<int>(variables.size(), request.levels), std::move(columns)));
  AUGUR_ASSIGN_OR_RETURN(auto candidates, reasoning::OmhisCandidates(source, request.depth));
  reasoning::SearchOptions options;
  options.max_complexity = request.max_complexity;
  options.measure = request.quality;
  options.workers = std::max(1, request.workers);
  AUGUR_ASSIGN_OR_RETURN(auto searches, reasoning::SearchOptimalMasks(source, series, candidates, options));

  Analysis analysis{source, std::move(analysed), series, {}, {}};
  for (std::size_t i = 0; i < searches.size(); ++i) {
    auto& search = searches[i];
    if (search.data_size_warning) analysis.warnings.push_back(request.outputs[i] + ": " + *search.data_size_warning);
    analysis.outputs.push_back({request.outputs[i], std::move(search)});
  }
  return analysis;
}

std::string AnalysisJson(const Analysis& analysis) {
  json::Writer w;
  w.BeginObject().Key("landmarks").BeginObject();
  for (const auto& v : analysis.variables) {
    if (!v.recoding) continue;
    w.Key(v.field).BeginArray();
    for (double landmark : v.recoding->inner_landmarks()) w.Number(landmark);
    w.EndArray();
  }
  w.EndObject().Key("outputs").BeginObject();
  for (const auto& out : analysis.outputs) {
    w.Key(out.field).BeginObject().Key("optimal");
    WriteMask(w, out.search.optimum.mask);
    w.Key("runner_up");
    if (out.search.runner_up)
      WriteMask(w, out.search.runner_up->mask);
    else
      w.Null();
    w.Key("history").BeginArray();
    for (const auto& h : out.search.history) {
      w.BeginObject().Key("complexity").Int(h.mask.complexity()).Key("mask");
      WriteMask(w, h.mask);
      w.Key("hm").Number(h.quality.h_m).Key("hr").Number(h.quality.h_r).Key("q").Number(h.quality.q);
      w.EndObject();
    }
    w.EndArray().Key("masks_evaluated").Int(out.search.masks_evaluated).EndObject();
  }
  w.EndObject().Key("warnings").BeginArray();
  for (const auto& warning : analysis.warnings) w.String(warning);
  w.EndArray().EndObject();
  return w.str() + "\n";
}

std::string AnalysisText(const Analysis& analysis) {
  std::ostringstream out;
  out << "variables (columns of the masks):";
  for (const auto& v : analysis.variables) out << " " << v.field;
  out << "\n\nrecoding\n";
  for (const auto& v : analysis.variables) {
    out << "  " << v.field << ": ";
    if (!v.recoding) {
      out << "already levels\n";
      continue;
    }
    out << "inner landmarks";
    for (double l : v.recoding->inner_landmarks()) out << " " << l;
    out << "  (range " << v.recoding->lower_limit() << " .. " << v.recoding->upper_limit();
    if (v.mean != 0.0) out << ", mean " << v.mean << " removed";
    out << ")\n";
  }
  for (const auto& o : analysis.outputs) {
    out << "\noutput " << o.field << ": " << o.search.masks_evaluated << " masks\n";
    out << "  optimal mask (Q " << o.search.optimum.quality.q << ")\n" << o.search.optimum.mask.ToString();
    if (o.search.runner_up)
      out << "  runner-up (Q " << o.search.runner_up->quality.q << ")\n" << o.search.runner_up->mask.ToString();
    out << "  mask history\n    complexity      H_m      H_r        Q\n";
    for (const auto& h : o.search.history) {
      char line[96];
      std::snprintf(line, sizeof line, "    %10d %8.4f %8.4f %8.4f\n", h.mask.complexity(), h.quality.h_m,
                    h.quality.h_r, h.quality.q);
      out << line;
    }
  }
  for (const auto& warning : analysis.warnings) out << "\nwarning: " << warning << "\n";
  return out.str();
}

namespace {

// A new model as the request describes it, learned now unless its provenance says when.
v1::Model DescribedModel(const LearnRequest& request) {
  v1::Model model;
  model.set_name(request.name);
  model.set_description(request.description);
  model.set_sampling_interval_s(request.sampling_interval_s);
  model.set_enabled(true);
  *model.mutable_provenance() = request.provenance;
  if (model.provenance().learned_at_utc().empty()) model.mutable_provenance()->set_learned_at_utc(NowUtc());
  for (const auto& tag : request.tags) model.add_tags(tag);
  return model;
}

// Adds the model's variable for an analysed column: its recoding from the shaken
// flight, its level counts in the normal flight. Returns the normal flight's levels of
// it, recoded as the model recodes.
Result<std::vector<reasoning::Level>> AddVariable(const AnalysedVariable& analysed, const reasoning::Variable& variable,
                                                  const RecordingTable& normal, v1::Model& model) {
  auto* v = model.add_variables();
  v->set_name(VariableName(analysed.field));
  v->set_role(variable.role == Role::kOutput ? v1::ROLE_OUTPUT : v1::ROLE_INPUT);
  v->set_telemetry_field(analysed.field);
  v->set_levels(static_cast<unsigned>(variable.levels));
  auto normal_column = normal.Column(analysed.field);
  if (!normal_column.ok()) return normal_column.status().WithContext("normal flight");
  std::vector<reasoning::Level> normal_levels;
  if (!analysed.recoding) {
    v->set_preprocessing(v1::PREPROCESSING_LEVELS);
    auto levels = reasoning::LevelsFromNumbers(*normal_column, variable.levels);
    if (!levels.ok()) return levels.status().WithContext("normal flight " + analysed.field);
    normal_levels = std::move(levels).value();
  } else {
    v->set_preprocessing(analysed.deviation ? v1::PREPROCESSING_DEVIATION : v1::PREPROCESSING_RAW);
    const auto inner = analysed.recoding->inner_landmarks();
    for (double landmark : inner) v->add_inner_landmarks(landmark);
    // Thesis 5.3: the outer limits are widened to the extremes of the normal flight's
    // values (deviations). They also keep the shaken flight's own range, so the training
    // counts (recoded within it) agree with the stored recoding.
    auto deviations =
        analysed.deviation
            ? Deviations(*normal_column)
            : Result<std::vector<double>>(std::vector<double>(normal_column->begin(), normal_column->end()));
    if (!deviations.ok()) return deviations.status().WithContext("normal flight " + analysed.field);
    double sum = 0;
    for (double x : *normal_column) sum += x;
    v->set_normal_mean(sum / static_cast<double>(normal_column->size()));
    const auto [lo, hi] = std::minmax_element(deviations->begin(), deviations->end());
    v->set_lower_limit(std::min(*lo, analysed.recoding->lower_limit()));
    v->set_upper_limit(std::max(*hi, analysed.recoding->upper_limit()));
    auto recoding =
        reasoning::Recoding::Create(variable.levels, {inner.begin(), inner.end()}, v->lower_limit(), v->upper_limit());
    if (!recoding.ok()) return recoding.status().WithContext(analysed.field);
    auto levels = recoding->Recode(*deviations);
    if (!levels.ok()) return levels.status().WithContext("normal flight " + analysed.field);
    normal_levels = std::move(levels).value();
  }
  std::vector<std::uint64_t> counts(static_cast<std::size_t>(variable.levels) + 2, 0);
  for (auto level : normal_levels) ++counts[level];
  for (auto count : counts) v->add_normal_level_counts(count);
  return normal_levels;
}

// The channels the pilot's inputs move (the plant's pde and ptr step the trim
// references), sorted by name, with their RMS deviation in the normal flight; a
// recording without them leaves the model unscaled.
Status AddExcitation(const RecordingTable& normal, v1::Model& model) {
  for (const char* field : {"elevator_trim_rad", "thrust_trim_lbf"}) {
    auto column = normal.Column(field);
    if (!column.ok()) continue;
    auto deviations = Deviations(*column);
    if (!deviations.ok()) return deviations.status().WithContext(std::string("normal flight ") + field);
    double squares = 0;
    for (double d : *deviations) squares += d * d;
    const double rms = std::sqrt(squares / static_cast<double>(deviations->size()));
    if (rms > 0) {
      auto* e = model.add_excitation();
      e->set_telemetry_field(field);
      e->set_rms_deviation(rms);
    }
  }
  return Status::Ok();
}

// The mask's behaviour table on `series` into `counts` (a table of v1::OutputMasks).
Status AddCounts(const reasoning::Mask& mask, const reasoning::QualitativeSeries& series,
                 google::protobuf::RepeatedPtrField<v1::BehaviourCount>& counts) {
  AUGUR_ASSIGN_OR_RETURN(auto table, reasoning::BehaviourTable::Build(mask, series));
  for (const auto& transition : table.Transitions()) {
    auto* count = counts.Add();
    for (int level : transition.input_levels) count->add_input_levels(static_cast<unsigned>(level));
    count->set_output_level(static_cast<unsigned>(transition.output_level));
    count->set_count(static_cast<std::uint64_t>(transition.count));
  }
  return Status::Ok();
}

// Each output's optimal mask and runner-up, with the optimal mask's behaviour counts in
// the shaken (training) and the normal flight.
Status AddMasks(const Analysis& analysis, const reasoning::QualitativeSeries& normal_series, v1::Model& model) {
  for (const auto& output : analysis.outputs) {
    auto* masks = model.add_masks();
    masks->set_output(VariableName(output.field));
    *masks->mutable_mask() = ToRanked(output.search.optimum);
    if (output.search.runner_up) *masks->add_runner_ups() = ToRanked(*output.search.runner_up);
    AUGUR_RETURN_IF_ERROR(AddCounts(output.search.optimum.mask, analysis.series, *masks->mutable_training_counts()));
    AUGUR_RETURN_IF_ERROR(AddCounts(output.search.optimum.mask, normal_series, *masks->mutable_normal_counts()));
  }
  return Status::Ok();
}

// The rows a watch reads from a noisy feed of `records` (in time order) at `interval`:
// for the grid instants k·interval, k in [first, first + count), the mean of the samples
// in [g - interval, g) (grid_resampler.h), the `levels` fields (the pilot's) from the
// sample nearest g; an interval that lost every sample repeats the row before it.
Result<RecordingTable> IntervalMeans(std::span<const plant::Record> records, double interval, std::size_t first,
                                     std::size_t count, const std::vector<std::string>& levels) {
  const RecordingTable table = plant::RecordingOf(records);
  AUGUR_ASSIGN_OR_RETURN(auto times, table.Column("t_s"));
  std::vector<std::span<const double>> fields;
  std::vector<bool> is_level;
  for (const auto& name : table.names()) {
    AUGUR_ASSIGN_OR_RETURN(auto column, table.Column(name));
    fields.push_back(column);
    is_level.push_back(std::find(levels.begin(), levels.end(), name) != levels.end());
  }
  std::vector<std::vector<double>> columns(fields.size());
  for (std::size_t k = first; k < first + count; ++k) {
    const double g = static_cast<double>(k) * interval;
    const auto from = std::lower_bound(times.begin(), times.end(), g - interval - 1e-9);
    const auto to = std::lower_bound(times.begin(), times.end(), g - 1e-9);
    const auto nearest = std::min(to, times.end() - 1);
    for (std::size_t c = 0; c < columns.size(); ++c) {
      const auto at = [&](auto it) { return fields[c][static_cast<std::size_t>(it - times.begin())]; };
      double value = 0;
      if (is_level[c]) {
        value = at(nearest);
      } else if (from < to) {
        for (auto it = from; it != to; ++it) value += at(it);
        value /= static_cast<double>(to - from);
      } else {
        if (columns[c].empty()) return Status::FailedPrecondition("the sensors lost every sample of the first row");
        value = columns[c].back();
      }
      columns[c].push_back(value);
    }
  }
  return RecordingTable::Create(table.names(), std::move(columns));
}

// The rows of `table` recoded as the monitor reads `model`'s variables (model_reading.h),
// deviations taken from each column's mean over the rows.
Result<reasoning::QualitativeSeries> RecodedAsRead(const v1::Model& model, const RecordingTable& table) {
  AUGUR_ASSIGN_OR_RETURN(auto generative, ToGenerativeModel(model));
  std::vector<int> levels;
  std::vector<std::vector<reasoning::Level>> columns;
  for (int c = 0; c < model.variables_size(); ++c) {
    const auto& v = model.variables(c);
    AUGUR_ASSIGN_OR_RETURN(auto column, table.Column(v.telemetry_field()));
    levels.push_back(static_cast<int>(v.levels()));
    const auto& recoding = generative.recoding(c);
    if (!recoding) {
      AUGUR_ASSIGN_OR_RETURN(auto read, reasoning::LevelsFromNumbers(column, static_cast<int>(v.levels())));
      columns.push_back(std::move(read));
      continue;
    }
    std::vector<double> values(column.begin(), column.end());
    if (v.preprocessing() == v1::PREPROCESSING_DEVIATION) {
      AUGUR_ASSIGN_OR_RETURN(values, Deviations(values));
    }
    AUGUR_ASSIGN_OR_RETURN(auto reading, ReadingRecoding(v, *recoding));
    AUGUR_ASSIGN_OR_RETURN(auto read, reading.Recode(values));
    columns.push_back(std::move(read));
  }
  return reasoning::QualitativeSeries::FromColumns(std::move(levels), std::move(columns));
}

// The sensed counts (idl/library.proto) of the shaken and normal flights' fine records.
Status AddSensedCounts(const plant::SensorProfile& sensors, double seed, std::span<const plant::Record> shaken,
                       std::span<const plant::Record> normal, double interval, std::size_t first, std::size_t rows,
                       v1::Model& model) {
  AUGUR_ASSIGN_OR_RETURN(auto source, ToSourceModel(model));
  std::vector<std::string> levels;
  for (const auto& v : model.variables())
    if (v.preprocessing() == v1::PREPROCESSING_LEVELS) levels.push_back(v.telemetry_field());
  std::vector<reasoning::QualitativeSeries> series;
  for (const auto flight : {shaken, normal}) {
    const auto measured = plant::Measure(sensors, seed, {flight.begin(), flight.end()});
    AUGUR_ASSIGN_OR_RETURN(auto table, IntervalMeans(measured, interval, first, rows, levels));
    AUGUR_ASSIGN_OR_RETURN(auto recoded, RecodedAsRead(model, table));
    series.push_back(std::move(recoded));
  }
  for (auto& masks : *model.mutable_masks()) {
    AUGUR_ASSIGN_OR_RETURN(auto mask, ToMask(source, masks.mask().mask()));
    AUGUR_RETURN_IF_ERROR(AddCounts(mask, series[0], *masks.mutable_sensed_training_counts()));
    AUGUR_RETURN_IF_ERROR(AddCounts(mask, series[1], *masks.mutable_sensed_normal_counts()));
  }
  model.mutable_provenance()->set_sensors(sensors.name);
  return Status::Ok();
}

}  // namespace

Result<v1::Model> LearnFromRecordings(const RecordingTable& shaken, const RecordingTable& normal,
                                      const LearnRequest& request, const Progress& progress) {
  AnalysisRequest analysis_request = request.analysis;
  analysis_request.deviation = true;
  if (progress) progress("optimal mask analysis of " + std::to_string(shaken.rows()) + " rows");
  AUGUR_ASSIGN_OR_RETURN(auto analysis, Analyze(shaken, analysis_request));

  v1::Model model = DescribedModel(request);
  std::vector<int> level_counts;
  std::vector<std::vector<reasoning::Level>> normal_columns;
  for (int column = 0; column < analysis.source.size(); ++column) {
    const auto& variable = analysis.source.variable(column);
    auto normal_levels = AddVariable(analysis.variables[static_cast<std::size_t>(column)], variable, normal, model);
    if (!normal_levels.ok()) return normal_levels.status();
    level_counts.push_back(variable.levels);
    normal_columns.push_back(std::move(normal_levels).value());
  }
  auto normal_series = reasoning::QualitativeSeries::FromColumns(level_counts, std::move(normal_columns));
  if (!normal_series.ok()) return normal_series.status().WithContext("normal flight");
  AUGUR_RETURN_IF_ERROR(AddExcitation(normal, model));
  AUGUR_RETURN_IF_ERROR(AddMasks(analysis, *normal_series, model));
  AUGUR_RETURN_IF_ERROR(ValidateModel(model));
  return model;
}

Result<double> SuggestedSamplingInterval(const plant::AircraftParameters& aircraft,
                                         const std::optional<plant::AircraftParameters>& broken) {
  plant::Scenario scenario;
  scenario.aircraft = aircraft;
  scenario.broken = broken;
  plant::Linearization lin;
  if (broken) {
    AUGUR_ASSIGN_OR_RETURN(auto point, plant::SettleAfterAccident(scenario));
    lin = plant::Linearize(point.model, point.references, point.state);
  } else {
    AUGUR_ASSIGN_OR_RETURN(auto flight, plant::Flight::Start(scenario));
    lin = plant::Linearize(flight.model(), flight.references(), flight.state());
  }
  if (!lin.sampling_interval_s || *lin.sampling_interval_s <= 0)
    return Status::FailedPrecondition("the linearized aircraft is not stable: no sampling interval");
  return *lin.sampling_interval_s;
}

Result<v1::Model> LearnFromScenario(const ScenarioLearnRequest& request, const Progress& progress) {
  double interval = request.learn.sampling_interval_s;
  if (interval <= 0) {
    AUGUR_ASSIGN_OR_RETURN(auto suggested, SuggestedSamplingInterval(request.aircraft, request.broken));
    interval = suggested;
  }
  // Thesis 5.4: flights start as B4 and break at the tenth interval; the first 100
  // records, where the transients are, are discarded. 2501 rows remain either way.
  constexpr int kRows = 2501, kDiscarded = 100, kBreakInterval = 10;
  const bool broken = request.broken.has_value();
  plant::Scenario shaken;
  shaken.aircraft = request.aircraft;
  shaken.broken = request.broken;
  shaken.h_max_s = request.h_max_s;
  shaken.settings.driving_function = 2;
  shaken.settings.communication_interval_s = interval;
  shaken.settings.seed = static_cast<double>(request.seed);
  shaken.settings.duration_s = (kRows - 1 + (broken ? kDiscarded : 0)) * interval;
  if (broken) shaken.settings.accident_time_s = kBreakInterval * interval;
  plant::Scenario normal = shaken;
  normal.settings.driving_function = 4;
  // CINT = 1 s (thesis 5.3), or the largest step below it that divides the interval.
  normal.settings.communication_interval_s = interval / std::ceil(interval - 1e-9);

  if (progress) progress("shaken flight (INPT=2) at CINT=" + FormatNumber(interval) + " s");
  auto shaken_records = plant::Simulate(shaken);
  if (!shaken_records.ok()) return shaken_records.status().WithContext("shaken flight");
  if (progress)
    progress("normal flight (INPT=4) at CINT=" + FormatNumber(normal.settings.communication_interval_s) +
             " s, sampled every " + FormatNumber(interval) + " s");
  auto normal_records = plant::Simulate(normal);
  if (!normal_records.ok()) return normal_records.status().WithContext("normal flight");
  auto shaken_table = plant::RecordingOf(*shaken_records);
  AUGUR_ASSIGN_OR_RETURN(auto normal_table, plant::RecordingOf(*normal_records).SampledEvery(interval));
  const std::size_t first = broken ? kDiscarded : 0;

  LearnRequest learn = request.learn;
  learn.sampling_interval_s = interval;
  learn.provenance.set_method("scenario");
  learn.provenance.add_seeds(request.seed);
  AUGUR_ASSIGN_OR_RETURN(auto model, LearnFromRecordings(shaken_table.Rows(first, kRows),
                                                         normal_table.Rows(first, kRows), learn, progress));

  AUGUR_ASSIGN_OR_RETURN(auto sensors, plant::LoadSensors(request.sensors));
  if (sensors.exact()) return model;
  plant::Scenario fine_shaken = shaken;
  fine_shaken.settings.communication_interval_s = normal.settings.communication_interval_s;
  if (progress)
    progress(
        "sensed counts: the shaken flight again at CINT=" + FormatNumber(normal.settings.communication_interval_s) +
        " s, both flights through the " + sensors.name + " sensors");
  auto fine_shaken_records = plant::Simulate(fine_shaken);
  if (!fine_shaken_records.ok()) return fine_shaken_records.status().WithContext("shaken flight at the normal CINT");
  AUGUR_RETURN_IF_ERROR(AddSensedCounts(sensors, shaken.settings.seed, *fine_shaken_records, *normal_records, interval,
                                        std::max<std::size_t>(first, 1), kRows - 1, model));
  AUGUR_RETURN_IF_ERROR(ValidateModel(model));
  return model;
}

namespace {

struct ThesisCondition {
  const char* name;
  const char* broken;  // nullptr: the nominal aircraft itself
  double interval_s;
  const char* description;
  const char* tag;
};
constexpr ThesisCondition kThesisLibrary[] = {
    {"B4", nullptr, 6, "normal cruise of the B4 aircraft (thesis 5.3)", "cruise"},
    {"B747", "B747", 11, "power approach configuration of a B747 (thesis 5.4)", "accident"},
    {"B5", "B5", 19, "angle of attack acts differently, pitch gain halved (thesis 5.5)", "accident"},
    {"B13", "B13", 16, "drag in alpha tripled, stronger elevator (thesis 5.5)", "accident"},
    {"B14", "B14", 12, "elevator barely acts on the moment (thesis 5.5)", "accident"},
};

}  // namespace

Result<std::vector<v1::Model>> LearnThesisLibrary(const ThesisLibraryRequest& request,
                                                  const std::function<Progress(const std::string&)>& progress_for) {
  AUGUR_ASSIGN_OR_RETURN(auto b4, plant::LoadAircraft("B4"));
  std::vector<v1::Model> models;
  for (const auto& condition : kThesisLibrary) {
    ScenarioLearnRequest learn;
    learn.aircraft = b4;
    if (condition.broken) {
      AUGUR_ASSIGN_OR_RETURN(auto broken, plant::LoadAircraft(condition.broken));
      learn.broken = broken;
    }
    learn.seed = request.seed;
    learn.sensors = request.sensors;
    learn.learn.name = condition.name;
    learn.learn.description = condition.description;
    learn.learn.analysis = request.analysis;
    if (learn.learn.analysis.inputs.empty()) learn.learn.analysis.inputs = kThesisInputs;
    if (learn.learn.analysis.outputs.empty()) learn.learn.analysis.outputs = kThesisOutputs;
    learn.learn.tags = {condition.tag};
    learn.learn.sampling_interval_s = request.derive_intervals ? 0 : condition.interval_s;
    if (learn.learn.sampling_interval_s <= 0) {
      AUGUR_ASSIGN_OR_RETURN(auto suggested, SuggestedSamplingInterval(learn.aircraft, learn.broken));
      learn.learn.sampling_interval_s = suggested;
    }
    learn.learn.provenance.set_tool_version(request.tool_version);
    learn.learn.provenance.set_scenario("--aircraft B4" + std::string(condition.broken ? " --broken " : "") +
                                        (condition.broken ? condition.broken : "") + " --sampling-interval " +
                                        FormatNumber(learn.learn.sampling_interval_s) + " --seed " +
                                        std::to_string(request.seed));
    const Progress progress = progress_for ? progress_for(condition.name) : Progress{};
    auto model = LearnFromScenario(learn, progress);
    if (!model.ok()) return model.status().WithContext(condition.name);
    if (progress) progress("learned");
    models.push_back(std::move(model).value());
  }
  return models;
}

}  // namespace augur::library
