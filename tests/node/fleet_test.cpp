// The fleet of monitors (service/include/augur/service/fleet.h, the core) over the plant's B4 flights (INPT=4,
// CINT=1 s) with the thesis's library learned from the plant: a monitor per aircraft
// id, the fleet's and the rate limit's refusals, gaps, the feed's states, and what an
// accident makes the fleet publish. Arrival times come from a manual monotonic clock
// the tests advance; nothing sleeps.
#include "augur/service/fleet.h"

#include <gtest/gtest.h>

#include <chrono>
#include <limits>
#include <map>
#include <memory>
#include <ostream>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "plant_flights.h"
#include "wire_messages.h"

// Names in gtest's messages, beside the enums (augur/wire_names.h).
namespace augur::wire_names {
[[maybe_unused]] static void PrintTo(MonitorState state, std::ostream* os) { *os << Words(state); }
[[maybe_unused]] static void PrintTo(FeedState feed, std::ostream* os) { *os << Words(feed); }
}  // namespace augur::wire_names

namespace augur::service {
namespace node {

namespace {

using Snapshot = std::shared_ptr<const library::LibrarySnapshot>;
using Topic = Publication::Topic;
using Published = std::vector<std::pair<Topic, AircraftId>>;
using Lines = std::vector<std::string>;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The thesis's five models learned from the plant, once per test program.
Snapshot Library() {
  static const Snapshot library = std::make_shared<const library::LibrarySnapshot>(testing::LearnedLibrary());
  return library;
}

const std::vector<TelemetrySample>& NormalFlight() { return testing::Flight("", 0, 1400); }

// The normal flight's sample at whole second `time_s` (0..1400), of `aircraft`.
TelemetrySample At(double time_s, AircraftId aircraft) {
  TelemetrySample s = NormalFlight().at(static_cast<std::size_t>(time_s));
  EXPECT_EQ(s.time_s, time_s);
  s.aircraft_id = aircraft;
  return s;
}

// The same sample restamped to any time, for hand-made timings.
TelemetrySample Restamped(double time_s, AircraftId aircraft) {
  TelemetrySample s = At(100, aircraft);
  s.time_s = time_s;
  return s;
}

// The service's monotonic clock, advanced by hand.
struct ManualClock {
  MonotonicTime now = MonotonicTime{} + std::chrono::hours(1);
  void Advance(double seconds) {
    now += std::chrono::duration_cast<MonotonicTime::duration>(std::chrono::duration<double>(seconds));
  }
};

Published Topics(const FleetOutcome& outcome) {
  Published out;
  for (const auto& p : outcome.publish) out.emplace_back(p.topic(), p.aircraft);
  return out;
}

// Ingests a sample that must not fail the monitor.
FleetOutcome Ingest(Fleet& fleet, const TelemetrySample& sample, MonotonicTime arrived) {
  FleetOutcome outcome = fleet.Ingest(sample, arrived);
  EXPECT_FALSE(outcome.error.has_value()) << "t = " << sample.time_s << ": " << outcome.error->message();
  return outcome;
}

// The aircraft's record; a test without it fails (gtest reports the exception).
const AircraftRecord& Record(const Fleet& fleet, AircraftId aircraft) {
  const AircraftRecord* record = fleet.Find(aircraft);
  if (!record) throw std::runtime_error("no record of aircraft " + std::to_string(aircraft));
  return *record;
}

FleetConfig Config() { return FleetConfig{}; }  // Augur mode, B4, the service's defaults

// ---- a monitor per aircraft ----------------------------------------------------------

TEST(Fleet, ANewAircraftGetsAMonitorWatchingWithTheInitialModel) {
  Fleet fleet(Library(), Config());
  ManualClock clock;
  const FleetOutcome first = Ingest(fleet, At(100, 7), clock.now);
  EXPECT_EQ(Topics(first), (Published{{Topic::kAlarm, 7}, {Topic::kStatus, 7}}));
  EXPECT_EQ(first.log, (Lines{"aircraft 7: new aircraft, watching with B4 (1 monitored)"}));
  ASSERT_NE(fleet.Find(7), nullptr);
  const AircraftRecord& record = Record(fleet, 7);
  EXPECT_EQ(record.monitor.aircraft(), 7);
  EXPECT_EQ(record.monitor.current_model(), "B4");
  EXPECT_EQ(record.monitor.state(), MonitorState::kWarmingUp);
  EXPECT_EQ(record.monitor.samples_seen(), 1);
  EXPECT_EQ(record.alarm.state, AlarmState::kClear);
  EXPECT_EQ(record.feed, FeedState::kLive);
  EXPECT_EQ(record.state_since_s, 100.0);  // the first sample's time
  EXPECT_EQ(record.last_arrival, clock.now);
  EXPECT_EQ(record.consultations, 0);
  EXPECT_EQ(fleet.aircraft().size(), 1u);

  // Its next sample changes nothing anyone must hear about.
  clock.Advance(1);
  const FleetOutcome second = Ingest(fleet, At(101, 7), clock.now);
  EXPECT_TRUE(second.publish.empty());
  EXPECT_TRUE(second.log.empty());
  EXPECT_EQ(Record(fleet, 7).monitor.samples_seen(), 2);
  EXPECT_EQ(Record(fleet, 7).last_arrival, clock.now);
}

// The Alarm topic's since_s is the sample time its state began (idl/augur.idl): a
// newly heard aircraft is CLEAR from its first sample on.
TEST(Fleet, ANewAircraftsClearAlarmBeginsAtItsFirstSample) {
  Fleet fleet(Library(), Config());
  Ingest(fleet, At(100, 7), ManualClock{}.now);
  EXPECT_EQ(Record(fleet, 7).alarm.state, AlarmState::kClear);
  EXPECT_EQ(Record(fleet, 7).alarm.since_s, 100.0);  // the first sample
}

TEST(Fleet, TheConfiguredInitialModelWatchesNewAircraft) {
  FleetConfig config = Config();
  config.monitor.initial_model = "B747";
  Fleet fleet(Library(), config);
  const FleetOutcome outcome = Ingest(fleet, At(100, 3), ManualClock{}.now);
  EXPECT_EQ(outcome.log, (Lines{"aircraft 3: new aircraft, watching with B747 (1 monitored)"}));
  EXPECT_EQ(Record(fleet, 3).monitor.current_model(), "B747");
}

TEST(Fleet, AMonitorThatCannotStartIsAnErrorAndTheSampleIsCountedRejected) {
  FleetConfig config = Config();
  config.monitor.initial_model = "B99";  // not in the library
  Fleet fleet(Library(), config);
  const FleetOutcome outcome = fleet.Ingest(At(100, 3), ManualClock{}.now);
  ASSERT_TRUE(outcome.error.has_value());
  EXPECT_EQ(outcome.error->message().rfind("aircraft 3: cannot start monitoring (1st sample refused so): ", 0), 0u)
      << outcome.error->message();
  EXPECT_TRUE(outcome.publish.empty());
  EXPECT_EQ(fleet.Find(3), nullptr);
  EXPECT_EQ(fleet.samples_rejected(), 1);
}

TEST(Fleet, TwoAircraftAreMonitoredIndependently) {
  Fleet fleet(Library(), Config());
  ManualClock clock;
  // Both fly the normal flight from 0 s, interleaved: both nominal after B4's 200 rows
  // of warm-up at 0, 6, ..., 1194 s.
  for (double t = 0; t <= 1300; ++t) {
    Ingest(fleet, At(t, 1), clock.now);
    Ingest(fleet, At(t, 2), clock.now);
    clock.Advance(1);
  }
  ASSERT_EQ(Record(fleet, 1).monitor.state(), MonitorState::kNominal);
  ASSERT_EQ(Record(fleet, 2).monitor.state(), MonitorState::kNominal);
  const std::int64_t seen_1 = Record(fleet, 1).monitor.samples_seen();
  const std::int64_t seen_2 = Record(fleet, 2).monitor.samples_seen();
  EXPECT_EQ(seen_1, 1301);

  // A NaN lift on aircraft 2 is its rejection alone.
  TelemetrySample bad = At(1301, 2);
  bad.lift_lbf = kNaN;
  const FleetOutcome outcome = Ingest(fleet, bad, clock.now);
  EXPECT_TRUE(outcome.publish.empty());
  EXPECT_EQ(outcome.log, (Lines{"aircraft 2: refused a sample (non-finite channel, 1st): lift_lbf is not finite"}));
  EXPECT_EQ(Record(fleet, 2).monitor.rejected(RejectCause::kNonFinite), 1);
  EXPECT_EQ(Record(fleet, 2).monitor.samples_seen(), seen_2);
  EXPECT_EQ(Record(fleet, 1).monitor.rejected(RejectCause::kNonFinite), 0);
  EXPECT_EQ(Record(fleet, 1).monitor.samples_seen(), seen_1);
  EXPECT_EQ(Record(fleet, 1).monitor.state(), MonitorState::kNominal);
  EXPECT_EQ(fleet.samples_rejected(), 1);

  // Both go on: aircraft 1 at 1301 s, aircraft 2 with its good sample of 1301 s.
  Ingest(fleet, At(1301, 1), clock.now);
  Ingest(fleet, At(1301, 2), clock.now);
  EXPECT_EQ(Record(fleet, 1).monitor.samples_seen(), seen_1 + 1);
  EXPECT_EQ(Record(fleet, 2).monitor.samples_seen(), seen_2 + 1);
  EXPECT_EQ(fleet.samples_rejected(), 1);
}

TEST(Fleet, RepeatedRejectionsAreLoggedAtTheFirstTenthAndHundredth) {
  Fleet fleet(Library(), Config());
  ManualClock clock;
  Ingest(fleet, At(0, 4), clock.now);
  Lines logged;
  for (int i = 1; i <= 120; ++i) {
    TelemetrySample bad = Restamped(i, 4);
    bad.airspeed_ft_s = kNaN;
    clock.Advance(1);
    for (auto& line : Ingest(fleet, bad, clock.now).log) logged.push_back(std::move(line));
  }
  EXPECT_EQ(logged, (Lines{"aircraft 4: refused a sample (non-finite channel, 1st): airspeed_ft_s is not finite",
                           "aircraft 4: refused a sample (non-finite channel, 10th): airspeed_ft_s is not finite",
                           "aircraft 4: refused a sample (non-finite channel, 100th): airspeed_ft_s is not finite"}));
  EXPECT_EQ(fleet.samples_rejected(), 120);
}

// ---- refusals ----------------------------------------------------------------------

TEST(Fleet, BeyondMaxAircraftANewAircraftsSamplesAreRefusedAndCounted) {
  FleetConfig config = Config();
  config.max_aircraft = 2;
  Fleet fleet(Library(), config);
  ManualClock clock;
  Ingest(fleet, At(0, 1), clock.now);
  Ingest(fleet, At(0, 2), clock.now);
  Lines logged;
  for (double t = 1; t <= 10; ++t) {
    clock.Advance(1);
    const FleetOutcome outcome = Ingest(fleet, At(t, 3), clock.now);
    EXPECT_TRUE(outcome.publish.empty());
    for (const auto& line : outcome.log) logged.push_back(line);
    // The first two go on.
    Ingest(fleet, At(t, 1), clock.now);
    Ingest(fleet, At(t, 2), clock.now);
  }
  EXPECT_EQ(fleet.refused_fleet_full(), 10);
  EXPECT_EQ(fleet.samples_rejected(), 10);
  EXPECT_EQ(fleet.Find(3), nullptr);
  EXPECT_EQ(fleet.aircraft().size(), 2u);
  // Logged at the 1st and the 10th refusal.
  EXPECT_EQ(logged,
            (Lines{"aircraft 3: refused: already monitoring max_aircraft = 2 aircraft (1st sample refused so)",
                   "aircraft 3: refused: already monitoring max_aircraft = 2 aircraft (10th sample refused so)"}));
  for (const AircraftId id : {1, 2}) {
    EXPECT_EQ(Record(fleet, id).monitor.samples_seen(), 11) << id;
    EXPECT_EQ(Record(fleet, id).monitor.rejected(RejectCause::kNonFinite), 0) << id;
  }
}

TEST(Fleet, TheRateLimitAdmitsOneSecondOfSamplesAtOnceThenTheRate) {
  FleetConfig config = Config();
  config.max_aircraft_rate_hz = 10;
  Fleet fleet(Library(), config);
  ManualClock clock;
  // 15 samples (sample times 1..15 s) arriving at the same monotonic instant: the
  // bucket starts full with one second of samples, 10 tokens: 10 admitted, 5 refused.
  Lines logged;
  for (int i = 1; i <= 15; ++i)
    for (auto& line : Ingest(fleet, Restamped(i, 1), clock.now).log) logged.push_back(std::move(line));
  EXPECT_EQ(Record(fleet, 1).monitor.samples_seen(), 10);
  EXPECT_EQ(Record(fleet, 1).monitor.last_sample_time_s(), 10.0);
  EXPECT_EQ(Record(fleet, 1).refused_rate, 5);
  EXPECT_EQ(fleet.samples_rejected(), 5);
  ASSERT_EQ(logged.size(), 2u);  // the new aircraft and the 1st refusal
  EXPECT_EQ(logged[1].rfind("aircraft 1: refused a sample: faster than max_aircraft_rate_hz = 10", 0), 0u) << logged[1];
  EXPECT_TRUE(logged[1].ends_with("(1st)")) << logged[1];

  // Another aircraft at the same instant has its own bucket.
  Ingest(fleet, Restamped(1, 2), clock.now);
  EXPECT_EQ(Record(fleet, 2).monitor.samples_seen(), 1);
  EXPECT_EQ(Record(fleet, 2).refused_rate, 0);

  // 0.5 s later the bucket holds 0.5 s · 10 Hz = 5 tokens: 5 of 8 admitted.
  clock.Advance(0.5);
  for (int i = 16; i <= 23; ++i) Ingest(fleet, Restamped(i, 1), clock.now);
  EXPECT_EQ(Record(fleet, 1).monitor.samples_seen(), 15);
  EXPECT_EQ(Record(fleet, 1).monitor.last_sample_time_s(), 20.0);
  EXPECT_EQ(Record(fleet, 1).refused_rate, 8);

  // After a quiet minute the bucket is full again, but holds no more than one second:
  // 10 of 12 admitted, not 600.
  clock.Advance(60);
  for (int i = 24; i <= 35; ++i) Ingest(fleet, Restamped(i, 1), clock.now);
  EXPECT_EQ(Record(fleet, 1).monitor.samples_seen(), 25);
  EXPECT_EQ(Record(fleet, 1).refused_rate, 10);
  EXPECT_EQ(fleet.samples_rejected(), 10);
}

// ---- a flood of new aircraft ids ----------------------------------------------------

// `count` one-shot samples of ids from `first_id` on, arriving evenly over `duration_s`.
void Flood(Fleet& fleet, ManualClock& clock, AircraftId first_id, int count, double duration_s) {
  for (int i = 0; i < count; ++i) {
    fleet.Ingest(Restamped(100, first_id + i), clock.now);
    clock.Advance(duration_s / count);
  }
}

TEST(Fleet, AFloodOfFakeIdsIsAdmittedAtTheNewAircraftRateAndARealAircraftAfterItIsMonitoredAtOnce) {
  Fleet fleet(Library(), Config());  // max_new_aircraft_rate_hz 100, max_aircraft 20,000
  ManualClock clock;
  Flood(fleet, clock, 100000, 20000, 0.46);  // as measured: 20,000 ids in 0.46 s
  // The bucket's second of 100, then 100 a second for 0.46 s.
  EXPECT_NEAR(static_cast<double>(fleet.aircraft().size()), 100 + 46, 1);
  EXPECT_EQ(fleet.new_aircraft_refused(), 20000 - static_cast<std::int64_t>(fleet.aircraft().size()));
  ASSERT_TRUE(fleet.last_refused().has_value());
  EXPECT_EQ(fleet.last_refused()->aircraft, 119999);
  EXPECT_EQ(fleet.refused_fleet_full(), 0);
  // A real aircraft 0.1 s later: 10 tokens have come back.
  clock.Advance(0.1);
  const FleetOutcome first = Ingest(fleet, Restamped(100, 7), clock.now);
  EXPECT_EQ(first.log.front(),
            "aircraft 7: new aircraft, watching with B4 (" + std::to_string(fleet.aircraft().size()) + " monitored)");
}

TEST(Fleet, DuringAFloodOfOneShotIdsAnAircraftThatKeepsSendingGetsInWithItsSecondSample) {
  Fleet fleet(Library(), Config());
  ManualClock clock;
  Lines logged;
  // 40,000 new ids a second for 2 s; aircraft 7 sends at 10 Hz among them.
  for (int burst = 0; burst < 20; ++burst) {
    Flood(fleet, clock, 100000 + burst * 4000, 4000, 0.1);
    for (auto& line : Ingest(fleet, Restamped(100 + burst * 0.1, 7), clock.now).log) logged.push_back(line);
  }
  // Its first sample found the first bucket empty; its second used the second chance.
  EXPECT_EQ(Record(fleet, 7).monitor.samples_seen(), 19);
  ASSERT_FALSE(logged.empty());
  EXPECT_TRUE(logged.front().starts_with("aircraft 7: new aircraft, watching with B4")) << logged.front();
  // The fakes got the first bucket: its second of 100 and 100 a second after it.
  EXPECT_NEAR(static_cast<double>(fleet.aircraft().size()), 100 + 200 + 1, 2);
}

TEST(Fleet, AircraftThatNeverProveThemselvesAreForgottenAfterForgetUnprovenAfterS) {
  FleetConfig config = Config();
  ASSERT_EQ(config.forget_unproven_after_s, 30);
  Fleet fleet(Library(), config);
  ManualClock clock;
  for (int t = 100; t < 100 + kProvenSamples; ++t) Ingest(fleet, At(t, 1), clock.now);  // proven
  for (int t = 100; t < 103; ++t) Ingest(fleet, At(t, 2), clock.now);                   // a handful
  clock.Advance(30);
  EXPECT_TRUE(fleet.CheckFeeds(clock.now).forgotten.empty());
  clock.Advance(1);
  const FleetOutcome outcome = fleet.CheckFeeds(clock.now);
  ASSERT_EQ(outcome.forgotten.size(), 1u);
  EXPECT_EQ(outcome.forgotten[0].aircraft, 2);
  EXPECT_EQ(outcome.log.front(),
            "aircraft 2: forgotten: no sample for 31 s (forget_unproven_after_s 30 s, fewer "
            "than 10 samples accepted); a later sample starts afresh");
  ASSERT_NE(fleet.Find(1), nullptr);  // kept until forget_after_s
  EXPECT_EQ(Record(fleet, 1).feed, FeedState::kStale);
}

TEST(Fleet, OnlyAcceptedSamplesKeepAFeedLiveAndAnAircraftRemembered) {
  FleetConfig config = Config();
  config.forget_after_s = 60;
  Fleet fleet(Library(), config);
  ManualClock clock;
  for (int t = 100; t < 120; ++t) {
    Ingest(fleet, At(t, 1), clock.now);
    clock.Advance(1);
  }
  // Then only refused samples, one a second: a stale feed, then a forgotten aircraft.
  TelemetrySample bad = At(120, 1);
  bad.lift_lbf = kNaN;
  bool stale = false, forgotten = false;
  for (int s = 1; s <= 62 && !forgotten; ++s) {
    Ingest(fleet, bad, clock.now);
    const FleetOutcome checked = fleet.CheckFeeds(clock.now);
    if (!stale && fleet.Find(1) && Record(fleet, 1).feed == FeedState::kStale) {
      stale = true;
      EXPECT_EQ(s, 11);  // more than stale_after_s 10 s after the last accepted sample
    }
    if (!checked.forgotten.empty()) {
      forgotten = true;
      EXPECT_EQ(s, 61);
    }
    clock.Advance(1);
  }
  EXPECT_TRUE(stale);
  EXPECT_TRUE(forgotten);
}

TEST(Fleet, ARestartedTimeBaseIsLoggedPublishedAndCountedAsAGap) {
  Fleet fleet(Library(), Config());
  ManualClock clock;
  for (double t : {1.0, 2.0, 3.0, 1000.0, 4.0, 5.0}) Ingest(fleet, Restamped(t, 1), clock.now);
  EXPECT_EQ(Record(fleet, 1).gaps, 1);  // 1000 s after 3 s
  const FleetOutcome restart = Ingest(fleet, Restamped(6, 1), clock.now);
  EXPECT_EQ(restart.log, (Lines{"aircraft 1: 3 samples in a row agree on t = 6 s, after 1000 s: the feed's time "
                                "base restarted"}));
  EXPECT_EQ(Topics(restart), (Published{{Topic::kStatus, 1}}));
  EXPECT_EQ(Record(fleet, 1).gaps, 2);
  EXPECT_EQ(Record(fleet, 1).monitor.rejected(RejectCause::kNotIncreasing), 2);
  EXPECT_EQ(Record(fleet, 1).monitor.last_sample_time_s(), 6.0);
}

// ---- gaps ----------------------------------------------------------------------------

TEST(Fleet, ASampleLongerThanMaxGapAfterThePreviousCountsOneGap) {
  Fleet fleet(Library(), Config());
  ASSERT_EQ(fleet.config().monitor.max_gap_s, 6.0);
  ManualClock clock;
  for (int t = 1; t <= 5; ++t) {
    Ingest(fleet, Restamped(t, 1), clock.now);
    clock.Advance(1);
  }
  EXPECT_EQ(Record(fleet, 1).gaps, 0);  // 1 s apart
  clock.Advance(19);
  Ingest(fleet, Restamped(25, 1), clock.now);  // 20 s after 5 s
  EXPECT_EQ(Record(fleet, 1).gaps, 1);
  clock.Advance(6);
  Ingest(fleet, Restamped(31, 1), clock.now);  // 6 s: not longer than max_gap_s
  EXPECT_EQ(Record(fleet, 1).gaps, 1);
  // A rejected sample is no sample: the gap is counted from the last accepted one.
  TelemetrySample bad = Restamped(50, 1);
  bad.pitch_rad = kNaN;
  Ingest(fleet, bad, clock.now);
  EXPECT_EQ(Record(fleet, 1).gaps, 1);
  Ingest(fleet, Restamped(52, 1), clock.now);  // 21 s after 31 s
  EXPECT_EQ(Record(fleet, 1).gaps, 2);
  EXPECT_EQ(Record(fleet, 1).monitor.samples_seen(), 8);
}

// ---- the feed ----------------------------------------------------------------------

TEST(Fleet, AFeedWithoutSamplesForStaleAfterSIsStaleUntilItsNextSample) {
  Fleet fleet(Library(), Config());  // stale_after_s 10
  ManualClock clock;
  Ingest(fleet, At(100, 5), clock.now);
  const MonotonicTime arrived = clock.now;

  clock.Advance(10);  // exactly stale_after_s: still live
  EXPECT_TRUE(fleet.CheckFeeds(clock.now).publish.empty());
  EXPECT_EQ(Record(fleet, 5).feed, FeedState::kLive);

  clock.Advance(1);  // 11 s without a sample
  const FleetOutcome stale = fleet.CheckFeeds(clock.now);
  EXPECT_EQ(Topics(stale), (Published{{Topic::kStatus, 5}}));
  EXPECT_EQ(stale.log, (Lines{"aircraft 5: STALE: no sample for 11 s (stale_after_s 10 s)"}));
  EXPECT_EQ(Record(fleet, 5).feed, FeedState::kStale);
  EXPECT_EQ(Record(fleet, 5).last_arrival, arrived);
  // Said once.
  clock.Advance(5);
  EXPECT_TRUE(fleet.CheckFeeds(clock.now).publish.empty());
  // The monitor is kept as it was.
  EXPECT_EQ(Record(fleet, 5).monitor.samples_seen(), 1);
  EXPECT_EQ(Record(fleet, 5).monitor.state(), MonitorState::kWarmingUp);

  const FleetOutcome live = Ingest(fleet, At(101, 5), clock.now);
  EXPECT_EQ(Topics(live), (Published{{Topic::kStatus, 5}}));
  EXPECT_EQ(live.log, (Lines{"aircraft 5: feed live again after being stale"}));
  EXPECT_EQ(Record(fleet, 5).feed, FeedState::kLive);
  EXPECT_EQ(Record(fleet, 5).monitor.samples_seen(), 2);
}

TEST(Fleet, AFeedWithoutALivePublisherIsLostUntilItsNextSample) {
  Fleet fleet(Library(), Config());
  ManualClock clock;
  Ingest(fleet, At(100, 5), clock.now);
  Ingest(fleet, At(100, 6), clock.now);

  const FleetOutcome lost = fleet.FeedLost(5);
  EXPECT_EQ(Topics(lost), (Published{{Topic::kStatus, 5}}));
  EXPECT_EQ(lost.log, (Lines{"aircraft 5: feed LOST: no live publisher"}));
  EXPECT_EQ(Record(fleet, 5).feed, FeedState::kLost);
  EXPECT_EQ(Record(fleet, 6).feed, FeedState::kLive);
  EXPECT_TRUE(fleet.FeedLost(5).publish.empty());   // said once
  EXPECT_TRUE(fleet.FeedLost(99).publish.empty());  // never heard: nothing to say

  // Lost stays lost when the deadline passes (aircraft 6 goes stale).
  clock.Advance(30);
  EXPECT_EQ(Topics(fleet.CheckFeeds(clock.now)), (Published{{Topic::kStatus, 6}}));
  EXPECT_EQ(Record(fleet, 5).feed, FeedState::kLost);

  const FleetOutcome back = Ingest(fleet, At(101, 5), clock.now);
  EXPECT_EQ(Topics(back), (Published{{Topic::kStatus, 5}}));
  EXPECT_EQ(back.log, (Lines{"aircraft 5: feed live again after being lost"}));
  EXPECT_EQ(Record(fleet, 5).feed, FeedState::kLive);
}

TEST(Fleet, AnAircraftWithoutASampleForForgetAfterSIsForgottenAndStartsAfreshOnItsNextSample) {
  FleetConfig config = Config();
  config.forget_after_s = 60;
  config.forget_unproven_after_s = 0;  // aircraft 6 sends 2 samples only
  Fleet fleet(Library(), config);
  ManualClock clock;
  for (int t = 100; t < 110; ++t) Ingest(fleet, At(t, 5), clock.now);
  Ingest(fleet, At(100, 6), clock.now);
  ASSERT_EQ(Record(fleet, 5).monitor.samples_seen(), 10);

  clock.Advance(30);
  Ingest(fleet, At(101, 6), clock.now);  // aircraft 6 goes on
  clock.Advance(30);                     // 5: exactly forget_after_s, still kept (and stale)
  EXPECT_TRUE(fleet.CheckFeeds(clock.now).forgotten.empty());
  ASSERT_NE(fleet.Find(5), nullptr);

  clock.Advance(1);
  const FleetOutcome gone = fleet.CheckFeeds(clock.now);
  ASSERT_EQ(gone.forgotten.size(), 1u);
  EXPECT_EQ(gone.forgotten[0].aircraft, 5);
  EXPECT_EQ(gone.forgotten[0].consultations, 0);
  EXPECT_EQ(gone.log,
            (Lines{"aircraft 5: forgotten: no sample for 61 s (forget_after_s 60 s); a later sample starts afresh"}));
  EXPECT_EQ(fleet.Find(5), nullptr);
  EXPECT_EQ(fleet.order(), (std::vector<AircraftId>{6}));
  EXPECT_EQ(Record(fleet, 6).monitor.samples_seen(), 2);       // untouched
  EXPECT_TRUE(fleet.CheckFeeds(clock.now).forgotten.empty());  // said once

  // Back: a new monitor, as for an aircraft never heard.
  const FleetOutcome back = Ingest(fleet, At(200, 5), clock.now);
  EXPECT_EQ(back.log, (Lines{"aircraft 5: new aircraft, watching with B4 (2 monitored)"}));
  EXPECT_EQ(Record(fleet, 5).monitor.samples_seen(), 1);
  EXPECT_EQ(Record(fleet, 5).monitor.state(), MonitorState::kWarmingUp);
  EXPECT_EQ(fleet.order(), (std::vector<AircraftId>{6, 5}));
}

TEST(Fleet, TheRepublishingRoundGoesOnWhereItWasWhenAircraftAreForgotten) {
  FleetConfig config = Config();
  config.forget_after_s = 60;
  Fleet fleet(Library(), config);
  ManualClock clock;
  for (AircraftId id : {1, 2, 3, 4, 5}) Ingest(fleet, At(100, id), clock.now);
  EXPECT_EQ(fleet.NextToRepublish(3), (std::vector<AircraftId>{1, 2, 3}));
  clock.Advance(61);
  for (AircraftId id : {3, 5}) Ingest(fleet, At(101, id), clock.now);  // 1, 2 and 4 fall silent
  ASSERT_EQ(fleet.CheckFeeds(clock.now).forgotten.size(), 3u);
  // 3 was republished, 5 is next; then the round starts again.
  EXPECT_EQ(fleet.NextToRepublish(1), (std::vector<AircraftId>{5}));
  EXPECT_EQ(fleet.NextToRepublish(3), (std::vector<AircraftId>{3, 5}));  // never one twice in a call
}

TEST(Fleet, ForgetAfterTimesOfZeroKeepEveryAircraft) {
  FleetConfig config = Config();
  config.forget_after_s = 0;
  config.forget_unproven_after_s = 0;
  Fleet fleet(Library(), config);
  ManualClock clock;
  Ingest(fleet, At(100, 5), clock.now);
  clock.Advance(30 * 86400.0);
  EXPECT_TRUE(fleet.CheckFeeds(clock.now).forgotten.empty());
  EXPECT_NE(fleet.Find(5), nullptr);
}

TEST(Fleet, AStaleFeedCanBeLost) {
  Fleet fleet(Library(), Config());
  ManualClock clock;
  Ingest(fleet, At(100, 5), clock.now);
  clock.Advance(11);
  EXPECT_EQ(Topics(fleet.CheckFeeds(clock.now)), (Published{{Topic::kStatus, 5}}));
  EXPECT_EQ(Topics(fleet.FeedLost(5)), (Published{{Topic::kStatus, 5}}));
  EXPECT_EQ(Record(fleet, 5).feed, FeedState::kLost);
}

// ---- an accident through the fleet ---------------------------------------------------

// Thesis 5.6: B4 in normal flight broken into B747 at 6000 s, watched in Augur mode
// from 4501 s (as the monitor's tests fly it: nominal at 4506 + 199·6 = 5700 s).
TEST(Fleet, AnAccidentIsRaisedConsultedAndRecognisedAsB747) {
  Fleet fleet(Library(), Config());
  ManualClock clock;
  constexpr AircraftId kId = 11;
  std::vector<AlarmRecord> alarms;  // the record at each Alarm publication
  std::vector<int> consultations;   // the record's number at each Hypotheses publication
  std::vector<double> hypotheses_times;
  Lines logged;
  double last_time_s = 0;
  for (TelemetrySample sample : testing::Flight("B747", 6000, 9000)) {
    if (sample.time_s < 4501) continue;
    sample.aircraft_id = kId;
    const FleetOutcome outcome = Ingest(fleet, sample, clock.now);
    clock.Advance(1);
    last_time_s = sample.time_s;
    for (const auto& line : outcome.log) logged.push_back(line);
    const AircraftRecord& record = Record(fleet, kId);
    for (const auto& p : outcome.publish) {
      EXPECT_EQ(p.aircraft, kId);
      if (p.topic() == Topic::kAlarm) alarms.push_back(record.alarm);
      if (p.topic() == Topic::kHypotheses) {
        consultations.push_back(record.consultations);
        hypotheses_times.push_back(record.hypotheses_time_s);
        EXPECT_EQ(record.hypotheses_time_s, sample.time_s);
        EXPECT_TRUE(record.hypotheses.has_value());
      }
    }
    if (record.alarm.state == AlarmState::kRecognised) break;  // the rest is B747 watching
  }
  // CLEAR (new aircraft), RAISED, RECOGNISED.
  ASSERT_EQ(alarms.size(), 3u);
  EXPECT_EQ(alarms[0].state, AlarmState::kClear);

  const AlarmRecord& raised = alarms[1];
  EXPECT_EQ(raised.state, AlarmState::kRaised);
  // B4's first rows after the accident are 6006, 6012, 6018 s: raised within three.
  EXPECT_GE(raised.raised_s, 6006);
  EXPECT_LE(raised.raised_s, 6006 + 2 * 6);
  EXPECT_EQ(raised.since_s, raised.raised_s);
  EXPECT_EQ(raised.watching_model, "B4");
  ASSERT_TRUE(raised.evidence.has_value());
  EXPECT_EQ(raised.evidence->time_s, raised.raised_s);
  EXPECT_EQ(raised.evidence->surprise_bits.size(), 3u);  // l, v, γ
  EXPECT_TRUE(raised.recognised_model.empty());

  // Hypotheses numbered 1, 2, ..., a minute apart (Augur's sequential consultations).
  ASSERT_FALSE(consultations.empty());
  for (std::size_t i = 0; i < consultations.size(); ++i) {
    EXPECT_EQ(consultations[i], static_cast<int>(i) + 1);
    if (i > 0) {
      EXPECT_EQ(hypotheses_times[i] - hypotheses_times[i - 1], 60.0) << i;
    }
  }
  EXPECT_GT(hypotheses_times.front(), raised.raised_s);

  const AlarmRecord& recognised = alarms[2];
  EXPECT_EQ(recognised.state, AlarmState::kRecognised);
  EXPECT_EQ(recognised.recognised_model, "B747");
  EXPECT_GT(recognised.confidence, 0.0);
  EXPECT_EQ(recognised.since_s, hypotheses_times.back());  // decided by the last consultation
  EXPECT_EQ(recognised.since_s, last_time_s);
  EXPECT_EQ(recognised.raised_s, raised.raised_s);  // still the row that raised it
  EXPECT_EQ(recognised.watching_model, "B4");

  const AircraftRecord& record = Record(fleet, kId);
  EXPECT_EQ(record.monitor.current_model(), "B747");
  EXPECT_EQ(record.hypotheses->recognised, "B747");
  EXPECT_EQ(fleet.samples_rejected(), 0);

  // The log tells the story.
  const auto logged_line = [&](const std::string& start) {
    for (const auto& line : logged)
      if (line.rfind(start, 0) == 0) return true;
    return false;
  };
  EXPECT_TRUE(logged_line("aircraft 11: new aircraft, watching with B4"));
  EXPECT_TRUE(logged_line("aircraft 11: ALARM at 60"));
  EXPECT_TRUE(logged_line("aircraft 11: hypotheses #1 at "));
  EXPECT_TRUE(logged_line("aircraft 11: recognised at "));

  // The records are what the wire messages need: B4's three outputs by field name.
  AlarmMessage message(kId, raised, DecisionMode::kAugur);
  ASSERT_EQ(message.sample().outputs._length, 3u);
  EXPECT_STREQ(message.sample().outputs._buffer[0].output, "lift_lbf");
  EXPECT_STREQ(message.sample().outputs._buffer[2].output, "flight_path_rad");
  HypothesesMessage hypotheses(
      kId, HypothesesOf(record.consultations, record.hypotheses_time_s, *record.hypotheses, *Library()),
      DecisionMode::kAugur);
  EXPECT_EQ(hypotheses.sample().ranked._length, 5u);
  EXPECT_STREQ(hypotheses.sample().recognised_model, "B747");
}

// With only B4 in the library the B747 accident is unrecognised; the monitor consults
// again on fresh data and decides "unrecognised" a second time (the monitor's tests:
// at 7446 s and at 8707 s). The alarm stays UNRECOGNISED since the first decision: its
// since_s, "the sample time `state` began" (idl/augur.idl), does not move.
TEST(Fleet, AnUnrecognisedAlarmKeepsTheTimeItBecameUnrecognised) {
  Fleet fleet(testing::OnlyB4(), Config());
  ManualClock clock;
  constexpr AircraftId kId = 12;
  std::vector<AlarmRecord> alarms;
  int unrecognised_decisions = 0;
  for (TelemetrySample sample : testing::Flight("B747", 6000, 8800)) {
    if (sample.time_s < 4501) continue;
    sample.aircraft_id = kId;
    const FleetOutcome outcome = Ingest(fleet, sample, clock.now);
    clock.Advance(1);
    for (const auto& line : outcome.log)
      if (line.rfind("aircraft 12: unrecognised at ", 0) == 0) ++unrecognised_decisions;
    for (const auto& p : outcome.publish)
      if (p.topic() == Topic::kAlarm) alarms.push_back(Record(fleet, kId).alarm);
  }
  // Collecting from 6006 + 180 s; B4, its operating point moved and alone in the
  // library, is ruled out on its first 30 rows of 6 s: unrecognised at 6366 s, and
  // again on each fresh collection, every 181 s.
  ASSERT_GE(unrecognised_decisions, 2);
  ASSERT_GE(alarms.size(), 3u);  // CLEAR, RAISED, UNRECOGNISED (, ...)
  EXPECT_EQ(alarms[1].state, AlarmState::kRaised);
  EXPECT_EQ(alarms[2].state, AlarmState::kUnrecognised);
  EXPECT_EQ(alarms[2].since_s, 6366);
  const AlarmRecord& now = Record(fleet, kId).alarm;
  EXPECT_EQ(now.state, AlarmState::kUnrecognised);
  EXPECT_EQ(now.since_s, 6366);  // the first decision, not a later one (6547 s, ...)
  EXPECT_EQ(now.raised_s, alarms[1].raised_s);
  EXPECT_TRUE(now.recognised_model.empty());
}

}  // namespace
}  // namespace node
}  // namespace augur::service
