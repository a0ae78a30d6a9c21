#include "campaign.h"

#include <algorithm>
#include <cmath>

#include "augur/number_text.h"
#include "augur/plant/random.h"
#include "augur/telemetry_channels.h"
#include "evaluation.h"

namespace augur::service::eval {
namespace {

// The campaign's own draws (accident time, the pilot's changes) come from the flight's
// seed mixed once, so that they share no draw with the pilot's or the sensors' streams.
constexpr std::uint64_t kCampaignStreamSalt = 0x63616d706169676eULL;  // "campaign"

// What a flight's events and states say, sample by sample.
struct Watcher {
  const CampaignSettings& settings;
  std::optional<double> accident_s;
  CampaignFlight& flight;
  std::optional<double> watching_since_s;  // the first nominal state
  std::optional<double> last_s;
  std::optional<double> first_alarm_after_s;
  std::optional<std::pair<double, std::string>> first_decision_after;

  bool Healthy(double t_s) const { return !accident_s || t_s < *accident_s; }

  // The healthy time since the sample before, counted blind when the initial model is
  // not watching.
  void Account(double t_s, const AircraftMonitor& monitor) {
    const double end_s = accident_s ? std::min(t_s, *accident_s) : t_s;
    if (watching_since_s && last_s && *last_s < end_s) {
      const double dt = end_s - *last_s;
      flight.healthy_s += dt;
      const bool watched =
          monitor.state() == MonitorState::kNominal && monitor.current_model() == settings.monitor.initial_model;
      if (!watched) flight.blind_s += dt;
    }
    last_s = t_s;
  }

