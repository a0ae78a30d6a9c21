// The aircraft one service instance monitors: an AircraftMonitor per aircraft id it
// hears, what the Alarm, Hypotheses and MonitorStatus topics say about each, and the
// service's own rules for bad feeds. DDS-free and clock-free: the node hands in each
// sample with the monotonic time it arrived, and publishes what Ingest says changed,
// each Publication with its record (publication.h).
//
// Rules (README "Bad input"):
// - an aircraft id never heard before gets a monitor watching with the initial model,
//   up to max_aircraft and at most max_new_aircraft_rate_hz new ids a second (with a
//   second chance for ids that come again, admission.h); samples of aircraft not
//   admitted are refused and counted (new_aircraft_refused, with the last one's id);
// - an aircraft's samples beyond max_aircraft_rate_hz (a token bucket holding one
//   second of samples) are refused and counted as REJECT_RATE, so one flooding
//   publisher cannot starve the others; its monitor sees the gap;
// - a NaN or infinite channel, a time that does not increase, a level channel (pde,
//   ptr) that is not a whole level: the monitor refuses and counts them (AircraftMonitor);
// - a gap longer than the watch's (max_gap_s, or the model's interval if longer):
//   accepted, the rows restart, counted;
// - no sample for stale_after_s: the feed is STALE; no live writer: LOST; the
//   monitor's state is kept, and the next sample makes the feed LIVE again;
// - no sample for forget_after_s (unless 0): the aircraft is forgotten, its monitor
//   dropped (a landed aircraft no longer holds one of the max_aircraft places); a
//   later sample starts a new monitor, as for an aircraft never heard;
// - an aircraft that never proved itself (fewer than kProvenSamples accepted samples:
//   a fake id, or a feed that never got going) is forgotten after
//   forget_unproven_after_s already, so a flood of fake ids holds at most
//   2 x max_new_aircraft_rate_hz x forget_unproven_after_s places.
// Only accepted samples make a feed live and keep an aircraft from being forgotten: a
// publisher sending nothing but refused samples is STALE, then forgotten.
// Rejections are logged at their 1st, 10th, 100th, ... occurrence per aircraft and
// cause (refusals of a full fleet: over the whole fleet, since the refused aircraft
// are not kept), so a flood does not flood the log.
//
// Thread safety: one thread (the node's ingest thread) owns a Fleet.
#pragma once

#include <chrono>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "augur/library/snapshot.h"
#include "augur/service/admission.h"
#include "augur/service/aircraft_monitor.h"
#include "augur/service/publication.h"
#include "augur/status.h"

namespace augur::service {

// The service's refusals, beside the monitor's RejectCause.
enum class FleetReject { kRate };

// Accepted samples after which an aircraft is no longer forgotten as unproven.
inline constexpr std::int64_t kProvenSamples = 10;

struct FleetConfig {
  MonitorConfig monitor;
  int max_aircraft = 20000;
  double max_aircraft_rate_hz = 5000;
  double stale_after_s = 10;
  double forget_after_s = 3600;  // 0: never
  double max_new_aircraft_rate_hz = 100;
  double forget_unproven_after_s = 30;
};

struct AircraftRecord {
  AircraftRecord(AircraftMonitor m, double rate_hz, MonotonicTime arrived, double time_s)
      : monitor(std::move(m)), rate(rate_hz), last_arrival(arrived), state_since_s(time_s) {}

  AircraftMonitor monitor;
  RateLimit rate;
  MonotonicTime last_arrival;
  double state_since_s = 0;  // sample time the monitor's state began
  FeedState feed = FeedState::kLive;
  AlarmRecord alarm;
  int consultations = 0;                         // Hypotheses published, numbered 1, 2, ...
  std::optional<ConsultationResult> hypotheses;  // the last
  double hypotheses_time_s = 0;
  std::int64_t refused_rate = 0;
  std::int64_t gaps = 0;
};

// The records of an aircraft's Hypotheses and MonitorStatus, as Publications carry them.
HypothesesRecord HypothesesOf(int consultation, double time_s, ConsultationResult result,
                              const library::LibrarySnapshot& library);
StatusRecord StatusOf(const AircraftRecord& record);

class Fleet {
 public:
  Fleet(std::shared_ptr<const library::LibrarySnapshot> library, FleetConfig config)
      : library_(std::move(library)), config_(std::move(config)), admission_(config_.max_new_aircraft_rate_hz) {}

