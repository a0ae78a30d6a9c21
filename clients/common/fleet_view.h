// FleetView: everything the console knows, built from plain copies of the samples it
// took (records.h) and DDS-free, so the views, --follow, --json and the tests share one
// model. It is handed the arrival time of each sample and never reads a clock.
//
// Per aircraft: its latest MonitorStatus, Alarm and Hypotheses (the latest
// consultation), whether the service's writer of its status is gone, and for a bounded
// number of aircraft a trace of the Telemetry channels for sparklines. Per service: its
// latest ServiceHealth, whether its writer is gone, whether its health went stale.
// Over time: the alarm list and the event log, each bounded, newest last.
//
// Rules:
// - an event is made only for a change: a status whose state, feed or model changed
//   (or an aircraft seen for the first time, or back after its writer was gone), an
//   alarm whose state, start, raised time or recognised model changed (not the first
//   CLEAR of a new aircraft), a consultation newer than the latest, a service heard
//   for the first time or with a new process id, a service whose error count grew, a
//   writer gone, a service whose ingest stalled (its report's ingest_turn_age_s beyond
//   kIngestStalledAfter_s) or turns again, one whose count of refused new-aircraft
//   samples grew, one whose health went stale (CheckServices) or came back. The
//   periodic republishing of the same state says nothing.
// - a service's health is stale when none arrived for three of its health periods (at
//   least 2 s) while its writer lives: a process that hangs whole, or whose health
//   thread does, keeps its DDS lease.
// - a consultation older than the latest is ignored (its instance was superseded),
//   unless the aircraft's status writer went away since: a restarted service, or one
//   that forgot the aircraft, numbers its consultations from 1 again.
// - when `only` is not empty, samples of other aircraft are ignored (services never).
// - sorting (Sorted): raised alarms first, then unrecognised, then recognised, then
//   aircraft whose picture is not live (stale, lost, gone, no status yet), then the
//   rest; by aircraft id within each group.
//
// Thread safety: a value owned by one thread.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <vector>

#include "bounded_ring.h"
#include "events.h"
#include "records.h"

namespace augur::console {

// How current an aircraft's picture is.
enum class Freshness {
  kLive,     // the service hears its feed
  kStale,    // the service has had no sample within its deadline
  kLost,     // the aircraft's publisher is gone
  kGone,     // the service that monitored it is gone (its status lost its writer)
  kUnknown,  // no status received yet
};

// The last `points` values of every Telemetry channel, one per `spacing_s` of sample
// time at most, for sparklines.
struct Trace {
  explicit Trace(std::size_t points) : times_s(points), channels(kChannelCount, BoundedRing<double>(points)) {}
  BoundedRing<double> times_s;
  std::vector<BoundedRing<double>> channels;  // indexed by Channel
  std::optional<double> last_time_s;          // of the last sample seen (kept or not)
  std::uint64_t looked_at = 0;                // LookAt()'s stamp: the most recent is evicted last
};

struct AircraftView {
  AircraftId id = 0;
  std::optional<StatusRecord> status;
  MonotonicTime status_received{};
  bool status_gone = false;  // the status instance lost its writer
  std::optional<AlarmRecord> alarm;
  std::optional<HypothesesRecord> hypotheses;
  bool any_consultation_next = false;  // the next consultation is taken whatever its number
};

struct ServiceView {
  HealthRecord health;
  MonotonicTime received{};
  WallTime received_wall{};
  bool gone = false;
  bool stale = false;  // as CheckServices last found it
};

// How current a service's picture is, and what it says of its ingest.
enum class ServiceFreshness {
  kLive,     // its health arrives, its ingest turns
  kStalled,  // its health arrives and says its ingest completed no turn for kIngestStalledAfter_s
  kStale,    // no health for three of its periods, its writer alive
  kGone,     // its health lost its writer
};

// The service stops telling systemd's watchdog it is alive at the same age
// (AUGUR_WIRE_INGEST_STALLED_S; wire_copy.cpp checks they agree).
inline constexpr double kIngestStalledAfter_s = 5;
inline constexpr double kHealthStalePeriods = 3;
inline constexpr double kHealthStaleAtLeast_s = 2;

struct AlarmEntry {
  std::uint64_t sequence = 0;  // 1, 2, ... in arrival order: a stable handle for a selection
  WallTime at{};
  AlarmRecord alarm;
};

class FleetView {
 public:
  struct Settings {
    std::size_t alarm_capacity = 200;
    std::size_t log_capacity = 500;
    std::size_t trace_points = 60;
    double trace_spacing_s = 6;  // B4's sampling interval: 60 points are 6 minutes of flight
    std::size_t traced_aircraft = 64;
    std::set<AircraftId> only;  // empty: every aircraft
  };

