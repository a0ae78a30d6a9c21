// The service's side of the wire: a Telemetry sample read into the monitor's
// TelemetrySample, and the Alarm, Hypotheses, MonitorStatus and ServiceHealth samples
// built from the records a Publication carries (augur/service/publication.h) and the
// health's figures (idl/augur.idl).
//
// The core's enums are the wire's (augur/wire_names.h, held to the generated ones by
// idl/wire_names_check.cpp), so they are cast; the monitor's RejectCause goes through
// WireCause.
//
// A message object owns the storage its sample's sequences point into, so it is
// neither copied nor moved; build it, write its sample(), let it go. Texts longer than
// their bound are cut short and end with "...".
//
// Thread safety: plain values.
#pragma once

#include <array>
#include <chrono>
#include <string>
#include <vector>

#include "augur.h"
#include "augur/service/publication.h"

namespace augur::service::node {

TelemetrySample FromWire(const augur_wire_Telemetry& wire);

class AlarmMessage {
 public:
  AlarmMessage(AircraftId aircraft, const AlarmRecord& alarm, DecisionMode mode);
  AlarmMessage(const AlarmMessage&) = delete;
  AlarmMessage& operator=(const AlarmMessage&) = delete;
  const augur_wire_Alarm& sample() const { return sample_; }

 private:
  std::vector<augur_wire_AlarmOutput> outputs_;
  augur_wire_Alarm sample_{};
};

class HypothesesMessage {
 public:
  HypothesesMessage(AircraftId aircraft, const HypothesesRecord& hypotheses, DecisionMode mode);
  HypothesesMessage(const HypothesesMessage&) = delete;
  HypothesesMessage& operator=(const HypothesesMessage&) = delete;
  const augur_wire_Hypotheses& sample() const { return sample_; }

 private:
  std::vector<augur_wire_Hypothesis> ranked_;
  std::vector<std::array<char, augur_wire_MAX_REASON_CHARS + 1>> reasons_;
  augur_wire_Hypotheses sample_{};
};

class StatusMessage {
 public:
  // The data's age is `now` less the status's last arrival.
  StatusMessage(AircraftId aircraft, const StatusRecord& status, std::int32_t service_id, DecisionMode mode,
                MonotonicTime now);
  StatusMessage(const StatusMessage&) = delete;
  StatusMessage& operator=(const StatusMessage&) = delete;
  const augur_wire_MonitorStatus& sample() const { return sample_; }

 private:
  std::array<augur_wire_RejectedSamples, augur_wire_MAX_REJECT_CAUSES> rejected_{};
  augur_wire_MonitorStatus sample_{};
};

// The figures of one ServiceHealth report.
struct HealthFigures {
  std::int32_t service_id;
  std::int32_t process_id;
  double up_since_utc_s;
  double reported_utc_s;
  std::int64_t library_version;
  std::int32_t models_enabled;
  std::int32_t models_skipped;
  std::int32_t aircraft;
  double ingest_samples_per_s;
  std::int64_t samples_rejected;
  std::int64_t errors;
  std::string last_error;
  double last_error_utc_s;
  std::int64_t new_aircraft_refused;
  std::int32_t last_refused_aircraft_id;
  double last_refused_utc_s;
  double ingest_turn_age_s;
  double health_period_s;
};
augur_wire_ServiceHealth HealthSample(const HealthFigures& figures);

}  // namespace augur::service::node
