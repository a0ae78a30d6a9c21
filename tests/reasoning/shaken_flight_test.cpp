// Integration: the plant's shaken flight (INPT=2, TMX=15000, CINT=6) through rekode and
// the optimal mask search must give the thesis's masks (sections 4.4 and 5.3) for every
// seed, not only for the one the thesis happened to use.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "augur/plant/flight.h"
#include "augur/reasoning/mask_search.h"
#include "augur/reasoning/recoding.h"
#include "matrix_literal.h"

namespace augur::reasoning {
namespace {

using plant::Record;

// 555 and 1177 are the thesis's seeds (4.4); the others are arbitrary.
constexpr std::uint64_t kSeeds[] = {555, 1177, 2024, 4711, 90001};

std::vector<Record> ShakenFlight(std::uint64_t seed) {
  plant::Scenario s;
  s.settings.driving_function = 2;
  s.settings.duration_s = 15000;
  s.settings.communication_interval_s = 6;
  s.settings.seed = static_cast<double>(seed);
  auto records = plant::Simulate(s);
  EXPECT_TRUE(records.ok()) << records.status().message();
  return records.ok() ? std::move(*records) : std::vector<Record>{};
}

std::vector<double> Column(const std::vector<Record>& records, double Record::*member) {
  std::vector<double> out;
  for (const auto& r : records) out.push_back(r.*member);
  return out;
}

struct OutputColumn {
  const char* name;
  double Record::*member;
};

struct RecodedFlight {
  SourceModel model;
  QualitativeSeries series;
  std::vector<Recoding> recodings;  // per output
};

// {pde ptr outputs...}: the inputs are levels already, the outputs are rekoded into 3
// levels, raw (thesis 4.3) or as deviations from their mean (thesis 5.3).
RecodedFlight Recode(const std::vector<Record>& records, const std::vector<OutputColumn>& outputs, bool deviations) {
  std::vector<Variable> variables{{"pde", Role::kInput, 3}, {"ptr", Role::kInput, 3}};
  for (const auto& o : outputs) variables.push_back({o.name, Role::kOutput, 3});
  auto model = SourceModel::Create(variables);
  EXPECT_TRUE(model.ok());
  std::vector<std::vector<Level>> columns;
  columns.push_back(*LevelsFromNumbers(Column(records, &Record::pde), 3));
  columns.push_back(*LevelsFromNumbers(Column(records, &Record::ptr), 3));
  std::vector<Recoding> recodings;
  for (const auto& o : outputs) {
    std::vector<double> values = Column(records, o.member);
    if (deviations) values = DeviationsFromMean(values)->values;
    auto recoding = Rekode(values, 3);
    EXPECT_TRUE(recoding.ok()) << recoding.status().message();
    columns.push_back(*recoding->Recode(values));
    recodings.push_back(*recoding);
  }
  auto series = QualitativeSeries::FromColumns({3, 3, 3, 3, 3}, std::move(columns));
  EXPECT_TRUE(series.ok()) << series.status().message();
  return {*model, *series, recodings};
}

using test_support::M;

// Thesis 4.4, identical for seeds 555 and 1177.
const MaskMatrix kThesisMl = M({{-1, 0, 0, 0, -2}, {-3, -4, 0, 0, 0}, {0, 0, 1, 0, 0}});
const MaskMatrix kThesisMd = M({{-1, 0, 0, 0, 0}, {-2, -3, 0, -4, 0}, {0, 0, 0, 1, 0}});
const MaskMatrix kThesisMgamma = M({{0, 0, 0, 0, 0}, {-1, 0, 0, 0, -2}, {0, 0, 0, 0, 1}});
// Thesis 5.3: mb4_l is the optimum, mb4_v "in reality, the second best mask".
const MaskMatrix kThesisMb4l = kThesisMl;
const MaskMatrix kThesisMb4v = M({{-1, 0, 0, 0, 0}, {0, -2, 0, -3, 0}, {0, 0, 0, 1, 0}});

TEST(ShakenFlight, SearchFindsTheSection44OptimalMasksForEverySeed) {
  for (std::uint64_t seed : kSeeds) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const auto records = ShakenFlight(seed);
    ASSERT_EQ(records.size(), 2501u);  // thesis 4.3: TMX=15000, CINT=6
    const auto flight =
        Recode(records, {{"l", &Record::lift_lbf}, {"d", &Record::drag_lbf}, {"gamma", &Record::flight_path_rad}},
               /*deviations=*/false);
    auto candidates = OmhisCandidates(flight.model, 2);
    ASSERT_TRUE(candidates.ok());
    auto results = SearchOptimalMasks(flight.model, flight.series, *candidates, {.max_complexity = 5});
    ASSERT_TRUE(results.ok()) << results.status().message();
    ASSERT_EQ(results->size(), 3u);
    for (const auto& r : *results) EXPECT_EQ(r.masks_evaluated, 793);  // thesis 4.4 candidates
    EXPECT_EQ((*results)[0].optimum.mask.matrix(), kThesisMl) << (*results)[0].optimum.mask.ToString();
    EXPECT_EQ((*results)[1].optimum.mask.matrix(), kThesisMd) << (*results)[1].optimum.mask.ToString();
    EXPECT_EQ((*results)[2].optimum.mask.matrix(), kThesisMgamma) << (*results)[2].optimum.mask.ToString();
  }
}

// Thesis 4.4 mask histories (complexities 2..5). m_d3 differs between the thesis's own
// two seeds (its two contenders have Q .637 and .603, "comparable quality factors"), and
// m_gamma4 likewise differs between our seeds; for those two the thesis's mask must be
// within 10 % of the best Q at its complexity instead of being the best.
TEST(ShakenFlight, MaskHistoriesMatchTheSection44HistoriesTheThesisSeedsAgreeOn) {
  const MaskMatrix l_history[] = {M({{0, 0, 0, 0, 0}, {-1, 0, 0, 0, 0}, {0, 0, 1, 0, 0}}),
                                  M({{-1, 0, 0, 0, 0}, {-2, 0, 0, 0, 0}, {0, 0, 1, 0, 0}}),
                                  M({{-1, 0, 0, 0, 0}, {-2, -3, 0, 0, 0}, {0, 0, 1, 0, 0}}), kThesisMl};
  const MaskMatrix d_history[] = {M({{-1, 0, 0, 0, 0}, {0, 0, 0, 0, 0}, {0, 0, 0, 1, 0}}),
                                  M({{-1, 0, 0, 0, 0}, {-2, -3, 0, 0, 0}, {0, 0, 0, 1, 0}}), kThesisMd};
  const MaskMatrix gamma_history[] = {M({{0, 0, 0, 0, 0}, {-1, 0, 0, 0, 0}, {0, 0, 0, 0, 1}}), kThesisMgamma,
                                      M({{0, 0, 0, 0, -1}, {-2, 0, 0, -3, 0}, {0, 0, 0, 0, 1}}),
                                      M({{-1, 0, 0, 0, 0}, {-2, 0, 0, -3, -4}, {0, 0, 0, 0, 1}})};
  const MaskMatrix d3_seed_1177 = M({{-1, 0, 0, 0, 0}, {-2, 0, 0, 0, 0}, {0, 0, 0, 1, 0}});
  const MaskMatrix d3_seed_555 = M({{-1, 0, 0, 0, 0}, {0, -2, 0, 0, 0}, {0, 0, 0, 1, 0}});
  for (std::uint64_t seed : kSeeds) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const auto flight =
        Recode(ShakenFlight(seed),
               {{"l", &Record::lift_lbf}, {"d", &Record::drag_lbf}, {"gamma", &Record::flight_path_rad}}, false);
    auto candidates = OmhisCandidates(flight.model, 2);
    ASSERT_TRUE(candidates.ok());
    auto results = SearchOptimalMasks(flight.model, flight.series, *candidates, {.max_complexity = 5});
    ASSERT_TRUE(results.ok());
    const auto& l = (*results)[0].history;
    const auto& d = (*results)[1].history;
    const auto& g = (*results)[2].history;
    ASSERT_EQ(l.size(), 4u);
    ASSERT_EQ(d.size(), 4u);
    ASSERT_EQ(g.size(), 4u);
    for (int k = 0; k < 4; ++k) EXPECT_EQ(l[k].mask.matrix(), l_history[k]) << "m_l" << k + 2;
    EXPECT_EQ(d[0].mask.matrix(), d_history[0]) << "m_d2";
    EXPECT_EQ(d[2].mask.matrix(), d_history[1]) << "m_d4";
    EXPECT_EQ(d[3].mask.matrix(), d_history[2]) << "m_d5";
    for (int k : {0, 1, 3}) EXPECT_EQ(g[k].mask.matrix(), gamma_history[k]) << "m_gamma" << k + 2;
    auto q_of = [&](const MaskMatrix& m) {
      auto mask = Mask::Create(flight.model, m);
      EXPECT_TRUE(mask.ok());
      auto q = EvaluateMask(*mask, flight.series, 3);
      EXPECT_TRUE(q.ok());
      return q.ok() ? q->q : 0.0;
    };
    EXPECT_GE(q_of(gamma_history[2]), 0.9 * g[2].quality.q) << "m_gamma4";
    EXPECT_GE(std::max(q_of(d3_seed_555), q_of(d3_seed_1177)), 0.9 * d[1].quality.q) << "m_d3";
    // Thesis m3a (the γ mask the thesis finally used) is amask = the complexity-4 entry.
    // H_r of the optima, thesis 4.4 (seeds 555 / 1177): l .8326/.8230, d .7737/.7796,
    // γ .4404/.4060.
    EXPECT_NEAR(l[3].quality.h_r, 0.83, 0.03);
    EXPECT_NEAR(d[3].quality.h_r, 0.78, 0.03);
    EXPECT_NEAR(g[1].quality.h_r, 0.42, 0.04);
  }
}

