#include "augur/reasoning/forecaster.h"

#include <gtest/gtest.h>

#include "matrix_literal.h"

namespace augur::reasoning {
namespace {

using test_support::M;

SourceModel InputAndOutput() { return *SourceModel::Create({{"u", Role::kInput, 3}, {"y", Role::kOutput, 3}}); }

// y(t) from y(t-1) and u(t).
Mask PreviousOutputAndPresentInput() { return *Mask::Create(InputAndOutput(), M({{0, -1}, {-2, 1}})); }

// Rows (u, y): the windows (y(t-1), u(t)) → y(t) are (1,2)→2 twice, (2,2)→3 once,
// (2,2)→2 once, (3,1)→1 once.
QualitativeSeries HandPast() {
  return *QualitativeSeries::FromRows({3, 3}, {{1, 1}, {2, 2}, {2, 3}, {1, 1}, {2, 2}, {2, 2}});
}

TEST(Forecaster, ForecastsTheMostFrequentOutputWithTiesToTheLowestLevel) {
  auto f = Forecaster::Create(InputAndOutput(), {PreviousOutputAndPresentInput()}, HandPast(), 7);
  ASSERT_TRUE(f.ok()) << f.status().message();
  // y(t-1) = 2, u(t) = 2: seen followed by 3 once and by 2 once → 2, p = 1/2.
  const int row[] = {2, 0};
  auto forecast = f->Forecast(row);
  ASSERT_TRUE(forecast.ok());
  ASSERT_EQ(forecast->size(), 1u);
  EXPECT_EQ((*forecast)[0].level, 2);
  EXPECT_DOUBLE_EQ((*forecast)[0].probability, 0.5);
  EXPECT_FALSE((*forecast)[0].guessed);
  EXPECT_EQ(f->past().rows(), 6);  // Forecast alone does not change the past
}

TEST(Forecaster, EnnustusAppendsTheMeasuredRowAndLearnsFromIt) {
  auto f = *Forecaster::Create(InputAndOutput(), {PreviousOutputAndPresentInput()}, HandPast(), 7);
  const int measured[] = {2, 3};
  auto step = f.Ennustus(measured);
  ASSERT_TRUE(step.ok());
  EXPECT_EQ(step->forecasts[0].level, 2);
  EXPECT_EQ(step->error[0], -1);  // forecast − measured = 2 − 3
  EXPECT_EQ(step->saturation[0], 0);
  EXPECT_EQ(f.past().rows(), 7);
  // Now (2,2)→3 has been seen twice against (2,2)→2 once: a fresh table from the same
  // past agrees with the incrementally updated one.
  auto rebuilt = *Forecaster::Create(InputAndOutput(), {PreviousOutputAndPresentInput()}, f.past(), 7);
  // y(t-1) is now 3 for both; (3, u=1) was followed by 1 once.
  const int probe_row[] = {1, 0};
  auto a = f.Forecast(probe_row);
  auto b = rebuilt.Forecast(probe_row);
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_EQ((*a)[0].level, 1);
  EXPECT_DOUBLE_EQ((*a)[0].probability, 1.0);
  EXPECT_EQ((*a)[0].level, (*b)[0].level);
  EXPECT_DOUBLE_EQ((*a)[0].probability, (*b)[0].probability);
  // And (2,2) now forecasts 3 (seen twice against once).
  auto again = *Forecaster::Create(InputAndOutput(), {PreviousOutputAndPresentInput()}, *f.past().Slice(0, 6), 7);
  const int row[] = {2, 0};
  EXPECT_EQ((*again.Forecast(row))[0].level, 2);  // the original past still ties → 2
}

TEST(Forecaster, AnUnseenInputStateIsAGuessedLevelWithProbabilityOneOverN) {
  auto f = *Forecaster::Create(InputAndOutput(), {PreviousOutputAndPresentInput()}, HandPast(), 7);
  // y(t-1) = 2, u(t) = 3 never occurred: thesis `manicure`.
  const int row[] = {3, 0};
  auto forecast = f.Forecast(row);
  ASSERT_TRUE(forecast.ok());
  EXPECT_TRUE((*forecast)[0].guessed);
  EXPECT_GE((*forecast)[0].level, 1);
  EXPECT_LE((*forecast)[0].level, 3);
  EXPECT_DOUBLE_EQ((*forecast)[0].probability, 1.0 / 3);
}

TEST(Forecaster, GuessesAreReproducibleFromTheSeedAndCoverTheRegularLevels) {
  std::vector<int> first, second;
  for (auto* out : {&first, &second}) {
    auto f = *Forecaster::Create(InputAndOutput(), {PreviousOutputAndPresentInput()}, HandPast(), 99);
    const int row[] = {3, 0};
    for (int i = 0; i < 300; ++i) out->push_back((*f.Forecast(row))[0].level);
  }
  EXPECT_EQ(first, second);
  for (int level = 1; level <= 3; ++level)
    EXPECT_GT(std::count(first.begin(), first.end(), level), 60) << level;  // ≈ 1/3 each
}

TEST(Forecaster, SaturatedMeasurementsAreFlagged) {
  auto f = *Forecaster::Create(InputAndOutput(), {PreviousOutputAndPresentInput()}, HandPast(), 7);
  const int high[] = {2, 4}, low[] = {2, 0};
  EXPECT_EQ(f.Ennustus(high)->saturation[0], 1);  // level n+1: the thesis's bounds = +1
  EXPECT_EQ(f.Ennustus(low)->saturation[0], -1);  // level 0: bounds = -1
}

TEST(Forecaster, FrcAppendsTheForecastRow) {
  auto f = *Forecaster::Create(InputAndOutput(), {PreviousOutputAndPresentInput()}, HandPast(), 7);
  const int inputs[] = {2, 0};
  auto forecast = f.Frc(inputs);
  ASSERT_TRUE(forecast.ok());
  EXPECT_EQ(f.past().rows(), 7);
  EXPECT_EQ(f.past().at(6, 1), (*forecast)[0].level);
}

TEST(Forecaster, BatchEnnustusBuildsTheErrorAndBoundsMatrices) {
  auto future = *QualitativeSeries::FromRows({3, 3}, {{2, 3}, {2, 4}});
  auto run = Ennustus(InputAndOutput(), HandPast(), future, {PreviousOutputAndPresentInput()}, 7);
  ASSERT_TRUE(run.ok()) << run.status().message();
  EXPECT_EQ(run->forecast(0, 0), 2);
  EXPECT_EQ(run->error(0, 0), -1);
  // Instant 2: y(t-1) = 3 (measured, appended), u = 2: never seen → guessed.
  EXPECT_TRUE(run->guessed(1, 0));
  EXPECT_EQ(run->saturation(1, 0), 1);
  EXPECT_EQ(run->error(1, 0), run->forecast(1, 0) - 4);
}

TEST(Forecaster, RejectsBadMasksShortPastsAndBadRows) {
  const SourceModel model = InputAndOutput();
  EXPECT_FALSE(Forecaster::Create(model, {}, HandPast(), 1).ok());
  auto too_short = *QualitativeSeries::FromRows({3, 3}, {});
  auto short_past = Forecaster::Create(model, {PreviousOutputAndPresentInput()}, too_short, 1);
  ASSERT_FALSE(short_past.ok());
  EXPECT_NE(short_past.status().message().find("past"), std::string::npos);
  auto f = *Forecaster::Create(model, {PreviousOutputAndPresentInput()}, HandPast(), 1);
  const int level_too_high[] = {5, 1};
  auto bad = f.Ennustus(level_too_high);
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.status().message().find("outside 0..4"), std::string::npos);
  const int too_few[] = {1};
  EXPECT_FALSE(f.Forecast(too_few).ok());
  EXPECT_EQ(f.past().rows(), 6);
}

}  // namespace
}  // namespace augur::reasoning
