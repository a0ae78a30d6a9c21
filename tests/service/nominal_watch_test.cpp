// Thesis 5.6: the B4 model watching a B4 cruise (INPT=4, CINT=1 s) that suffers the
// B747 accident at 6000 s.
#include "augur/service/nominal_watch.h"

#include <gtest/gtest.h>

#include "augur/library/learning.h"
#include "augur/library/model_validation.h"
#include "augur/plant/aircraft_catalog.h"
#include "plant_flights.h"

namespace augur::service {
namespace {

using testing::Fly;

library::LoadedModel LearnedB4() { return testing::LearnedLibrary().models.front(); }

// The times of the alarms of a B4 watch over the detection flight of `seed`.
std::vector<double> AlarmTimes(const library::LoadedModel& b4, double seed) {
  plant::Scenario flight;  // thesis 5.6
  flight.broken = *plant::LoadAircraft("B747");
  flight.settings.driving_function = 4;
  flight.settings.communication_interval_s = 1;
  flight.settings.accident_time_s = 6000;
  flight.settings.duration_s = 6060;
  flight.settings.seed = seed;
  const auto samples = Fly(flight);
  auto resampler = *GridResampler::Create(6.0, 6.0);
  auto watch = *NominalWatch::Create(b4, WatchConfig{});
  std::vector<double> alarms;
  for (const auto& sample : samples)
    for (const auto& row : resampler.Push(sample)) {
      auto step = watch.Observe(row);
      EXPECT_TRUE(step.ok()) << step.status().message();
      if (step.ok() && *step && (*step)->alarm.alarm()) alarms.push_back(row.time_s);
    }
  EXPECT_FALSE(watch.warming_up());
  return alarms;
}

TEST(NominalWatch, B747AccidentIsDetectedOneSampleAfterItHappens) {
  const auto b4 = LearnedB4();
  for (double seed : {555.0, 556.0, 557.0}) {
    const auto alarms = AlarmTimes(b4, seed);
    // (An alarm at or before 6000 s is a false alarm of the normal flight: thesis mode
    // raises about 13 an hour.)
    const auto first_after = std::find_if(alarms.begin(), alarms.end(), [](double t) { return t > 6000; });
    ASSERT_NE(first_after, alarms.end()) << "seed " << seed;
    // The accident reaches the outputs with the first row after 6000 s (DESIGN §5).
    EXPECT_EQ(*first_after, 6006) << "seed " << seed;
    // ... and the alarm stays on through the transients (thesis 5.6: 1 from 6012 on).
    EXPECT_EQ(std::count_if(alarms.begin(), alarms.end(), [](double t) { return t >= 6006; }), 10);
  }
}

TEST(NominalWatch, WarmupBuildsThePastAndTheNormalMean) {
  const auto b4 = LearnedB4();
  auto watch = *NominalWatch::Create(b4, WatchConfig{3, 1});
  TelemetrySample s;
  s.pde = 2;
  s.ptr = 2;
  for (double lift : {500000.0, 500300.0, 499700.0}) {
    s.lift_lbf = lift;
    s.airspeed_ft_s = 500;
    auto step = watch.Observe({0, 0, s, false, s});
    ASSERT_TRUE(step.ok());
    EXPECT_FALSE(step->has_value());
  }
  EXPECT_FALSE(watch.warming_up());
  EXPECT_DOUBLE_EQ(watch.normal_mean()[2], 500000.0);  // lift: the mean of the three rows
  EXPECT_EQ(watch.normal_mean()[0], 0.0);              // pde holds levels: nothing removed
  // A lift 20000 lb above the mean is beyond fb4's outer limit: saturated, an alarm.
  s.lift_lbf = 520000;
  auto step = watch.Observe({3, 18, s, false, s});
  ASSERT_TRUE(step.ok() && step->has_value());
  EXPECT_EQ((*step)->levels[2], 4);  // level n+1
  EXPECT_TRUE((*step)->alarm.saturation_alarm);
}

TEST(NominalWatch, AFieldTheTelemetryDoesNotCarryIsNamed) {
  auto b4 = LearnedB4();
  b4.stored.mutable_variables(2)->set_telemetry_field("lift_newtons");
  auto watch = NominalWatch::Create(b4, WatchConfig{});
  ASSERT_FALSE(watch.ok());
  EXPECT_NE(watch.status().message().find("'lift_newtons'"), std::string::npos);
}

}  // namespace
}  // namespace augur::service