TEST(ShakenFlight, RekodeInnerLandmarksMatchTheThesisFromMatrices) {
  for (std::uint64_t seed : kSeeds) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const auto flight =
        Recode(ShakenFlight(seed),
               {{"l", &Record::lift_lbf}, {"d", &Record::drag_lbf}, {"gamma", &Record::flight_path_rad}}, false);
    // Thesis 4.3/4.4 from-matrices (seeds 555, 1177): fl 4.9885e5/5.0110e5 and
    // 4.9891e5/5.0107e5; fd 32936/33073 and 32937/33072; fga ±0.0013 and ±0.0012.
    // DESIGN §3: l ≈ 498.9e3/501.1e3, d ≈ 32937/33074, γ ≈ ±0.00125.
    // The tolerances are the seed-to-seed spread of the plant's stream (the thesis's
    // own two seeds differ by 60 lb, 1 lb and 0.0001 rad in the printed digits).
    EXPECT_NEAR(flight.recodings[0].inner_landmarks()[0], 498.9e3, 100);
    EXPECT_NEAR(flight.recodings[0].inner_landmarks()[1], 501.1e3, 100);
    EXPECT_NEAR(flight.recodings[1].inner_landmarks()[0], 32937, 10);
    EXPECT_NEAR(flight.recodings[1].inner_landmarks()[1], 33074, 10);
    EXPECT_NEAR(flight.recodings[2].inner_landmarks()[0], -0.00125, 0.00025);
    EXPECT_NEAR(flight.recodings[2].inner_landmarks()[1], 0.00125, 0.00025);
  }
}