  void Take(const MonitorEvent& e) {
    if (e.kind == MonitorEvent::Kind::kStateChanged && e.state == MonitorState::kNominal && !watching_since_s)
      watching_since_s = e.time_s;
    if (e.kind == MonitorEvent::Kind::kAlarm) {
      if (Healthy(e.time_s)) {
        ++flight.false_alarms;
        flight.false_alarms_at_s.push_back(e.time_s);
      } else if (!first_alarm_after_s)
        first_alarm_after_s = e.time_s;
    }
    if (e.kind != MonitorEvent::Kind::kHypotheses || !(e.hypotheses->recognised || e.hypotheses->complete)) return;
    const std::string decision = e.hypotheses->recognised.value_or("unrecognised");
    if (Healthy(e.time_s) && decision != settings.monitor.initial_model)
      flight.misjudgements.push_back(FormatSeconds(e.time_s, 0) + ": " + decision);
    if (first_alarm_after_s && !first_decision_after) first_decision_after = {e.time_s, decision};
  }
};

FlightOutcome Classify(const CampaignFlight& flight, const std::string& right, double in_time_s) {
  if (!flight.accident_s)
    return flight.misjudgements.empty() ? FlightOutcome::kHealthyOk : FlightOutcome::kHealthyMisjudged;
  if (flight.false_alarms > 0) return FlightOutcome::kFalseAlarmBefore;
  if (!flight.detection_delay_s) return FlightOutcome::kMissed;
  if (!flight.decision_delay_s) return FlightOutcome::kUndecided;
  if (flight.decision == right)
    return *flight.decision_delay_s <= in_time_s ? FlightOutcome::kRightInTime : FlightOutcome::kRightLate;
  if (flight.decision == "unrecognised") return FlightOutcome::kUnrecognised;
  return FlightOutcome::kWrong;
}

Result<CampaignFlight> FlyOne(const CampaignSettings& settings, const CampaignCondition& condition,
                              const std::string& right, const std::shared_ptr<const library::LibrarySnapshot>& library,
                              std::uint64_t seed) {
  const plant::Scenario scenario = CampaignScenario(settings, condition, seed);
  CampaignFlight flight;
  flight.seed = seed;
  if (condition.broken) flight.accident_s = scenario.settings.accident_time_s;
  flight.amplitude_changes = scenario.amplitude_changes;
  AUGUR_ASSIGN_OR_RETURN(auto monitor, AircraftMonitor::Create(0, library, settings.monitor));
  AUGUR_ASSIGN_OR_RETURN(auto plane, plant::Flight::Start(scenario));
  plant::Sensors sensors(settings.sensors, scenario.settings.seed);
  Watcher watcher{settings, flight.accident_s, flight, {}, {}, {}, {}};
  for (;;) {
    if (const auto reading = sensors.Measure(plane.record())) {
      TelemetrySample sample;
      sample.time_s = reading->t_s;
      CopyTelemetryChannels(*reading, sample);
      if (!settings.pilot_levels) sample.pde = sample.ptr = 0.0;
      AUGUR_ASSIGN_OR_RETURN(auto events, monitor.Observe(sample));
      watcher.Account(sample.time_s, monitor);
      for (const auto& e : events) watcher.Take(e);
    }
    if (plane.finished()) break;
    AUGUR_RETURN_IF_ERROR(plane.Advance());
  }
  if (watcher.first_alarm_after_s) flight.detection_delay_s = *watcher.first_alarm_after_s - *flight.accident_s;
  if (watcher.first_decision_after) {
    flight.decision_delay_s = watcher.first_decision_after->first - *flight.accident_s;
    flight.decision = watcher.first_decision_after->second;
  }
  flight.outcome = Classify(flight, right, settings.in_time_s);
  return flight;
}

}  // namespace

const char* FlightOutcomeName(FlightOutcome outcome) {
  switch (outcome) {
    case FlightOutcome::kRightInTime: return "right_in_time";
    case FlightOutcome::kRightLate: return "right_late";
    case FlightOutcome::kFalseAlarmBefore: return "false_alarm_before";
    case FlightOutcome::kWrong: return "wrong";
    case FlightOutcome::kUnrecognised: return "unrecognised";
    case FlightOutcome::kMissed: return "missed";
    case FlightOutcome::kUndecided: return "undecided";
    case FlightOutcome::kHealthyOk: return "healthy_ok";
    case FlightOutcome::kHealthyMisjudged: return "healthy_misjudged";
  }
  return "?";
}

int ConditionReport::count(FlightOutcome outcome) const {
  int n = 0;
  for (const auto& flight : flights) n += flight.outcome == outcome ? 1 : 0;
  return n;
}

plant::Scenario CampaignScenario(const CampaignSettings& settings, const CampaignCondition& condition,
                                 std::uint64_t seed) {
  plant::Scenario s = NormalFlight(settings.aircraft, condition.broken, seed, settings.duration_s);
  // The draws are the same whatever the condition: flight k of a healthy condition is
  // flight k of an accident without its accident.
  plant::SplitMix64 draws(plant::SplitMix64(seed ^ kCampaignStreamSalt).Next());
  const double accident_s = std::round(draws.Uniform(settings.accident_earliest_s, settings.accident_latest_s));
  if (condition.broken) s.settings.accident_time_s = accident_s;
  for (double t = 0;;) {
    t += -settings.mean_amplitude_interval_s * std::log(1.0 - draws.Uniform(0.0, 1.0));
    const double factor = draws.Uniform(settings.amplitude_low, settings.amplitude_high);
    if (t >= settings.duration_s) break;
    if (std::abs(t - accident_s) < settings.quiet_around_accident_s) continue;
    s.amplitude_changes.push_back({std::round(t), factor});
  }
  return s;
}

Result<std::vector<ConditionReport>> RunCampaign(const CampaignSettings& settings,
                                                 const library::LibrarySnapshot& library, const Progress& progress) {
  if (settings.conditions.empty()) return Status::InvalidArgument("the campaign has no conditions");
  if (settings.flights < 1) return Status::InvalidArgument("the campaign needs at least one flight per condition");
  if (!(settings.accident_earliest_s <= settings.accident_latest_s) ||
      settings.accident_latest_s >= settings.duration_s)
    return Status::InvalidArgument("the accident window must lie within the flight");
  const auto snapshot = std::make_shared<const library::LibrarySnapshot>(library);
  std::vector<ConditionReport> reports;
  for (const auto& condition : settings.conditions) {
    ConditionReport report{condition, "", std::vector<CampaignFlight>(static_cast<std::size_t>(settings.flights))};
    if (condition.broken) report.right = library.Find(condition.name) ? condition.name : "unrecognised";
    reports.push_back(std::move(report));
  }
  const std::int64_t per_condition = settings.flights;
  const auto total = static_cast<std::int64_t>(reports.size()) * per_condition;
  const auto seed_of = [&](std::int64_t i) {
    return settings.first_seed + static_cast<std::uint64_t>(i % per_condition);
  };
  AUGUR_RETURN_IF_ERROR(ForEachIndex(
      total, settings.threads, progress,
      [&](std::int64_t i) -> Status {
        ConditionReport& report = reports[static_cast<std::size_t>(i / per_condition)];
        AUGUR_ASSIGN_OR_RETURN(auto flight, FlyOne(settings, report.condition, report.right, snapshot, seed_of(i)));
        report.flights[static_cast<std::size_t>(i % per_condition)] = std::move(flight);
        return Status::Ok();
      },
      [&](std::int64_t i) {
        return reports[static_cast<std::size_t>(i / per_condition)].condition.name + " seed " +
               std::to_string(seed_of(i));
      }));
  return reports;
}

}  // namespace augur::service::eval
