#include "wire_messages.h"

#include <algorithm>
#include <cstring>

#include "augur/telemetry_channels.h"
#include "augur/wire_qos.h"

namespace augur::service::node {
namespace {

// The service takes the sample times the wire promises publishers (wire_qos.h).
static_assert(kMaxTime_s == AUGUR_WIRE_MAX_TIME_S);
static_assert(kDefaultMaxTimeJump_s == AUGUR_WIRE_DEFAULT_MAX_TIME_JUMP_S);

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

HypothesesMessage::HypothesesMessage(AircraftId aircraft, const HypothesesRecord& hypotheses, DecisionMode mode) {
  const ConsultationResult& result = hypotheses.result;
  sample_.aircraft_id = aircraft;
  sample_.consultation = hypotheses.consultation;
  sample_.time_s = hypotheses.time_s;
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
    if (i < hypotheses.strategies.size()) CopyText(h.strategy, hypotheses.strategies[i]);
  }
  sample_.ranked = {static_cast<std::uint32_t>(listed), static_cast<std::uint32_t>(listed), ranked_.data(), false};
}

StatusMessage::StatusMessage(AircraftId aircraft, const StatusRecord& status, std::int32_t service_id,
                             DecisionMode mode, MonotonicTime now) {
  sample_.aircraft_id = aircraft;
  sample_.service_id = service_id;
  sample_.state = static_cast<augur_wire_MonitorState>(status.state);
  sample_.state_since_s = status.state_since_s;
  sample_.mode = WireMode(mode);
  CopyText(sample_.current_model, status.current_model);
  sample_.samples_seen = status.samples_seen;
  std::uint32_t n = 0;
  for (const auto& [cause, samples] : status.rejected)  // in the monitor's order of its causes
    if (samples > 0) rejected_[n++] = {static_cast<augur_wire_RejectCause>(WireCause(cause)), samples};
  if (status.refused_rate > 0) rejected_[n++] = {augur_wire_REJECT_RATE, status.refused_rate};
  sample_.rejected = {n, n, rejected_.data(), false};
  sample_.gaps = status.gaps;
  sample_.last_sample_time_s = status.last_sample_time_s.value_or(0);
  sample_.feed = static_cast<augur_wire_FeedState>(status.feed);
  sample_.data_age_s = std::chrono::duration<double>(now - status.last_arrival).count();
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
