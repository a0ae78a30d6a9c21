#include "augur/reasoning/model_checks.h"

#include <gtest/gtest.h>

namespace augur::reasoning {
namespace {

TEST(ModelChecks, SharesOfSaturatedAndCentralStatesPerOutput) {
  auto model = *SourceModel::Create({{"u", Role::kInput, 3}, {"l", Role::kOutput, 3}, {"v", Role::kOutput, 3}});
  // l: 0 4 2 1 → half saturated; v: 2 2 2 1 → 75 % in the central level (thesis 5.7:
  // v in level 2 for 77 % of B14 data under fmb13 was "visible overdimensioning").
  auto series = *QualitativeSeries::FromRows({3, 3, 3}, {{1, 0, 2}, {1, 4, 2}, {2, 2, 2}, {3, 1, 1}});
  Eigen::Array<bool, Eigen::Dynamic, Eigen::Dynamic> guessed(2, 2);
  guessed << true, false, true, false;
  auto checks = CheckOutputs(model, series, guessed);
  ASSERT_TRUE(checks.ok()) << checks.status().message();
  ASSERT_EQ(checks->size(), 2u);
  const auto& l = (*checks)[0];
  const auto& v = (*checks)[1];
  EXPECT_DOUBLE_EQ(l.saturated_share, 0.5);
  EXPECT_TRUE(l.saturated);
  EXPECT_DOUBLE_EQ(*l.central_share, 0.25);
  EXPECT_FALSE(l.non_varying);
  EXPECT_EQ(l.guessed_forecasts, 2);
  EXPECT_DOUBLE_EQ(v.saturated_share, 0.0);
  EXPECT_FALSE(v.saturated);
  EXPECT_DOUBLE_EQ(*v.central_share, 0.75);
  EXPECT_TRUE(v.non_varying);
  EXPECT_EQ(v.guessed_forecasts, 0);
}

TEST(ModelChecks, EvenLevelCountsHaveNoCentralLevel) {
  auto model = *SourceModel::Create({{"u", Role::kInput, 3}, {"y", Role::kOutput, 4}});
  auto series = *QualitativeSeries::FromRows({3, 4}, {{1, 2}, {1, 3}});
  auto checks = CheckOutputs(model, series, {});
  ASSERT_TRUE(checks.ok());
  EXPECT_FALSE((*checks)[0].central_share.has_value());
  EXPECT_FALSE((*checks)[0].non_varying);
}

TEST(ModelChecks, RejectsEmptyOrMismatchedInput) {
  auto model = *SourceModel::Create({{"u", Role::kInput, 3}, {"y", Role::kOutput, 3}});
  EXPECT_FALSE(CheckOutputs(model, *QualitativeSeries::FromRows({3, 3}, {}), {}).ok());
  EXPECT_FALSE(CheckOutputs(model, *QualitativeSeries::FromRows({3}, {{1}}), {}).ok());
  Eigen::Array<bool, Eigen::Dynamic, Eigen::Dynamic> wrong(1, 2);
  wrong << false, false;
  EXPECT_FALSE(CheckOutputs(model, *QualitativeSeries::FromRows({3, 3}, {{1, 1}}), wrong).ok());
}

}  // namespace
}  // namespace augur::reasoning
