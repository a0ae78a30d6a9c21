#include "augur/reasoning/mask_search.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "matrix_literal.h"

namespace augur::reasoning {
namespace {

using test_support::M;
using test_support::ThesisSourceModel;

// Random inputs; l(t) = pde(t-1), d(t) = f(ptr(t), l(t-1)) mostly, γ random: each
// output has a known best relation.
QualitativeSeries Synthetic(int rows, std::uint64_t seed) {
  std::uint64_t state = seed;
  auto next = [&] {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<int>((state >> 33) % 3) + 1;
  };
  std::vector<std::vector<int>> data;
  for (int t = 0; t < rows; ++t) {
    const int pde = next(), ptr = next();
    const int l = t == 0 ? 2 : data[t - 1][0];
    const int d = t == 0 ? 2 : ((ptr + data[t - 1][2]) % 3) + 1;
    data.push_back({pde, ptr, l, d, next()});
  }
  return *QualitativeSeries::FromRows({3, 3, 3, 3, 3}, data);
}

TEST(MaskSearch, FindsADeterministicRelationWithZeroEntropy) {
  const auto model = ThesisSourceModel();
  auto candidates = *OmhisCandidates(model, 2);
  auto result = SearchOptimalMask(model, Synthetic(600, 1), candidates[0], {.max_complexity = 3});
  ASSERT_TRUE(result.ok()) << result.status().message();
  // l(t) = pde(t-1): complexity 2 with H_m = 0, better than any larger mask.
  EXPECT_EQ(result->optimum.mask.matrix(), M({{0, 0, 0, 0, 0}, {-1, 0, 0, 0, 0}, {0, 0, 1, 0, 0}}));
  EXPECT_NEAR(result->optimum.quality.h_m, 0.0, 1e-12);
  EXPECT_NEAR(result->optimum.quality.h_r, 1.0, 1e-12);
  // Q = 1 / (5·2/3) = 0.3 (table form).
  EXPECT_NEAR(result->optimum.quality.q, 0.3, 1e-12);
  ASSERT_TRUE(result->runner_up.has_value());
  EXPECT_FALSE(result->runner_up->mask == result->optimum.mask);
  EXPECT_LE(result->runner_up->quality.q, result->optimum.quality.q);
}

TEST(MaskSearch, FindsATwoInputRelation) {
  const auto model = ThesisSourceModel();
  auto candidates = *OmhisCandidates(model, 2);
  auto result = SearchOptimalMask(model, Synthetic(2000, 2), candidates[1], {.max_complexity = 4});
  ASSERT_TRUE(result.ok());
  // d(t) is a function of l(t-1) and ptr(t); but l(t-1) = pde(t-2), so the mask with
  // pde(t-2) is just as deterministic, and being first in row-major order it wins.
  EXPECT_EQ(result->optimum.mask.matrix(), M({{-1, 0, 0, 0, 0}, {0, 0, 0, 0, 0}, {0, -2, 0, 1, 0}}));
  EXPECT_NEAR(result->optimum.quality.h_m, 0.0, 1e-12);
}

TEST(MaskSearch, HistoryHoldsTheBestMaskOfEachComplexityWithItsQuality) {
  const auto model = ThesisSourceModel();
  const auto series = Synthetic(800, 3);
  auto candidates = *OmhisCandidates(model, 2);
  auto result = SearchOptimalMask(model, series, candidates[2], {.max_complexity = 5});
  ASSERT_TRUE(result.ok());
  ASSERT_EQ(result->history.size(), 4u);
  for (std::size_t k = 0; k < 4; ++k) {
    EXPECT_EQ(result->history[k].mask.complexity(), static_cast<int>(k) + 2);
    // The search's fast path and the behaviour-table path agree.
    auto check = EvaluateMask(result->history[k].mask, series, 3);
    ASSERT_TRUE(check.ok());
    EXPECT_NEAR(check->h_m, result->history[k].quality.h_m, 1e-12);
    EXPECT_NEAR(check->q, result->history[k].quality.q, 1e-12);
  }
  EXPECT_EQ(result->masks_evaluated, 793);  // thesis 4.4 candidates, complexity ≤ 5
  EXPECT_EQ(result->row_visits, 793 * (800 - 2));
}

TEST(MaskSearch, TiesGoToTheFirstMaskInRowMajorOrder) {
  // Two identical inputs: every mask using a has a twin using b with the same Q.
  auto model = *SourceModel::Create({{"a", Role::kInput, 3}, {"b", Role::kInput, 3}, {"y", Role::kOutput, 3}});
  std::vector<std::vector<int>> rows;
  for (int t = 0; t < 300; ++t) {
    const int a = (t * 7 + t / 5) % 3 + 1;
    rows.push_back({a, a, t == 0 ? 1 : rows[t - 1][0]});
  }
  auto series = *QualitativeSeries::FromRows({3, 3, 3}, rows);
  auto candidate = *MaskCandidate::Create(model, M({{-1, -1, -1}, {-1, -1, 1}}));
  auto result = SearchOptimalMask(model, series, candidate, {.max_complexity = 2});
  ASSERT_TRUE(result.ok());
  EXPECT_EQ(result->optimum.mask.matrix(), M({{-1, 0, 0}, {0, 0, 1}}));  // a(t-1), not b(t-1)
  ASSERT_TRUE(result->runner_up.has_value());
  EXPECT_EQ(result->runner_up->mask.matrix(), M({{0, -1, 0}, {0, 0, 1}}));
}

TEST(MaskSearch, TwoWorkersGiveExactlyTheSingleThreadResult) {
  const auto model = ThesisSourceModel();
  const auto series = Synthetic(1500, 4);
  auto candidates = *OmhisCandidates(model, 2);
  auto one = SearchOptimalMasks(model, series, candidates, {.max_complexity = 5, .workers = 1});
  auto two = SearchOptimalMasks(model, series, candidates, {.max_complexity = 5, .workers = 2});
  ASSERT_TRUE(one.ok() && two.ok());
  for (std::size_t c = 0; c < 3; ++c) {
    EXPECT_EQ((*one)[c].optimum.mask, (*two)[c].optimum.mask);
    EXPECT_EQ((*one)[c].optimum.quality.q, (*two)[c].optimum.quality.q);
    EXPECT_EQ((*one)[c].runner_up->mask, (*two)[c].runner_up->mask);
    EXPECT_EQ((*one)[c].masks_evaluated, (*two)[c].masks_evaluated);
    for (std::size_t k = 0; k < (*one)[c].history.size(); ++k)
      EXPECT_EQ((*one)[c].history[k].mask, (*two)[c].history[k].mask);
  }
}

TEST(MaskSearch, ObservationRatioMeasureAgreesWithTheBehaviourTablePath) {
  const auto model = ThesisSourceModel();
  const auto series = Synthetic(400, 5);
  auto candidates = *OmhisCandidates(model, 2);
  auto result = SearchOptimalMask(model, series, candidates[0],
                                  {.max_complexity = 4, .measure = QualityMeasure::kObservationRatio});
  ASSERT_TRUE(result.ok());
  auto check = EvaluateMask(result->optimum.mask, series, 3, QualityMeasure::kObservationRatio);
  ASSERT_TRUE(check.ok());
  EXPECT_NEAR(check->q, result->optimum.quality.q, 1e-12);
}

TEST(MaskSearch, WarnsWhenTheDataAreTooFewForEquation41) {
  const auto model = ThesisSourceModel();
  auto candidates = *OmhisCandidates(model, 2);
  auto few = SearchOptimalMask(model, Synthetic(200, 6), candidates[0], {.max_complexity = 5});
  ASSERT_TRUE(few.ok());
  ASSERT_TRUE(few->data_size_warning.has_value());  // 200 < 5·3^5 = 1215
  auto enough = SearchOptimalMask(model, Synthetic(1300, 6), candidates[0], {.max_complexity = 5});
  ASSERT_TRUE(enough.ok());
  EXPECT_FALSE(enough->data_size_warning.has_value());
}

TEST(MaskSearch, RejectsEmptySeriesBadOptionsAndMismatchedModels) {
  const auto model = ThesisSourceModel();
  auto candidates = *OmhisCandidates(model, 2);
  auto empty = *QualitativeSeries::FromRows({3, 3, 3, 3, 3}, {});
  auto on_empty = SearchOptimalMask(model, empty, candidates[0]);
  ASSERT_FALSE(on_empty.ok());
  EXPECT_NE(on_empty.status().message().find("empty"), std::string::npos);
  EXPECT_FALSE(SearchOptimalMask(model, Synthetic(100, 1), candidates[0], {.max_complexity = 1}).ok());
  EXPECT_FALSE(SearchOptimalMask(model, Synthetic(100, 1), candidates[0], {.workers = 0}).ok());
  EXPECT_FALSE(SearchOptimalMask(model, *Synthetic(100, 1).Slice(0, 2), candidates[0]).ok());
  auto four_levels = *SourceModel::Create({{"pde", Role::kInput, 3},
                                           {"ptr", Role::kInput, 3},
                                           {"l", Role::kOutput, 4},
                                           {"d", Role::kOutput, 3},
                                           {"gamma", Role::kOutput, 3}});
  auto mismatch = SearchOptimalMask(four_levels, Synthetic(100, 1), candidates[0]);
  ASSERT_FALSE(mismatch.ok());
  EXPECT_NE(mismatch.status().message().find("levels"), std::string::npos);
  EXPECT_FALSE(SearchOptimalMasks(model, Synthetic(100, 1), {}).ok());
}

}  // namespace
}  // namespace augur::reasoning
