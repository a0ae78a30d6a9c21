// The console's views (clients/console/render.h) drawn from known samples
// (console_samples.h) into an in-memory screen and read back line by line: the fleet
// view, the detail view of an aircraft in alarm, a STALE aircraft, the alarm list and
// the event log, and a 40-column screen that cuts every line without overflowing.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "console_samples.h"
#include "memory_screen.h"
#include "render.h"

namespace augur::console::testing {
namespace {

RenderContext DrawnContext() { return {kDrawn, kDrawnWall, "domain 0", true, true}; }

MemoryScreen Draw(const FleetView& fleet, const UiState& state, int width, int height, bool unicode = true) {
  MemoryScreen screen(width, height, unicode);
  Render(fleet, state, DrawnContext(), screen);
  return screen;
}

UiState Showing(View view, AircraftId detail = 0) {
  UiState state;
  state.view = view;
  state.detail = detail;
  return state;
}

// Row by row, naming the first row that differs.
void ExpectRows(const MemoryScreen& screen, const std::vector<std::string>& expected) {
  ASSERT_LE(static_cast<int>(expected.size()), screen.height());
  for (int row = 0; row < screen.height(); ++row) {
    const std::string want = row < static_cast<int>(expected.size()) ? expected[static_cast<std::size_t>(row)] : "";
    EXPECT_EQ(screen.Line(row), want) << "row " << row;
  }
}

TEST(ConsoleRender, FleetViewListsRaisedThenRecognisedThenStaleUnderTheServiceLine) {
  const FleetView fleet = FleetOfThree();
  const MemoryScreen screen = Draw(fleet, Showing(View::kFleet), 100, 30);
  std::vector<std::string> expected = {
      " augur-console | fleet | domain 0 | 3 aircraft: 1 raised, 1 recognised, 1 not live        00:00:00Z",
      "service 1 up 1h02m | 3 aircraft | 812 samples/s | library v3 (5 models) | augur 0.1.0 | pid 4242",
      "AIRCRAFT  STATE        FEED       MODEL      ALARM                TOP HYPOTHESIS             SVC",
      "       1  collecting   live 0.8s  B4         RAISED 6012 s        #2 B747 0.21 bits          1",
      "       3  nominal      live 0.8s  B747       RECOGNISED B747      #4 B747 0.05 bits          1",
      "       2  nominal      STALE 12s  B4         -                    -                          1",
  };
  expected.resize(29);
  expected.emplace_back(" j/k select | Enter detail | a alarms | l log | ? help | q quit | aircraft 1-3 of 3");
  ExpectRows(screen, expected);
  // The selection starts on the first row; the raised alarm is drawn as an alarm.
  EXPECT_EQ(screen.AttributeAt(3, 0), Attribute::kSelected);
  EXPECT_EQ(screen.AttributeAt(4, 46), Attribute::kNotice);   // RECOGNISED B747
  EXPECT_EQ(screen.AttributeAt(5, 23), Attribute::kWarning);  // STALE 12s
  EXPECT_EQ(screen.AttributeAt(0, 5), Attribute::kTitle);
}

TEST(ConsoleRender, DetailViewShowsTheEvidenceTheRankingTheStrategyAndSparklines) {
  const FleetView fleet = FleetOfThree();
  const MemoryScreen screen = Draw(fleet, Showing(View::kDetail, 1), 100, 30);
  std::vector<std::string> expected = {
      " augur-console | aircraft 1 | domain 0 | 3 aircraft: 1 raised, 1 recognised, 1 not live   00:00:00Z",
      "aircraft 1 | service 1 | collecting since 6200 s | feed live 0.8s | model B4 | augur mode",
      "samples 6500 | last sample at 6500 s | gaps 0 | rejected: non_finite 2",
      "",
      "ALARM RAISED at 6012 s under B4 | surprise 23.1 bits",
      "  OUTPUT           LEVEL  SATURATION    SURPRISE",
      "  lift_lbf             4  above        12.3 bits",
      "  airspeed_ft_s        2  within        3.1 bits",
      "  flight_path_rad      0  below         7.7 bits",
      "",
      "HYPOTHESES #2 at 6400 s | provisional | none recognised | 5 models consulted",
      "   #  MODEL       VERDICT    SCORE  EXCESS  DIVERG  EXCIT  ROWS",
      "   1  B747        put aside   0.21   0.147   0.063   1.02    40",
      "      - score 0.21 bits/row over 40 rows",
      "   2  B13         rejected     2.4    1.68    0.72   0.98    40",
      "   3  B5          rejected     3.1    2.17    0.93      1    40  RULED OUT",
      "      - operating point moved",
      "  +2 more models consulted, not listed",
      "IF B747 (ranked first, not recognised): Reduce airspeed to 250 kt and keep the wings level.",
      "",
      "TELEMETRY 8 points, one per 6 s at most, 6000 s to 6042 s",
      "  lift_lbf          4.97e+05 ▁▂▃▄▅▆▇█ 5.04e+05  now 5.04e+05",  // lift rising 1000 lbf per point
      "  airspeed_ft_s          500 ▄▄▄▄▄▄▄▄ 500       now 500",       // steady: the middle level
      "  flight_path_rad     -0.001 █▁█▁█▁█▁ 0         now -0.001",    // alternating 0 / -0.001 rad
  };
  expected.resize(29);
  expected.emplace_back(" j/k scroll | Esc back | f fleet | a alarms | l log | ? help | q quit | lines 1-23 of 23");
  ExpectRows(screen, expected);
  EXPECT_EQ(screen.AttributeAt(4, 0), Attribute::kAlarm);
  EXPECT_EQ(screen.AttributeAt(6, 2), Attribute::kWarning) << "a saturated output stands out";
  EXPECT_EQ(screen.AttributeAt(15, 72), Attribute::kWarning) << "RULED OUT";
}

TEST(ConsoleRender, SparklinesFallBackToAsciiOutsideAUtf8Locale) {
  const FleetView fleet = FleetOfThree();
  const MemoryScreen screen = Draw(fleet, Showing(View::kDetail, 1), 100, 30, /*unicode=*/false);
  EXPECT_EQ(screen.Line(21), "  lift_lbf          4.97e+05 _.:-=+*# 5.04e+05  now 5.04e+05");
  EXPECT_EQ(screen.Line(22), "  airspeed_ft_s          500 -------- 500       now 500");
  EXPECT_EQ(screen.Line(23), "  flight_path_rad     -0.001 #_#_#_#_ 0         now -0.001");
}

TEST(ConsoleRender, AStaleAircraftSaysSoWithItsAgeInTheFleetAndItsDetail) {
  const FleetView fleet = FleetOfThree();
  const MemoryScreen screen = Draw(fleet, Showing(View::kDetail, 2), 100, 30);
  EXPECT_EQ(screen.Line(1), "aircraft 2 | service 1 | nominal since 1200 s | feed STALE 12s | model B4 | augur mode");
  EXPECT_EQ(screen.AttributeAt(1, 55), Attribute::kWarning);
  EXPECT_EQ(screen.Line(4), "alarm: clear");
  EXPECT_EQ(screen.Line(6), "hypotheses: no consultation yet");
  EXPECT_EQ(screen.Line(8), "telemetry: no sample received yet for this aircraft");
}

TEST(ConsoleRender, AnAircraftWhoseServiceIsGoneIsShownGoneAndTheServiceLineSaysSo) {
  FleetView fleet = FleetOfThree();
  (void)fleet.StatusGone(2, kArrival);
  (void)fleet.ServiceGone(1, kArrival);
  const MemoryScreen screen = Draw(fleet, Showing(View::kFleet), 100, 12);
  EXPECT_EQ(screen.Line(1), "service 1 GONE since 00:00:00Z | pid 4242 | was monitoring 3 aircraft, library v3");
  EXPECT_EQ(screen.AttributeAt(1, 0), Attribute::kWarning);
  EXPECT_EQ(screen.Line(5),
            "       2  nominal      GONE       B4         -                    -                          1");
}

TEST(ConsoleRender, AServiceWhoseIngestStalledSaysSoOnItsLineAndInTheDetailOfItsAircraft) {
  FleetView fleet = FleetOfThree();
  (void)fleet.Observe(StalledHealth(65), kArrival);
  const MemoryScreen screen = Draw(fleet, Showing(View::kFleet), 120, 12);
  // 65 s when reported, half a second before the console draws.
  EXPECT_EQ(screen.Line(1),
            "service 1 up 1h02m | INGEST STALLED 1m05s | 3 aircraft | 0.0 samples/s | library v3 (5 models) | "
            "augur 0.1.0 | pid 4242");
  EXPECT_EQ(screen.AttributeAt(1, 22), Attribute::kAlarm);
  const MemoryScreen detail = Draw(fleet, Showing(View::kDetail, 3), 120, 12);
  EXPECT_EQ(detail.Line(2),
            "service 1 INGEST STALLED 1m05s: this aircraft's status is not current and its samples wait");
  EXPECT_EQ(detail.AttributeAt(2, 0), Attribute::kAlarm);
  EXPECT_EQ(detail.Line(3), "samples 6500 | last sample at 6500 s | gaps 0 | rejected: none");
}

TEST(ConsoleRender, AServiceWhoseHealthStoppedArrivingIsStaleAfterThreeOfItsPeriods) {
  const FleetView fleet = FleetOfThree();  // health every 2 s, received at kReceived
  const auto at = [&](std::chrono::milliseconds after) {
    MemoryScreen screen(120, 12, true);
    Render(fleet, Showing(View::kFleet), {kReceived + after, kReceivedWall + after, "domain 0", true, true}, screen);
    return screen;
  };
  EXPECT_EQ(at(std::chrono::milliseconds(5900)).Line(1).substr(0, 18), "service 1 up 1h02m");
  const MemoryScreen stale = at(std::chrono::milliseconds(7000));
  EXPECT_EQ(stale.Line(1),
            "service 1 STALE: no health for 7.0s (it reports every 2.0s) | pid 4242 | was monitoring 3 aircraft, "
            "library v3");
  EXPECT_EQ(stale.AttributeAt(1, 0), Attribute::kWarning);
}

TEST(ConsoleRender, AServiceThatRefusedNewAircraftSaysHowManySamplesAndTheLastAircraft) {
  FleetView fleet = FleetOfThree();
  (void)fleet.Observe(RefusingHealth(), kArrival);
  const MemoryScreen screen = Draw(fleet, Showing(View::kFleet), 160, 12);
  EXPECT_EQ(screen.Line(1),
            "service 1 up 1h02m | 3 aircraft | 812 samples/s | refused 120 new-aircraft samples, last aircraft 40001 | "
            "library v3 (5 models) | augur 0.1.0 | pid 4242");
  EXPECT_EQ(screen.AttributeAt(1, 52), Attribute::kWarning);
}

TEST(ConsoleRender, ServicesBeyondTheThirdAreSummedUpWithThoseInTrouble) {
  FleetView fleet;
  for (ServiceId id = 1; id <= 5; ++id) (void)fleet.Observe(Health(id, 100 + id), kArrival);
  EXPECT_EQ(Draw(fleet, Showing(View::kFleet), 100, 12).Line(3), "+3 more services (0 gone)");
  (void)fleet.ServiceGone(3, kArrival);
  HealthRecord stuck = StalledHealth();
  stuck.service_id = 4;
  stuck.process_id = 104;
  (void)fleet.Observe(stuck, kArrival);
  const MemoryScreen screen = Draw(fleet, Showing(View::kFleet), 100, 12);
  EXPECT_EQ(screen.Line(1).substr(0, 18), "service 1 up 1h02m");
  EXPECT_EQ(screen.Line(2).substr(0, 18), "service 2 up 1h02m");
  EXPECT_EQ(screen.Line(3), "+3 more services (1 gone, 1 stalled)");
  EXPECT_EQ(screen.AttributeAt(3, 0), Attribute::kWarning);
}

TEST(ConsoleRender, AlarmListAndEventLogAreNewestFirst) {
  const FleetView fleet = FleetOfThree();
  const MemoryScreen alarms = Draw(fleet, Showing(View::kAlarms), 100, 12);
  EXPECT_EQ(alarms.Line(1), "TIME       AIRCRAFT  ALARM");
  EXPECT_EQ(alarms.Line(2),
            "00:00:00Z         3  RECOGNISED as B747 (confidence 0.97) at 6946 s; raised at 6012 s under B4");
  EXPECT_EQ(alarms.Line(3), "00:00:00Z         1  ALARM raised at 6012 s under B4 (surprise 23.1 bits)");
  EXPECT_EQ(alarms.Line(4), "");
  EXPECT_EQ(alarms.AttributeAt(2, 0), Attribute::kSelected);

  const MemoryScreen log = Draw(fleet, Showing(View::kLog), 100, 14);
  const std::vector<std::string> expected = {
      "TIME       SUBJECT       WHAT",
      "00:00:00Z  aircraft 3    HYPOTHESES #4 (final) B747 0.05 bits (recognised)",
      "00:00:00Z  aircraft 3    RECOGNISED as B747 (confidence 0.97) at 6946 s; raised at 6012 s under B4",
      "00:00:00Z  aircraft 3    new aircraft: nominal, feed live, model B747, service 1",
      "00:00:00Z  aircraft 2    new aircraft: nominal, feed STALE, model B4, service 1",
      "00:00:00Z  aircraft 1    HYPOTHESES #2 B747 0.21 bits, B13 2.4, B5 3.1",
      "00:00:00Z  aircraft 1    ALARM raised at 6012 s under B4 (surprise 23.1 bits)",
      "00:00:00Z  aircraft 1    new aircraft: collecting, feed live, model B4, service 1",
      "00:00:00Z  service 1     service 1 up: pid 4242, augur 0.1.0, library v3 (5 models)",
  };
  for (std::size_t k = 0; k < expected.size(); ++k) EXPECT_EQ(log.Line(static_cast<int>(k) + 1), expected[k]) << k;
  EXPECT_EQ(log.Line(13), " j/k scroll | Esc back | f fleet | a alarms | ? help | q quit | events 1-8 of 8");
}

TEST(ConsoleRender, ANarrowScreenCutsEveryLineAtItsWidthAndWrapsTheDetail) {
  const FleetView fleet = FleetOfThree();
  for (View view : {View::kFleet, View::kAlarms, View::kLog, View::kDetail, View::kHelp}) {
    const MemoryScreen screen = Draw(fleet, Showing(view, 1), 40, 12);
    for (int row = 0; row < screen.height(); ++row) EXPECT_LE(screen.UsedWidth(row), 40) << "row " << row;
  }
  const MemoryScreen fleet_screen = Draw(fleet, Showing(View::kFleet), 40, 12);
  EXPECT_EQ(fleet_screen.Line(0), " augur-console | fleet | domain 0 | 3 ai");
  EXPECT_EQ(fleet_screen.Line(3), "       1  collecting   live 0.8s  B4");
  EXPECT_EQ(fleet_screen.Line(11), " j/k select | Enter detail | a alarms |");

  // The detail wraps the reasons and the strategy instead of cutting them.
  const MemoryScreen detail = Draw(fleet, Showing(View::kDetail, 1), 40, 30);
  EXPECT_EQ(detail.Line(13), "      - score 0.21 bits/row over 40 rows");
  EXPECT_EQ(detail.Line(18), "IF B747 (ranked first, not");
  EXPECT_EQ(detail.Line(19), "  recognised): Reduce airspeed to 250 kt");
  EXPECT_EQ(detail.Line(20), "  and keep the wings level.");
}

TEST(ConsoleRender, TinyScreensDrawWhatFitsAndNothingOutside) {
  const FleetView fleet = FleetOfThree();
  for (auto [width, height] : {std::pair{1, 1}, std::pair{5, 2}, std::pair{0, 0}, std::pair{100, 3}}) {
    for (View view : {View::kFleet, View::kAlarms, View::kLog, View::kDetail, View::kHelp}) {
      const MemoryScreen screen = Draw(fleet, Showing(view, 1), width, height);
      for (int row = 0; row < screen.height(); ++row) EXPECT_LE(screen.UsedWidth(row), width);
    }
  }
  const MemoryScreen three = Draw(fleet, Showing(View::kFleet), 100, 3);
  EXPECT_EQ(three.Line(1).substr(0, 9), "service 1");
  EXPECT_EQ(three.Line(2).substr(0, 9), " j/k sele") << "no room for the list: the key bar stays";
}

TEST(ConsoleRender, AFleetLongerThanTheScreenIsShownAPageAtATimeAroundTheSelection) {
  FleetView fleet;
  for (AircraftId id = 1; id <= 25; ++id)
    (void)fleet.Observe(Status(id, MonitorState::kNominal, FeedState::kLive, "B4"), kArrival);
  UiState state;
  state.selected = 12;  // rows 3..8 hold 6 aircraft: 12 is on the second page (7..12)
  const MemoryScreen screen = Draw(fleet, state, 100, 10);
  EXPECT_EQ(screen.Line(3).substr(0, 8), "       7");
  EXPECT_EQ(screen.Line(8).substr(0, 8), "      12");
  EXPECT_EQ(screen.AttributeAt(8, 0), Attribute::kSelected);
  EXPECT_EQ(screen.Line(9), " j/k select | Enter detail | a alarms | l log | ? help | q quit | aircraft 7-12 of 25");
}

TEST(ConsoleRender, TextFromTheWireCannotMoveTheCursorOrWidenALine) {
  const auto model_column = [](const std::string& model) {  // 10 cells and the blank after them
    FleetView fleet;
    (void)fleet.Observe(Status(1, MonitorState::kNominal, FeedState::kLive, model), kArrival);
    return Draw(fleet, Showing(View::kFleet), 100, 8).Line(3).substr(34, 11);
  };
  EXPECT_EQ(model_column("\x1b[2J\n宽"), "\\x1b[2J\\n? ")
      << "the escape and the newline shown as every tool shows them, a wide character '?'";
  EXPECT_EQ(model_column("B4\x1b[2J\x07"), "B4\\x1b[2J~ ") << "cut at the column's width";
}

}  // namespace
}  // namespace augur::console::testing
