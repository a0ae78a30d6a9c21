// Learning the thesis's library from the plant (thesis 5.3-5.5).
#include "augur/library/learning.h"

#include <gtest/gtest.h>

#include "augur/library/model_validation.h"
#include "augur/plant/aircraft_catalog.h"

namespace augur::library {
namespace {

std::vector<int> Cells(const v1::Model& model, const std::string& output) {
  for (const auto& masks : model.masks())
    if (masks.output() == output) return {masks.mask().mask().cells().begin(), masks.mask().mask().cells().end()};
  return {};
}

v1::Model Learn(const char* broken, double interval_s) {
  ScenarioLearnRequest request;
  request.aircraft = *plant::LoadAircraft("B4");
  if (broken) request.broken = *plant::LoadAircraft(broken);
  request.learn.name = broken ? broken : "B4";
  request.learn.sampling_interval_s = interval_s;
  request.learn.analysis.inputs = {"pde", "ptr"};
  request.learn.analysis.outputs = {"lift_lbf", "airspeed_ft_s", "flight_path_rad"};
  auto model = LearnFromScenario(request);
  EXPECT_TRUE(model.ok()) << model.status().message();
  return model.ok() ? *model : v1::Model{};
}

TEST(Learning, B4LearnsTheThesisMasksForLiftAndFlightPath) {
  const v1::Model b4 = Learn(nullptr, 6);
  // mb4_l and mb4_gamma of thesis 5.3.
  EXPECT_EQ(Cells(b4, "l"), (std::vector<int>{-1, 0, 0, 0, -2, -3, -4, 0, 0, 0, 0, 0, 1, 0, 0}));
  EXPECT_EQ(Cells(b4, "ga"), (std::vector<int>{0, 0, 0, 0, 0, -1, 0, 0, -2, -3, 0, 0, 0, 0, 1}));
  // fb4 of thesis 5.3: inner landmarks near ±1100 lb, ±0.76 ft/s, ±0.0013 rad, and outer
  // limits near ±11000 lb, ±7.5 ft/s, ±0.012 rad from the INPT=4 flight.
  const auto& l = b4.variables(2);
  EXPECT_NEAR(l.inner_landmarks(0), -1101, 100);
  EXPECT_NEAR(l.inner_landmarks(1), 1059, 100);
  EXPECT_NEAR(l.lower_limit(), -11000, 1000);
  EXPECT_NEAR(l.upper_limit(), 11000, 1000);
  EXPECT_NEAR(b4.variables(3).inner_landmarks(0), -0.7844, 0.05);
  EXPECT_NEAR(b4.variables(4).upper_limit(), 0.012, 0.001);
  EXPECT_TRUE(ValidateModel(b4).ok());
}

TEST(Learning, B5B13AndB14LearnTheThesisMasks) {
  // Thesis 5.5: mb5, mb13, mb14 at sintb5 = 19, sintb13 = 16, sintb14 = 12.
  const v1::Model b5 = Learn("B5", 19), b13 = Learn("B13", 16), b14 = Learn("B14", 12);
  const std::vector<int> l_mask = {0, 0, 0, 0, 0, 0, -1, 0, 0, -2, 0, 0, 1, 0, 0};
  EXPECT_EQ(Cells(b5, "l"), l_mask);
  EXPECT_EQ(Cells(b13, "l"), l_mask);
  EXPECT_EQ(Cells(b14, "l"), l_mask);
  EXPECT_EQ(Cells(b5, "v"), (std::vector<int>{-1, 0, 0, -2, 0, -3, -4, 0, 0, 0, 0, 0, 0, 1, 0}));
  EXPECT_EQ(Cells(b5, "ga"), (std::vector<int>{0, 0, 0, 0, 0, -1, -2, 0, -3, 0, 0, 0, 0, 0, 1}));
  EXPECT_EQ(Cells(b13, "v"), (std::vector<int>{0, 0, 0, 0, 0, -1, -2, 0, -3, 0, 0, 0, 0, 1, 0}));
  EXPECT_EQ(Cells(b13, "ga"), (std::vector<int>{0, 0, 0, 0, 0, -1, 0, 0, -2, 0, 0, 0, 0, 0, 1}));
  EXPECT_EQ(Cells(b14, "v"), (std::vector<int>{0, 0, 0, 0, 0, 0, -1, 0, 0, 0, 0, 0, 0, 1, 0}));
  EXPECT_EQ(Cells(b14, "ga"), (std::vector<int>{0, 0, 0, 0, 0, 0, -1, 0, -2, 0, 0, 0, 0, 0, 1}));
}

TEST(Learning, ModelsCarryWhatConsultationNeedsFromTraining) {
  const v1::Model b4 = Learn(nullptr, 6);
  for (const auto& masks : b4.masks()) {
    std::uint64_t windows = 0;
    for (const auto& count : masks.training_counts()) windows += count.count();
    EXPECT_EQ(windows, 2501u - 2u) << masks.output();  // every window of a depth-2 mask
    std::uint64_t normal_windows = 0;
    for (const auto& count : masks.normal_counts()) normal_windows += count.count();
    EXPECT_EQ(normal_windows, 2501u - 2u) << masks.output();  // the normal flight's windows
  }
  for (const auto& v : b4.variables()) {
    std::uint64_t total = 0;
    for (auto count : v.normal_level_counts()) total += count;
    EXPECT_EQ(total, 2501u) << v.name();  // every row of the normal flight
  }
  // INPT=4 steps the trim references by -1, 0 or +1 pulse (DDE = 0.001 rad, DTR = 3000
  // lb), each equally likely: rms deviation = pulse * sqrt(2/3), within sampling error.
  ASSERT_EQ(b4.excitation_size(), 2);
  EXPECT_EQ(b4.excitation(0).telemetry_field(), "elevator_trim_rad");
  EXPECT_NEAR(b4.excitation(0).rms_deviation(), 0.001 * std::sqrt(2.0 / 3.0), 0.05 * 0.000816);
  EXPECT_EQ(b4.excitation(1).telemetry_field(), "thrust_trim_lbf");
  EXPECT_NEAR(b4.excitation(1).rms_deviation(), 3000 * std::sqrt(2.0 / 3.0), 0.05 * 2449);
}

std::uint64_t Windows(const google::protobuf::RepeatedPtrField<v1::BehaviourCount>& counts) {
  std::uint64_t windows = 0;
  for (const auto& count : counts) windows += count.count();
  return windows;
}

// The sensed tables: the same two flights through the `typical` sensors, 2500 rows each
// (one less than the exact ones: a row is the mean of the interval before its instant,
// and the first instant has none), counted with the same masks; the exact tables stay
// what they are without them.
TEST(Learning, SensedCountsAreTheFlightsAsTypicalSensorsReportThem) {
  ScenarioLearnRequest request;
  request.aircraft = *plant::LoadAircraft("B4");
  request.learn.name = "B4";
  request.learn.sampling_interval_s = 6;
  request.learn.analysis.inputs = kThesisInputs;
  request.learn.analysis.outputs = kThesisOutputs;
  const auto sensed = LearnFromScenario(request);
  ASSERT_TRUE(sensed.ok()) << sensed.status().message();
  request.sensors = "exact";
  const auto exact = LearnFromScenario(request);
  ASSERT_TRUE(exact.ok()) << exact.status().message();
  EXPECT_EQ(sensed->provenance().sensors(), "typical");
  EXPECT_EQ(exact->provenance().sensors(), "");
  EXPECT_TRUE(ValidateModel(*sensed).ok());
  // Where B4 flies: its trim airspeed VZ (500.1 ft/s), lift that carries its weight
  // (500,000 lbf) in level flight and the elevator reference DEZ (0.027886 rad), the
  // pilot's pulses of -1, 0, +1 DDE averaging out.
  EXPECT_NEAR(sensed->variables(3).normal_mean(), 500.1375, 1.0);
  EXPECT_NEAR(sensed->variables(2).normal_mean(), 500000, 0.005 * 500000);
  EXPECT_NEAR(sensed->variables(0).normal_mean(), 0.027886, 0.1 * 0.001);
  ASSERT_EQ(sensed->masks_size(), 3);
  for (int i = 0; i < 3; ++i) {
    const auto& with = sensed->masks(i);
    const auto& without = exact->masks(i);
    SCOPED_TRACE(with.output());
    EXPECT_EQ(Windows(with.sensed_training_counts()), 2500u - 2u);
    EXPECT_EQ(Windows(with.sensed_normal_counts()), 2500u - 2u);
    EXPECT_TRUE(without.sensed_training_counts().empty() && without.sensed_normal_counts().empty());
    EXPECT_EQ(with.training_counts_size(), without.training_counts_size());
    for (int k = 0; k < with.training_counts_size(); ++k)
      EXPECT_EQ(with.training_counts(k).count(), without.training_counts(k).count());
    // The noise moves rows across landmarks: the sensed flight is not the exact one.
    bool differ = with.sensed_normal_counts_size() != with.normal_counts_size();
    for (int k = 0; !differ && k < with.normal_counts_size(); ++k)
      differ = with.sensed_normal_counts(k).count() != with.normal_counts(k).count();
    EXPECT_TRUE(differ);
  }
}

TEST(Learning, AnalysisNamesAMissingField) {
  auto recording = RecordingTable::Create({"t_s", "pde"}, {{0, 6}, {1, 2}});
  AnalysisRequest request;
  request.inputs = {"pde"};
  request.outputs = {"lift_lbf"};
  auto analysis = Analyze(*recording, request);
  ASSERT_FALSE(analysis.ok());
  EXPECT_NE(analysis.status().message().find("no column 'lift_lbf'"), std::string::npos);
}

}  // namespace
}  // namespace augur::library
