#include "augur/reasoning/behaviour_table.h"

#include <gtest/gtest.h>

#include <map>

#include "matrix_literal.h"

namespace augur::reasoning {
namespace {

using test_support::M;

SourceModel FourInputsOneOutput() {
  return *SourceModel::Create({{"v1", Role::kInput, 3},
                               {"v2", Role::kInput, 3},
                               {"v3", Role::kInput, 3},
                               {"v4", Role::kInput, 3},
                               {"v5", Role::kOutput, 3}});
}

// The first ten rows of the data model of thesis 3.4.
QualitativeSeries Section34DataModel() {
  return *QualitativeSeries::FromRows({3, 3, 3, 3, 3}, {{1, 3, 3, 2, 2},
                                                        {1, 2, 2, 2, 2},
                                                        {2, 3, 3, 1, 1},
                                                        {1, 1, 1, 2, 3},
                                                        {3, 2, 2, 3, 3},
                                                        {2, 2, 3, 1, 1},
                                                        {1, 1, 2, 3, 2},
                                                        {3, 2, 3, 2, 1},
                                                        {1, 1, 3, 2, 2},
                                                        {2, 3, 2, 2, 3}});
}

Mask Section34Mask() {
  return *Mask::Create(FourInputsOneOutput(), M({{0, 0, -1, 0, 0}, {-2, 0, 0, -3, 0}, {0, -4, 0, 0, 1}}));
}

TEST(BehaviourModel, Section34MaskOnTheTenRowDataModelGivesTheEightListedRows) {
  auto model = BehaviourModel(Section34Mask(), Section34DataModel());
  ASSERT_TRUE(model.ok());
  // Thesis 3.4, the behaviour model column (depth 2: 10 - 2 = 8 rows).
  const Eigen::MatrixXi expected = test_support::M<Eigen::MatrixXi>({{3, 1, 2, 3, 1},
                                                                     {2, 2, 1, 1, 3},
                                                                     {3, 1, 2, 2, 3},
                                                                     {1, 3, 3, 2, 1},
                                                                     {2, 2, 1, 1, 2},
                                                                     {3, 1, 3, 2, 1},
                                                                     {2, 3, 2, 1, 2},
                                                                     {3, 1, 2, 3, 3}});
  EXPECT_EQ(*model, expected);
}

TEST(BehaviourTable, CountsEveryWindowOfTheBehaviourModel) {
  auto table = BehaviourTable::Build(Section34Mask(), Section34DataModel());
  ASSERT_TRUE(table.ok());
  EXPECT_EQ(table->windows(), 8);
  // Thesis 3.4 rows: inputs "3 1 2 3" occur twice (outputs 1 and 3), "2 2 1 1" twice
  // (outputs 3 and 2), the four others once: six input states.
  std::map<std::vector<int>, std::int64_t> seen;
  for (const auto& t : table->Transitions()) seen[t.input_levels] = t.input_count;
  EXPECT_EQ(seen.size(), 6u);
  EXPECT_EQ((seen[{3, 1, 2, 3}]), 2);
  EXPECT_EQ((seen[{2, 2, 1, 1}]), 2);
  EXPECT_EQ((seen[{1, 3, 3, 2}]), 1);
  for (const auto& t : table->Transitions()) {
    if (t.input_levels == std::vector<int>{3, 1, 2, 3}) {
      EXPECT_EQ(t.count, 1);
      EXPECT_DOUBLE_EQ(t.probability, 0.5);
    }
  }
}

TEST(BehaviourTable, ExtendingRowByRowGivesTheSameCountsAsBuildingAtOnce) {
  const auto full = Section34DataModel();
  auto grown = *full.Slice(0, 1);
  auto table = BehaviourTable::Build(Section34Mask(), grown);
  ASSERT_TRUE(table.ok());
  EXPECT_EQ(table->windows(), 0);  // fewer rows than the mask: no window yet
  for (int r = 1; r < full.rows(); ++r) {
    std::vector<int> row;
    for (int c = 0; c < full.columns(); ++c) row.push_back(full.at(r, c));
    ASSERT_TRUE(grown.Append(row).ok());
    ASSERT_TRUE(table->Extend(grown).ok());
  }
  const auto at_once = *BehaviourTable::Build(Section34Mask(), full);
  EXPECT_EQ(table->windows(), at_once.windows());
  const auto a = table->Transitions(), b = at_once.Transitions();
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].input_levels, b[k].input_levels);
    EXPECT_EQ(a[k].count, b[k].count);
  }
}

TEST(BehaviourTable, ReadsTheInputStateOfARowNotYetInTheSeries) {
  auto table = *BehaviourTable::Build(Section34Mask(), Section34DataModel());
  const auto past = Section34DataModel();
  // The mask's top two rows are the last two rows of the past; its bottom row's input
  // v2 comes from the new row (2 here); the output column is not read.
  const int present[] = {1, 2, 1, 1, 0};
  auto state = table.InputStateFor(past, present);
  ASSERT_TRUE(state.ok());
  // -1: row 9 v3 = 3, -2: row 10 v1 = 2, -3: row 10 v4 = 2, -4: new v2 = 2.
  EXPECT_EQ(table.DecodeInput(*state), (std::vector<int>{3, 2, 2, 2}));
  const int too_short[] = {1, 2};
  EXPECT_FALSE(table.InputStateFor(past, too_short).ok());
}

TEST(BehaviourTable, CountingReadWindowsOverARollingPastGivesTheSameCountsAsExtending) {
  // A watch that keeps only the rows the mask reads: each new row's input state is read
  // against the rolling past, counted with its output, and the row rolled in.
  const auto full = Section34DataModel();
  const int depth = Section34Mask().depth();
  auto recent = *full.Slice(0, depth);
  auto table = *BehaviourTable::Build(Section34Mask(), recent);
  for (int r = depth; r < full.rows(); ++r) {
    std::vector<int> row;
    for (int c = 0; c < full.columns(); ++c) row.push_back(full.at(r, c));
    const auto state = table.InputStateFor(recent, row);
    ASSERT_TRUE(state.ok());
    ASSERT_TRUE(table.Count(*state, row[4]).ok());
    ASSERT_TRUE(recent.Roll(row).ok());
    EXPECT_EQ(recent.rows(), depth);
  }
  const auto at_once = *BehaviourTable::Build(Section34Mask(), full);
  EXPECT_EQ(table.windows(), at_once.windows());
  const auto a = table.Transitions(), b = at_once.Transitions();
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].input_levels, b[k].input_levels);
    EXPECT_EQ(a[k].output_level, b[k].output_level);
    EXPECT_EQ(a[k].count, b[k].count);
  }
  EXPECT_FALSE(table.Count(static_cast<BehaviourTable::InputState>(table.input_states()), 1).ok());
  EXPECT_FALSE(table.Count(0, table.output_radix()).ok());
}

TEST(BehaviourTable, RejectsAMaskOfTheWrongShapeForTheSeries) {
  auto narrow = *QualitativeSeries::FromRows({3, 3}, {{1, 1}, {2, 2}, {3, 3}});
  auto table = BehaviourTable::Build(Section34Mask(), narrow);
  ASSERT_FALSE(table.ok());
  EXPECT_NE(table.status().message().find("wrong shape"), std::string::npos);
}

}  // namespace
}  // namespace augur::reasoning
