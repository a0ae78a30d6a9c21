// The input excitation of collected data against a model's training excitation.
#include "augur/service/excitation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace augur::service {
namespace {

library::v1::Model ModelExcitedBy(double elevator_rms, double thrust_rms) {
  library::v1::Model model;
  auto* elevator = model.add_excitation();
  elevator->set_telemetry_field("elevator_trim_rad");
  elevator->set_rms_deviation(elevator_rms);
  auto* thrust = model.add_excitation();
  thrust->set_telemetry_field("thrust_trim_lbf");
  thrust->set_rms_deviation(thrust_rms);
  return model;
}

// Trim references stepping between mean ± amplitude: an rms deviation of `amplitude`.
std::vector<TelemetrySample> Alternating(double elevator_amplitude, double thrust_amplitude) {
  std::vector<TelemetrySample> samples(100);
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const double sign = i % 2 ? 1.0 : -1.0;
    samples[i].time_s = static_cast<double>(i);
    samples[i].elevator_trim_rad = 0.05 + sign * elevator_amplitude;
    samples[i].thrust_trim_lbf = 33000 + sign * thrust_amplitude;
  }
  return samples;
}

TEST(Excitation, OutputsAreScaledByTheRatioOfTrainingToObservedInputs) {
  // 0.67x the training inputs on both channels: the outputs must grow by 1/0.67.
  const auto scale = MeasureExcitation(ModelExcitedBy(0.001, 3000), Alternating(0.00067, 2010));
  EXPECT_NEAR(scale.factor, 1 / 0.67, 1e-9);
  EXPECT_NE(scale.explanation.find("0.67x"), std::string::npos) << scale.explanation;
}

TEST(Excitation, SeveralChannelsGiveTheGeometricMeanOfTheirRatios) {
  // Ratios 2 and 8: sqrt(2 * 8) = 4.
  EXPECT_NEAR(MeasureExcitation(ModelExcitedBy(0.002, 8000), Alternating(0.001, 1000)).factor, 4.0, 1e-9);
}

TEST(Excitation, FarFromTrainingTheFactorIsClampedAndSaysSo) {
  const auto scale = MeasureExcitation(ModelExcitedBy(0.001, 3000), Alternating(0.00001, 30));
  EXPECT_EQ(scale.factor, kMaxExcitationFactor);
  EXPECT_NE(scale.explanation.find("clamped"), std::string::npos) << scale.explanation;
}

TEST(Excitation, WithoutInputsOrTrainingFiguresNothingIsScaled) {
  EXPECT_EQ(MeasureExcitation(ModelExcitedBy(0.001, 3000), Alternating(0, 0)).factor, 1.0);
  EXPECT_EQ(MeasureExcitation(library::v1::Model(), Alternating(0.001, 3000)).factor, 1.0);
}

// The watch's tracker follows a pilot who starts flying harder: 100 rows at the
// training amplitude (factor 1), then 1.5x. Over a 20-row window around the mean of
// every row so far the rms is 1.5x once the window holds only the new rows
// (the mean stays at the trims' centre, the alternation being symmetric).
TEST(Excitation, TheTrackerFollowsAChangeOfThePilotsAmplitudeWithinItsWindow) {
  const auto model = ModelExcitedBy(0.001, 3000);
  ExcitationTracker tracker(model, 20);
  const auto before = Alternating(0.001, 3000), after = Alternating(0.0015, 4500);
  double factor = 0;
  for (const auto& s : before) factor = tracker.Observe(s);
  EXPECT_NEAR(factor, 1.0, 1e-9);
  for (int i = 0; i < 20; ++i) factor = tracker.Observe(after[static_cast<std::size_t>(i)]);
  EXPECT_NEAR(factor, 1 / 1.5, 1e-9);
}

TEST(Excitation, TheTrackerLeavesUnexcitedOrUntrainedDataUnscaled) {
  ExcitationTracker untrained(library::v1::Model(), 20);
  EXPECT_EQ(untrained.Observe(Alternating(0.002, 6000)[0]), 1.0);
  ExcitationTracker steady(ModelExcitedBy(0.001, 3000), 20);
  TelemetrySample trimmed;
  trimmed.elevator_trim_rad = 0.05;
  trimmed.thrust_trim_lbf = 33000;
  for (int i = 0; i < 30; ++i) EXPECT_EQ(steady.Observe(trimmed), 1.0);
}

}  // namespace
}  // namespace augur::service
