// FleetView (clients/common/fleet_view.h): what the console knows, fed plain records
// at fixed times: the fleet's order, events only on change, bounded rings, liveliness.
#include <gtest/gtest.h>

#include "console_samples.h"
#include "fleet_view.h"
#include "ui_state.h"

namespace augur::console::testing {
namespace {

std::vector<AircraftId> Order(const FleetView& fleet) {
  std::vector<AircraftId> ids;
  for (const AircraftView* a : fleet.Sorted()) ids.push_back(a->id);
  return ids;
}

AlarmRecord WithState(AlarmRecord alarm, AlarmState state) {
  alarm.state = state;
  return alarm;
}

TEST(ConsoleFleetView, SortsRaisedThenUnrecognisedThenRecognisedThenNotLiveThenById) {
  FleetView fleet;
  const auto live = [&](AircraftId id) {
    (void)fleet.Observe(Status(id, MonitorState::kNominal, FeedState::kLive, "B4"), kArrival);
  };
  live(1);                                                                                    // nominal, live
  (void)fleet.Observe(Status(2, MonitorState::kNominal, FeedState::kStale, "B4"), kArrival);  // stale
  live(3);
  (void)fleet.Observe(WithState(RaisedAlarm(3), AlarmState::kRecognised), kArrival);
  live(4);
  (void)fleet.Observe(WithState(RaisedAlarm(4), AlarmState::kUnrecognised), kArrival);
  live(5);
  (void)fleet.Observe(RaisedAlarm(5), kArrival);
  (void)fleet.Observe(Status(6, MonitorState::kNominal, FeedState::kLost, "B4"), kArrival);  // lost
  (void)fleet.Observe(RaisedAlarm(7), kArrival);  // an alarm before any status
  live(8);
  (void)fleet.StatusGone(8, kArrival);  // its service is gone
  live(9);
  (void)fleet.Observe(RaisedAlarm(9), kArrival);
  EXPECT_EQ(Order(fleet), (std::vector<AircraftId>{5, 7, 9, 4, 3, 2, 6, 8, 1}));
}

TEST(ConsoleFleetView, ARepublishedStatusMakesNoEventAChangedStateFeedOrModelDoes) {
  FleetView fleet;
  const StatusRecord first = Status(1, MonitorState::kWarmingUp, FeedState::kLive, "B4");
  const auto arrived = fleet.Observe(first, kArrival);
  ASSERT_TRUE(arrived);
  EXPECT_EQ(arrived->fields, "aircraft=1 service=1 state=warming_up since_s=1200 feed=live model=B4 samples=6500");
  StatusRecord again = first;
  again.samples_seen += 100;  // the periodic republish: only the counts moved
  again.data_age_s = 0.1;
  EXPECT_FALSE(fleet.Observe(again, kArrival));
  StatusRecord nominal = again;
  nominal.state = MonitorState::kNominal;
  EXPECT_EQ(fleet.Observe(nominal, kArrival)->summary, "state nominal");
  StatusRecord stale = nominal;
  stale.feed = FeedState::kStale;
  EXPECT_EQ(fleet.Observe(stale, kArrival)->summary, "feed STALE");
  StatusRecord adopted = stale;
  adopted.feed = FeedState::kLive;
  adopted.current_model = "B747";
  EXPECT_EQ(fleet.Observe(adopted, kArrival)->summary, "feed live again, model B747");
  EXPECT_EQ(fleet.log().size(), 4u);
}

TEST(ConsoleFleetView, AlarmsMakeEventsOnlyOnChangeAndTheFirstClearIsNone) {
  FleetView fleet;
  EXPECT_FALSE(fleet.Observe(ClearAlarm(1), kArrival)) << "a new aircraft's CLEAR is not a change";
  EXPECT_TRUE(fleet.Observe(RaisedAlarm(1), kArrival));
  EXPECT_FALSE(fleet.Observe(RaisedAlarm(1), kArrival)) << "the same alarm again";
  EXPECT_TRUE(fleet.Observe(RecognisedAlarm(1), kArrival));
  EXPECT_TRUE(fleet.Observe(ClearAlarm(1), kArrival)) << "cleared after an alarm";
  ASSERT_EQ(fleet.alarms().size(), 3u);
  EXPECT_EQ(fleet.alarms().Newest(0).alarm.state, AlarmState::kClear);
  EXPECT_EQ(fleet.alarms().Newest(2).alarm.state, AlarmState::kRaised);
  EXPECT_EQ(fleet.alarms().Newest(0).sequence, 3u);
}

TEST(ConsoleFleetView, TheAlarmListAndTheLogKeepOnlyTheirNewest) {
  FleetView::Settings settings;
  settings.alarm_capacity = 3;
  settings.log_capacity = 4;
  FleetView fleet(settings);
  for (AircraftId id = 1; id <= 10; ++id) (void)fleet.Observe(RaisedAlarm(id), kArrival);
  ASSERT_EQ(fleet.alarms().size(), 3u);
  EXPECT_EQ(fleet.alarms().Newest(0).alarm.aircraft, 10);
  EXPECT_EQ(fleet.alarms().Newest(2).alarm.aircraft, 8);
  ASSERT_EQ(fleet.log().size(), 4u);
  EXPECT_EQ(fleet.log().Newest(0).subject, 10);
  EXPECT_EQ(fleet.log().Newest(3).subject, 7);
}

TEST(ConsoleFleetView, ATraceKeepsTheLastSixtyPointsOnePerSpacingOfSampleTime) {
  FleetView fleet;                                                                   // 60 points, 6 s apart
  for (int t = 0; t < 600; ++t) fleet.Observe(Telemetry(1, t, 497000 + t, 500, 0));  // a 1 Hz feed
  const Trace* trace = fleet.TraceOf(1);
  ASSERT_NE(trace, nullptr);
  ASSERT_EQ(trace->times_s.size(), 60u);
  EXPECT_EQ(trace->times_s.Newest(), 594);  // 0, 6, ..., 594 were kept: the last 60
  EXPECT_EQ(trace->times_s[0], 594 - 59 * 6);
  EXPECT_EQ(trace->channels[static_cast<std::size_t>(Channel::lift_lbf)].Newest(), 497594);
  // A time that goes back is a new flight: the trace starts again.
  fleet.Observe(Telemetry(1, 10, 1, 1, 1));
  EXPECT_EQ(fleet.TraceOf(1)->times_s.size(), 1u);
}

TEST(ConsoleFleetView, TracesAreBoundedAndTheAircraftLookedAtGetsOne) {
  FleetView::Settings settings;
  settings.traced_aircraft = 2;
  FleetView fleet(settings);
  for (AircraftId id = 1; id <= 3; ++id) fleet.Observe(Telemetry(id, 0, 1, 1, 1));
  EXPECT_NE(fleet.TraceOf(1), nullptr);
  EXPECT_NE(fleet.TraceOf(2), nullptr);
  EXPECT_EQ(fleet.TraceOf(3), nullptr);
  EXPECT_EQ(fleet.untraced_telemetry(), 1);
  fleet.LookAt(1);
  fleet.LookAt(3);  // evicts 2, the one looked at least recently
  EXPECT_NE(fleet.TraceOf(1), nullptr);
  EXPECT_EQ(fleet.TraceOf(2), nullptr);
  fleet.Observe(Telemetry(3, 0, 1, 1, 1));
  EXPECT_EQ(fleet.TraceOf(3)->times_s.size(), 1u);
}

TEST(ConsoleFleetView, AStatusThatLosesItsWriterMakesTheAircraftGoneUntilAStatusComesBack) {
  FleetView fleet;
  (void)fleet.Observe(Status(5, MonitorState::kNominal, FeedState::kLive, "B4"), kArrival);
  const auto gone = fleet.StatusGone(5, kArrival);
  ASSERT_TRUE(gone);
  EXPECT_EQ(gone->fields, "aircraft=5 gone service=1 state=nominal model=B4");
  EXPECT_EQ(FreshnessOf(*fleet.Find(5)), Freshness::kGone);
  EXPECT_EQ(SortGroup(*fleet.Find(5)), 3);
  EXPECT_FALSE(fleet.StatusGone(5, kArrival)) << "once";
  EXPECT_FALSE(fleet.StatusGone(6, kArrival)) << "an aircraft never seen";
  const auto back = fleet.Observe(Status(5, MonitorState::kNominal, FeedState::kLive, "B4"), kArrival);
  ASSERT_TRUE(back) << "the same state, but back";
  EXPECT_EQ(back->summary, "back: nominal, feed live, model B4, service 1");
  EXPECT_EQ(FreshnessOf(*fleet.Find(5)), Freshness::kLive);
}

TEST(ConsoleFleetView, AServiceIsUpOnceRestartedOnANewPidAndGoneWhenItsHealthLosesItsWriter) {
  FleetView fleet;
  ASSERT_EQ(fleet.Observe(Health(1, 100), kArrival).size(), 1u);
  EXPECT_TRUE(fleet.Observe(Health(1, 100), kArrival).empty()) << "the periodic report";
  HealthRecord failing = Health(1, 100);
  failing.errors = 1;
  failing.last_error = "writing Alarm: timeout";
  const auto error = fleet.Observe(failing, kArrival);
  ASSERT_EQ(error.size(), 1u);
  EXPECT_EQ(error[0].fields, "id=1 error errors=1 last_error=\"writing Alarm: timeout\"");
  const auto restarted = fleet.Observe(Health(1, 200), kArrival);
  ASSERT_EQ(restarted.size(), 1u);
  EXPECT_EQ(restarted[0].summary, "service 1 restarted: pid 200, augur 0.1.0, library v3 (5 models)");
  const auto gone = fleet.ServiceGone(1, kArrival);
  ASSERT_TRUE(gone);
  EXPECT_EQ(FollowLine(*gone), "2026-01-01T00:00:00.000Z service id=1 gone pid=200");
  EXPECT_TRUE(fleet.services().at(1).gone);
  EXPECT_FALSE(fleet.ServiceGone(1, kArrival));
}

TEST(ConsoleFleetView, AServiceWhoseIngestStallsMakesOneStalledEventAndOneResumedWhenItTurnsAgain) {
  FleetView fleet;
  (void)fleet.Observe(Health(), kArrival);
  EXPECT_TRUE(fleet.Observe(StalledHealth(5), kArrival).empty()) << "5 s is the bound itself";
  const auto stalled = fleet.Observe(StalledHealth(5.5), kArrival);
  ASSERT_EQ(stalled.size(), 1u);
  EXPECT_EQ(FollowLine(stalled[0]), "2026-01-01T00:00:00.000Z service id=1 stalled ingest_age_s=5.5");
  EXPECT_EQ(stalled[0].summary, "service 1 INGEST STALLED: no turn completed for 5.5s; its aircraft are not monitored");
  EXPECT_EQ(stalled[0].severity, Severity::kAlarm);
  EXPECT_EQ(FreshnessOf(fleet.services().at(1), kReceived), ServiceFreshness::kStalled);
  EXPECT_TRUE(fleet.Observe(StalledHealth(65), kArrival).empty()) << "still stalled";
  const auto resumed = fleet.Observe(Health(), kArrival);
  ASSERT_EQ(resumed.size(), 1u);
  EXPECT_EQ(resumed[0].fields, "id=1 resumed ingest_age_s=0.02");
  EXPECT_EQ(FreshnessOf(fleet.services().at(1), kReceived), ServiceFreshness::kLive);
  // A service heard first while stalled: up, and stalled.
  FleetView late;
  const auto first = late.Observe(StalledHealth(), kArrival);
  ASSERT_EQ(first.size(), 2u);
  EXPECT_EQ(first[1].fields, "id=1 stalled ingest_age_s=65");
}

TEST(ConsoleFleetView, AServiceWhoseHealthStopsArrivingIsStaleOnceAfterThreePeriodsAndFreshWhenItComesBack) {
  FleetView fleet;
  (void)fleet.Observe(Health(), kArrival);  // a report every 2 s
  const auto after = [](double s) {
    const auto d = std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::duration<double>(s));
    return Arrival{kReceived + d, kReceivedWall + std::chrono::duration_cast<WallTime::duration>(d)};
  };
  EXPECT_TRUE(fleet.CheckServices(after(6)).empty()) << "three periods is the bound itself";
  const auto stale = fleet.CheckServices(after(6.5));
  ASSERT_EQ(stale.size(), 1u);
  EXPECT_EQ(FollowLine(stale[0]), "2026-01-01T00:00:06.500Z service id=1 stale health_age_s=6.5 pid=4242");
  EXPECT_EQ(stale[0].summary, "service 1 STALE: no health for 6.5s (it reports every 2.0s)");
  EXPECT_TRUE(fleet.CheckServices(after(30)).empty()) << "once";
  EXPECT_EQ(FreshnessOf(fleet.services().at(1), after(30).monotonic), ServiceFreshness::kStale);
  const auto back = fleet.Observe(Health(), after(31));
  ASSERT_EQ(back.size(), 1u);
  EXPECT_EQ(back[0].fields, "id=1 fresh silent_s=31");
  EXPECT_EQ(FreshnessOf(fleet.services().at(1), after(31).monotonic), ServiceFreshness::kLive);
  // A service that reports fast is stale after 2 s at least; one that is gone, never.
  HealthRecord fast = Health(2);
  fast.health_period_s = 0.1;
  (void)fleet.Observe(fast, kArrival);
  (void)fleet.ServiceGone(1, kArrival);
  const auto fast_stale = fleet.CheckServices(after(2.1));
  ASSERT_EQ(fast_stale.size(), 1u);
  EXPECT_EQ(fast_stale[0].subject, 2);
}

TEST(ConsoleFleetView, AServiceThatRefusesMoreNewAircraftSamplesMakesARefusedEvent) {
  FleetView fleet;
  const auto first = fleet.Observe(RefusingHealth(), kArrival);
  ASSERT_EQ(first.size(), 2u) << "up, and refused";
  EXPECT_EQ(first[1].fields, "id=1 refused new_aircraft_refused=120 last_aircraft=40001");
  EXPECT_EQ(first[1].summary, "service 1 refused 120 new-aircraft samples, last aircraft 40001");
  EXPECT_TRUE(fleet.Observe(RefusingHealth(), kArrival).empty()) << "the same count";
  HealthRecord more = RefusingHealth();
  more.new_aircraft_refused = 121;
  EXPECT_EQ(fleet.Observe(more, kArrival).size(), 1u);
}

TEST(ConsoleFleetView, AnOlderConsultationIsIgnoredUnlessTheServiceWentAwaySince) {
  FleetView fleet;
  HypothesesRecord second = ProvisionalConsultation(1);
  ASSERT_TRUE(fleet.Observe(second, kArrival));
  HypothesesRecord first = second;
  first.consultation = 1;
  EXPECT_FALSE(fleet.Observe(first, kArrival)) << "superseded";
  EXPECT_FALSE(fleet.Observe(second, kArrival)) << "the same again";
  fleet.HypothesesGone(1, 1);  // the older instance unregistered: says nothing
  EXPECT_FALSE(fleet.Observe(first, kArrival));
  fleet.HypothesesGone(1, 2);  // the latest's writer gone: a restarted service counts from 1
  EXPECT_TRUE(fleet.Observe(first, kArrival));
  EXPECT_EQ(fleet.Find(1)->hypotheses->consultation, 1);
}

TEST(ConsoleFleetView, OnlyTheAircraftAskedForAreKeptServicesAlways) {
  FleetView::Settings settings;
  settings.only = {5};
  FleetView fleet(settings);
  EXPECT_FALSE(fleet.Observe(Status(4, MonitorState::kNominal, FeedState::kLive, "B4"), kArrival));
  EXPECT_TRUE(fleet.Observe(Status(5, MonitorState::kNominal, FeedState::kLive, "B4"), kArrival));
  EXPECT_FALSE(fleet.Observe(RaisedAlarm(4), kArrival));
  fleet.Observe(Telemetry(4, 0, 1, 1, 1));
  EXPECT_EQ(fleet.Observe(Health(), kArrival).size(), 1u);
  EXPECT_EQ(Order(fleet), std::vector<AircraftId>{5});
  EXPECT_EQ(fleet.TraceOf(4), nullptr);
}

TEST(ConsoleFleetView, DataAgeGrowsWithTheTimeSinceTheStatusArrived) {
  FleetView fleet;
  (void)fleet.Observe(Status(1, MonitorState::kNominal, FeedState::kLive, "B4", 0.25), kArrival);
  EXPECT_DOUBLE_EQ(*DataAge_s(*fleet.Find(1), kReceived + std::chrono::seconds(2)), 2.25);
  EXPECT_DOUBLE_EQ(*DataAge_s(*fleet.Find(1), kReceived - std::chrono::seconds(1)), 0.25) << "never negative";
}

// The keys (ui_state.h) over the fleet of three, sorted 1, 3, 2.
TEST(ConsoleKeys, TheSelectionFollowsItsAircraftAndEnterEscOpenAndCloseTheDetail) {
  FleetView fleet = FleetOfThree();
  const Page page{10, 40};
  UiState state;
  state = Press(state, Key::kDown, fleet, page);
  EXPECT_EQ(state.selected, 3);
  state = Press(state, Key::kDown, fleet, page);
  state = Press(state, Key::kDown, fleet, page);
  EXPECT_EQ(state.selected, 2) << "stops at the last";
  // Aircraft 2 raises an alarm and moves to the top: the selection stays on it.
  (void)fleet.Observe(RaisedAlarm(2), kArrival);
  EXPECT_EQ(SelectedIndex(state, fleet), 1u);
  state = Press(state, Key::kEnter, fleet, page);
  EXPECT_EQ(state.view, View::kDetail);
  EXPECT_EQ(state.detail, 2);
  state = Press(state, Key::kPageDown, fleet, page);
  EXPECT_EQ(state.detail_offset, 10u);
  state = Press(state, Key::kEnd, fleet, page);
  EXPECT_EQ(state.detail_offset, 30u) << "the last page starts at 40 - 10";
  state = Press(state, Key::kHelp, fleet, page);
  state = Press(state, Key::kBack, fleet, page);
  EXPECT_EQ(state.view, View::kDetail) << "help goes back where it was opened";
  state = Press(state, Key::kBack, fleet, page);
  EXPECT_EQ(state.view, View::kFleet);
  state = Press(state, Key::kAlarms, fleet, page);
  state = Press(state, Key::kDown, fleet, page);
  state = Press(state, Key::kEnter, fleet, page);
  EXPECT_EQ(state.view, View::kDetail);
  EXPECT_EQ(state.detail, 3) << "the second newest alarm: aircraft 3's recognition";
  state = Press(state, Key::kBack, fleet, page);
  EXPECT_EQ(state.view, View::kAlarms) << "back to the list it was opened from";
  EXPECT_TRUE(Press(state, Key::kQuit, fleet, page).quit);
}

}  // namespace
}  // namespace augur::console::testing
