// What the fleet (fleet.h) says changed after one of its calls: the samples to publish
// on Alarm, Hypotheses and MonitorStatus, each carrying its record, the aircraft
// forgotten, the log lines, and a failure of the monitor. A record is the core's own
// value of what its topic says (idl/augur.idl), copied from the fleet when the call
// returned: the node's outbox turns it into its wire message without reading the fleet
// again (service/node/outbox.h), and several changes to one aircraft in one call each
// publish the state the call left, as they did when the node read the fleet.
//
// Thread safety: plain values.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "augur/service/admission.h"
#include "augur/service/aircraft_monitor.h"
#include "augur/status.h"
#include "augur/wire_names.h"

namespace augur::service {

// The wire's enums, with their names (augur/wire_names.h).
using FeedState = wire_names::FeedState;
const char* FeedStateName(FeedState feed);  // "live", "stale", "lost"
using AlarmState = wire_names::AlarmState;

// Where an aircraft's alarm stands: the Alarm topic's content.
struct AlarmRecord {
  AlarmState state = AlarmState::kClear;
  double since_s = 0;                      // sample time the state began
  double raised_s = 0;                     // sample time of the row that raised the alarm
  std::string watching_model;              // whose forecasts failed
  std::vector<std::string> output_fields;  // its outputs' telemetry fields, as when it raised
  std::optional<Judgement> evidence;       // that row
  std::string recognised_model;
  double confidence = 0;
};

// One consultation's ranking: the Hypotheses topic's content.
struct HypothesesRecord {
  int consultation = 0;  // 1, 2, ... per aircraft
  double time_s = 0;     // sample time of the consultation
  ConsultationResult result;
  // Per ranked model, in ranking order: its recommended strategy in the library the
  // fleet holds, "" when that library has no such model.
  std::vector<std::string> strategies;
};

// What the MonitorStatus topic says about an aircraft, but for the data's age, which
// is counted when the status is written (from last_arrival).
struct StatusRecord {
  MonitorState state = MonitorState::kWarmingUp;
  double state_since_s = 0;  // sample time the state began
  std::string current_model;
  std::int64_t samples_seen = 0;
  std::map<RejectCause, std::int64_t> rejected;  // by the monitor: only the causes seen
  std::int64_t refused_rate = 0;                 // by the fleet's rate limit (REJECT_RATE)
  std::int64_t gaps = 0;
  std::optional<double> last_sample_time_s;
  FeedState feed = FeedState::kLive;
  MonotonicTime last_arrival{};  // of the last accepted sample
};

// One sample to publish about one aircraft.
struct Publication {
  enum class Topic { kAlarm, kHypotheses, kStatus };
  AircraftId aircraft;
  std::variant<AlarmRecord, HypothesesRecord, StatusRecord> record;

  // The topic the record is published on.
  Topic topic() const;
};

// An aircraft dropped from the fleet: its instances are to be unregistered.
struct Forgotten {
  AircraftId aircraft;
  int consultations;  // the latest Hypotheses instance; 0 when none was published
};

// What one call changed: the publications in order, the aircraft forgotten, the log
// lines, and a failure of the monitor itself (counted by the node as a service error).
struct FleetOutcome {
  std::vector<Publication> publish;
  std::vector<Forgotten> forgotten;
  std::vector<std::string> log;
  std::optional<Status> error;
};

}  // namespace augur::service
