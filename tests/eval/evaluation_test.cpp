// The thesis mode as the issue measures it (an independent reimplementation found
// about 13 false alarm episodes per flight hour and the right accident accepted in
// about one flight in five), over seeded flights of the plant.
#include "evaluation.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "augur/plant/aircraft_catalog.h"
#include "plant_flights.h"

namespace augur::service::eval {
namespace {

EvalFlight Accident(const char* broken) {
  EvalFlight flight;
  flight.aircraft = *plant::LoadAircraft("B4");
  flight.broken = *plant::LoadAircraft(broken);
  flight.truth = broken;
  return flight;
}

// A B4 flight without an accident.
EvalFlight NormalFlight() {
  EvalFlight flight;
  flight.aircraft = *plant::LoadAircraft("B4");
  flight.truth = "normal";
  return flight;
}

EvalOptions Seeds(std::uint64_t first, std::uint64_t last, DecisionMode mode = DecisionMode::kThesis) {
  EvalOptions options;
  options.first_seed = first;
  options.last_seed = last;
  options.monitor.detector.mode = mode;
  return options;
}

TEST(ThesisModeEvaluation, B747AccidentIsDetectedOneSampleLateInEveryFlight) {
  auto report = EvaluateDetection(Accident("B747"), testing::LearnedLibrary(), Seeds(1, 20));
  ASSERT_TRUE(report.ok()) << report.status().message();
  ASSERT_EQ(report->delay_s.size(), 20u);
  for (const auto& delay : report->delay_s) EXPECT_EQ(delay.value_or(-1), 6.0);  // one row of sintb4
}

TEST(ThesisModeEvaluation, NormalFlightRaisesAboutThirteenAlarmEpisodesAnHour) {
  const EvalFlight normal = NormalFlight();
  auto report = EvaluateDetection(normal, testing::LearnedLibrary(), Seeds(1, 4));
  ASSERT_TRUE(report.ok()) << report.status().message();
  EXPECT_NEAR(report->watched_hours, 12.0, 0.01);  // 4 flights of 3 watched hours
  EXPECT_GT(report->false_alarms_per_hour(), 8.0);
  EXPECT_LT(report->false_alarms_per_hour(), 20.0);
}

TEST(ThesisModeEvaluation, RecognitionGivesOneTopHypothesisPerFlight) {
  auto report = EvaluateRecognition(Accident("B13"), testing::LearnedLibrary(), Seeds(1, 6));
  ASSERT_TRUE(report.ok()) << report.status().message();
  int flights = 0;
  for (const auto& [top, count] : report->top) flights += count;
  EXPECT_EQ(flights, 6);
  EXPECT_EQ(report->per_seed.size(), 6u);
  // Thesis mode is weak, but never names a model outside the library, and decides only
  // on complete data: 200 + 10 rows of B5's 19 s after its 600 s of stabilisation.
  int decided = 0;
  for (const auto& outcome : report->per_seed) {
    const std::string& top = outcome.top;
    EXPECT_TRUE(top == "unrecognised" || top == "B4" || top == "B747" || top == "B5" || top == "B13" || top == "B14")
        << top;
    ASSERT_TRUE(outcome.alarm_s.has_value());
    ASSERT_TRUE(outcome.decided_s.has_value());
    EXPECT_GE(*outcome.decided_s - *outcome.alarm_s, 600 + 209 * 19.0);
    ++decided;
  }
  EXPECT_EQ(decided, 6);
}

TEST(ThesisModeEvaluation, RecognitionNeedsAnAccident) {
  const EvalFlight normal = NormalFlight();
  EXPECT_FALSE(EvaluateRecognition(normal, testing::LearnedLibrary(), Seeds(1, 1)).ok());
}

TEST(AugurModeEvaluation, EveryThesisAccidentIsDetectedWithinFiveRows) {
  const EvalOptions options = Seeds(1, 10, DecisionMode::kAugur);
  for (const char* broken : {"B747", "B5", "B13", "B14"}) {
    auto report = EvaluateDetection(Accident(broken), testing::LearnedLibrary(), options);
    ASSERT_TRUE(report.ok()) << report.status().message();
    for (const auto& delay : report->delay_s) {
      ASSERT_TRUE(delay.has_value()) << broken;
      EXPECT_LE(*delay, 5 * 6.0) << broken;  // issue 5: at most 5 samples of 6 s
    }
  }
}

TEST(AugurModeEvaluation, NormalFlightRarelyRaisesAnAlarm) {
  const EvalFlight normal = NormalFlight();
  const EvalOptions options = Seeds(1, 4, DecisionMode::kAugur);
  auto report = EvaluateDetection(normal, testing::LearnedLibrary(), options);
  ASSERT_TRUE(report.ok()) << report.status().message();
  // 12 h of normal flight; the thesis mode raises about 160 episodes in that time.
  EXPECT_LE(report->alarm_episodes, 3);
}

TEST(AugurModeEvaluation, TheThesisAccidentsAreRecognisedAtTheLibrarysExcitation) {
  const EvalOptions options = Seeds(1, 5, DecisionMode::kAugur);
  for (const char* broken : {"B747", "B5", "B13", "B14"}) {
    auto report = EvaluateRecognition(Accident(broken), testing::LearnedLibrary(), options);
    ASSERT_TRUE(report.ok()) << report.status().message();
    EXPECT_EQ(report->accuracy(broken), 1.0) << broken;
    // Sequential consultations decide in less than half the time of the thesis's single
    // consultation (600 s + 210 rows of 19 s), and never later. (Over 100 flights the
    // median is under the 20 minutes: augur-eval recognize.)
    std::vector<double> times = report->time_to_recognition_s(broken);
    ASSERT_EQ(times.size(), 5u);
    std::sort(times.begin(), times.end());
    EXPECT_LT(times[2], (600 + 210 * 19.0) / 2) << broken;
    EXPECT_LT(times.back(), 600 + 210 * 19.0) << broken;
  }
}

TEST(AugurModeEvaluation, OtherPilotInputAmplitudesAreRecognisedToo) {
  const EvalOptions options = Seeds(1, 5, DecisionMode::kAugur);
  for (const double scale : {0.67, 1.5}) {
    EvalFlight flight = Accident("B5");
    flight.broken->elevator_pulse_rad *= scale;  // the listing's DDE and DTR
    flight.broken->thrust_pulse_lbf *= scale;
    auto report = EvaluateRecognition(flight, testing::LearnedLibrary(), options);
    ASSERT_TRUE(report.ok()) << report.status().message();
    EXPECT_EQ(report->accuracy("B5"), 1.0) << scale;
  }
}

// The thesis's library reads the pilot's inputs as the trims their pulses step, which
// recode into the very levels the thesis's models read: a publisher that sends no
// levels gets the decisions of one that does, and those of the levels' own models.
TEST(AugurModeEvaluation, APublisherWithoutPilotLevelsGetsTheDecisionsOfTheLevelsOwnModels) {
  const EvalOptions options = Seeds(1001, 1003, DecisionMode::kAugur);
  const library::LibrarySnapshot levels_library = testing::LearnLibrary({"pde", "ptr"});
  for (const char* broken : {"B14", "ICING"}) {
    const EvalFlight with_levels = Accident(broken);
    EvalFlight without_levels = with_levels;
    without_levels.pilot_levels = false;
    auto trims = EvaluateRecognition(with_levels, testing::LearnedLibrary(), options);
    auto blind = EvaluateRecognition(without_levels, testing::LearnedLibrary(), options);
    auto levels = EvaluateRecognition(with_levels, levels_library, options);
    ASSERT_TRUE(trims.ok() && blind.ok() && levels.ok()) << broken;
    ASSERT_EQ(trims->per_seed.size(), 3u);
    for (std::size_t i = 0; i < 3; ++i) {
      SCOPED_TRACE(std::string(broken) + " flight " + std::to_string(i));
      for (const auto* other : {&*blind, &*levels}) {
        EXPECT_EQ(other->per_seed[i].top, trims->per_seed[i].top);
        EXPECT_EQ(other->per_seed[i].alarm_s, trims->per_seed[i].alarm_s);
        EXPECT_EQ(other->per_seed[i].decided_s, trims->per_seed[i].decided_s);
      }
    }
  }
}

TEST(AugurModeEvaluation, AccidentsOutsideTheLibraryAreUnrecognised) {
  const EvalOptions options = Seeds(1, 5, DecisionMode::kAugur);
  // A jammed flap keeps B4's dynamics: B4 is ruled out by its moved operating point.
  auto flapjam = EvaluateRecognition(Accident("FLAPJAM"), testing::LearnedLibrary(), options);
  ASSERT_TRUE(flapjam.ok()) << flapjam.status().message();
  EXPECT_EQ(flapjam->accuracy("unrecognised"), 1.0);
  // An aft centre of gravity barely changes B4's forecasts: it is noticed late (seed 1
  // after 246 s, its collection restarted by every new alarm and not decided within the
  // protocol's flight; seed 5 after 2658 s), but never taken for a library model or for
  // B4 again, even when its watch goes quiet.
  auto aftcg = EvaluateRecognition(Accident("AFTCG"), testing::LearnedLibrary(), options);
  ASSERT_TRUE(aftcg.ok()) << aftcg.status().message();
  EXPECT_EQ(aftcg->accuracy("unrecognised"), 0.8);
  for (const auto& [decision, count] : aftcg->top)
    if (decision != "unrecognised" && decision != "undetected" && decision != "undecided") {
      EXPECT_EQ(count, 0) << decision;
    }
}

}  // namespace
}  // namespace augur::service::eval
