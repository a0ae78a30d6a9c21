// The campaign: whole flights drawn as the protocol says (the accident between
// 1.5 h and 4.5 h, the pilot's changes between 0.67x and 1.5x, none near the accident),
// the same draws for every condition, and outcomes that say what the figures say.
#include "campaign.h"

#include <gtest/gtest.h>

#include <cmath>

#include "augur/plant/aircraft_catalog.h"
#include "plant_flights.h"
#include "process.h"

namespace augur::service::eval {
namespace {

CampaignSettings Settings() {
  CampaignSettings settings;
  settings.aircraft = *plant::LoadAircraft("B4");
  settings.sensors.name = "exact";
  return settings;
}

CampaignCondition Broken(const char* name) { return {name, *plant::LoadAircraft(name)}; }

TEST(Campaign, EachFlightDrawsItsAccidentAndThePilotsChangesWithinTheProtocolTheSameForEveryCondition) {
  const CampaignSettings settings = Settings();
  double changes = 0;
  constexpr int kSeeds = 200;
  for (std::uint64_t seed = 1; seed <= kSeeds; ++seed) {
    const plant::Scenario accident = CampaignScenario(settings, Broken("B747"), seed);
    const plant::Scenario healthy = CampaignScenario(settings, {"normal", std::nullopt}, seed);
    const double at = accident.settings.accident_time_s;
    EXPECT_GE(at, 1.5 * 3600);
    EXPECT_LE(at, 4.5 * 3600);
    EXPECT_EQ(at, std::round(at));
    EXPECT_FALSE(healthy.broken.has_value());
    EXPECT_EQ(accident.settings.seed, healthy.settings.seed);
    ASSERT_EQ(accident.amplitude_changes.size(), healthy.amplitude_changes.size()) << seed;
    for (std::size_t i = 0; i < accident.amplitude_changes.size(); ++i) {
      const auto& change = accident.amplitude_changes[i];
      EXPECT_EQ(change.time_s, healthy.amplitude_changes[i].time_s);
      EXPECT_EQ(change.factor, healthy.amplitude_changes[i].factor);
      EXPECT_GE(change.factor, 0.67);
      EXPECT_LE(change.factor, 1.5);
      EXPECT_GE(std::abs(change.time_s - at), 600) << "seed " << seed;
      if (i > 0) {
        EXPECT_GT(change.time_s, accident.amplitude_changes[i - 1].time_s);
      }
    }
    changes += static_cast<double>(accident.amplitude_changes.size());
  }
  // A change an hour on average over 6 h, less the 20 min kept quiet around the accident:
  // ~5.7 a flight; the mean of 200 flights is within 0.17 (one deviation) of it.
  EXPECT_NEAR(changes / kSeeds, 6.0 * (1 - 1200.0 / 21600), 0.6);
}

TEST(Campaign, AnOutcomeSaysWhatTheFlightsFiguresSay) {
  CampaignSettings settings = Settings();
  settings.conditions = {Broken("B747"), {"normal", std::nullopt}, Broken("ICING")};
  settings.first_seed = 20001;
  settings.flights = 4;
  settings.duration_s = 3 * 3600.0;  // the accident within the first 2 h: shorter flights, the same protocol
  settings.accident_latest_s = 2 * 3600.0;
  auto reports = RunCampaign(settings, testing::LearnedLibrary());
  ASSERT_TRUE(reports.ok()) << reports.status().message();
  ASSERT_EQ(reports->size(), 3u);
  EXPECT_EQ((*reports)[0].right, "B747");
  EXPECT_EQ((*reports)[1].right, "");
  EXPECT_EQ((*reports)[2].right, "unrecognised");  // ICING is not in the library
  for (const auto& report : *reports) {
    ASSERT_EQ(report.flights.size(), 4u);
    int counted = 0;
    for (const FlightOutcome outcome : kFlightOutcomes) counted += report.count(outcome);
    EXPECT_EQ(counted, 4);
    for (const auto& flight : report.flights) {
      SCOPED_TRACE(report.condition.name + " seed " + std::to_string(flight.seed));
      EXPECT_LE(flight.blind_s, flight.healthy_s);
      // Healthy time: from the end of the first warm-up (200 rows of 6 s, the first at
      // t = 0, so the last at 1194 s) to the accident or the end of the flight.
      EXPECT_DOUBLE_EQ(flight.healthy_s, flight.accident_s.value_or(settings.duration_s) - 1194);
      switch (flight.outcome) {
        case FlightOutcome::kHealthyOk:
        case FlightOutcome::kHealthyMisjudged:
          EXPECT_FALSE(flight.accident_s.has_value());
          EXPECT_EQ(flight.misjudgements.empty(), flight.outcome == FlightOutcome::kHealthyOk);
          break;
        case FlightOutcome::kFalseAlarmBefore: EXPECT_GT(flight.false_alarms, 0); break;
        case FlightOutcome::kMissed: EXPECT_FALSE(flight.detection_delay_s.has_value()); break;
        case FlightOutcome::kRightInTime:
        case FlightOutcome::kRightLate:
          EXPECT_EQ(flight.decision, report.right);
          EXPECT_EQ(*flight.decision_delay_s <= settings.in_time_s, flight.outcome == FlightOutcome::kRightInTime);
          break;
        case FlightOutcome::kWrong: EXPECT_NE(flight.decision, "unrecognised"); break;
        case FlightOutcome::kUnrecognised: EXPECT_EQ(flight.decision, "unrecognised"); break;
        case FlightOutcome::kUndecided: EXPECT_TRUE(flight.decision.empty()); break;
      }
      if (flight.accident_s && flight.false_alarms == 0) {
        // Without a false alarm the accident is detected: B747 within the 8 rows of B4.
        ASSERT_TRUE(flight.detection_delay_s.has_value());
        if (report.condition.name == "B747") {
          EXPECT_LE(*flight.detection_delay_s, 8 * 6.0);
        }
      }
    }
  }
}

TEST(CampaignTool, TheJsonHasEveryConditionsFiguresAndBadFlagsAreRefused) {
  const auto run = augur::testing::RunTool(
      AUGUR_EVAL_BIN,
      "campaign --seeds 20001-20001 --conditions B747,normal --duration 7200 --accident-window 5400-6000 --json",
      false);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  for (const char* key : {"\"conditions\": {\"B747\": {\"flights\": 1", "\"normal\": {\"flights\": 1",
                          "\"outcomes\": {", "\"right_in_time\": ", "\"healthy_ok\": ", "\"detection_delay_s\": ",
                          "\"time_to_decision_s\": ", "\"false_alarms_per_hour\": ", "\"blind_time_s\": "})
    EXPECT_NE(run.output.find(key), std::string::npos) << key << " in " << run.output;
  for (const auto& [arguments, named] :
       {std::pair<std::string, std::string>{"--conditions B999", "unknown aircraft 'B999'"},
        {"--true B747", "campaign takes --conditions"},
        {"--accident-window 9-3", "--accident-window '9-3' is not A-B"},
        {"--accident-window 5400-30000", "the accident window must lie within the flight"},
        {"--sensors noisy", "--sensors: unknown sensor profile 'noisy'"}}) {
    const auto bad = augur::testing::RunTool(AUGUR_EVAL_BIN, "campaign --seeds 1-1 " + arguments);
    EXPECT_NE(bad.exit_code, 0) << arguments;
    EXPECT_NE(bad.output.find(named), std::string::npos) << arguments << ": " << bad.output;
  }
}

}  // namespace
}  // namespace augur::service::eval
