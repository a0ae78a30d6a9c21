#include "augur/service/grid_resampler.h"

#include <gtest/gtest.h>

#include <cmath>

namespace augur::service {
namespace {

TelemetrySample At(double t, double lift = 0.0) {
  TelemetrySample s;
  s.time_s = t;
  s.lift_lbf = lift;
  return s;
}

// Feeds samples and collects every row.
std::vector<GridRow> Feed(GridResampler& r, const std::vector<TelemetrySample>& samples) {
  std::vector<GridRow> rows;
  for (const auto& s : samples)
    for (auto& row : r.Push(s)) rows.push_back(row);
  return rows;
}

TEST(GridResampler, OneSecondDataReadEverySixSecondsKeepsEverySixthSample) {
  // Thesis 5.6: CINT = 1 s data, xraw(1:sintb4:...) = the samples at 0, 6, 12, ...
  auto r = *GridResampler::Create(6.0, 6.0);
  std::vector<TelemetrySample> samples;
  for (int t = 0; t <= 30; ++t) samples.push_back(At(t, 100.0 * t));
  const auto rows = Feed(r, samples);
  ASSERT_EQ(rows.size(), 6u);  // 0, 6, ..., 30
  for (std::size_t k = 0; k < rows.size(); ++k) {
    EXPECT_EQ(rows[k].index, static_cast<std::int64_t>(k));
    EXPECT_EQ(rows[k].sample.lift_lbf, 600.0 * static_cast<double>(k));
    EXPECT_FALSE(rows[k].after_gap);
  }
}

// Augur's rows: the mean of the interval up to each instant, [g − 6, g): a ramp of
// 100 lbf/s gives 100 · (g − 3.5) (the mean of g − 6 .. g − 1), the level the nearest
// sample's.
TEST(GridResampler, IntervalMeansAreTheMeanOfTheSamplesUpToEachInstant) {
  auto r = *GridResampler::Create(6.0, 6.0, RowValue::kIntervalMean);
  std::vector<TelemetrySample> samples;
  for (int t = 0; t <= 30; ++t) {
    samples.push_back(At(t, 100.0 * t));
    samples.back().pde = t % 3;  // a level: never averaged
  }
  const auto rows = Feed(r, samples);
  ASSERT_EQ(rows.size(), 6u);  // 0 (only its own sample), 6, ..., 30
  EXPECT_EQ(rows[0].sample.lift_lbf, 0.0);
  for (std::size_t k = 1; k < rows.size(); ++k) {
    const double g = 6.0 * static_cast<double>(k);
    EXPECT_EQ(rows[k].time_s, g);
    EXPECT_DOUBLE_EQ(rows[k].sample.lift_lbf, 100.0 * (g - 3.5));
    EXPECT_EQ(rows[k].sample.pde, static_cast<double>(static_cast<int>(g) % 3));
    EXPECT_EQ(rows[k].sample.time_s, g);  // the nearest sample's time
  }
}

// Noise of σ shrinks to σ/√6 in the mean of six samples: ±1 alternating becomes ±0
// or ±1/6 ... here exactly 0, as six alternating samples cancel.
TEST(GridResampler, IntervalMeansCancelAlternatingNoise) {
  auto r = *GridResampler::Create(6.0, 6.0, RowValue::kIntervalMean);
  std::vector<TelemetrySample> samples;
  for (int t = 0; t <= 60; ++t) samples.push_back(At(t, 5000.0 + (t % 2 ? 1000.0 : -1000.0)));
  for (const auto& row : Feed(r, samples))
    if (row.index > 0) {
      EXPECT_DOUBLE_EQ(row.sample.lift_lbf, 5000.0) << row.time_s;
    }
}

// A feed slower than the grid leaves instants without a sample of their own interval:
// those rows are the nearest sample, as without means.
TEST(GridResampler, IntervalMeansFallBackToTheNearestSampleWhereAnIntervalHasNone) {
  auto mean = *GridResampler::Create(1.0, 10.0, RowValue::kIntervalMean);
  auto nearest = *GridResampler::Create(1.0, 10.0);
  const std::vector<TelemetrySample> samples = {At(0, 0), At(4, 400), At(8, 800), At(12, 1200)};
  const auto a = Feed(mean, samples), b = Feed(nearest, samples);
  ASSERT_EQ(a.size(), b.size());  // 0..12 s: the sample at 12 s belongs to the interval of 13 s
  for (std::size_t k = 0; k < a.size(); ++k) {
    const double g = a[k].time_s;
    const bool has_own = g == 1 || g == 5 || g == 9;  // the samples 0, 4, 8 s lie in [g - 1, g)
    EXPECT_EQ(a[k].sample.lift_lbf, has_own ? 100.0 * (g - 1) : b[k].sample.lift_lbf) << g;
  }
}

TEST(GridResampler, JitteredSamplesGiveTheNearestToEachGridInstant) {
  auto r = *GridResampler::Create(6.0, 6.0);
  // 1 s samples with ±0.3 s jitter; the one nearest 6 s is the one stamped 5.8 s.
  const auto rows = Feed(r, {At(0.0, 0), At(1.2, 1), At(2.1, 2), At(3.3, 3), At(3.9, 4), At(5.1, 5), At(5.8, 6),
                             At(7.3, 7), At(8.0, 8), At(9.1, 9), At(10.2, 10), At(10.9, 11), At(12.25, 12)});
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[1].sample.lift_lbf, 6);   // 5.8 s is 0.2 s from 6 s, 7.3 s is 1.3 s away
  EXPECT_EQ(rows[2].sample.lift_lbf, 12);  // 12.25 s is nearer to 12 s than 10.9 s
}

TEST(GridResampler, SamplesSlowerThanTheGridFillEveryInstantBetweenThem) {
  auto r = *GridResampler::Create(1.0, 10.0);
  const auto rows = Feed(r, {At(0, 0), At(4, 4)});
  ASSERT_EQ(rows.size(), 5u);  // 0, 1, 2, 3, 4: nearest of 0 s and 4 s
  EXPECT_EQ(rows[1].sample.lift_lbf, 0);
  EXPECT_EQ(rows[3].sample.lift_lbf, 4);
}

TEST(GridResampler, GridInstantsInsideAGapHaveNoRowAndTheNextIsMarked) {
  auto r = *GridResampler::Create(6.0, 6.0);
  // Samples every 6 s, then nothing from 12 s to 36 s.
  const auto rows = Feed(r, {At(0), At(6), At(12), At(36), At(42)});
  ASSERT_EQ(rows.size(), 5u);
  EXPECT_EQ(rows[2].index, 2);
  EXPECT_EQ(rows[3].index, 6);  // 18, 24, 30 were skipped
  EXPECT_TRUE(rows[3].after_gap);
  EXPECT_FALSE(rows[4].after_gap);
  EXPECT_EQ(r.gaps(), 1);
}

TEST(GridResampler, ASampleFarAheadSkipsTheGapAtOnceWithOneRowAtMost) {
  auto r = *GridResampler::Create(6.0, 6.0);
  // 1e10 s ahead: 1.7e9 grid instants, which a walk over them took seconds to skip.
  const auto rows = Feed(r, {At(0), At(6), At(1e10 + 0.5), At(1e10 + 6.5)});
  ASSERT_EQ(rows.size(), 3u);  // 0, 6, then 1e10 + 2 (nearest: 1e10 + 0.5) after the gap
  EXPECT_EQ(rows[2].index, static_cast<std::int64_t>(std::ceil((1e10 + 0.5) / 6.0)));
  EXPECT_TRUE(rows[2].after_gap);
  EXPECT_EQ(r.gaps(), 1);
}

TEST(GridResampler, ASampleOnTheGridAfterAGapHasItsOwnRowMarked) {
  auto r = *GridResampler::Create(6.0, 6.0);
  const auto rows = Feed(r, {At(0), At(600, 7)});
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[1].index, 100);
  EXPECT_EQ(rows[1].sample.lift_lbf, 7);
  EXPECT_TRUE(rows[1].after_gap);
}

