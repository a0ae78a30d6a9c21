#include "fleet_view.h"

#include <algorithm>

namespace augur::console {
namespace {

bool SameAlarm(const AlarmRecord& a, const AlarmRecord& b) {
  return a.state == b.state && a.since_s == b.since_s && a.raised_s == b.raised_s &&
         a.recognised_model == b.recognised_model && a.watching_model == b.watching_model;
}

}  // namespace

FleetView::FleetView(Settings settings)
    : settings_(std::move(settings)), alarms_(settings_.alarm_capacity), log_(settings_.log_capacity) {}

std::optional<Event> FleetView::Record(std::optional<Event> event) {
  if (event) log_.Push(*event);
  return event;
}

std::optional<Event> FleetView::Observe(const StatusRecord& status, const Arrival& arrival) {
  if (!Wanted(status.aircraft)) return std::nullopt;
  AircraftView& view = aircraft_[status.aircraft];
  view.id = status.aircraft;
  const bool back = view.status_gone;
  std::optional<Event> event;
  if (!view.status || back) {
    event = StatusEvent(status, view.status ? &*view.status : nullptr, back, arrival.wall);
  } else if (view.status->state != status.state || view.status->feed != status.feed ||
             view.status->current_model != status.current_model) {
    event = StatusEvent(status, &*view.status, false, arrival.wall);
  }
  view.status = status;
  view.status_received = arrival.monotonic;
  view.status_gone = false;
  return Record(std::move(event));
}

std::optional<Event> FleetView::Observe(const AlarmRecord& alarm, const Arrival& arrival) {
  if (!Wanted(alarm.aircraft)) return std::nullopt;
  AircraftView& view = aircraft_[alarm.aircraft];
  view.id = alarm.aircraft;
  const bool changed = view.alarm ? !SameAlarm(*view.alarm, alarm) : alarm.state != AlarmState::kClear;
  const bool was_clear = !view.alarm || view.alarm->state == AlarmState::kClear;
  view.alarm = alarm;
  if (!changed) return std::nullopt;
  if (alarm.state != AlarmState::kClear || !was_clear) alarms_.Push({++alarm_sequence_, arrival.wall, alarm});
  return Record(AlarmEvent(alarm, arrival.wall));
}

std::optional<Event> FleetView::Observe(const HypothesesRecord& hypotheses, const Arrival& arrival) {
  if (!Wanted(hypotheses.aircraft)) return std::nullopt;
  AircraftView& view = aircraft_[hypotheses.aircraft];
  view.id = hypotheses.aircraft;
  if (view.hypotheses && !view.any_consultation_next && hypotheses.consultation <= view.hypotheses->consultation)
    return std::nullopt;
  view.hypotheses = hypotheses;
  view.any_consultation_next = false;
  return Record(HypothesesEvent(hypotheses, arrival.wall));
}

std::vector<Event> FleetView::Observe(const HealthRecord& health, const Arrival& arrival) {
  const auto [it, fresh] = services_.try_emplace(health.service_id);
  ServiceView& service = it->second;
  const bool up = fresh || service.gone || service.health.process_id != health.process_id;
  // What the console knew of this process before (nothing when it is new).
  const HealthRecord before = up ? HealthRecord{} : service.health;
  std::vector<Event> events;
  if (up)
    events.push_back(ServiceUpEvent(health, !fresh, arrival.wall));
  else if (service.stale)
    events.push_back(ServiceFreshEvent(
        health, std::chrono::duration<double>(arrival.monotonic - service.received).count(), arrival.wall));
  if ((health.ingest_turn_age_s > kIngestStalledAfter_s) != (before.ingest_turn_age_s > kIngestStalledAfter_s))
    events.push_back(ServiceIngestEvent(health, health.ingest_turn_age_s > kIngestStalledAfter_s, arrival.wall));
  if (!up && health.errors > before.errors) events.push_back(ServiceErrorEvent(health, arrival.wall));
  if (health.new_aircraft_refused > before.new_aircraft_refused)
    events.push_back(ServiceRefusedEvent(health, arrival.wall));
  service.health = health;
  service.received = arrival.monotonic;
  service.received_wall = arrival.wall;
  service.gone = false;
  service.stale = false;
  for (const Event& event : events) log_.Push(event);
  return events;
}

std::vector<Event> FleetView::CheckServices(const Arrival& now) {
  std::vector<Event> events;
  for (auto& [id, service] : services_) {
    if (service.stale || FreshnessOf(service, now.monotonic) != ServiceFreshness::kStale) continue;
    service.stale = true;
    events.push_back(ServiceStaleEvent(service.health, HealthAge_s(service, now.monotonic), now.wall));
    log_.Push(events.back());
  }
  return events;
}

void FleetView::Observe(const TelemetryRecord& telemetry) {
  if (!Wanted(telemetry.aircraft)) return;
  auto it = traces_.find(telemetry.aircraft);
  if (it == traces_.end()) {
    if (traces_.size() >= settings_.traced_aircraft) {
      ++untraced_;
      return;
    }
    it = traces_.emplace(telemetry.aircraft, Trace(settings_.trace_points)).first;
  }
  Trace& trace = it->second;
  if (trace.last_time_s && telemetry.time_s < *trace.last_time_s) {  // time went back: a new flight
    trace.times_s.Clear();
    for (auto& channel : trace.channels) channel.Clear();
  }
  trace.last_time_s = telemetry.time_s;
  // A point per spacing_s at most (a relative tolerance for rounding of the sample times).
  if (!trace.times_s.empty() && telemetry.time_s - trace.times_s.Newest() < settings_.trace_spacing_s * (1 - 1e-9))
    return;
  trace.times_s.Push(telemetry.time_s);
  for (std::size_t k = 0; k < kChannelCount; ++k) trace.channels[k].Push(telemetry.values[k]);
}

std::optional<Event> FleetView::StatusGone(AircraftId aircraft, const Arrival& arrival) {
  const auto it = aircraft_.find(aircraft);
  if (it == aircraft_.end() || !it->second.status || it->second.status_gone) return std::nullopt;
  it->second.status_gone = true;
  it->second.any_consultation_next = true;
  return Record(AircraftGoneEvent(*it->second.status, arrival.wall));
}

void FleetView::HypothesesGone(AircraftId aircraft, int consultation) {
  const auto it = aircraft_.find(aircraft);
  if (it == aircraft_.end() || !it->second.hypotheses) return;
  // An older consultation's instance is unregistered when a newer one is published;
  // only the latest's going says its writer is gone.
  if (it->second.hypotheses->consultation == consultation) it->second.any_consultation_next = true;
}

std::optional<Event> FleetView::ServiceGone(ServiceId service, const Arrival& arrival) {
  const auto it = services_.find(service);
  if (it == services_.end() || it->second.gone) return std::nullopt;
  it->second.gone = true;
  it->second.received = arrival.monotonic;
  it->second.received_wall = arrival.wall;
  return Record(ServiceGoneEvent(it->second.health, arrival.wall));
}

void FleetView::LookAt(AircraftId aircraft) {
  const std::uint64_t stamp = ++look_stamp_;
  auto it = traces_.find(aircraft);
  if (it == traces_.end()) {
    if (!Wanted(aircraft)) return;
    if (traces_.size() >= settings_.traced_aircraft && !traces_.empty()) {
      const auto least = std::min_element(traces_.begin(), traces_.end(), [](const auto& a, const auto& b) {
        return a.second.looked_at < b.second.looked_at;
      });
      traces_.erase(least);
    }
    it = traces_.emplace(aircraft, Trace(settings_.trace_points)).first;
  }
  it->second.looked_at = stamp;
}

const AircraftView* FleetView::Find(AircraftId aircraft) const {
  const auto it = aircraft_.find(aircraft);
  return it == aircraft_.end() ? nullptr : &it->second;
}

const Trace* FleetView::TraceOf(AircraftId aircraft) const {
  const auto it = traces_.find(aircraft);
  return it == traces_.end() ? nullptr : &it->second;
}

std::vector<const AircraftView*> FleetView::Sorted() const {
  std::vector<const AircraftView*> sorted;
  sorted.reserve(aircraft_.size());
  for (const auto& [id, view] : aircraft_) sorted.push_back(&view);
  std::stable_sort(sorted.begin(), sorted.end(),
                   [](const AircraftView* a, const AircraftView* b) { return SortGroup(*a) < SortGroup(*b); });
  return sorted;  // the map's order: by id within each group
}

Freshness FreshnessOf(const AircraftView& aircraft) {
  if (!aircraft.status) return Freshness::kUnknown;
  if (aircraft.status_gone) return Freshness::kGone;
  switch (aircraft.status->feed) {
    case FeedState::kLive: return Freshness::kLive;
    case FeedState::kStale: return Freshness::kStale;
    case FeedState::kLost: return Freshness::kLost;
  }
  return Freshness::kUnknown;
}

std::optional<double> DataAge_s(const AircraftView& aircraft, MonotonicTime now) {
  if (!aircraft.status) return std::nullopt;
  const double since_received = std::chrono::duration<double>(now - aircraft.status_received).count();
  return aircraft.status->data_age_s + std::max(0.0, since_received);
}

ServiceFreshness FreshnessOf(const ServiceView& service, MonotonicTime now) {
  if (service.gone) return ServiceFreshness::kGone;
  if (HealthAge_s(service, now) > std::max(kHealthStalePeriods * service.health.health_period_s, kHealthStaleAtLeast_s))
    return ServiceFreshness::kStale;
  if (service.health.ingest_turn_age_s > kIngestStalledAfter_s) return ServiceFreshness::kStalled;
  return ServiceFreshness::kLive;
}

double HealthAge_s(const ServiceView& service, MonotonicTime now) {
  return std::max(0.0, std::chrono::duration<double>(now - service.received).count());
}

double IngestAge_s(const ServiceView& service, MonotonicTime now) {
  return service.health.ingest_turn_age_s + HealthAge_s(service, now);
}

int SortGroup(const AircraftView& aircraft) {
  if (aircraft.alarm) {
    switch (aircraft.alarm->state) {
      case AlarmState::kRaised: return 0;
      case AlarmState::kUnrecognised: return 1;
      case AlarmState::kRecognised: return 2;
      case AlarmState::kClear: break;
    }
  }
  return FreshnessOf(aircraft) == Freshness::kLive ? 4 : 3;
}

}  // namespace augur::console
