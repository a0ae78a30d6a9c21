#include "augur/service/likelihood_watch.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <vector>

#include "plant_flights.h"

namespace augur::service {
namespace {

const library::LoadedModel& B4() { return testing::LearnedLibrary().models.front(); }

TelemetrySample Cruise(double lift_deviation) {
  TelemetrySample s;
  s.pde = 2;
  s.ptr = 2;
  s.lift_lbf = 500000 + lift_deviation;
  s.airspeed_ft_s = 500;
  return s;
}

// What a fitting model costs per row: its normal flight's windows scored by the
// training behaviour alone, p = (1 − floor)·q(o | i) + floor / (n + 2), q the training
// share of o among the windows of state i (for a state training never saw, 1/n for a
// regular level and 0 for a saturation level).
using Counts = google::protobuf::RepeatedPtrField<library::v1::BehaviourCount>;
double NormalFlightSurpriseBits(const Counts& training_counts, const Counts& normal_counts, int levels, double floor) {
  std::map<std::vector<unsigned>, std::map<unsigned, double>> training;
  for (const auto& c : training_counts)
    training[{c.input_levels().begin(), c.input_levels().end()}][c.output_level()] += static_cast<double>(c.count());
  double bits = 0, windows = 0;
  for (const auto& c : normal_counts) {
    const auto state = training.find({c.input_levels().begin(), c.input_levels().end()});
    const unsigned level = c.output_level();
    double q = level >= 1 && level <= static_cast<unsigned>(levels) ? 1.0 / levels : 0.0;
    if (state != training.end()) {
      double total = 0;
      for (const auto& [seen, count] : state->second) total += count;
      q = state->second.count(level) ? state->second.at(level) / total : 0.0;
    }
    bits -= static_cast<double>(c.count()) * std::log2((1 - floor) * q + floor / (levels + 2));
    windows += static_cast<double>(c.count());
  }
  return bits / windows;
}

TEST(LikelihoodWatch, ExpectsTheSurpriseOfTheModelsOwnNormalFlight) {
  const LikelihoodConfig config;
  auto watch = *LikelihoodWatch::Create(B4(), config);
  double expected = 0;
  for (const auto& m : B4().stored.masks())
    expected += NormalFlightSurpriseBits(m.training_counts(), m.normal_counts(), 3, config.floor);
  for (int i = 0; i < 200; ++i) ASSERT_TRUE(watch.Observe({i, 6.0 * i, Cruise(i % 2 ? 300 : -300), false, {}}).ok());
  EXPECT_FALSE(watch.warming_up());
  EXPECT_EQ(watch.tables(), Tables::kExact);
  EXPECT_NEAR(watch.expected_bits(), expected, 1e-9);
}

// A warm-up that ends on rows read as noisy: the same, by the sensed tables.
TEST(LikelihoodWatch, OnANoisyFeedExpectsTheSurpriseOfTheSensedNormalFlight) {
  const LikelihoodConfig config;
  auto watch = *LikelihoodWatch::Create(B4(), config);
  double sensed = 0, exact = 0;
  for (const auto& m : B4().stored.masks()) {
    ASSERT_FALSE(m.sensed_training_counts().empty());
    sensed += NormalFlightSurpriseBits(m.sensed_training_counts(), m.sensed_normal_counts(), 3, config.floor);
    exact += NormalFlightSurpriseBits(m.training_counts(), m.normal_counts(), 3, config.floor);
  }
  ASSERT_GT(std::abs(sensed - exact), 0.1);  // the tables differ: the test tells which was read
  for (int i = 0; i < 200; ++i)
    ASSERT_TRUE(watch.Observe({i, 6.0 * i, Cruise(i % 2 ? 300 : -300), false, {}, true}).ok());
  EXPECT_EQ(watch.tables(), Tables::kSensed);
  EXPECT_NEAR(watch.expected_bits(), sensed, 1e-9);
}

TEST(LikelihoodWatch, SaturationOfEveryOutputAlarmsAtOnceAnIsolatedSurpriseDoesNot) {
  LikelihoodConfig config;
  auto watch = *LikelihoodWatch::Create(B4(), config);
  for (int i = 0; i < 200; ++i) ASSERT_TRUE(watch.Observe({i, 6.0 * i, Cruise(i % 2 ? 300 : -300), false, {}}).ok());
  // One lift far above fb4's outer limit: at most −log2(floor/5) ≈ 9 bits, below 20.
  auto step = watch.Observe({200, 1200, Cruise(30000), false, {}});
  ASSERT_TRUE(step.ok() && step->has_value());
  EXPECT_EQ((*step)->saturation[0], 1);
  EXPECT_LE((*step)->surprise_bits[0], -std::log2(config.floor / 5) + 1e-9);
  EXPECT_FALSE((*step)->alarm);
  // Every output saturated, as in the first row after the B747 accident.
  TelemetrySample broken = Cruise(30000);
  broken.airspeed_ft_s = 450;
  broken.flight_path_rad = 0.3;
  step = watch.Observe({201, 1206, broken, false, {}});
  ASSERT_TRUE(step.ok() && step->has_value());
  EXPECT_TRUE((*step)->alarm);
}

// The same saturated rows: read from an exact feed they cross threshold_bits at once;
// read as the means of a noisy feed they need noisy_threshold_bits (here 60): the alarm
// comes on the first row whose accumulated surprise reaches it, a few rows later.
TEST(LikelihoodWatch, RowsOfANoisyFeedNeedTheNoisyThreshold) {
  LikelihoodConfig config;
  config.noisy_threshold_bits = 60;
  TelemetrySample broken = Cruise(30000);
  broken.airspeed_ft_s = 450;
  broken.flight_path_rad = 0.3;
  for (const bool noisy : {false, true}) {
    SCOPED_TRACE(noisy);
    auto watch = *LikelihoodWatch::Create(B4(), config);
    for (int i = 0; i < 200; ++i)
      ASSERT_TRUE(watch.Observe({i, 6.0 * i, Cruise(i % 2 ? 300 : -300), false, {}, noisy}).ok());
    std::vector<double> evidence;
    for (int i = 200; i < 206; ++i) {
      auto step = watch.Observe({i, 6.0 * i, broken, false, {}, noisy});
      ASSERT_TRUE(step.ok() && step->has_value());
      evidence.push_back((*step)->evidence_bits);
      if ((*step)->alarm) break;
    }
    const double threshold = noisy ? config.noisy_threshold_bits : config.threshold_bits;
    EXPECT_GE(evidence.back(), threshold);
    for (std::size_t k = 0; k + 1 < evidence.size(); ++k) EXPECT_LT(evidence[k], threshold);
    EXPECT_EQ(evidence.size() > 1, noisy);
  }
}

TEST(LikelihoodWatch, SettingsAreChecked) {
  LikelihoodConfig config;
  config.floor = 0;
  EXPECT_FALSE(LikelihoodWatch::Create(B4(), config).ok());
  config = LikelihoodConfig{};
  config.warmup_rows = 1;
  EXPECT_FALSE(LikelihoodWatch::Create(B4(), config).ok());
}

}  // namespace
}  // namespace augur::service
