// The feed's sensor noise, estimated from the data alone, and the rows a watch reads
// because of it.
#include "augur/service/sensor_noise.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <random>
#include <vector>

#include "augur/plant/sensors.h"
#include "augur/service/likelihood_watch.h"
#include "augur/service/watch_rows.h"
#include "plant_flights.h"

namespace augur::service {
namespace {

using testing::LearnedLibrary;
using DecisionMode = wire_names::DecisionMode;

const library::LoadedModel& B4() { return *LearnedLibrary().Find("B4"); }
const std::vector<Channel>& B4Outputs() {
  static const std::vector<Channel> channels = NoiseChannels({&B4(), 1});
  return channels;
}

// B4 in normal flight for 20 minutes, through the shipped sensor profile `name`; flown
// once per profile and program.
const std::vector<TelemetrySample>& Measured(const std::string& name) {
  static std::map<std::string, std::vector<TelemetrySample>> flights;
  if (const auto it = flights.find(name); it != flights.end()) return it->second;
  plant::Scenario s;
  s.settings.driving_function = 4;
  s.settings.communication_interval_s = 1;
  s.settings.duration_s = 1200;
  auto truth = plant::Simulate(s);
  EXPECT_TRUE(truth.ok());
  auto& samples = flights[name];
  for (const auto& r : plant::Measure(*plant::LoadSensors(name), 1, *truth)) samples.push_back(testing::ToSample(r));
  return samples;
}

// A slow sine of amplitude 5000 (the aircraft's motion) plus Gaussian noise of σ = 1000:
// over 2000 samples the median of |Δ²| finds σ within 5 %.
TEST(SensorNoise, TheSecondDifferencesFindTheNoiseAndIgnoreTheMotion) {
  std::mt19937_64 random(7);
  std::normal_distribution<double> noise(0, 1000);
  std::vector<double> motion, noisy;
  for (int i = 0; i < 2000; ++i) {
    motion.push_back(5000 * std::sin(2 * M_PI * i / 60.0));  // a 60 s period at 1 Hz
    noisy.push_back(motion.back() + noise(random));
  }
  EXPECT_NEAR(RobustNoiseSigma(noisy), 1000, 50);
  // Δ² of the sine alone is 5000·(2 − 2cos 6°)·sin φ = 54.8·sin φ at phases 6° apart,
  // whose median magnitude is at φ = 48°: 40.7, so σ̂ = 40.7 / (0.6745·√6) = 24.6,
  // 2.5 % of the noise.
  EXPECT_NEAR(RobustNoiseSigma(motion), 24.6, 0.1);
  EXPECT_EQ(RobustNoiseSigma(std::vector<double>{1, 2}), 0);
}

// The plant's exact telemetry reads as exact, the `typical` profile's as noisy: its
// lift σ̂ is the profile's 1000 lbf within 15 %, some 45 % of B4's central level (the
// airspeed's 0.8 ft/s within 25 %: its own motion at 1 Hz adds to it).
TEST(SensorNoise, ExactTelemetryIsNotNoisyTypicalSensorsAre) {
  EXPECT_EQ(B4Outputs(), (std::vector<Channel>{&TelemetrySample::lift_lbf, &TelemetrySample::airspeed_ft_s,
                                               &TelemetrySample::flight_path_rad}));
  const auto exact = NoiseOf(Measured("exact"), B4Outputs()), typical = NoiseOf(Measured("typical"), B4Outputs());
  EXPECT_FALSE(ReadsAsNoisy(B4(), exact));
  EXPECT_TRUE(ReadsAsNoisy(B4(), typical));
  EXPECT_NEAR(typical.of(&TelemetrySample::lift_lbf), 1000, 150);
  EXPECT_NEAR(typical.of(&TelemetrySample::airspeed_ft_s), 0.8, 0.2);
  EXPECT_LT(exact.of(&TelemetrySample::lift_lbf), 0.01 * 2240);  // B4's central level: about 2240 lbf
}

// The meter over each 128 samples agrees with the whole-flight estimate.
TEST(SensorNoise, TheMeterFollowsTheFeedEveryWindow) {
  const auto samples = Measured("typical");
  NoiseMeter meter(B4Outputs());
  int updates = 0;
  for (const auto& s : samples) updates += meter.Observe(s);
  EXPECT_EQ(updates, static_cast<int>(samples.size() / NoiseMeter::kWindow));
  EXPECT_NEAR(meter.levels().of(&TelemetrySample::lift_lbf), 1000, 250);
}

// A watch reads the nearest samples of exact telemetry (as the library was learned)
// and, once the meter has seen the noise, the means of noisy telemetry; the thesis
// mode always the nearest.
TEST(WatchRows, NoisyTelemetryIsReadAsIntervalMeansExactAsTheNearestSamples) {
  const auto rows_of = [](const std::vector<TelemetrySample>& samples, DecisionMode mode) {
    auto rows = *WatchRows::Create(B4(), 6.0, mode);
    std::vector<GridRow> out;
    for (const auto& s : samples)
      for (auto& row : rows.Push(s)) out.push_back(std::move(row));
    return std::make_pair(out, rows.noisy());
  };
  for (const char* profile : {"exact", "typical"}) {
    SCOPED_TRACE(profile);
    const bool noisy = std::string(profile) == "typical";
    const auto [augur, augur_noisy] = rows_of(Measured(profile), DecisionMode::kAugur);
    const auto [thesis, thesis_noisy] = rows_of(Measured(profile), DecisionMode::kThesis);
    EXPECT_EQ(augur_noisy, noisy);
    EXPECT_FALSE(thesis_noisy);
    EXPECT_EQ(augur.back().noisy, noisy);  // the watch's threshold follows the row
    EXPECT_FALSE(thesis.back().noisy);
    ASSERT_EQ(augur.size(), thesis.size());
    const GridRow& last = augur.back();
    EXPECT_EQ(thesis.back().sample.lift_lbf, last.nearest.lift_lbf);
    if (noisy) {
      EXPECT_NE(last.sample.lift_lbf, last.nearest.lift_lbf);  // a mean of six samples
    } else {
      EXPECT_EQ(last.sample.lift_lbf, last.nearest.lift_lbf);
    }
  }
}

// A watch measures the warm-up's own surprise, each row judged by the rows before it.
// On exact telemetry it is below the surprise of the library's normal flight, which stays
// the level the CUSUM expects (a steady cruise shows that level: the watch's own tests
// compute it by hand). With `typical` sensors the watch judges by the sensed tables, whose
// normal flight went through `typical` sensors too: the feed costs within a quarter bit a
// row of it (2.77 against 2.59); the noise of `poor` sensors costs more than half a bit
// more, and that cost is expected, so the noise alone does not accumulate to an alarm.
TEST(LikelihoodWatch, ExpectsTheCostOfANoisyFeedMeasuredOnItsWarmUp) {
  const auto watch_on = [](const std::vector<TelemetrySample>& samples) {
    auto watch = *LikelihoodWatch::Create(B4(), LikelihoodConfig{});
    auto rows = *WatchRows::Create(B4(), 6.0, DecisionMode::kAugur);
    for (const auto& s : samples)
      for (const auto& row : rows.Push(s)) EXPECT_TRUE(watch.Observe(row).ok());
    EXPECT_FALSE(watch.warming_up());
    return watch;
  };
  const auto normal_flight = [](Tables tables) {
    const LikelihoodConfig config;
    const auto masks = TransitionModel::CreateAll(B4(), reasoning::QualitativeSeries::Empty(B4().model.source_model()),
                                                  config.prior_weight, config.floor, tables);
    EXPECT_TRUE(masks.ok());
    double bits = 0;
    for (const auto& t : *masks) bits += t.normal_surprise_bits();
    return bits;
  };
  const auto exact = watch_on(Measured("exact"));
  EXPECT_EQ(exact.tables(), Tables::kExact);
  EXPECT_EQ(exact.expected_bits(), normal_flight(Tables::kExact));
  const auto typical = watch_on(Measured("typical"));
  EXPECT_EQ(typical.tables(), Tables::kSensed);
  EXPECT_GE(typical.expected_bits(), normal_flight(Tables::kSensed));
  EXPECT_LT(typical.expected_bits(), normal_flight(Tables::kSensed) + 0.25);
  const auto poor = watch_on(Measured("poor"));
  EXPECT_EQ(poor.tables(), Tables::kSensed);
  EXPECT_GT(poor.expected_bits(), normal_flight(Tables::kSensed) + 0.5);
}

}  // namespace
}  // namespace augur::service
