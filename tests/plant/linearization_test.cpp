#include "augur/plant/linearization.h"

#include <gtest/gtest.h>

#include "scenarios.h"

namespace augur::plant {
namespace {

using testing::Shipped;

Linearization AtStart() {
  auto flight = Flight::Start(Scenario{});
  EXPECT_TRUE(flight.ok());
  return Linearize(flight->model(), flight->references(), flight->state());
}

Linearization AfterAccident(std::string_view broken) {
  Scenario s;
  s.broken = Shipped(broken);
  auto point = SettleAfterAccident(s);
  EXPECT_TRUE(point.ok()) << point.status().message();
  return Linearize(point->model, point->references, point->state);
}

void ExpectEigenvalues(const Linearization& lin, const std::vector<std::complex<double>>& thesis) {
  ASSERT_EQ(lin.eigenvalues.size(), thesis.size());
  for (std::size_t i = 0; i < thesis.size(); ++i) {
    EXPECT_NEAR(lin.eigenvalues[i].real(), thesis[i].real(), 1e-3) << "eigenvalue " << i;
    EXPECT_NEAR(lin.eigenvalues[i].imag(), thesis[i].imag(), 1e-3) << "eigenvalue " << i;
  }
}

TEST(Linearization, B4JacobianAtStartIsTheThesisAMatrix) {
  // Thesis 4.3, `a = jacobian` with x and h frozen, states (GA, Q, TH, V).
  const double thesis[4][4] = {{-0.6034, 0.0236, 0.6137, 0.0003},
                               {0.5538, -0.7408, -0.8705, 0.0001},
                               {0.0, 1.0, 0.0, 0.0},
                               {-17.1213, 0.0, -15.0787, -0.0059}};
  const Linearization lin = AtStart();
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) EXPECT_NEAR(lin.a(i, j), thesis[i][j], 0.002) << i << "," << j;
}

TEST(Linearization, B4ModesGiveTimeConstantsOf12And2SecondsAndA6SecondSampling) {
  const Linearization lin = AtStart();
  ExpectEigenvalues(lin, {{-0.0850, 0.0056}, {-0.0850, -0.0056}, {-0.5901, 0.8722}, {-0.5901, -0.8722}});  // thesis 4.3
  ASSERT_EQ(lin.time_constants_s.size(), 2u);
  EXPECT_NEAR(lin.time_constants_s[0], 11.7648, 0.02);  // thesis: tau = 11.7648, 1.6948
  EXPECT_NEAR(lin.time_constants_s[1], 1.6948, 0.01);
  ASSERT_TRUE(lin.sampling_interval_s.has_value());
  EXPECT_EQ(*lin.sampling_interval_s, 6.0);  // tsample = round(tau/2)
}

TEST(Linearization, B747SettlesToTheThesisModesAndAnElevenSecondSampling) {
  const Linearization lin = AfterAccident("B747");
  ExpectEigenvalues(lin, {{-0.0461, 0.1596}, {-0.0461, -0.1596}, {-0.4600, 0.6876}, {-0.4600, -0.6876}});  // thesis 5.4
  EXPECT_EQ(lin.sampling_interval_s.value_or(0), 11.0);  // t_s B747 = 11
}

TEST(Linearization, B5SettlesToTheThesisModesAndA19SecondSampling) {
  const Linearization lin = AfterAccident("B5");
  ExpectEigenvalues(lin, {{-0.0262, 0.0696}, {-0.0262, -0.0696}, {-0.5284, 0.9631}, {-0.5284, -0.9631}});  // thesis 5.5
  EXPECT_EQ(lin.sampling_interval_s.value_or(0), 19.0);  // sintb5 = 19
}

TEST(Linearization, B13PhugoidSplitsIntoTwoDecaysAndA16SecondSampling) {
  const Linearization lin = AfterAccident("B13");
  ExpectEigenvalues(lin, {{-0.0322, 0.0}, {-0.0937, 0.0}, {-0.6994, 0.9452}, {-0.6994, -0.9452}});  // thesis 5.5
  ASSERT_EQ(lin.time_constants_s.size(), 3u);
  EXPECT_NEAR(lin.time_constants_s[0], 31.0, 0.5);  // "about 31 seconds"
  // 5.6 says 15 s, but round(31.06 / 2) = 16 and the printed B13 masks need 16 (DESIGN §5).
  EXPECT_EQ(lin.sampling_interval_s.value_or(0), 16.0);
}

TEST(Linearization, B14SettlesToTheThesisModesAndA12SecondSampling) {
  const Linearization lin = AfterAccident("B14");
  ExpectEigenvalues(lin, {{-0.0406, 0.0740}, {-0.0406, -0.0740}, {-0.5109, 0.7413}, {-0.5109, -0.7413}});  // thesis 5.5
  EXPECT_NEAR(lin.time_constants_s[0], 25.0, 0.5);  // "about 25 seconds"
  EXPECT_EQ(lin.sampling_interval_s.value_or(0), 12.0);
}

TEST(Linearization, LiteralListingVariantsMissTheThesisEigenvalues) {
  // Why the presets exist: B5 with the text's S = 6000 is not the thesis's B5.
  const Linearization literal = AfterAccident("B5-literal");
  EXPECT_GT(std::abs(literal.eigenvalues[0].real() - -0.0262), 0.001);
}

TEST(Linearization, SettlingNeedsABrokenModel) {
  auto point = SettleAfterAccident(Scenario{});
  ASSERT_FALSE(point.ok());
  EXPECT_NE(point.status().message().find("broken model"), std::string::npos);
}

}  // namespace
}  // namespace augur::plant