TEST(GridResampler, ARestartedFeedStartsTheGridAfreshEvenEarlierThanBefore) {
  auto r = *GridResampler::Create(6.0, 6.0);
  Feed(r, {At(1000), At(1002), At(1008)});
  r.Restart();  // the publisher's clock started again at 0
  const auto rows = Feed(r, {At(0, 1), At(3, 2), At(6, 3)});
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].index, 0);
  EXPECT_TRUE(rows[0].after_gap);
  EXPECT_EQ(rows[1].sample.lift_lbf, 3);
  EXPECT_FALSE(rows[1].after_gap);
  EXPECT_EQ(r.gaps(), 1);
}

TEST(GridResampler, FirstRowIsTheFirstGridInstantCoveredByData) {
  auto r = *GridResampler::Create(6.0, 6.0);
  const auto rows = Feed(r, {At(2.5, 1), At(5.5, 2), At(8.5, 3)});
  ASSERT_EQ(rows.size(), 1u);  // 6 s; 0 s came before the first sample
  EXPECT_EQ(rows[0].index, 1);
  EXPECT_EQ(rows[0].sample.lift_lbf, 2);
}

TEST(GridResampler, RejectsAnIntervalThatIsNotPositive) {
  EXPECT_FALSE(GridResampler::Create(0.0, 6.0).ok());
  EXPECT_FALSE(GridResampler::Create(6.0, -1.0).ok());
  EXPECT_FALSE(GridResampler::Create(std::nan(""), 6.0).ok());
}

TEST(Telemetry, ChannelsAreFoundByTheirRecordingNames) {
  TelemetrySample s;
  s.airspeed_ft_s = 500.1375;
  EXPECT_EQ(s.*(*FindChannel("airspeed_ft_s")), 500.1375);
  EXPECT_FALSE(FindChannel("speed").has_value());
  EXPECT_FALSE(FirstNonFiniteChannel(s).has_value());
  s.flight_path_rad = std::nan("");
  EXPECT_EQ(FirstNonFiniteChannel(s).value_or(""), "flight_path_rad");
}

}  // namespace
}  // namespace augur::service
