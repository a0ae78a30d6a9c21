// How a library model reads telemetry: the set-point inputs' reach.
#include "augur/service/model_reader.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "augur/library/model_reading.h"
#include "augur/plant/aircraft_catalog.h"
#include "plant_flights.h"

namespace augur::service {
namespace {

using testing::LearnedLibrary;

// B4's elevator trim: its column and the training flight's lowest and highest set point.
struct ElevatorTrim {
  int column = -1;
  double low = 0, high = 0;
};

ElevatorTrim B4ElevatorTrim() {
  const auto& stored = LearnedLibrary().Find("B4")->stored;
  for (int c = 0; c < stored.variables_size(); ++c)
    if (stored.variables(c).telemetry_field() == "elevator_trim_rad")
      return {c, stored.variables(c).lower_limit(), stored.variables(c).upper_limit()};
  return {};
}

// The elevator trim's level when a sample holds `trim` (the other channels at zero: only
// this column is looked at).
int LevelOfElevatorTrim(double trim) {
  const auto reader = *ModelReader::Create(*LearnedLibrary().Find("B4"));
  TelemetrySample sample;
  sample.elevator_trim_rad = trim;
  const auto values = reader.Values(sample);
  return (*reader.Recode(values, std::vector<double>(values.size(), 0.0)))[B4ElevatorTrim().column];
}

TEST(ModelReader, SetPointsBeyondTrainingsAreItsLowAndHighLevelsWithinTheReach) {
  const ElevatorTrim trim = B4ElevatorTrim();
  ASSERT_GE(trim.column, 0);
  const double middle = (trim.low + trim.high) / 2, pulse = (trim.high - trim.low) / 2;
  ASSERT_GT(pulse, 0);
  EXPECT_EQ(LevelOfElevatorTrim(trim.low), 1);
  EXPECT_EQ(LevelOfElevatorTrim(middle), 2);
  EXPECT_EQ(LevelOfElevatorTrim(trim.high), 3);
  // A mean of samples that all hold the top set point can come out a rounding error
  // above it (0.028886000000000005 for 0.028886000000000002): still the top level.
  EXPECT_EQ(LevelOfElevatorTrim(std::nextafter(trim.high, std::numeric_limits<double>::infinity())), 3);
  // A pilot pulsing 1.5 times as hard as in training.
  EXPECT_EQ(LevelOfElevatorTrim(middle + 1.5 * pulse), 3);
  EXPECT_EQ(LevelOfElevatorTrim(middle - 1.5 * pulse), 1);
  // Beyond the reach, and at B747's elevator reference (-0.0366 rad, 64 pulses below
  // B4's), the saturation levels.
  EXPECT_EQ(LevelOfElevatorTrim(middle + 1.01 * library::kSetPointReach * pulse), 4);
  EXPECT_EQ(LevelOfElevatorTrim(plant::LoadAircraft("B747")->elevator_reference_rad), 0);
}

}  // namespace
}  // namespace augur::service