  FleetView() : FleetView(Settings{}) {}
  explicit FleetView(Settings settings);

  // Each returns the event the sample makes, if any (also appended to the log).
  std::optional<Event> Observe(const StatusRecord& status, const Arrival& arrival);
  std::optional<Event> Observe(const AlarmRecord& alarm, const Arrival& arrival);
  std::optional<Event> Observe(const HypothesesRecord& hypotheses, const Arrival& arrival);
  void Observe(const TelemetryRecord& telemetry);
  // A health report may make several at once (up, stalled, refused, ...).
  std::vector<Event> Observe(const HealthRecord& health, const Arrival& arrival);
  // Services whose health went stale by `now`: an event for each, once.
  std::vector<Event> CheckServices(const Arrival& now);
  // An instance lost its writer (a sample without data, NOT_ALIVE_NO_WRITERS).
  std::optional<Event> StatusGone(AircraftId aircraft, const Arrival& arrival);
  void HypothesesGone(AircraftId aircraft, int consultation);
  std::optional<Event> ServiceGone(ServiceId service, const Arrival& arrival);
  // A sample the console could not read (an enumerator it does not know).
  void CountUnreadable() { ++unreadable_; }

  // The operator looks at `aircraft`: it gets a trace, evicting the one looked at
  // least recently when traced_aircraft are traced already.
  void LookAt(AircraftId aircraft);

  const std::map<AircraftId, AircraftView>& aircraft() const { return aircraft_; }
  const AircraftView* Find(AircraftId aircraft) const;
  const Trace* TraceOf(AircraftId aircraft) const;
  std::vector<const AircraftView*> Sorted() const;
  const std::map<ServiceId, ServiceView>& services() const { return services_; }
  const BoundedRing<AlarmEntry>& alarms() const { return alarms_; }
  const BoundedRing<Event>& log() const { return log_; }
  std::int64_t unreadable() const { return unreadable_; }
  std::int64_t untraced_telemetry() const { return untraced_; }
  const Settings& settings() const { return settings_; }

 private:
  bool Wanted(AircraftId aircraft) const { return settings_.only.empty() || settings_.only.count(aircraft) > 0; }
  std::optional<Event> Record(std::optional<Event> event);

  Settings settings_;
  std::map<AircraftId, AircraftView> aircraft_;
  std::map<AircraftId, Trace> traces_;
  std::map<ServiceId, ServiceView> services_;
  BoundedRing<AlarmEntry> alarms_;
  BoundedRing<Event> log_;
  std::uint64_t alarm_sequence_ = 0;
  std::uint64_t look_stamp_ = 0;
  std::int64_t unreadable_ = 0;
  std::int64_t untraced_ = 0;
};

Freshness FreshnessOf(const AircraftView& aircraft);
// The age of the aircraft's last sample now: the service's data age when it published
// the status, plus the time since the console received it; nullopt without a status.
std::optional<double> DataAge_s(const AircraftView& aircraft, MonotonicTime now);
// 0 raised, 1 unrecognised, 2 recognised, 3 not live, 4 the rest (Sorted's groups).
int SortGroup(const AircraftView& aircraft);

ServiceFreshness FreshnessOf(const ServiceView& service, MonotonicTime now);
// The time since the console received the service's last health.
double HealthAge_s(const ServiceView& service, MonotonicTime now);
// How long ago the service's ingest last completed a turn, now: its report's age plus
// the time since the report arrived.
double IngestAge_s(const ServiceView& service, MonotonicTime now);

}  // namespace augur::console