TEST(ShakenFlight, DeviationSourceModelGivesTheSection53MasksForLiftAndSpeed) {
  for (std::uint64_t seed : kSeeds) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const auto flight =
        Recode(ShakenFlight(seed),
               {{"l", &Record::lift_lbf}, {"v", &Record::airspeed_ft_s}, {"gamma", &Record::flight_path_rad}},
               /*deviations=*/true);
    auto candidates = OmhisCandidates(flight.model, 2);
    ASSERT_TRUE(candidates.ok());
    auto results = SearchOptimalMasks(flight.model, flight.series, *candidates, {.max_complexity = 5});
    ASSERT_TRUE(results.ok()) << results.status().message();
    EXPECT_EQ((*results)[0].optimum.mask.matrix(), kThesisMb4l) << (*results)[0].optimum.mask.ToString();
    ASSERT_TRUE((*results)[1].runner_up.has_value());
    EXPECT_EQ((*results)[1].runner_up->mask.matrix(), kThesisMb4v)
        << "optimum\n"
        << (*results)[1].optimum.mask.ToString() << "\nrunner-up\n"
        << (*results)[1].runner_up->mask.ToString();
    // Thesis 5.3 prints fb4_l inner landmarks -0.1101e4/0.1059e4 and fb4_v -0.7844/0.7376.
    EXPECT_NEAR(flight.recodings[0].inner_landmarks()[0], -1101, 150);
    EXPECT_NEAR(flight.recodings[0].inner_landmarks()[1], 1059, 150);
    EXPECT_NEAR(flight.recodings[1].inner_landmarks()[0], -0.7844, 0.1);
    EXPECT_NEAR(flight.recodings[1].inner_landmarks()[1], 0.7376, 0.1);
  }
}

}  // namespace
}  // namespace augur::reasoning
