// Known samples for the console's tests, one helper per scenario, at fixed times: the
// console received everything at kReceived (monotonic) / kReceivedWall (wall,
// 2026-01-01T00:00:00Z) and draws half a second later (kDrawn).
//
// The fleet of three (FleetOfThree):
// - aircraft 1: the alarm RAISED at 6012 s under B4 (Augur mode, surprise 23.1 bits),
//   with the evidence per output (lift above its learned range, airspeed within,
//   flight path below), collecting since 6200 s, feed live 0.3 s old; a provisional
//   consultation #2 ranking B747 0.21 bits (put aside), B13 2.4, B5 3.1 (ruled out); 8
//   telemetry points 6 s apart (lift rising, airspeed steady, flight path alternating);
// - aircraft 2: nominal under B4, its feed STALE for 12 s, no alarm;
// - aircraft 3: the alarm RECOGNISED as B747 (confidence 0.97) after the final
//   consultation #4, nominal under B747, feed live.
// - service 1: up 3723 s, pid 4242, augur 0.1.0, library v3 with 5 models, 3 aircraft,
//   812.4 samples/s, no error, its ingest's last turn 0.02 s before the report, a
//   report every 2 s.
#pragma once

#include "fleet_view.h"
#include "records.h"
#include "text.h"

namespace augur::console::testing {

inline const MonotonicTime kReceived = MonotonicTime(std::chrono::seconds(1000));
inline const WallTime kReceivedWall = FromUtcSeconds(1767225600);  // 2026-01-01T00:00:00Z
inline const MonotonicTime kDrawn = kReceived + std::chrono::milliseconds(500);
inline const WallTime kDrawnWall = kReceivedWall + std::chrono::milliseconds(500);
inline const Arrival kArrival{kReceived, kReceivedWall};

inline StatusRecord Status(AircraftId aircraft, MonitorState state, FeedState feed, std::string model,
                           double data_age_s = 0.3) {
  StatusRecord s;
  s.aircraft = aircraft;
  s.service_id = 1;
  s.state = state;
  s.state_since_s = 1200;
  s.mode = DecisionMode::kAugur;
  s.current_model = std::move(model);
  s.samples_seen = 6500;
  s.last_sample_time_s = 6500;
  s.feed = feed;
  s.data_age_s = data_age_s;
  return s;
}

inline AlarmRecord RaisedAlarm(AircraftId aircraft) {
  AlarmRecord a;
  a.aircraft = aircraft;
  a.state = AlarmState::kRaised;
  a.since_s = 6012;
  a.raised_s = 6012;
  a.mode = DecisionMode::kAugur;
  a.watching_model = "B4";
  a.surprise_cusum_bits = 23.1;
  a.outputs = {{"lift_lbf", 4, +1, 0, false, 12.3},
               {"airspeed_ft_s", 2, 0, 0, false, 3.1},
               {"flight_path_rad", 0, -1, 0, false, 7.7}};
  return a;
}

inline AlarmRecord RecognisedAlarm(AircraftId aircraft) {
  AlarmRecord a = RaisedAlarm(aircraft);
  a.state = AlarmState::kRecognised;
  a.since_s = 6946;
  a.recognised_model = "B747";
  a.recognition_confidence = 0.97;
  return a;
}

inline AlarmRecord ClearAlarm(AircraftId aircraft) {
  AlarmRecord a;
  a.aircraft = aircraft;
  a.watching_model = "B4";
  return a;
}

inline HypothesisRecord Model(std::string name, Verdict verdict, double score_bits, std::vector<std::string> reasons,
                              double excitation = 1.02) {
  HypothesisRecord m;
  m.model = std::move(name);
  m.verdict = verdict;
  m.score_bits = score_bits;
  m.excess_surprise_bits = score_bits * 0.7;
  m.level_divergence_bits = score_bits * 0.3;
  m.excitation_factor = excitation;
  m.rows = 40;
  m.reasons = std::move(reasons);
  return m;
}

inline HypothesesRecord ProvisionalConsultation(AircraftId aircraft) {
  HypothesesRecord h;
  h.aircraft = aircraft;
  h.consultation = 2;
  h.time_s = 6400;
  h.mode = DecisionMode::kAugur;
  h.models_consulted = 5;
  h.ranked = {Model("B747", Verdict::kPutAside, 0.21, {"score 0.21 bits/row over 40 rows"}),
              Model("B13", Verdict::kRejected, 2.4, {}, 0.98),
              Model("B5", Verdict::kRejected, 3.1, {"operating point moved"}, 1.0)};
  h.ranked[0].strategy = "Reduce airspeed to 250 kt and keep the wings level.";
  h.ranked[2].ruled_out = true;
  return h;
}

inline HypothesesRecord FinalConsultation(AircraftId aircraft) {
  HypothesesRecord h;
  h.aircraft = aircraft;
  h.consultation = 4;
  h.time_s = 6946;
  h.mode = DecisionMode::kAugur;
  h.complete = true;
  h.recognised = true;
  h.recognised_model = "B747";
  h.confidence = 0.97;
  h.models_consulted = 5;
  h.ranked = {Model("B747", Verdict::kAccepted, 0.05, {"explains the data"})};
  return h;
}

inline HealthRecord Health(ServiceId id = 1, std::int32_t pid = 4242) {
  HealthRecord h;
  h.service_id = id;
  h.process_id = pid;
  h.up_since_utc_s = 1767225600 - 3723;
  h.reported_utc_s = 1767225600;
  h.software_version = "augur 0.1.0";
  h.library_snapshot_version = 3;
  h.library_models_enabled = 5;
  h.aircraft_monitored = 3;
  h.ingest_samples_per_s = 812.4;
  h.ingest_turn_age_s = 0.02;
  h.health_period_s = 2;
  return h;
}

// Service 1 whose ingest has completed no turn for `ingest_age_s`: it took nothing since.
inline HealthRecord StalledHealth(double ingest_age_s = 65) {
  HealthRecord h = Health();
  h.ingest_turn_age_s = ingest_age_s;
  h.ingest_samples_per_s = 0;
  return h;
}

// Service 1 after refusing 120 samples of aircraft it did not admit, the last of 40001
// (a flood of new ids).
inline HealthRecord RefusingHealth() {
  HealthRecord h = Health();
  h.new_aircraft_refused = 120;
  h.last_refused_aircraft_id = 40001;
  h.last_refused_utc_s = 1767225600 - 1;
  return h;
}

inline TelemetryRecord Telemetry(AircraftId aircraft, double time_s, double lift_lbf, double airspeed_ft_s,
                                 double flight_path_rad) {
  TelemetryRecord t;
  t.aircraft = aircraft;
  t.time_s = time_s;
  t.values[static_cast<std::size_t>(Channel::lift_lbf)] = lift_lbf;
  t.values[static_cast<std::size_t>(Channel::airspeed_ft_s)] = airspeed_ft_s;
  t.values[static_cast<std::size_t>(Channel::flight_path_rad)] = flight_path_rad;
  return t;
}

inline FleetView FleetOfThree() {
  FleetView fleet;
  (void)fleet.Observe(Health(), kArrival);

  StatusRecord one = Status(1, MonitorState::kCollecting, FeedState::kLive, "B4");
  one.state_since_s = 6200;
  one.rejected = {{RejectCause::kNonFinite, 2}};
  (void)fleet.Observe(one, kArrival);
  (void)fleet.Observe(RaisedAlarm(1), kArrival);
  (void)fleet.Observe(ProvisionalConsultation(1), kArrival);
  for (int k = 0; k < 8; ++k)
    fleet.Observe(Telemetry(1, 6000 + 6 * k, 497000 + 1000 * k, 500, k % 2 == 0 ? 0 : -0.001));

  (void)fleet.Observe(Status(2, MonitorState::kNominal, FeedState::kStale, "B4", 12), kArrival);
  (void)fleet.Observe(ClearAlarm(2), kArrival);

  (void)fleet.Observe(Status(3, MonitorState::kNominal, FeedState::kLive, "B747"), kArrival);
  (void)fleet.Observe(RecognisedAlarm(3), kArrival);
  (void)fleet.Observe(FinalConsultation(3), kArrival);
  return fleet;
}

}  // namespace augur::console::testing
