// The console's formats: the --follow lines (events.h, which scripts and the
// end-to-end tests grep), the --json report (json_report.h), the text helpers and
// sparklines, and the copy of the wire's C structs (wire_copy.h).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "console_samples.h"
#include "events.h"
#include "json_report.h"
#include "sparkline.h"
#include "text.h"
#include "wire_copy.h"

namespace augur::console::testing {
namespace {

TEST(ConsoleFollow, AlarmLinesCarryTheStateTheTimesTheModelAndTheEvidence) {
  EXPECT_EQ(FollowLine(AlarmEvent(RaisedAlarm(1), kReceivedWall)),
            "2026-01-01T00:00:00.000Z alarm aircraft=1 state=raised since_s=6012 raised_s=6012 model=B4 mode=augur "
            "surprise_bits=23.1");
  EXPECT_EQ(AlarmEvent(RecognisedAlarm(1), kReceivedWall).fields,
            "aircraft=1 state=recognised since_s=6946 raised_s=6012 model=B4 mode=augur surprise_bits=23.1 "
            "recognised=B747 confidence=0.97");
  AlarmRecord thesis = RaisedAlarm(2);
  thesis.mode = DecisionMode::kThesis;
  thesis.filter_average_levels = 5.333333;
  EXPECT_EQ(AlarmEvent(thesis, kReceivedWall).fields,
            "aircraft=2 state=raised since_s=6012 raised_s=6012 model=B4 mode=thesis filter_levels=5.333 "
            "saturation_alarm=false");
  EXPECT_EQ(AlarmEvent(RaisedAlarm(1), kReceivedWall).summary, "ALARM raised at 6012 s under B4 (surprise 23.1 bits)");
}

TEST(ConsoleFollow, HypothesesLinesRankEveryModelWithItsScoreAndVerdict) {
  const Event event = HypothesesEvent(ProvisionalConsultation(1), kReceivedWall + std::chrono::milliseconds(1234));
  EXPECT_EQ(FollowLine(event),
            "2026-01-01T00:00:01.234Z hypotheses aircraft=1 consultation=2 time_s=6400 mode=augur complete=false "
            "recognised=\"\" confidence=0 first=B747 score=0.21 models=5 "
            "ranked=B747:0.21:put_aside,B13:2.4:rejected,B5:3.1:rejected");
  EXPECT_EQ(HypothesesEvent(FinalConsultation(3), kReceivedWall).fields,
            "aircraft=3 consultation=4 time_s=6946 mode=augur complete=true recognised=B747 confidence=0.97 "
            "first=B747 score=0.05 models=5 ranked=B747:0.05:accepted");
  EXPECT_EQ(HypothesesEvent(FinalConsultation(3), kReceivedWall).summary,
            "HYPOTHESES #4 (final) B747 0.05 bits (recognised)");
}

TEST(ConsoleFollow, StatusAndServiceLines) {
  EXPECT_EQ(
      StatusEvent(Status(5, MonitorState::kNominal, FeedState::kLive, "B4"), nullptr, false, kReceivedWall).fields,
      "aircraft=5 service=1 state=nominal since_s=1200 feed=live model=B4 samples=6500");
  EXPECT_EQ(ServiceUpEvent(Health(), false, kReceivedWall).fields,
            "id=1 up pid=4242 version=\"augur 0.1.0\" library=3 models=5 aircraft=3");
}

TEST(ConsoleFollow, AValueIsBareOrQuotedWithItsQuotesAndBackslashesEscaped) {
  EXPECT_EQ(FollowValue("B747"), "B747");
  EXPECT_EQ(FollowValue(""), "\"\"");
  EXPECT_EQ(FollowValue("augur 0.1.0"), "\"augur 0.1.0\"");
  EXPECT_EQ(FollowValue("a=b"), "\"a=b\"");
  EXPECT_EQ(FollowValue("say \"hi\" \\ bye\n"), "\"say \\\"hi\\\" \\\\ bye\\n\"");
}

TEST(ConsoleFollow, ControlsInAValueAreShownAndCannotBeTakenForTheTextTheyLookLike) {
  EXPECT_EQ(FollowValue("B4\x1b]0;pwned\x07"), "\"B4\\x1b]0;pwned\\x07\"") << "OSC: the window title";
  EXPECT_EQ(FollowValue("\xc2\x9b"
                        "2J\xe2\x80\xae"),
            "\"\\u009b2J\\u202e\"")
      << "C1 CSI, RIGHT-TO-LEFT OVERRIDE";
  EXPECT_EQ(FollowValue("a\\x1b"), "\"a\\\\x1b\"") << "a backslash the value holds is doubled";
  EXPECT_EQ(FollowValue("Réduire"), "\"Réduire\"");
}

TEST(ConsoleText, FitCutsWithATildeAndCountsCodePointsNotBytes) {
  EXPECT_EQ(Fit("RECOGNISED B747-fitted", 15, true), "RECOGNISED B74~");
  EXPECT_EQ(Fit("B4", 5, true), "B4   ");
  EXPECT_EQ(Fit("▁▂▃", 4, true), "▁▂▃ ");
  EXPECT_EQ(Fit("▁▂▃", 4, false), "??? ") << "no UTF-8 outside a UTF-8 locale";
  EXPECT_EQ(FitRight("12", 4, true), "  12");
  EXPECT_EQ(Fit("\xff\xfe", 9, true), "\\xff\\xfe ") << "invalid UTF-8: each byte shown, a cell per character";
  EXPECT_EQ(Fit("a\x1b[2J", 8, false), "a\\x1b[2J") << "an escape shown, a cell per character";
  EXPECT_EQ(Wrap("the quick brown fox", 9, true), (std::vector<std::string>{"the quick", "brown fox"}));
}

TEST(ConsoleText, AgesAndTimesReadAsAnOperatorWritesThem) {
  EXPECT_EQ(Age(0.44), "0.4s");
  EXPECT_EQ(Age(12.7), "12s");
  EXPECT_EQ(Age(192), "3m12s");
  EXPECT_EQ(Age(7380), "2h03m");
  EXPECT_EQ(Age(-3), "0.0s");
  EXPECT_EQ(SampleSeconds(6012), "6012 s");
  EXPECT_EQ(SampleSeconds(6012.5), "6012.5 s");
  EXPECT_EQ(IsoTime(kReceivedWall + std::chrono::milliseconds(61001)), "2026-01-01T00:01:01.001Z");
  EXPECT_EQ(ClockTime(kReceivedWall + std::chrono::seconds(3661)), "01:01:01Z");
}

TEST(ConsoleSparkline, EightLevelsBetweenTheMinAndTheMaxOfTheLastValues) {
  const Sparkline line = MakeSparkline({9, 0, 1, 2, 3, 4, 5, 6, 7}, 8, true);  // the first falls off
  EXPECT_EQ(line.glyphs, "▁▂▃▄▅▆▇█");
  EXPECT_EQ(*line.min, 0);
  EXPECT_EQ(*line.max, 7);
  EXPECT_EQ(MakeSparkline({1, NAN, 3}, 8, false).glyphs, "_ #") << "a NaN is a blank";
  EXPECT_FALSE(MakeSparkline({NAN}, 8, true).min);
}

TEST(ConsoleJson, TheReportHoldsEveryAircraftWithItsStatusAlarmHypothesesAndTheServices) {
  const FleetView fleet = FleetOfThree();
  const std::string json = JsonReport(fleet, kDrawn);
  const auto has = [&](const std::string& part) {
    EXPECT_NE(json.find(part), std::string::npos) << part << "\nin " << json;
  };
  has("{\"aircraft\": [{\"id\": 1, \"service_id\": 1, \"gone\": false, \"freshness\": \"live\", \"state\": "
      "\"collecting\", \"state_since_s\": 6200, \"mode\": \"augur\", \"feed\": \"live\", \"data_age_s\": 0.8, "
      "\"current_model\": \"B4\", \"samples_seen\": 6500, \"rejected\": {\"non_finite\": 2}, \"gaps\": 0, "
      "\"last_sample_time_s\": 6500, \"alarm\": {\"state\": \"raised\", \"since_s\": 6012, \"raised_s\": 6012");
  has("\"outputs\": [{\"output\": \"lift_lbf\", \"measured_level\": 4, \"saturation\": 1, \"forecast_error_levels\": 0, "
      "\"guessed_forecast\": false, \"surprise_bits\": 12.3}");
  has("\"ranked\": [{\"model\": \"B747\", \"priority_position\": 0, \"verdict\": \"put_aside\", \"score_bits\": 0.21");
  has("\"reasons\": [\"score 0.21 bits/row over 40 rows\"], \"strategy\": \"Reduce airspeed to 250 kt and keep the wings level.\"");
  has("{\"id\": 2, \"service_id\": 1, \"gone\": false, \"freshness\": \"stale\", \"state\": \"nominal\"");
  has("\"feed\": \"stale\", \"data_age_s\": 12.5");
  has("\"alarm\": {\"state\": \"clear\"");
  has("\"hypotheses\": null}");
  has("\"services\": [{\"service_id\": 1, \"gone\": false, \"process_id\": 4242, \"software_version\": \"augur 0.1.0\"");
  has("\"unreadable_samples\": 0}");
  // In the fleet's order: 1 (raised), 3 (recognised), 2 (stale).
  EXPECT_LT(json.find("\"id\": 1,"), json.find("\"id\": 3,"));
  EXPECT_LT(json.find("\"id\": 3,"), json.find("\"id\": 2,"));
}

TEST(ConsoleJson, AServiceSaysItsIngestAgeItsRefusedAircraftAndHowFreshItIs) {
  FleetView fleet = FleetOfThree();
  HealthRecord health = StalledHealth(65);
  health.new_aircraft_refused = 120;
  health.last_refused_aircraft_id = 40001;
  health.last_refused_utc_s = 1767225599;
  (void)fleet.Observe(health, kArrival);
  const std::string json = JsonReport(fleet, kDrawn);
  EXPECT_NE(json.find("\"last_error_utc_s\": 0, \"new_aircraft_refused\": 120, \"last_refused_aircraft_id\": 40001, "
                      "\"last_refused_utc_s\": 1767225599, \"ingest_turn_age_s\": 65, \"health_period_s\": 2, "
                      "\"freshness\": \"stalled\", \"health_age_s\": 0.5}"),
            std::string::npos)
      << json;
}

TEST(ConsoleJson, AnAircraftWithoutAStatusHasNullFields) {
  FleetView fleet;
  (void)fleet.Observe(RaisedAlarm(9), kArrival);
  const std::string json = JsonReport(fleet, kDrawn);
  EXPECT_NE(json.find("{\"id\": 9, \"service_id\": null, \"gone\": false, \"freshness\": \"unknown\", \"state\": null"),
            std::string::npos)
      << json;
}

TEST(ConsoleWireCopy, ASampleIsCopiedFieldByFieldAndBoundedStringsAreReadToTheirBound) {
  augur_wire_MonitorStatus wire{};
  wire.aircraft_id = 5;
  wire.service_id = 2;
  wire.state = augur_wire_MONITOR_COLLECTING;
  wire.feed = augur_wire_FEED_STALE;
  std::memset(wire.current_model, 'x', sizeof wire.current_model);  // not terminated: 65 bytes
  augur_wire_RejectedSamples rejected[] = {{augur_wire_REJECT_RATE, 17}};
  wire.rejected = {1, 1, rejected, false};
  const auto copy = Copy(wire);
  ASSERT_TRUE(copy.ok()) << copy.status().message();
  EXPECT_EQ(copy->aircraft, 5);
  EXPECT_EQ(copy->state, MonitorState::kCollecting);
  EXPECT_EQ(copy->feed, FeedState::kStale);
  EXPECT_EQ(copy->current_model.size(), sizeof wire.current_model);
  ASSERT_EQ(copy->rejected.size(), 1u);
  EXPECT_EQ(copy->rejected[0], std::make_pair(RejectCause::kRate, std::int64_t{17}));
}

TEST(ConsoleWireCopy, AnEnumeratorTheConsoleDoesNotKnowRefusesTheSample) {
  augur_wire_Alarm wire{};
  const int unknown = 7;  // as a newer service's enumerator would arrive
  static_assert(sizeof wire.state == sizeof unknown);
  std::memcpy(&wire.state, &unknown, sizeof unknown);
  const auto copy = Copy(wire);
  ASSERT_FALSE(copy.ok());
  EXPECT_EQ(copy.status().message(), "Alarm.state has the unknown value 7");
}

}  // namespace
}  // namespace augur::console::testing
