#include "wire_messages.h"

#include <algorithm>
#include <cstring>

#include "augur/telemetry_channels.h"
#include "augur/wire_qos.h"

namespace augur::service::node {
namespace {

// The wire's enums follow the monitor's order (idl/augur.idl says so); kept honest here.
static_assert(augur_wire_MONITOR_WARMING_UP == static_cast<int>(MonitorState::kWarmingUp));
static_assert(augur_wire_MONITOR_NOMINAL == static_cast<int>(MonitorState::kNominal));
static_assert(augur_wire_MONITOR_ALARM == static_cast<int>(MonitorState::kAlarm));
static_assert(augur_wire_MONITOR_STABILISING == static_cast<int>(MonitorState::kStabilising));
static_assert(augur_wire_MONITOR_COLLECTING == static_cast<int>(MonitorState::kCollecting));
static_assert(augur_wire_MONITOR_CONSULTING == static_cast<int>(MonitorState::kConsulting));
static_assert(augur_wire_MONITOR_RECOGNISED == static_cast<int>(MonitorState::kRecognised));
static_assert(augur_wire_MONITOR_UNRECOGNISED == static_cast<int>(MonitorState::kUnrecognised));
static_assert(augur_wire_VERDICT_ACCEPTED == static_cast<int>(Verdict::kAccepted));
static_assert(augur_wire_VERDICT_PUT_ASIDE == static_cast<int>(Verdict::kPutAside));
static_assert(augur_wire_VERDICT_REJECTED == static_cast<int>(Verdict::kRejected));
static_assert(augur_wire_VERDICT_NOT_TRIED == static_cast<int>(Verdict::kNotTried));
static_assert(augur_wire_ALARM_CLEAR == static_cast<int>(AlarmState::kClear));
static_assert(augur_wire_ALARM_RAISED == static_cast<int>(AlarmState::kRaised));
static_assert(augur_wire_ALARM_RECOGNISED == static_cast<int>(AlarmState::kRecognised));
static_assert(augur_wire_ALARM_UNRECOGNISED == static_cast<int>(AlarmState::kUnrecognised));
static_assert(augur_wire_FEED_LIVE == static_cast<int>(FeedState::kLive));
static_assert(augur_wire_FEED_STALE == static_cast<int>(FeedState::kStale));
static_assert(augur_wire_FEED_LOST == static_cast<int>(FeedState::kLost));
static_assert(augur_wire_REJECT_NON_FINITE == static_cast<int>(RejectCause::kNonFinite));
static_assert(augur_wire_REJECT_NOT_INCREASING == static_cast<int>(RejectCause::kNotIncreasing));
static_assert(augur_wire_REJECT_WRONG_AIRCRAFT == static_cast<int>(RejectCause::kWrongAircraft));

// The service takes the sample times the wire promises publishers (wire_qos.h).
static_assert(kMaxTime_s == AUGUR_WIRE_MAX_TIME_S);
static_assert(MonitorConfig{}.max_time_jump_s == AUGUR_WIRE_DEFAULT_MAX_TIME_JUMP_S);

augur_wire_RejectCause WireCause(RejectCause cause) {
  // The wire's REJECT_RATE (the service's own) comes between the monitor's causes.
  switch (cause) {
    case RejectCause::kNonFinite: return augur_wire_REJECT_NON_FINITE;
    case RejectCause::kNotIncreasing: return augur_wire_REJECT_NOT_INCREASING;
    case RejectCause::kWrongAircraft: return augur_wire_REJECT_WRONG_AIRCRAFT;
    case RejectCause::kNotALevel: return augur_wire_REJECT_NOT_A_LEVEL;
    case RejectCause::kTimeJump: return augur_wire_REJECT_TIME_JUMP;
    case RejectCause::kTimeRange: return augur_wire_REJECT_TIME_RANGE;
  }
  return augur_wire_REJECT_NON_FINITE;
}

// `text` into a bounded string of `size` bytes (its bound + 1), cut short with "...".
void CopyText(char* to, std::size_t size, std::string_view text) {
  if (text.size() < size) {
    std::memcpy(to, text.data(), text.size());
    to[text.size()] = '\0';
    return;
  }
  std::memcpy(to, text.data(), size - 4);
  std::memcpy(to + size - 4, "...", 4);
}
template <std::size_t N>
void CopyText(char (&to)[N], std::string_view text) {
  CopyText(to, N, text);
}

using Reason = char[augur_wire_MAX_REASON_CHARS + 1];

augur_wire_DecisionMode WireMode(DecisionMode mode) {
  return mode == DecisionMode::kThesis ? augur_wire_MODE_THESIS : augur_wire_MODE_AUGUR;
}

}  // namespace

TelemetrySample FromWire(const augur_wire_Telemetry& w) {
  TelemetrySample s;
  s.aircraft_id = w.aircraft_id;
  s.time_s = w.time_s;
  CopyTelemetryChannels(w, s);
  return s;
}

AlarmMessage::AlarmMessage(AircraftId aircraft, const AlarmRecord& alarm, DecisionMode mode) {
  sample_.aircraft_id = aircraft;
  sample_.state = static_cast<augur_wire_AlarmState>(alarm.state);
  sample_.since_s = alarm.since_s;
  sample_.raised_s = alarm.state == AlarmState::kClear ? 0 : alarm.raised_s;
  sample_.mode = WireMode(mode);
  CopyText(sample_.watching_model, alarm.watching_model);
  CopyText(sample_.recognised_model, alarm.recognised_model);
  sample_.recognition_confidence = alarm.confidence;
  if (const auto& j = alarm.evidence) {
    sample_.saturation_alarm = j->saturation_alarm;
    (mode == DecisionMode::kThesis ? sample_.filter_average_levels : sample_.surprise_cusum_bits) = j->evidence;
    const std::vector<std::string>& fields = alarm.output_fields;
    const std::size_t outputs = std::min<std::size_t>(j->saturation.size(), augur_wire_MAX_OUTPUTS);
    const std::size_t first_output = j->levels.size() - j->saturation.size();  // inputs come first
    outputs_.resize(outputs);
    for (std::size_t k = 0; k < outputs; ++k) {
      augur_wire_AlarmOutput& o = outputs_[k];
      CopyText(o.output, k < fields.size() ? fields[k] : "output " + std::to_string(k + 1));
      o.measured_level = j->levels[first_output + k];
      o.saturation = static_cast<std::int8_t>(j->saturation[k]);
      if (k < j->errors.size()) o.forecast_error_levels = j->errors[k];
      if (k < j->guessed.size()) o.guessed_forecast = j->guessed[k];
      if (k < j->surprise_bits.size()) o.surprise_bits = j->surprise_bits[k];
    }
  }
  sample_.outputs = {static_cast<std::uint32_t>(outputs_.size()), static_cast<std::uint32_t>(outputs_.size()),
                     outputs_.data(), false};
}

HypothesesMessage::HypothesesMessage(AircraftId aircraft, int consultation, double time_s,
                                     const ConsultationResult& result, DecisionMode mode,
                                     const library::LibrarySnapshot& library) {
  sample_.aircraft_id = aircraft;
  sample_.consultation = consultation;
  sample_.time_s = time_s;
  sample_.mode = WireMode(mode);
  sample_.complete = result.complete;
  sample_.recognised = result.recognised.has_value();
  CopyText(sample_.recognised_model, result.recognised.value_or(""));
  sample_.confidence = result.confidence;
  sample_.models_consulted = static_cast<std::int32_t>(result.ranked.size());
  const std::size_t listed = std::min<std::size_t>(result.ranked.size(), augur_wire_MAX_HYPOTHESES);
  std::size_t reasons = 0;
  for (std::size_t i = 0; i < listed; ++i)
    reasons += std::min<std::size_t>(result.ranked[i].reasons.size(), augur_wire_MAX_REASONS);
  reasons_.resize(reasons);  // sized once: the hypotheses point into it
  ranked_.resize(listed);
  std::size_t next_reason = 0;
  for (std::size_t i = 0; i < listed; ++i) {
    const ModelEvidence& e = result.ranked[i];
    augur_wire_Hypothesis& h = ranked_[i];
    CopyText(h.model, e.model);
    h.priority_position = e.priority_position;
    h.verdict = static_cast<augur_wire_Verdict>(e.verdict);
    const std::size_t n = std::min<std::size_t>(e.reasons.size(), augur_wire_MAX_REASONS);
    for (std::size_t r = 0; r < n; ++r) CopyText(reasons_[next_reason + r].data(), sizeof(Reason), e.reasons[r]);
    h.reasons = {static_cast<std::uint32_t>(n), static_cast<std::uint32_t>(n),
                 n ? reinterpret_cast<Reason*>(reasons_[next_reason].data()) : nullptr, false};
    next_reason += n;
    h.ruled_out = e.ruled_out;
    h.rows = e.rows;
    h.score_bits = e.score_bits;
    h.excess_surprise_bits = e.excess_surprise_bits;
    h.level_divergence_bits = e.level_divergence_bits;
    h.excitation_factor = e.excitation_factor;
    h.alarms = e.alarms;
    h.error_sum_levels = e.error_sum;
    if (const auto* loaded = library.Find(e.model)) CopyText(h.strategy, loaded->stored.strategy().text());
  }
  sample_.ranked = {static_cast<std::uint32_t>(listed), static_cast<std::uint32_t>(listed), ranked_.data(), false};
}

StatusMessage::StatusMessage(const AircraftRecord& record, std::int32_t service_id, DecisionMode mode,
                             MonotonicTime now) {
  const AircraftMonitor& m = record.monitor;
  sample_.aircraft_id = m.aircraft();
  sample_.service_id = service_id;
  sample_.state = static_cast<augur_wire_MonitorState>(m.state());
  sample_.state_since_s = record.state_since_s;
  sample_.mode = WireMode(mode);
  CopyText(sample_.current_model, m.current_model());
  sample_.samples_seen = m.samples_seen();
  std::uint32_t n = 0;
  for (RejectCause cause : {RejectCause::kNonFinite, RejectCause::kNotIncreasing, RejectCause::kWrongAircraft,
                            RejectCause::kNotALevel, RejectCause::kTimeJump, RejectCause::kTimeRange})
    if (m.rejected(cause) > 0) rejected_[n++] = {WireCause(cause), m.rejected(cause)};
  if (record.refused_rate > 0) rejected_[n++] = {augur_wire_REJECT_RATE, record.refused_rate};
  sample_.rejected = {n, n, rejected_.data(), false};
  sample_.gaps = record.gaps;
  sample_.last_sample_time_s = m.last_sample_time_s().value_or(0);
  sample_.feed = static_cast<augur_wire_FeedState>(record.feed);
  sample_.data_age_s = std::chrono::duration<double>(now - record.last_arrival).count();
}

augur_wire_ServiceHealth HealthSample(const HealthFigures& f) {
  augur_wire_ServiceHealth h{};
  h.service_id = f.service_id;
  h.process_id = f.process_id;
  h.up_since_utc_s = f.up_since_utc_s;
  h.reported_utc_s = f.reported_utc_s;
  CopyText(h.software_version, "augur " AUGUR_VERSION);
  h.library_snapshot_version = f.library_version;
  h.library_models_enabled = f.models_enabled;
  h.library_models_skipped = f.models_skipped;
  h.aircraft_monitored = f.aircraft;
  h.ingest_samples_per_s = f.ingest_samples_per_s;
  h.samples_rejected = f.samples_rejected;
  h.errors = f.errors;
  CopyText(h.last_error, f.last_error);
  h.last_error_utc_s = f.last_error_utc_s;
  h.new_aircraft_refused = f.new_aircraft_refused;
  h.last_refused_aircraft_id = f.last_refused_aircraft_id;
  h.last_refused_utc_s = f.last_refused_utc_s;
  h.ingest_turn_age_s = f.ingest_turn_age_s;
  h.health_period_s = f.health_period_s;
  return h;
}

}  // namespace augur::service::node