  FleetOutcome Ingest(const TelemetrySample& sample, MonotonicTime arrived);
  // Feeds without a sample for stale_after_s become STALE; aircraft without one for
  // forget_after_s are forgotten.
  FleetOutcome CheckFeeds(MonotonicTime now);
  // The aircraft's publisher is gone (no live writer).
  FleetOutcome FeedLost(AircraftId aircraft);
  // A reloaded library for new monitors and every monitor's next watch and consultation.
  void SetLibrary(std::shared_ptr<const library::LibrarySnapshot> library);

  const std::unordered_map<AircraftId, AircraftRecord>& aircraft() const { return aircraft_; }
  const AircraftRecord* Find(AircraftId aircraft) const;
  // The aircraft ids in the order they were first heard.
  const std::vector<AircraftId>& order() const { return order_; }
  // The next `count` aircraft of a round over order() (each once while count <= the
  // fleet), where the last call stopped: the periodic republishing of every status.
  std::vector<AircraftId> NextToRepublish(std::size_t count);
  // The statuses of NextToRepublish(count), to publish.
  std::vector<Publication> StatusRound(std::size_t count);
  // Every aircraft's status, to publish: the service's last word when it stops.
  std::vector<Publication> AllStatuses() const;
  std::int64_t refused_fleet_full() const { return refused_fleet_full_; }
  // Samples of aircraft not admitted: the fleet was full, or new ids came too fast.
  std::int64_t new_aircraft_refused() const { return refused_fleet_full_ + refused_admission_; }
  struct Refusal {
    AircraftId aircraft;
    MonotonicTime when;
  };
  const std::optional<Refusal>& last_refused() const { return last_refused_; }
  std::int64_t samples_rejected() const { return samples_rejected_; }
  const FleetConfig& config() const { return config_; }
  const std::shared_ptr<const library::LibrarySnapshot>& library() const { return library_; }

 private:
  AircraftRecord* Admit(const TelemetrySample& sample, MonotonicTime arrived, FleetOutcome& outcome);
  AircraftRecord* Start(const TelemetrySample& sample, MonotonicTime arrived, FleetOutcome& outcome);
  void RefuseNew(AircraftId aircraft, MonotonicTime arrived);
  void Apply(AircraftRecord& record, const MonitorEvent& event, FleetOutcome& outcome);
  std::vector<std::string> OutputFields(const std::string& model) const;
  // A publication the running call asks for; Done gives each its record once the call
  // has made every change, and ends the call.
  void Ask(Publication::Topic topic, AircraftId aircraft) { asked_.push_back({topic, aircraft}); }
  FleetOutcome Done(FleetOutcome outcome);
  Publication PublicationOf(Publication::Topic topic, const AircraftRecord& record) const;

  std::shared_ptr<const library::LibrarySnapshot> library_;
  FleetConfig config_;
  std::unordered_map<AircraftId, AircraftRecord> aircraft_;
  std::vector<AircraftId> order_;
  std::size_t republish_next_ = 0;  // into order_
  NewAircraftAdmission admission_;
  std::int64_t refused_fleet_full_ = 0;
  std::int64_t refused_admission_ = 0;
  std::optional<Refusal> last_refused_;
  std::int64_t failed_starts_ = 0;
  std::int64_t samples_rejected_ = 0;
  struct Asked {
    Publication::Topic topic;
    AircraftId aircraft;
  };
  std::vector<Asked> asked_;  // by the running call
};

}  // namespace augur::service
