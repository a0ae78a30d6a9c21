#include "augur/reasoning/source_model.h"

#include <gtest/gtest.h>

#include <cmath>

#include "matrix_literal.h"

namespace augur::reasoning {
namespace {

using test_support::ThesisSourceModel;

TEST(SourceModel, KnowsItsOutputsAndColumnsByName) {
  const SourceModel model = ThesisSourceModel();
  EXPECT_EQ(model.size(), 5);
  EXPECT_EQ(model.output_columns(), (std::vector<int>{2, 3, 4}));
  EXPECT_EQ(*model.column("d"), 3);
  EXPECT_FALSE(model.column("v").ok());
}

TEST(SourceModel, RejectsDuplicateNamesMissingRolesAndTooFewLevels) {
  auto duplicate = SourceModel::Create({{"x", Role::kInput, 3}, {"x", Role::kOutput, 3}});
  ASSERT_FALSE(duplicate.ok());
  EXPECT_NE(duplicate.status().message().find("twice"), std::string::npos);
  EXPECT_FALSE(SourceModel::Create({{"x", Role::kInput, 3}}).ok());
  auto one_level = SourceModel::Create({{"u", Role::kInput, 1}, {"y", Role::kOutput, 3}});
  ASSERT_FALSE(one_level.ok());
  EXPECT_NE(one_level.status().message().find("levels"), std::string::npos);
}

TEST(RawSeries, RejectsEmptyRaggedAndNaNColumns) {
  auto empty = RawSeries::FromColumns({{}});
  ASSERT_FALSE(empty.ok());
  EXPECT_NE(empty.status().message().find("empty"), std::string::npos);
  EXPECT_FALSE(RawSeries::FromColumns({}).ok());
  auto ragged = RawSeries::FromColumns({{1, 2}, {1}});
  ASSERT_FALSE(ragged.ok());
  EXPECT_NE(ragged.status().message().find("column 1"), std::string::npos);
  auto nan = RawSeries::FromColumns({{1, 2}, {3, std::nan("")}});
  ASSERT_FALSE(nan.ok());
  EXPECT_NE(nan.status().message().find("row 1, column 1"), std::string::npos);
  EXPECT_EQ(RawSeries::FromColumns({{1, 2}, {3, 4}})->rows(), 2);
}

TEST(QualitativeSeries, AcceptsSaturationLevelsAndRejectsLevelsOutsideZeroToNPlusOne) {
  // 3 levels: 1..3 regular, 0 and 4 the fadjust saturation levels (thesis 5.6).
  auto ok = QualitativeSeries::FromRows({3, 3}, {{0, 4}, {1, 3}});
  ASSERT_TRUE(ok.ok());
  EXPECT_EQ(ok->at(0, 1), 4);
  auto bad = QualitativeSeries::FromRows({3, 3}, {{1, 2}, {5, 1}});
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.status().message().find("level 5 at row 1, column 0"), std::string::npos);
  auto negative = QualitativeSeries::FromRows({3, 3}, {{-1, 2}});
  ASSERT_FALSE(negative.ok());
  EXPECT_NE(negative.status().message().find("outside 0..4"), std::string::npos);
  EXPECT_FALSE(QualitativeSeries::FromRows({3, 3}, {{1, 2, 3}}).ok());
  EXPECT_FALSE(QualitativeSeries::FromColumns({3, 3}, {{1, 2}, {1}}).ok());
}

TEST(QualitativeSeries, SlicesAndAppendsRows) {
  auto series = *QualitativeSeries::FromRows({3, 3}, {{1, 1}, {2, 2}, {3, 3}});
  auto slice = series.Slice(1, 2);
  ASSERT_TRUE(slice.ok());
  EXPECT_EQ(slice->rows(), 2);
  EXPECT_EQ(slice->at(0, 0), 2);
  EXPECT_FALSE(series.Slice(2, 2).ok());
  const int row[] = {3, 1};
  ASSERT_TRUE(series.Append(row).ok());
  EXPECT_EQ(series.rows(), 4);
  const int bad[] = {3, 9};
  EXPECT_FALSE(series.Append(bad).ok());
  EXPECT_EQ(series.rows(), 4);  // a rejected row leaves the series as it was
}

TEST(QualitativeSeries, RollingARowInDropsTheOldestAndKeepsTheLength) {
  auto series = *QualitativeSeries::FromRows({3, 3}, {{1, 1}, {2, 2}, {3, 3}});
  const int row[] = {0, 4};  // saturation levels are levels too
  ASSERT_TRUE(series.Roll(row).ok());
  EXPECT_EQ(series.rows(), 3);
  EXPECT_EQ(series.at(0, 0), 2);
  EXPECT_EQ(series.at(1, 1), 3);
  EXPECT_EQ(series.at(2, 0), 0);
  EXPECT_EQ(series.at(2, 1), 4);
  const int bad[] = {3, 9};
  EXPECT_FALSE(series.Roll(bad).ok());
  EXPECT_EQ(series.at(2, 1), 4);  // a rejected row leaves the series as it was
  auto empty = *QualitativeSeries::FromRows({3, 3}, {});
  ASSERT_TRUE(empty.Roll(row).ok());
  EXPECT_EQ(empty.rows(), 0);
}

}  // namespace
}  // namespace augur::reasoning
