#include "wire_copy.h"

#include <cstring>

#include "augur/wire_columns.h"
#include "augur/wire_qos.h"
#include "fleet_view.h"

namespace augur::console {
namespace {

// The console's enums are the wire's (records.h: augur/wire_names.h, held to the
// generated enumerators by idl/wire_names_check.cpp).
// The console calls a service stalled where the service stops its watchdog's pings.
static_assert(kIngestStalledAfter_s == AUGUR_WIRE_INGEST_STALLED_S);

template <std::size_t N>
std::string Text(const char (&bounded)[N]) {
  return std::string(bounded, strnlen(bounded, N));
}

// `value` as the console's enum whose last enumerator is `last`. The field's bytes are
// read as an integer: loading a C++ enum that holds a value outside its enumerators'
// range is undefined, and a newer service may send one.
template <typename Enum, typename Wire>
Result<Enum> EnumOf(const Wire& value, Enum last, const char* field) {
  std::int32_t raw = 0;
  static_assert(sizeof value == sizeof raw, "the generated enums are 32-bit");
  std::memcpy(&raw, &value, sizeof raw);
  const auto n = static_cast<long long>(raw);
  if (n < 0 || n > static_cast<long long>(last))
    return Status::InvalidArgument(std::string(field) + " has the unknown value " + std::to_string(n));
  return static_cast<Enum>(n);
}

}  // namespace

Result<StatusRecord> Copy(const augur_wire_MonitorStatus& w) {
  StatusRecord s;
  s.aircraft = w.aircraft_id;
  s.service_id = w.service_id;
  AUGUR_ASSIGN_OR_RETURN(s.state, EnumOf(w.state, MonitorState::kUnrecognised, "MonitorStatus.state"));
  s.state_since_s = w.state_since_s;
  AUGUR_ASSIGN_OR_RETURN(s.mode, EnumOf(w.mode, DecisionMode::kAugur, "MonitorStatus.mode"));
  s.current_model = Text(w.current_model);
  s.samples_seen = w.samples_seen;
  for (std::uint32_t i = 0; i < w.rejected._length; ++i) {
    AUGUR_ASSIGN_OR_RETURN(const RejectCause cause, EnumOf(w.rejected._buffer[i].cause, RejectCause::kTimeRange,
                                                           "MonitorStatus.rejected.cause"));
    s.rejected.emplace_back(cause, w.rejected._buffer[i].samples);
  }
  s.gaps = w.gaps;
  s.last_sample_time_s = w.last_sample_time_s;
  AUGUR_ASSIGN_OR_RETURN(s.feed, EnumOf(w.feed, FeedState::kLost, "MonitorStatus.feed"));
  s.data_age_s = w.data_age_s;
  return s;
}

Result<AlarmRecord> Copy(const augur_wire_Alarm& w) {
  AlarmRecord a;
  a.aircraft = w.aircraft_id;
  AUGUR_ASSIGN_OR_RETURN(a.state, EnumOf(w.state, AlarmState::kUnrecognised, "Alarm.state"));
  a.since_s = w.since_s;
  a.raised_s = w.raised_s;
  AUGUR_ASSIGN_OR_RETURN(a.mode, EnumOf(w.mode, DecisionMode::kAugur, "Alarm.mode"));
  a.watching_model = Text(w.watching_model);
  a.saturation_alarm = w.saturation_alarm;
  a.filter_average_levels = w.filter_average_levels;
  a.surprise_cusum_bits = w.surprise_cusum_bits;
  for (std::uint32_t i = 0; i < w.outputs._length; ++i) {
    const augur_wire_AlarmOutput& o = w.outputs._buffer[i];
    a.outputs.push_back(
        {Text(o.output), o.measured_level, o.saturation, o.forecast_error_levels, o.guessed_forecast, o.surprise_bits});
  }
  a.recognised_model = Text(w.recognised_model);
  a.recognition_confidence = w.recognition_confidence;
  return a;
}

Result<HypothesesRecord> Copy(const augur_wire_Hypotheses& w) {
  HypothesesRecord h;
  h.aircraft = w.aircraft_id;
  h.consultation = w.consultation;
  h.time_s = w.time_s;
  AUGUR_ASSIGN_OR_RETURN(h.mode, EnumOf(w.mode, DecisionMode::kAugur, "Hypotheses.mode"));
  h.complete = w.complete;
  h.recognised = w.recognised;
  h.recognised_model = Text(w.recognised_model);
  h.confidence = w.confidence;
  h.models_consulted = w.models_consulted;
  for (std::uint32_t i = 0; i < w.ranked._length; ++i) {
    const augur_wire_Hypothesis& m = w.ranked._buffer[i];
    HypothesisRecord r;
    r.model = Text(m.model);
    r.priority_position = m.priority_position;
    AUGUR_ASSIGN_OR_RETURN(r.verdict, EnumOf(m.verdict, Verdict::kNotTried, "Hypotheses.ranked.verdict"));
    for (std::uint32_t k = 0; k < m.reasons._length; ++k) r.reasons.push_back(Text(m.reasons._buffer[k]));
    r.ruled_out = m.ruled_out;
    r.rows = m.rows;
    r.score_bits = m.score_bits;
    r.excess_surprise_bits = m.excess_surprise_bits;
    r.level_divergence_bits = m.level_divergence_bits;
    r.excitation_factor = m.excitation_factor;
    r.alarms = m.alarms;
    r.error_sum_levels = m.error_sum_levels;
    r.strategy = Text(m.strategy);
    h.ranked.push_back(std::move(r));
  }
  return h;
}

HealthRecord Copy(const augur_wire_ServiceHealth& w) {
  return {w.service_id,
          w.process_id,
          w.up_since_utc_s,
          w.reported_utc_s,
          Text(w.software_version),
          w.library_snapshot_version,
          w.library_models_enabled,
          w.library_models_skipped,
          w.aircraft_monitored,
          w.ingest_samples_per_s,
          w.samples_rejected,
          w.errors,
          Text(w.last_error),
          w.last_error_utc_s,
          w.new_aircraft_refused,
          w.last_refused_aircraft_id,
          w.last_refused_utc_s,
          w.ingest_turn_age_s,
          w.health_period_s};
}

TelemetryRecord Copy(const augur_wire_Telemetry& w) {
  TelemetryRecord record{w.aircraft_id, w.time_s, {}};
  // In Channel's order: the wire's columns after the time.
  for (std::size_t k = 0; k < kChannelCount; ++k) record.values[k] = w.*wire::kRecordingColumns[k + 1].member;
  return record;
}

}  // namespace augur::console
