// augur-eval campaign: whole flights as the service sees them, from their first sample.
//
// Each flight of a condition is a normal flight (INPT=4, CINT=1 s) of `duration_s`, the
// pilot's pulses changing size at seeded random times between `amplitude_low` and
// `amplitude_high` times the training flights' (never within `quiet_around_accident_s`
// of the accident), the accident at a seeded random time in the accident window, seen
// through the sensor profile, watched by one full monitor (the state machine of the
// service) from t = 0. Flight k of every condition flies seed first_seed + k: the same
// pilot, the same accident time, so conditions are compared flight by flight.
//
// Outcomes of a flight with an accident (its right decision: the model of the
// condition, or "unrecognised" for one the library does not hold):
//   false_alarm_before  an alarm before the accident, whatever came after
//   missed              no alarm after the accident
//   right_in_time       the right decision within `in_time_s` of the accident
//   right_late          the right decision later
//   wrong               another model adopted
//   unrecognised        "unrecognised" for a library accident
//   undecided           alarmed, and no decision by the end of the flight
// and of a healthy flight: healthy_ok, or healthy_misjudged (called unrecognised or
// adopted as another model than the initial one at some point).
//
// The blind time of a flight: its healthy time (before the accident, after the first
// warm-up) not watched by the initial model in nominal state.
//
// Thread safety: RunCampaign flies `threads` flights at once and is reentrant.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "augur/library/snapshot.h"
#include "augur/plant/flight.h"
#include "augur/plant/sensors.h"
#include "augur/service/aircraft_monitor.h"
#include "parallel.h"

namespace augur::service::eval {

struct CampaignCondition {
  std::string name;                                 // "B747", "normal", a file's path
  std::optional<plant::AircraftParameters> broken;  // none: a healthy flight
};

struct CampaignSettings {
  std::vector<CampaignCondition> conditions;
  std::uint64_t first_seed = 10001;
  int flights = 100;  // per condition
  double duration_s = 6 * 3600.0;
  double accident_earliest_s = 1.5 * 3600.0, accident_latest_s = 4.5 * 3600.0;
  double amplitude_low = 0.67, amplitude_high = 1.5;
  double mean_amplitude_interval_s = 3600.0;  // between the pilot's changes
  double quiet_around_accident_s = 600.0;     // no change this close to the accident
  double in_time_s = 1200.0;                  // a right decision later than this is late
  plant::AircraftParameters aircraft;         // before the accident (B4)
  plant::SensorProfile sensors;
  bool pilot_levels = true;
  MonitorConfig monitor;
  int threads = 2;
};

enum class FlightOutcome {
  kRightInTime,
  kRightLate,
  kFalseAlarmBefore,
  kWrong,
  kUnrecognised,
  kMissed,
  kUndecided,
  kHealthyOk,
  kHealthyMisjudged,
};
inline constexpr FlightOutcome kFlightOutcomes[] = {
    FlightOutcome::kRightInTime, FlightOutcome::kRightLate,    FlightOutcome::kFalseAlarmBefore,
    FlightOutcome::kWrong,       FlightOutcome::kUnrecognised, FlightOutcome::kMissed,
    FlightOutcome::kUndecided,   FlightOutcome::kHealthyOk,    FlightOutcome::kHealthyMisjudged};
const char* FlightOutcomeName(FlightOutcome outcome);  // "right_in_time"

// What one flight was and what the monitor made of it.
struct CampaignFlight {
  std::uint64_t seed = 0;
  std::optional<double> accident_s;  // none: healthy
  std::vector<plant::PilotAmplitudeChange> amplitude_changes;
  FlightOutcome outcome = FlightOutcome::kHealthyOk;
  int false_alarms = 0;                     // alarm episodes in healthy time
  std::vector<double> false_alarms_at_s;    // when each began
  double healthy_s = 0;                     // healthy time after the first warm-up
  double blind_s = 0;                       // of it, not watched by the initial model
  std::optional<double> detection_delay_s;  // from the accident to the first alarm after it
  std::optional<double> decision_delay_s;   // from the accident to the first decision after that alarm
  std::string decision;                     // that decision: a model, "unrecognised", or ""
  std::vector<std::string> misjudgements;   // healthy flights: what they were called, when
};

struct ConditionReport {
  CampaignCondition condition;
  std::string right;  // the right decision; "" for healthy flights
  std::vector<CampaignFlight> flights;

  int count(FlightOutcome outcome) const;
};

// One flight's scenario: the plant's flight and the campaign's draws for `seed`.
plant::Scenario CampaignScenario(const CampaignSettings& settings, const CampaignCondition& condition,
                                 std::uint64_t seed);

Result<std::vector<ConditionReport>> RunCampaign(const CampaignSettings& settings,
                                                 const library::LibrarySnapshot& library,
                                                 const Progress& progress = {});

}  // namespace augur::service::eval
