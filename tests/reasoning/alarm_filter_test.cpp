// The thesis's alarm filter on the error matrices it prints in sections 5.6 and 5.7.
// Saturation (bounds) is taken from the thesis's † marks where they mean "recoded to
// level 0 or 4"; in the B4/B14 section † marks level-2 states instead, which are not
// saturation. Several printed 5.7 alarm vectors have 11 entries for 10 forecasts; in
// every such case the last ten entries are the filter's output and the first is extra.
#include "augur/reasoning/alarm_filter.h"

#include <gtest/gtest.h>

#include <vector>

#include "matrix_literal.h"

namespace augur::reasoning {
namespace {

using Matrix = Eigen::MatrixXi;
using test_support::M;

// Saturation flags with a 1 in the given (1-based instant, 1-based output) cells.
Matrix Saturated(int rows, std::initializer_list<std::pair<int, int>> cells) {
  Matrix s = Matrix::Zero(rows, 3);
  for (auto [row, output] : cells) s(row - 1, output - 1) = 1;
  return s;
}

std::vector<int> Alarms(const Matrix& error, const Matrix& saturation) {
  auto samples = FilterAlarms(error, saturation);
  EXPECT_TRUE(samples.ok()) << samples.status().message();
  return samples.ok() ? AlarmVector(*samples) : std::vector<int>{};
}

// The printed 11-entry vector without its first entry.
std::vector<int> LastTen(std::vector<int> printed) {
  EXPECT_EQ(printed.size(), 11u);
  return {printed.begin() + 1, printed.end()};
}

TEST(AlarmFilter, Section56AccidentRaisesTheAlarmAt6012AndKeepsItOnSaturation) {
  // Thesis 5.6 RESULTS, instants 991..1030 (t = 5940..6174 s).
  const Matrix error =
      M<Matrix>({{0, 0, 0}, {0, 0, 0},  {-1, 0, 0}, {0, 0, 0},  {0, 0, 1},   {0, 0, 0},   {0, 0, 0},  {0, 0, 0},
                 {0, 0, 0}, {0, 0, 0},  {0, 0, -1}, {0, 0, 0},  {-2, 3, -1}, {-3, 1, -1}, {1, 0, 0},  {0, 0, 0},
                 {0, 0, 4}, {-3, 2, 2}, {-1, 3, 0}, {0, 0, 0},  {-1, 0, -2}, {-2, 2, 3},  {-2, 0, 3}, {-3, 2, 0},
                 {0, 0, 0}, {0, 0, 0},  {0, 0, 0},  {-3, 1, 0}, {0, 0, 0},   {0, 0, 0},   {-3, 0, 0}, {-1, -2, 0},
                 {0, 0, 0}, {0, 0, 0},  {-3, 0, 3}, {-3, 0, 0}, {0, 0, 0},   {-3, 0, 0},  {0, 0, 0},  {0, 0, 0}});
  ASSERT_EQ(error.rows(), 40);
  // "All data after time 6006 seconds (exclusive) are saturated": instants 1003.. .
  Matrix saturation = Matrix::Zero(40, 3);
  saturation.bottomRows(28).col(2).setOnes();
  std::vector<int> printed(40, 1);
  std::fill(printed.begin(), printed.begin() + 12, 0);  // 0 up to 6006 s, 1 from 6012 s
  EXPECT_EQ(Alarms(error, saturation), printed);
  // The forecast errors alone already fire at 6012 s (1003): |error| sum 1 + 0 + 6 ≥ 5.
  auto samples = *FilterAlarms(error, Matrix());
  EXPECT_FALSE(samples[11].forecast_alarm);
  EXPECT_TRUE(samples[12].forecast_alarm);
}

TEST(AlarmFilter, Section57B4747AccidentLibraryModels) {
  // fmb4: every instant saturated or badly forecast. Printed alarm_b4 has 11 ones.
  const Matrix e_b4 = M<Matrix>({{0, 0, 1},
                                 {0, -1, -1},
                                 {-2, -2, 0},
                                 {1, -1, 0},
                                 {1, 0, 0},
                                 {0, -1, 1},
                                 {-2, -2, 0},
                                 {0, 0, -1},
                                 {0, 0, -1},
                                 {2, 1, -2}});
  const Matrix s_b4 = Saturated(10, {{1, 3}, {4, 3}, {5, 1}, {6, 3}, {7, 3}, {9, 3}, {10, 3}});
  EXPECT_EQ(Alarms(e_b4, s_b4), LastTen({1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1}));

  // fmb5 (sintb5 = 19 s): printed 1 1 1 1 1 1 1 1 1 0 1 (11 entries).
  const Matrix e_b5 = M<Matrix>({{0, 0, 0},
                                 {0, -2, 0},
                                 {2, -1, 1},
                                 {0, 0, -1},
                                 {1, -1, 0},
                                 {-2, -2, 0},
                                 {0, 0, 0},
                                 {2, 1, 0},
                                 {0, 0, 0},
                                 {1, 0, 0}});
  EXPECT_EQ(Alarms(e_b5, Saturated(10, {{4, 3}, {10, 1}})), LastTen({1, 1, 1, 1, 1, 1, 1, 1, 1, 0, 1}));

  // fmb13: printed 1 1 1 1 1 1 1 1 1 0 (10 entries); no saturation needed.
  const Matrix e_b13 = M<Matrix>({{0, 0, -1},
                                  {-2, 0, 1},
                                  {0, 0, 1},
                                  {-1, 0, 1},
                                  {1, 0, 2},
                                  {1, 0, 2},
                                  {0, 0, 2},
                                  {1, 0, 0},
                                  {0, 0, 2},
                                  {0, 0, 1}});
  EXPECT_EQ(Alarms(e_b13, Matrix::Zero(10, 3)), (std::vector<int>{1, 1, 1, 1, 1, 1, 1, 1, 1, 0}));

  // fmb14: printed ten ones.
  const Matrix e_b14 = M<Matrix>({{-2, -2, -1},
                                  {-1, -1, 0},
                                  {0, 0, 2},
                                  {1, 0, -1},
                                  {0, 1, -1},
                                  {1, 1, -1},
                                  {0, 2, -1},
                                  {1, 0, 0},
                                  {-1, -2, 1},
                                  {-1, -1, -1}});
  const Matrix s_b14 = Saturated(10, {{1, 3}, {8, 1}, {9, 1}, {9, 3}, {10, 1}, {10, 3}});
  EXPECT_EQ(Alarms(e_b14, s_b14), std::vector<int>(10, 1));

  // fmb747, the right model: no saturation; printed 0 0 0 1 0 0 0 0 1 0.
  const Matrix e_b747 = M<Matrix>({{0, -1, 0},
                                   {0, 0, -2},
                                   {0, 0, -1},
                                   {-1, 0, -1},
                                   {1, 0, 0},
                                   {0, 0, 0},
                                   {1, 0, -1},
                                   {0, -1, 0},
                                   {-1, 0, -1},
                                   {0, 0, 0}});
  EXPECT_EQ(Alarms(e_b747, Matrix::Zero(10, 3)), (std::vector<int>{0, 0, 0, 1, 0, 0, 0, 0, 1, 0}));
}

TEST(AlarmFilter, Section57B4B13AccidentLibraryModels) {
  // fmb13 on its own data: printed ten zeros.
  const Matrix e_b13 = M<Matrix>({{0, 0, 0},
                                  {0, 0, 1},
                                  {0, 0, 1},
                                  {0, 0, 0},
                                  {-1, 0, 1},
                                  {0, 0, 0},
                                  {0, -1, 0},
                                  {-2, 0, 0},
                                  {0, 0, -1},
                                  {0, 0, 0}});
  EXPECT_EQ(Alarms(e_b13, Matrix::Zero(10, 3)), std::vector<int>(10, 0));
  // fmb5: clean errors, alarm from v's saturation (†): printed 1 1 1 1 0 0 0 0 1 1.
  const Matrix e_b5 = M<Matrix>({{0, 0, 0},
                                 {0, 0, 0},
                                 {-1, 0, 0},
                                 {1, 0, 0},
                                 {-1, 0, 0},
                                 {0, -1, 0},
                                 {0, 0, -1},
                                 {0, 1, 0},
                                 {0, 1, -1},
                                 {-1, 1, 0}});
  const Matrix s_b5 = Saturated(10, {{1, 2}, {2, 2}, {3, 2}, {4, 2}, {9, 2}, {10, 2}});
  EXPECT_EQ(Alarms(e_b5, s_b5), (std::vector<int>{1, 1, 1, 1, 0, 0, 0, 0, 1, 1}));
}

TEST(AlarmFilter, Section57B4B5AccidentLibraryModels) {
  // fmb5 on its own data: printed 0 0 0 0 0 0 0 0 1 0 (|error| 2+2+1 = 5 at instant 9).
  const Matrix e_b5 = M<Matrix>({{-1, 1, 0},
                                 {0, 0, -1},
                                 {0, 0, 0},
                                 {0, 0, 0},
                                 {0, 0, 1},
                                 {0, 0, 0},
                                 {1, 0, 1},
                                 {0, -1, -1},
                                 {0, -1, 0},
                                 {-1, 0, 0}});
  EXPECT_EQ(Alarms(e_b5, Matrix::Zero(10, 3)), (std::vector<int>{0, 0, 0, 0, 0, 0, 0, 0, 1, 0}));

  // fmb747: printed 0 0 0 1 1 1 0 0 0 0. The errors give 0 0 0 1 1 0 0 0 0 0; the text
  // rejects the model "considering the sporadic saturation of v_rec", which the error
  // matrix does not mark: the printed 1 at instant 6 needs v saturated there (inferred).
  const Matrix e_b747 = M<Matrix>({{0, 0, 0},
                                   {1, 0, 0},
                                   {1, -1, -1},
                                   {-1, -2, 0},
                                   {0, 0, 0},
                                   {0, -1, 0},
                                   {-2, -1, 0},
                                   {0, 0, 0},
                                   {0, 0, 1},
                                   {1, 1, 0}});
  EXPECT_EQ(Alarms(e_b747, Matrix::Zero(10, 3)), (std::vector<int>{0, 0, 0, 1, 1, 0, 0, 0, 0, 0}));
  EXPECT_EQ(Alarms(e_b747, Saturated(10, {{6, 2}})), (std::vector<int>{0, 0, 0, 1, 1, 1, 0, 0, 0, 0}));

  // fmb13: printed ten zeros.
  const Matrix e_b13 = M<Matrix>({{0, 0, 0},
                                  {0, 0, 0},
                                  {0, 0, -1},
                                  {0, 0, 0},
                                  {1, 0, 0},
                                  {0, -1, 1},
                                  {0, -1, 0},
                                  {0, 0, 0},
                                  {-1, 0, 0},
                                  {0, 0, 0}});
  EXPECT_EQ(Alarms(e_b13, Matrix::Zero(10, 3)), std::vector<int>(10, 0));

  // fmb14, saturated l (†) at instants 4 and 6: printed 1 1 1 1 1 0 1 0 0 0 0 (11 entries).
  const Matrix e_b14 = M<Matrix>({{-1, 1, -1},
                                  {0, 1, -1},
                                  {0, 0, 1},
                                  {-1, 0, 1},
                                  {0, 0, 0},
                                  {1, 2, 0},
                                  {0, 0, 0},
                                  {0, 1, 0},
                                  {0, 1, -1},
                                  {0, 0, 0}});
  EXPECT_EQ(Alarms(e_b14, Saturated(10, {{4, 1}, {6, 1}})), LastTen({1, 1, 1, 1, 1, 0, 1, 0, 0, 0, 0}));
}

TEST(AlarmFilter, Section57B4B14AccidentLibraryModels) {
  // fmb14 on its own data: printed ten zeros.
  const Matrix e_b14 = M<Matrix>({{-1, 0, 0},
                                  {0, 0, 0},
                                  {0, 0, 0},
                                  {-1, -1, 0},
                                  {0, 0, 0},
                                  {0, 1, 0},
                                  {0, 0, 0},
                                  {1, 0, 0},
                                  {1, 0, 0},
                                  {0, 0, 0}});
  EXPECT_EQ(Alarms(e_b14, Matrix::Zero(10, 3)), std::vector<int>(10, 0));
  // fmb747 ("triggered for two consecutive time instants"): printed 0 0 0 0 0 0 0 0 1 1 0.
  const Matrix e_b747 = M<Matrix>({{-1, 0, 0},
                                   {0, 0, 0},
                                   {0, -1, -1},
                                   {0, -1, 0},
                                   {0, 0, 0},
                                   {0, -1, -1},
                                   {0, 1, -1},
                                   {0, 0, -1},
                                   {1, 0, 1},
                                   {0, 0, 0}});
  EXPECT_EQ(Alarms(e_b747, Matrix::Zero(10, 3)), LastTen({0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 0}));
  // fmb5 ("triggered for three time instants"): printed 0 0 0 0 0 0 0 1 1 1 0.
  const Matrix e_b5 = M<Matrix>({{0, 0, 0},
                                 {0, -1, 0},
                                 {0, 0, 0},
                                 {0, 0, 0},
                                 {0, 0, 1},
                                 {0, -2, -1},
                                 {1, 1, 1},
                                 {0, -1, -1},
                                 {0, 0, 0},
                                 {0, 0, 0}});
  EXPECT_EQ(Alarms(e_b5, Matrix::Zero(10, 3)), LastTen({0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 0}));
  // fmb13: printed 0 0 0 0 1 0 0 0 0 0.
  const Matrix e_b13 = M<Matrix>({{0, 0, 0},
                                  {-1, 0, 0},
                                  {2, 0, -1},
                                  {0, 0, 0},
                                  {-1, -1, 0},
                                  {0, 0, 0},
                                  {-1, 0, 0},
                                  {1, 0, 0},
                                  {0, 0, 0},
                                  {0, 0, -1}});
  EXPECT_EQ(Alarms(e_b13, Matrix::Zero(10, 3)), (std::vector<int>{0, 0, 0, 0, 1, 0, 0, 0, 0, 0}));
}

TEST(AlarmFilter, FiresFromAThreeRowErrorSumOfFive) {
  // DESIGN §4: 1.49·4/12 rounds to 0, 1.49·5/12 to 1.
  EXPECT_EQ(Alarms(M<Matrix>({{2, 0, 0}, {1, 0, 0}, {1, 0, 0}}), Matrix()), (std::vector<int>{0, 0, 0}));
  EXPECT_EQ(Alarms(M<Matrix>({{2, 0, 0}, {1, 1, 0}, {1, 0, 0}}), Matrix()), (std::vector<int>{1, 1, 1}));
}

TEST(AlarmFilter, RejectsMismatchedOrTooShortInput) {
  auto mismatch = FilterAlarms(Matrix::Zero(5, 3), Matrix::Zero(4, 3));
  ASSERT_FALSE(mismatch.ok());
  EXPECT_NE(mismatch.status().message().find("saturation matrix"), std::string::npos);
  EXPECT_FALSE(FilterAlarms(Matrix::Zero(2, 3), Matrix()).ok());
  AlarmFilter filter;
  const int errors[] = {0, 0, 0}, two[] = {0, 0}, bad[] = {0, 2, 0};
  EXPECT_FALSE(filter.Push(errors, two).ok());
  EXPECT_FALSE(filter.Push(errors, bad).ok());
}

TEST(AlarmFilter, StreamingFormAgreesWithTheBatchFormFromTheThirdInstant) {
  const Matrix error = M<Matrix>({{0, -1, 0},
                                  {0, 0, -2},
                                  {0, 0, -1},
                                  {-1, 0, -1},
                                  {1, 0, 0},
                                  {0, 0, 0},
                                  {1, 0, -1},
                                  {0, -1, 0},
                                  {-1, 0, -1},
                                  {0, 0, 0}});
  Matrix saturation = Matrix::Zero(10, 3);
  saturation(6, 1) = -1;
  const auto batch = *FilterAlarms(error, saturation);
  AlarmFilter filter;
  for (int i = 0; i < 10; ++i) {
    std::vector<int> e{error(i, 0), error(i, 1), error(i, 2)};
    std::vector<int> s{saturation(i, 0), saturation(i, 1), saturation(i, 2)};
    auto sample = filter.Push(e, s);
    ASSERT_TRUE(sample.ok());
    if (i >= 2) {
      EXPECT_DOUBLE_EQ(sample->moving_average, batch[i].moving_average) << i;
      EXPECT_EQ(sample->alarm(), batch[i].alarm()) << i;
    }
  }
}

}  // namespace
}  // namespace augur::reasoning
