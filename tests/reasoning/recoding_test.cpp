#include "augur/reasoning/recoding.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace augur::reasoning {
namespace {

bool Mentions(const Status& status, std::string_view text) { return status.message().find(text) != std::string::npos; }

TEST(Rekode, EqualFrequencyLandmarksFollowTheThesisFormula) {
  // N = 9, sorted d = 1..9: r(9/3) = 3, r(18/3) = 6 → 0.5·(3+4), 0.5·(6+7) (thesis 4.3 code).
  auto r9 = Rekode(std::vector<double>{9, 1, 8, 2, 7, 3, 6, 4, 5}, 3);
  ASSERT_TRUE(r9.ok());
  EXPECT_DOUBLE_EQ(r9->inner_landmarks()[0], 3.5);
  EXPECT_DOUBLE_EQ(r9->inner_landmarks()[1], 6.5);
  EXPECT_DOUBLE_EQ(r9->lower_limit(), 1);
  EXPECT_DOUBLE_EQ(r9->upper_limit(), 9);
  // N = 10: r(3.33) = 3 → 3.5; r(6.67) = 7 → 7.5.
  auto r10 = Rekode(std::vector<double>{1, 2, 3, 4, 5, 6, 7, 8, 9, 10}, 3);
  ASSERT_TRUE(r10.ok());
  EXPECT_DOUBLE_EQ(r10->inner_landmarks()[0], 3.5);
  EXPECT_DOUBLE_EQ(r10->inner_landmarks()[1], 7.5);
}

TEST(Rekode, RoundsHalfAwayFromZero) {
  // 2 levels, N = 5: r(2.5) = 3 (not 2, as banker's rounding would give) → 0.5·(3+4).
  auto r = Rekode(std::vector<double>{1, 2, 3, 4, 5}, 2);
  ASSERT_TRUE(r.ok());
  EXPECT_DOUBLE_EQ(r->inner_landmarks()[0], 3.5);
}

TEST(Rekode, TheThesisShakenFlightSizeGivesEqualThirds) {
  // 2501 rows (thesis 4.3): r(833.67) = 834, r(1667.33) = 1667.
  std::vector<double> v;
  for (int i = 1; i <= 2501; ++i) v.push_back(i);
  auto r = Rekode(v, 3);
  ASSERT_TRUE(r.ok());
  EXPECT_DOUBLE_EQ(r->inner_landmarks()[0], 834.5);
  EXPECT_DOUBLE_EQ(r->inner_landmarks()[1], 1667.5);
  const auto levels = *r->Recode(v);
  EXPECT_EQ(std::count(levels.begin(), levels.end(), 1), 834);
  EXPECT_EQ(std::count(levels.begin(), levels.end(), 2), 833);
  EXPECT_EQ(std::count(levels.begin(), levels.end(), 3), 834);
}

TEST(Rekode, RejectsEmptyNaNTooFewAndTiedData) {
  auto empty = Rekode(std::vector<double>{}, 3);
  ASSERT_FALSE(empty.ok());
  EXPECT_TRUE(Mentions(empty.status(), "empty"));
  auto nan = Rekode(std::vector<double>{1, std::nan(""), 3}, 3);
  ASSERT_FALSE(nan.ok());
  EXPECT_TRUE(Mentions(nan.status(), "not finite"));
  EXPECT_FALSE(Rekode(std::vector<double>{1, 2}, 3).ok());
  auto tied = Rekode(std::vector<double>{1, 1, 1, 1, 1, 1}, 3);
  ASSERT_FALSE(tied.ok());
  EXPECT_TRUE(Mentions(tied.status(), "not increasing"));
}

TEST(RecodingOfFewValues, ThreeTrimValuesAreThreeLevelsWhateverTheirShares) {
  // A trim DEZ + (pde - 2)·DDE with DEZ = 0, DDE = 0.001: 2 rows of pde 1, 4 of pde 2, 3 of
  // pde 3. Rekode's first landmark is 0.5·(d(3) + d(4)) = 0, a value of pde 2, which then
  // shares level 1 with pde 1; the midpoints keep the three apart.
  const std::vector<double> trim = {-0.001, 0, 0, 0.001, 0, -0.001, 0, 0.001, 0.001};
  auto rekode = Rekode(trim, 3);
  ASSERT_TRUE(rekode.ok());
  EXPECT_EQ(*rekode->Recode(trim), (std::vector<Level>{1, 1, 1, 3, 1, 1, 1, 3, 3}));
  auto few = RecodingOfFewValues(trim, 3);
  ASSERT_TRUE(few.has_value());
  EXPECT_DOUBLE_EQ(few->inner_landmarks()[0], -0.0005);
  EXPECT_DOUBLE_EQ(few->inner_landmarks()[1], 0.0005);
  EXPECT_EQ(*few->Recode(trim), (std::vector<Level>{1, 2, 2, 3, 2, 1, 2, 3, 3}));
  // Columns of more or fewer values than levels, or with a NaN, are not few-valued.
  EXPECT_FALSE(RecodingOfFewValues(std::vector<double>{9, 1, 8, 2, 7, 3, 6, 4, 5}, 3).has_value());
  EXPECT_FALSE(RecodingOfFewValues(std::vector<double>{1, 2, 1, 2}, 3).has_value());
  EXPECT_FALSE(RecodingOfFewValues(std::vector<double>{1, 2, std::nan("")}, 3).has_value());
}

TEST(Recoding, SharedBoundaryGoesToTheLowerLevel) {
  auto r = *Recoding::Create(3, {3.5, 6.5}, 1, 9);
  EXPECT_EQ(*r.LevelOf(1), 1);
  EXPECT_EQ(*r.LevelOf(3.5), 1);  // DESIGN §4: boundary → lower level
  EXPECT_EQ(*r.LevelOf(std::nextafter(3.5, 4.0)), 2);
  EXPECT_EQ(*r.LevelOf(6.5), 2);
  EXPECT_EQ(*r.LevelOf(9), 3);
}

TEST(Recoding, ValuesOutsideTheRangeAreErrorsWithoutSaturationLevels) {
  auto r = *Recoding::Create(3, {3.5, 6.5}, 1, 9);
  auto below = r.LevelOf(0.5);
  ASSERT_FALSE(below.ok());
  EXPECT_TRUE(Mentions(below.status(), "outside the recoding range"));
  auto nan = r.LevelOf(std::nan(""));
  ASSERT_FALSE(nan.ok());
  EXPECT_TRUE(Mentions(nan.status(), "NaN"));
  auto column = r.Recode(std::vector<double>{2, 12});
  ASSERT_FALSE(column.ok());
  EXPECT_TRUE(Mentions(column.status(), "row 1"));
}

TEST(Recoding, RejectsLandmarksThatAreNotIncreasing) {
  auto swapped = Recoding::Create(3, {6.5, 3.5}, 1, 9);
  ASSERT_FALSE(swapped.ok());
  EXPECT_TRUE(Mentions(swapped.status(), "landmarks not increasing"));
  auto equal = Recoding::Create(3, {3.5, 3.5}, 1, 9);
  ASSERT_FALSE(equal.ok());
  EXPECT_TRUE(Mentions(equal.status(), "landmarks not increasing"));
  auto outer = Recoding::Create(3, {3.5, 6.5}, 4, 9);
  ASSERT_FALSE(outer.ok());
  EXPECT_TRUE(Mentions(outer.status(), "landmarks not increasing"));
  EXPECT_FALSE(Recoding::Create(3, {3.5}, 1, 9).ok());
  EXPECT_FALSE(Recoding::Create(3, {3.5, std::nan("")}, 1, 9).ok());
}

TEST(SaturationLevels, FadjustReproducesTheThesis57FromMatrices) {
  // fb4_l and fb4_v of thesis 5.3, adjusted to the B747 post-accident data of 5.7 whose
  // l deviations reach -1.7772e4 and 1.5610e4 and whose v stays inside ±7.5.
  auto fb4_l = *Recoding::Create(3, {-0.1101e4, 0.1059e4}, -1.1000e4, 1.1000e4);
  auto f_l = WithSaturationLevels(fb4_l, std::vector<double>{-1.7772e4, 0.0, 1.5610e4});
  ASSERT_TRUE(f_l.ok());
  const auto rows_l = f_l->from_matrix();
  ASSERT_EQ(rows_l.size(), 5u);
  // Printed: [-1.7772 -1.1000 -0.1101 0.1059 1.1000; -1.1000 -0.1101 0.1059 1.1000 1.5610]e4
  const double low[] = {-1.7772e4, -1.1000e4, -0.1101e4, 0.1059e4, 1.1000e4};
  const double high[] = {-1.1000e4, -0.1101e4, 0.1059e4, 1.1000e4, 1.5610e4};
  for (int j = 0; j < 5; ++j) {
    EXPECT_DOUBLE_EQ(rows_l[j].low, low[j]);
    EXPECT_DOUBLE_EQ(rows_l[j].high, high[j]);
  }
  auto fb4_v = *Recoding::Create(3, {-0.7844, 0.7376}, -7.5, 7.5);
  auto f_v = *WithSaturationLevels(fb4_v, std::vector<double>{-3.0, 2.0});
  // Printed f_v: levels 0 and 4 are widthless, [-7.5 -7.5] and [7.5 7.5].
  EXPECT_DOUBLE_EQ(f_v.from_matrix().front().low, -7.5);
  EXPECT_DOUBLE_EQ(f_v.from_matrix().front().high, -7.5);
  EXPECT_DOUBLE_EQ(f_v.from_matrix().back().low, 7.5);
  EXPECT_DOUBLE_EQ(f_v.from_matrix().back().high, 7.5);
}

TEST(SaturationLevels, OuterLimitsStayInLevelOneAndN) {
  auto r = *WithSaturationLevels(*Recoding::Create(3, {-1, 1}, -5, 5), std::vector<double>{-9, 9});
  EXPECT_EQ(*r.LevelOf(-9), 0);
  EXPECT_EQ(*r.LevelOf(std::nextafter(-5.0, -6.0)), 0);
  EXPECT_EQ(*r.LevelOf(-5), 1);  // DESIGN §4: a value equal to an outer limit stays in 1
  EXPECT_EQ(*r.LevelOf(5), 3);
  EXPECT_EQ(*r.LevelOf(5.01), 4);
  EXPECT_EQ(*r.LevelOf(100), 4);  // later data beyond the adjusted extreme still saturate
  EXPECT_FALSE(r.LevelOf(std::nan("")).ok());
}

TEST(Deviations, SubtractTheMeanOfTheGivenRows) {
  auto all = DeviationsFromMean(std::vector<double>{1, 2, 3, 6});
  ASSERT_TRUE(all.ok());
  EXPECT_DOUBLE_EQ(all->mean, 3);
  EXPECT_EQ(all->values, (std::vector<double>{-2, -1, 0, 3}));
  // Thesis 5.6: the mean of the rows before the accident only.
  auto before = DeviationsFromMean(std::vector<double>{1, 3, 100}, 2);
  ASSERT_TRUE(before.ok());
  EXPECT_DOUBLE_EQ(before->mean, 2);
  EXPECT_DOUBLE_EQ(before->values[2], 98);
  EXPECT_FALSE(DeviationsFromMean(std::vector<double>{}).ok());
  EXPECT_FALSE(DeviationsFromMean(std::vector<double>{1, 2}, 3).ok());
  EXPECT_FALSE(DeviationsFromMean(std::vector<double>{1, std::nan("")}).ok());
}

TEST(LevelsFromNumbers, AcceptsIntegerLevelsOnly) {
  EXPECT_EQ(*LevelsFromNumbers(std::vector<double>{1, 2, 3}, 3), (std::vector<Level>{1, 2, 3}));
  auto fractional = LevelsFromNumbers(std::vector<double>{1, 2.5}, 3);
  ASSERT_FALSE(fractional.ok());
  EXPECT_TRUE(Mentions(fractional.status(), "row 1"));
  EXPECT_FALSE(LevelsFromNumbers(std::vector<double>{5}, 3).ok());
  EXPECT_FALSE(LevelsFromNumbers(std::vector<double>{std::nan("")}, 3).ok());
  EXPECT_FALSE(LevelsFromNumbers(std::vector<double>{}, 3).ok());
}

TEST(DataSize, Equation41GivesTheThesisRecordingCounts) {
  // Thesis 4.3: five 3-level variables at complexity 5 → 1215 recordings; outputs at 4
  // levels → 2880; all outputs at 5 → 5625; two at 5 and one at 3 → 3375; one at 5 → 2025.
  EXPECT_EQ(SuggestedRecordings(std::vector<int>{3, 3, 3, 3, 3}), 1215);
  EXPECT_EQ(SuggestedRecordings(std::vector<int>{3, 3, 4, 4, 4}), 2880);
  EXPECT_EQ(SuggestedRecordings(std::vector<int>{3, 3, 5, 5, 5}), 5625);
  EXPECT_EQ(SuggestedRecordings(std::vector<int>{3, 3, 5, 5, 3}), 3375);
  EXPECT_EQ(SuggestedRecordings(std::vector<int>{3, 3, 3, 3, 5}), 2025);
  EXPECT_FALSE(DataSizeWarning(2501, std::vector<int>{3, 3, 3, 3, 3}).has_value());
  auto warning = DataSizeWarning(200, std::vector<int>{3, 3, 3, 3, 3});
  ASSERT_TRUE(warning.has_value());
  EXPECT_NE(warning->find("1215"), std::string::npos);
}

}  // namespace
}  // namespace augur::reasoning
