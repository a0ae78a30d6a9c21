#include "augur/service/fleet.h"

#include <algorithm>
#include <cmath>

#include "augur/number_text.h"

namespace augur::service {
namespace {

// 1, 10, 100, ...: the occurrences of a rejection worth a log line.
bool PowerOfTen(std::int64_t n) {
  while (n >= 10 && n % 10 == 0) n /= 10;
  return n == 1;
}

std::string Ordinal(std::int64_t n) { return std::to_string(n) + (n == 1 ? "st" : "th"); }

std::string Prefix(AircraftId aircraft) { return "aircraft " + std::to_string(aircraft) + ": "; }

}  // namespace

const char* FeedStateName(FeedState feed) { return wire_names::Words(feed).data(); }

// The output variables' telemetry fields of a library model, in output order.
std::vector<std::string> Fleet::OutputFields(const std::string& model) const {
  std::vector<std::string> fields;
  if (const auto* loaded = library_->Find(model))
    for (const auto& v : loaded->stored.variables())
      if (v.role() == library::v1::ROLE_OUTPUT) fields.push_back(v.telemetry_field());
  return fields;
}

Publication::Topic Publication::topic() const {
  if (std::holds_alternative<AlarmRecord>(record)) return Topic::kAlarm;
  if (std::holds_alternative<HypothesesRecord>(record)) return Topic::kHypotheses;
  return Topic::kStatus;
}

HypothesesRecord HypothesesOf(int consultation, double time_s, ConsultationResult result,
                              const library::LibrarySnapshot& library) {
  std::vector<std::string> strategies;
  for (const ModelEvidence& e : result.ranked) {
    const auto* loaded = library.Find(e.model);
    strategies.push_back(loaded ? loaded->stored.strategy().text() : "");
  }
  return {consultation, time_s, std::move(result), std::move(strategies)};
}

StatusRecord StatusOf(const AircraftRecord& record) {
  const AircraftMonitor& m = record.monitor;
  return {m.state(),           record.state_since_s, m.current_model(),      m.samples_seen(), m.rejected(),
          record.refused_rate, record.gaps,          m.last_sample_time_s(), record.feed,      record.last_arrival};
}

Publication Fleet::PublicationOf(Publication::Topic topic, const AircraftRecord& record) const {
  const AircraftId id = record.monitor.aircraft();
  switch (topic) {
    case Publication::Topic::kAlarm: return {id, record.alarm};
    case Publication::Topic::kHypotheses:
      return {id, HypothesesOf(record.consultations, record.hypotheses_time_s, *record.hypotheses, *library_)};
    case Publication::Topic::kStatus: break;
  }
  return {id, StatusOf(record)};
}

FleetOutcome Fleet::Done(FleetOutcome outcome) {
  for (const auto& [topic, id] : asked_)
    if (const AircraftRecord* record = Find(id)) outcome.publish.push_back(PublicationOf(topic, *record));
  asked_.clear();
  return outcome;
}

std::vector<Publication> Fleet::StatusRound(std::size_t count) {
  std::vector<Publication> due;
  for (const AircraftId id : NextToRepublish(count))
    due.push_back(PublicationOf(Publication::Topic::kStatus, *Find(id)));
  return due;
}

std::vector<Publication> Fleet::AllStatuses() const {
  std::vector<Publication> all;
  for (const auto& [id, record] : aircraft_) all.push_back(PublicationOf(Publication::Topic::kStatus, record));
  return all;
}

const AircraftRecord* Fleet::Find(AircraftId aircraft) const {
  const auto it = aircraft_.find(aircraft);
  return it == aircraft_.end() ? nullptr : &it->second;
}

void Fleet::SetLibrary(std::shared_ptr<const library::LibrarySnapshot> library) {
  library_ = std::move(library);
  for (auto& [id, record] : aircraft_) record.monitor.SetLibrary(library_);
}

void Fleet::RefuseNew(AircraftId aircraft, MonotonicTime arrived) {
  ++samples_rejected_;
  last_refused_ = Refusal{aircraft, arrived};
}

// The record of the sample's aircraft, created for a new one; nullptr when refused.
AircraftRecord* Fleet::Admit(const TelemetrySample& sample, MonotonicTime arrived, FleetOutcome& outcome) {
  const AircraftId id = sample.aircraft_id;
  auto it = aircraft_.find(id);
  AircraftRecord* record = it == aircraft_.end() ? Start(sample, arrived, outcome) : &it->second;
  if (!record) return nullptr;
  if (!record->rate.Admit(arrived)) {
    ++samples_rejected_;
    if (PowerOfTen(++record->refused_rate))
      outcome.log.push_back(Prefix(id) + "refused a sample: faster than max_aircraft_rate_hz = " +
                            FormatSignificant(config_.max_aircraft_rate_hz) + " Hz (" + Ordinal(record->refused_rate) +
                            ")");
    return nullptr;
  }
  return record;
}

// A monitor for an aircraft never heard (or forgotten), if the fleet admits one now.
AircraftRecord* Fleet::Start(const TelemetrySample& sample, MonotonicTime arrived, FleetOutcome& outcome) {
  const AircraftId id = sample.aircraft_id;
  if (static_cast<int>(aircraft_.size()) >= config_.max_aircraft) {
    RefuseNew(id, arrived);
    if (PowerOfTen(++refused_fleet_full_))
      outcome.log.push_back(Prefix(id) +
                            "refused: already monitoring max_aircraft = " + std::to_string(config_.max_aircraft) +
                            " aircraft (" + Ordinal(refused_fleet_full_) + " sample refused so)");
    return nullptr;
  }
  if (!admission_.Admit(id, arrived)) {
    RefuseNew(id, arrived);
    if (PowerOfTen(++refused_admission_))
      outcome.log.push_back(Prefix(id) + "refused for now: new aircraft come faster than max_new_aircraft_rate_hz = " +
                            FormatSignificant(config_.max_new_aircraft_rate_hz) + " Hz (" +
                            Ordinal(refused_admission_) +
                            " sample refused so; an aircraft that keeps sending gets in)");
    return nullptr;
  }
  auto monitor = AircraftMonitor::Create(id, library_, config_.monitor);
  if (!monitor.ok()) {  // the initial model cannot read the telemetry: every new aircraft fails alike
    ++samples_rejected_;
    if (PowerOfTen(++failed_starts_))
      outcome.error = monitor.status().WithContext(Prefix(id) + "cannot start monitoring (" + Ordinal(failed_starts_) +
                                                   " sample refused so)");
    return nullptr;
  }
  auto& record =
      aircraft_.try_emplace(id, std::move(monitor).value(), config_.max_aircraft_rate_hz, arrived, sample.time_s)
          .first->second;
  record.alarm.since_s = sample.time_s;  // clear since the aircraft was first heard
  order_.push_back(id);
  outcome.log.push_back(Prefix(id) + "new aircraft, watching with " + config_.monitor.initial_model + " (" +
                        std::to_string(aircraft_.size()) + " monitored)");
  Ask(Publication::Topic::kAlarm, id);
  Ask(Publication::Topic::kStatus, id);
  return &record;
}

FleetOutcome Fleet::Ingest(const TelemetrySample& sample, MonotonicTime arrived) {
  FleetOutcome outcome;
  AircraftRecord* record = Admit(sample, arrived, outcome);
  if (!record) return Done(std::move(outcome));
  AircraftMonitor& monitor = record->monitor;
  const std::optional<double> previous_s = monitor.last_sample_time_s();
  const std::int64_t seen = monitor.samples_seen(), restarts = monitor.time_base_restarts();
  const double gap_s = monitor.watch_gap_s();  // of the watch that reads this sample
  auto events = monitor.Observe(sample);
  const bool accepted = monitor.samples_seen() > seen;
  if (accepted) {  // a refused sample is no sign of a live feed
    record->last_arrival = arrived;
    if (record->feed != FeedState::kLive) {
      outcome.log.push_back(Prefix(sample.aircraft_id) + "feed live again after being " + FeedStateName(record->feed));
      record->feed = FeedState::kLive;
      Ask(Publication::Topic::kStatus, sample.aircraft_id);
    }
  }
  if (!events.ok()) {
    outcome.error = events.status().WithContext(Prefix(sample.aircraft_id) + "the monitor failed");
    return Done(std::move(outcome));
  }
  // A restarted time base counts as a gap of its own (Apply), whichever way the clock went.
  if (accepted && monitor.time_base_restarts() == restarts && previous_s && sample.time_s - *previous_s > gap_s)
    ++record->gaps;
  for (const auto& event : *events) Apply(*record, event, outcome);
  return Done(std::move(outcome));
}

// What one monitor event changes in the published state.
void Fleet::Apply(AircraftRecord& record, const MonitorEvent& event, FleetOutcome& outcome) {
  const AircraftId id = record.monitor.aircraft();
  AlarmRecord& alarm = record.alarm;
  switch (event.kind) {
    case MonitorEvent::Kind::kSampleRejected: {
      ++samples_rejected_;
      const std::int64_t n = record.monitor.rejected(*event.rejected);
      if (PowerOfTen(n))
        outcome.log.push_back(Prefix(id) + "refused a sample (" + RejectCauseName(*event.rejected) + ", " + Ordinal(n) +
                              "): " + event.detail);
      return;
    }
    case MonitorEvent::Kind::kTimeBaseRestarted:
      ++record.gaps;
      Ask(Publication::Topic::kStatus, id);
      outcome.log.push_back(Prefix(id) + event.detail);
      return;
    case MonitorEvent::Kind::kAlarm:
      alarm = {AlarmState::kRaised,
               event.time_s,
               event.time_s,
               record.monitor.current_model(),
               OutputFields(record.monitor.current_model()),
               event.alarm,
               "",
               0};
      Ask(Publication::Topic::kAlarm, id);
      outcome.log.push_back(Prefix(id) + "ALARM at " + FormatSeconds(event.time_s, 0) + ": " + event.detail);
      return;
    case MonitorEvent::Kind::kHypotheses: {
      ++record.consultations;
      record.hypotheses = event.hypotheses;
      record.hypotheses_time_s = event.time_s;
      Ask(Publication::Topic::kHypotheses, id);
      outcome.log.push_back(Prefix(id) + "hypotheses #" + std::to_string(record.consultations) + " at " +
                            FormatSeconds(event.time_s, 0) + ": " + event.detail);
      return;
    }
    case MonitorEvent::Kind::kStateChanged:
      record.state_since_s = event.time_s;
      if (event.state == MonitorState::kRecognised || event.state == MonitorState::kUnrecognised) {
        const bool recognised =
            event.state == MonitorState::kRecognised && record.hypotheses && record.hypotheses->recognised;
        const AlarmState state = recognised ? AlarmState::kRecognised : AlarmState::kUnrecognised;
        const std::string model = recognised ? *record.hypotheses->recognised : "";
        // Unrecognised again after fresh data is the same condition: it keeps its start.
        if (state != alarm.state || model != alarm.recognised_model) {
          alarm.state = state;
          alarm.since_s = event.time_s;
          alarm.recognised_model = model;
          alarm.confidence = recognised ? record.hypotheses->confidence : 0;
          Ask(Publication::Topic::kAlarm, id);
        }
      }
      Ask(Publication::Topic::kStatus, id);
      outcome.log.push_back(Prefix(id) + MonitorStateName(event.state) + " at " + FormatSeconds(event.time_s, 0) +
                            ": " + event.detail);
      return;
  }
}

FleetOutcome Fleet::CheckFeeds(MonotonicTime now) {
  FleetOutcome outcome;
  const auto stale_after = std::chrono::duration<double>(config_.stale_after_s);
  for (auto it = aircraft_.begin(); it != aircraft_.end();) {
    const auto& [id, record] = *it;
    const bool unproven = record.monitor.samples_seen() < kProvenSamples;
    const double limit_s = unproven ? config_.forget_unproven_after_s : config_.forget_after_s;
    if (limit_s <= 0 || now - record.last_arrival <= std::chrono::duration<double>(limit_s)) {
      ++it;
      continue;
    }
    outcome.forgotten.push_back({id, record.consultations});
    outcome.log.push_back(Prefix(id) + "forgotten: no sample for " +
                          FormatSeconds(std::chrono::duration<double>(now - record.last_arrival).count(), 0) + " (" +
                          (unproven ? "forget_unproven_after_s " : "forget_after_s ") + FormatSeconds(limit_s, 0) +
                          (unproven ? ", fewer than " + std::to_string(kProvenSamples) + " samples accepted" : "") +
                          "); a later sample starts afresh");
    it = aircraft_.erase(it);
  }
  if (!outcome.forgotten.empty()) {
    const auto gone = [this](AircraftId id) { return !aircraft_.contains(id); };
    // The round of republishing goes on where it was: past the ones left before it.
    const auto next = order_.begin() + static_cast<std::ptrdiff_t>(std::min(republish_next_, order_.size()));
    republish_next_ -= static_cast<std::size_t>(std::count_if(order_.begin(), next, gone));
    std::erase_if(order_, gone);
  }
  for (auto& [id, record] : aircraft_) {
    if (record.feed != FeedState::kLive || now - record.last_arrival <= stale_after) continue;
    record.feed = FeedState::kStale;
    Ask(Publication::Topic::kStatus, id);
    outcome.log.push_back(Prefix(id) + "STALE: no sample for " +
                          FormatSeconds(std::chrono::duration<double>(now - record.last_arrival).count(), 0) +
                          " (stale_after_s " + FormatSeconds(config_.stale_after_s, 0) + ")");
  }
  return Done(std::move(outcome));
}

std::vector<AircraftId> Fleet::NextToRepublish(std::size_t count) {
  std::vector<AircraftId> due;
  for (std::size_t k = 0; k < std::min(count, order_.size()); ++k, ++republish_next_) {
    if (republish_next_ >= order_.size()) republish_next_ = 0;
    due.push_back(order_[republish_next_]);
  }
  return due;
}

FleetOutcome Fleet::FeedLost(AircraftId aircraft) {
  FleetOutcome outcome;
  const auto it = aircraft_.find(aircraft);
  if (it == aircraft_.end() || it->second.feed == FeedState::kLost) return Done(std::move(outcome));
  it->second.feed = FeedState::kLost;
  Ask(Publication::Topic::kStatus, aircraft);
  outcome.log.push_back(Prefix(aircraft) + "feed LOST: no live publisher");
  return Done(std::move(outcome));
}

}  // namespace augur::service
