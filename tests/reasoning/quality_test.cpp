#include "augur/reasoning/quality.h"

#include <gtest/gtest.h>

#include <cmath>

#include "matrix_literal.h"

namespace augur::reasoning {
namespace {

using test_support::M;

// One section 4.4 table row: (H_r, H_m, Q) of the best mask of a complexity.
struct TableRow {
  double h_r, h_m, q;
  int complexity;
};

// Thesis 4.4, hq_l / hq_d / hq_γ of both analyses (seed 555, then seed 1177).
const TableRow kSection44Tables[] = {
    {0.1828, 1.2953, 0.0548, 2}, {0.4584, 0.8583, 0.0917, 3}, {0.6517, 0.5520, 0.0978, 4}, {0.8326, 0.2653, 0.0999, 5},
    {0.1520, 1.3441, 0.0456, 2}, {0.3187, 1.0799, 0.0637, 3}, {0.5604, 0.6967, 0.0841, 4}, {0.7737, 0.3587, 0.0928, 5},
    {0.2289, 1.2221, 0.0687, 2}, {0.4404, 0.8870, 0.0881, 3}, {0.5201, 0.7606, 0.0780, 4}, {0.6245, 0.5951, 0.0749, 5},
    {0.1997, 1.2685, 0.0599, 2}, {0.4539, 0.8656, 0.0908, 3}, {0.6534, 0.5494, 0.0980, 4}, {0.8230, 0.2806, 0.0988, 5},
    {0.1497, 1.3477, 0.0449, 2}, {0.3065, 1.0991, 0.0613, 3}, {0.5565, 0.7029, 0.0835, 4}, {0.7796, 0.3493, 0.0936, 5},
    {0.2004, 1.2674, 0.0601, 2}, {0.4060, 0.9414, 0.0812, 3}, {0.4960, 0.7989, 0.0774, 4}, {0.5990, 0.6355, 0.0719, 5},
};

TEST(Quality, Formula34GivesTheWorkedExample10667) {
  // Thesis 3.4: a 4-variable mask of depth 2 whose top row is empty (d_act = 2),
  // n_compl = 4, d_max = 3: C_m = 4·2·4/3.
  auto model = *SourceModel::Create(
      {{"v1", Role::kInput, 3}, {"v2", Role::kInput, 3}, {"v3", Role::kInput, 3}, {"v4", Role::kOutput, 3}});
  auto mask = *Mask::Create(model, M({{0, 0, 0, 0}, {-1, 0, -2, 0}, {-3, 0, 0, 1}}));
  const MaskShape shape{model.size(), mask.complexity(), mask.active_rows(), 3};
  EXPECT_EQ(mask.active_rows(), 2);
  EXPECT_NEAR(ComplexityWeight(QualityMeasure::kFormula34, shape), 10.667, 1e-3);  // thesis 3.4
  EXPECT_NEAR(ComplexityWeight(QualityMeasure::kTableComplexity, shape), 16.0 / 3, 1e-12);
}

TEST(Quality, Section44PairsSatisfyHrEqualsOneMinusHmOverLog2Of3) {
  for (const auto& row : kSection44Tables) {
    // Printed to 4 decimals: at most 5e-5 + 5e-5/log2(3) apart.
    EXPECT_NEAR(NormalizedEntropyReduction(row.h_m, 3), row.h_r, 1e-4) << "H_m " << row.h_m;
  }
}

TEST(Quality, Section44QualitiesFollowTheTableFormOfCm) {
  for (const auto& row : kSection44Tables) {
    // The second analysis prints Q = 0.0774 for γ at complexity 4, but its H_r = 0.4960
    // (consistent with its H_m 0.7989) gives 0.4960/(20/3) = 0.0744 and every other row
    // fits: a transposed digit in the thesis, checked against the corrected value.
    const double printed_q = (row.h_r == 0.4960 && row.q == 0.0774) ? 0.0744 : row.q;
    // Table form: C_m = 5·n_compl/3, whatever rows the mask actually uses (DESIGN §4).
    const MaskShape shape{5, row.complexity, 3, 3};
    EXPECT_NEAR(row.h_r / ComplexityWeight(QualityMeasure::kTableComplexity, shape), printed_q, 1e-4)
        << "H_r " << row.h_r;
  }
  // Formula 3.4 as printed would halve m_l2's Q (its top row is empty, d_act = 2):
  // 0.1828 / (5·2·2/3) = 0.0274, not the printed 0.0548.
  const MaskShape m_l2{5, 2, 2, 3};
  EXPECT_NEAR(0.1828 / ComplexityWeight(QualityMeasure::kFormula34, m_l2), 0.0274, 1e-4);
}

QualitativeSeries HandSeries() {
  // u = 1 1 1 2 2 2, y = 1 1 2 1 3 3: after u=1 came y = 1, 2, 1; after u=2, y = 3, 3.
  return *QualitativeSeries::FromRows({3, 3}, {{1, 1}, {1, 1}, {1, 2}, {2, 1}, {2, 3}, {2, 3}});
}

TEST(Quality, EntropyOfAHandCountedTable) {
  auto model = *SourceModel::Create({{"u", Role::kInput, 3}, {"y", Role::kOutput, 3}});
  auto mask = *Mask::Create(model, M({{-1, 0}, {0, 1}}));
  auto q = EvaluateMask(mask, HandSeries(), 2);
  ASSERT_TRUE(q.ok()) << q.status().message();
  // H(u=1) = H(2/3, 1/3) = 0.918296, H(u=2) = 0; p(u=1) = 3/5 → H_m = 0.550978.
  EXPECT_NEAR(q->h_m, 0.550978, 1e-6);
  EXPECT_NEAR(q->h_r, 1 - 0.550978 / std::log2(3.0), 1e-6);  // 0.652371
  EXPECT_NEAR(q->complexity_weight, 2.0, 1e-12);             // 2 variables · 2 / 2 rows
  EXPECT_NEAR(q->q, 0.652371 / 2, 1e-6);
}

TEST(Quality, ObservationRatioFormCountsInputStatesSeenUpToFiveTimes) {
  auto model = *SourceModel::Create({{"u", Role::kInput, 3}, {"y", Role::kOutput, 3}});
  auto mask = *Mask::Create(model, M({{-1, 0}, {0, 1}}));
  auto q = EvaluateMask(mask, HandSeries(), 2, QualityMeasure::kObservationRatio);
  ASSERT_TRUE(q.ok());
  // u=1 seen 3 times, u=2 twice, u=3 never, 3 legal states: OR = (3 + 2)/(5·3) = 1/3.
  EXPECT_NEAR(q->q, 0.652371 / 3, 1e-6);
  const std::uint32_t counts[] = {0, 7, 5, 1};
  EXPECT_NEAR(ObservationRatio(counts, 4), (5 + 5 + 1) / 20.0, 1e-12);
}

TEST(Quality, ADeterministicRelationHasZeroEntropy) {
  auto model = *SourceModel::Create({{"u", Role::kInput, 3}, {"y", Role::kOutput, 3}});
  // y(t) = u(t-1).
  auto series = *QualitativeSeries::FromRows({3, 3}, {{1, 2}, {3, 1}, {2, 3}, {2, 2}, {1, 2}, {1, 1}});
  auto q = EvaluateMask(*Mask::Create(model, M({{-1, 0}, {0, 1}})), series, 2);
  ASSERT_TRUE(q.ok());
  EXPECT_NEAR(q->h_m, 0.0, 1e-12);
  EXPECT_NEAR(q->h_r, 1.0, 1e-12);
}

TEST(Quality, RejectsASeriesShorterThanTheMask) {
  auto model = *SourceModel::Create({{"u", Role::kInput, 3}, {"y", Role::kOutput, 3}});
  auto one_row = *QualitativeSeries::FromRows({3, 3}, {{1, 2}});
  auto q = EvaluateMask(*Mask::Create(model, M({{-1, 0}, {0, 1}})), one_row, 2);
  ASSERT_FALSE(q.ok());
  EXPECT_NE(q.status().message().find("too short"), std::string::npos);
}

}  // namespace
}  // namespace augur::reasoning
