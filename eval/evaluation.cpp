#include "evaluation.h"

#include <algorithm>

#include "augur/plant/flight.h"
#include "augur/service/consultation.h"
#include "augur/service/nominal_watch.h"
#include "augur/service/watch_rows.h"
#include "augur/telemetry_channels.h"
#include "parallel.h"

namespace augur::service::eval {
namespace {

// Hours of watched normal flight in one evaluation flight without an accident.
constexpr double kNormalWatchedHours = 3.0;

Result<std::vector<TelemetrySample>> Fly(const EvalFlight& flight, std::uint64_t seed, double duration_s) {
  plant::Scenario s = NormalFlight(flight.aircraft, flight.broken, seed, duration_s);
  if (flight.broken) s.settings.accident_time_s = flight.accident_s;
  AUGUR_ASSIGN_OR_RETURN(auto records, plant::Simulate(s));
  std::vector<TelemetrySample> samples;
  samples.reserve(records.size());
  plant::Sensors sensors(flight.sensors, s.settings.seed);
  for (const auto& record : records) {
    const auto reading = sensors.Measure(record);
    if (!reading) continue;  // lost
    TelemetrySample sample;
    sample.time_s = reading->t_s;
    CopyTelemetryChannels(*reading, sample);
    if (!flight.pilot_levels) sample.pde = sample.ptr = 0.0;
    samples.push_back(sample);
  }
  return samples;
}

// Runs `task(seed, slot)` for every seed of the options on their workers.
template <class Task>
Status ForEachSeed(const EvalOptions& options, const Progress& progress, Task task) {
  if (options.last_seed < options.first_seed) return Status::InvalidArgument("the seed range is empty");
  const auto total = static_cast<std::int64_t>(options.last_seed - options.first_seed + 1);
  const auto seed = [&](std::int64_t i) { return options.first_seed + static_cast<std::uint64_t>(i); };
  return ForEachIndex(
      total, options.threads, progress, [&](std::int64_t i) { return task(seed(i), static_cast<std::size_t>(i)); },
      [&](std::int64_t i) { return "seed " + std::to_string(seed(i)); });
}

}  // namespace

plant::Scenario NormalFlight(const plant::AircraftParameters& aircraft,
                             const std::optional<plant::AircraftParameters>& broken, std::uint64_t seed,
                             double duration_s) {
  plant::Scenario s;
  s.aircraft = aircraft;
  s.broken = broken;
  s.settings.driving_function = 4;
  s.settings.communication_interval_s = 1;
  s.settings.seed = static_cast<double>(seed);
  s.settings.duration_s = duration_s;
  return s;
}

Result<std::vector<MonitorEvent>> TraceFlight(const EvalFlight& flight, const library::LibrarySnapshot& library,
                                              std::uint64_t seed, const MonitorConfig& config) {
  AUGUR_ASSIGN_OR_RETURN(auto example, FlyExample(flight, library, seed, config));
  return std::move(example.events);
}

Result<ExampleFlight> FlyExample(const EvalFlight& flight, const library::LibrarySnapshot& library, std::uint64_t seed,
                                 const MonitorConfig& config) {
  const library::LoadedModel* cruise = library.Find(config.initial_model);
  if (!cruise) return Status::NotFound("the library has no enabled model '" + config.initial_model + "'");
  const double duration = flight.duration_s > 0 ? flight.duration_s
                                                : flight.accident_s + config.stabilisation_s() +
                                                      RequiredSpan_s(library, config.consultation) + 120;
  AUGUR_ASSIGN_OR_RETURN(auto samples, Fly(flight, seed, duration));
  AUGUR_ASSIGN_OR_RETURN(auto monitor,
                         AircraftMonitor::Create(0, std::make_shared<const library::LibrarySnapshot>(library), config));
  AUGUR_ASSIGN_OR_RETURN(auto detector, Detector::Create(*cruise, config.detector));
  AUGUR_ASSIGN_OR_RETURN(auto resampler, WatchRows::Create(*cruise, config.max_gap_s, config.detector.mode));
  ExampleFlight example;
  for (int column : cruise->model.source_model().output_columns())
    example.outputs.push_back(cruise->model.source_model().variable(column).name);
  for (const auto& sample : samples) {
    AUGUR_ASSIGN_OR_RETURN(auto events, monitor.Observe(sample));
    for (auto& e : events) example.events.push_back(std::move(e));
    for (const auto& row : resampler.Push(sample)) {
      AUGUR_ASSIGN_OR_RETURN(auto judged, detector.Observe(row));
      if (judged) example.rows.push_back(std::move(*judged));
    }
  }
  return example;
}

Result<DetectionReport> EvaluateDetection(const EvalFlight& flight, const library::LibrarySnapshot& library,
                                          const EvalOptions& options, const Progress& progress) {
  const library::LoadedModel* cruise = library.Find(options.monitor.initial_model);
  if (!cruise) return Status::NotFound("the library has no enabled model '" + options.monitor.initial_model + "'");
  const double interval = cruise->model.sampling_interval_s();
  const auto& detector_config = options.monitor.detector;
  const int warmup_rows = detector_config.mode == DecisionMode::kThesis ? detector_config.thesis.warmup_rows
                                                                        : detector_config.augur.warmup_rows;
  const double warmup_s = warmup_rows * interval;
  const double duration = flight.duration_s > 0 ? flight.duration_s
                          : flight.broken       ? flight.accident_s + 60 * interval
                                                : warmup_s + kNormalWatchedHours * 3600;
  const auto seeds = static_cast<std::size_t>(options.last_seed - options.first_seed + 1);
  std::vector<std::optional<double>> delays(seeds);
  std::vector<int> episodes(seeds, 0);
  std::vector<double> watched_s(seeds, 0.0);
  AUGUR_RETURN_IF_ERROR(ForEachSeed(options, progress, [&](std::uint64_t seed, std::size_t slot) -> Status {
    AUGUR_ASSIGN_OR_RETURN(auto samples, Fly(flight, seed, duration));
    AUGUR_ASSIGN_OR_RETURN(auto detector, Detector::Create(*cruise, detector_config));
    AUGUR_ASSIGN_OR_RETURN(auto resampler, WatchRows::Create(*cruise, options.monitor.max_gap_s, detector_config.mode));
    bool in_alarm = false;
    for (const auto& sample : samples)
      for (const auto& row : resampler.Push(sample)) {
        AUGUR_ASSIGN_OR_RETURN(auto judged, detector.Observe(row));
        if (!judged) continue;
        const bool alarm = judged->alarm;
        const bool before_accident = !flight.broken || row.time_s <= flight.accident_s;
        if (before_accident) {
          watched_s[slot] += interval;
          if (alarm && !in_alarm) ++episodes[slot];
        } else if (alarm && !delays[slot]) {
          delays[slot] = row.time_s - flight.accident_s;
        }
        in_alarm = alarm;
      }
    return Status::Ok();
  }));
  DetectionReport report;
  report.delay_s = std::move(delays);
  for (std::size_t i = 0; i < seeds; ++i) {
    report.alarm_episodes += episodes[i];
    report.watched_hours += watched_s[i] / 3600.0;
  }
  return report;
}

std::vector<double> RecognitionReport::time_to_recognition_s(const std::string& truth) const {
  std::vector<double> times;
  for (const auto& outcome : per_seed)
    if (outcome.top == truth && outcome.decided_s) times.push_back(*outcome.decided_s - accident_s);
  return times;
}

Result<RecognitionReport> EvaluateRecognition(const EvalFlight& flight, const library::LibrarySnapshot& library,
                                              const EvalOptions& options, const Progress& progress) {
  if (!flight.broken) return Status::InvalidArgument("recognition needs an accident (--true MODEL)");
  const library::LoadedModel* cruise = library.Find(options.monitor.initial_model);
  if (!cruise) return Status::NotFound("the library has no enabled model '" + options.monitor.initial_model + "'");
  const double interval = cruise->model.sampling_interval_s();
  const auto& detector = options.monitor.detector;
  const int warmup_rows =
      detector.mode == DecisionMode::kThesis ? detector.thesis.warmup_rows : detector.augur.warmup_rows;
  // The monitor starts so that its warm-up ends just before the accident; the flight
  // lasts for a detection within 40 minutes and one complete consultation.
  const double start = std::max(0.0, flight.accident_s - (warmup_rows + 1) * interval);
  const double duration = flight.duration_s > 0 ? flight.duration_s
                                                : flight.accident_s + 2400 + options.monitor.stabilisation_s() +
                                                      RequiredSpan_s(library, options.monitor.consultation) + 120;
  const auto snapshot = std::make_shared<const library::LibrarySnapshot>(library);
  const auto seeds = static_cast<std::size_t>(options.last_seed - options.first_seed + 1);
  std::vector<RecognitionOutcome> outcomes(seeds);
  AUGUR_RETURN_IF_ERROR(ForEachSeed(options, progress, [&](std::uint64_t seed, std::size_t slot) -> Status {
    AUGUR_ASSIGN_OR_RETURN(auto samples, Fly(flight, seed, duration));
    AUGUR_ASSIGN_OR_RETURN(auto monitor, AircraftMonitor::Create(0, snapshot, options.monitor));
    RecognitionOutcome& outcome = outcomes[slot];
    outcome.top = "undetected";
    for (const auto& sample : samples) {
      if (sample.time_s < start) continue;
      AUGUR_ASSIGN_OR_RETURN(auto events, monitor.Observe(sample));
      for (auto& e : events) {
        if (e.time_s <= flight.accident_s) continue;
        if (e.kind == MonitorEvent::Kind::kAlarm && !outcome.alarm_s) outcome.alarm_s = e.time_s;
        if (e.kind != MonitorEvent::Kind::kHypotheses) continue;
        std::vector<std::string> ranking;
        for (const auto& m : e.hypotheses->ranked) ranking.push_back(m.model);
        outcome.rankings.emplace_back(e.time_s, std::move(ranking));
        if (e.hypotheses->recognised || e.hypotheses->complete) {
          outcome.top = e.hypotheses->recognised.value_or("unrecognised");
          outcome.decided_s = e.time_s;
          outcome.decision = std::move(e.hypotheses);
        }
      }
      if (outcome.decided_s) break;
    }
    if (outcome.alarm_s && !outcome.decided_s) outcome.top = "undecided";
    return Status::Ok();
  }));
  RecognitionReport report;
  report.flights = static_cast<int>(seeds);
  report.accident_s = flight.accident_s;
  for (const auto& outcome : outcomes) ++report.top[outcome.top];
  report.per_seed = std::move(outcomes);
  return report;
}

}  // namespace augur::service::eval
