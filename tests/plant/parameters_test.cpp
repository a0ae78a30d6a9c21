#include "augur/plant/parameters.h"

#include <gtest/gtest.h>

#include <cmath>

#include "augur/number_text.h"
#include "augur/plant/aircraft_catalog.h"

namespace augur::plant {
namespace {

TEST(Parameters, EveryListingConstantIsReachableByItsName) {
  AircraftParameters set;
  ASSERT_TRUE(SetAircraftParameter(set, "CLAL", 4.5).ok());
  EXPECT_EQ(set.cl_alpha_per_rad, 4.5);
  FlightSettings settings;
  ASSERT_TRUE(SetFlightSetting(settings, "DDE1", -0.002).ok());
  EXPECT_EQ(settings.elevator_step1_rad, -0.002);
  // Counted in the appendix listing: 33 constants of the aircraft (MASS aside) and 34
  // of run control, trim and the driving functions.
  EXPECT_EQ(AircraftSpecs().size(), 33u);
  EXPECT_EQ(FlightSpecs().size(), 34u);
}

TEST(Parameters, BrokenSetNamesOfTheListingResolveToTheirBaseNames) {
  auto snew = ResolveParameterName("SNEW");
  ASSERT_TRUE(snew.ok());
  EXPECT_EQ(snew->kind, ParameterKind::kBrokenAircraft);
  EXPECT_EQ(snew->name, "S");
  EXPECT_EQ(ResolveParameterName("CLALNW")->name, "CLAL");
  EXPECT_EQ(ResolveParameterName("TMX")->kind, ParameterKind::kFlight);
  EXPECT_EQ(ResolveParameterName("MASS")->kind, ParameterKind::kAircraft);
  auto unknown = ResolveParameterName("CLAX");
  ASSERT_FALSE(unknown.ok());
  EXPECT_NE(unknown.status().message().find("CLAX"), std::string::npos);
}

TEST(Parameters, MassFollowsTheWeightUnlessPinned) {
  AircraftParameters set;
  EXPECT_DOUBLE_EQ(set.mass_slug(), 500000.0 / 32.2);
  set.weight_lbf = 564000.0;
  EXPECT_DOUBLE_EQ(set.mass_slug(), 564000.0 / 32.2);
  ASSERT_TRUE(SetAircraftParameter(set, "MASS", 15000.0).ok());
  EXPECT_EQ(set.mass_slug(), 15000.0);
}

TEST(Parameters, NumbersMustBeWholeAndFinite) {
  EXPECT_EQ(*ParseNumber("  -0.001 "), -0.001);
  EXPECT_EQ(*ParseNumber("+3e3"), 3000.0);
  for (const char* bad : {"", "nan", "inf", "-inf", "1.2x", "0x10", "1,5", "--1", "+-4", "++4", "+"}) {
    auto value = ParseNumber(bad);
    EXPECT_FALSE(value.ok()) << bad;
  }
  AircraftParameters set;
  EXPECT_FALSE(SetAircraftParameter(set, "S", std::nan("")).ok());
}

TEST(Parameters, AssignmentsNameTheirConstant) {
  auto a = ParseAssignment("KTH = 0.2");
  ASSERT_TRUE(a.ok());
  EXPECT_EQ(a->name, "KTH");
  EXPECT_EQ(a->value, 0.2);
  auto bad = ParseAssignment("KTH=abc");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.status().message().find("KTH"), std::string::npos);
  EXPECT_FALSE(ParseAssignment("KTH").ok());
  EXPECT_FALSE(ParseAssignment("=1").ok());
}

TEST(AircraftCatalog, ShipsTheThesisConditionsAndTheirLiteralVariants) {
  const auto names = ShippedAircraftNames();
  for (const char* name :
       {"B4", "B747", "B5", "B13", "B14", "B747-literal", "B5-literal", "B13-literal", "B14-literal", "B747-fitted"})
    EXPECT_NE(std::find(names.begin(), names.end(), name), names.end()) << name;
}

TEST(AircraftCatalog, B4FileIsTheListing) {
  auto b4 = LoadAircraft("B4");
  ASSERT_TRUE(b4.ok()) << b4.status().message();
  const AircraftParameters listing;
  for (const auto& spec : AircraftSpecs()) EXPECT_EQ((*b4).*(spec.member), listing.*(spec.member)) << spec.name;
  EXPECT_FALSE(b4->mass_override_slug.has_value());
}

TEST(AircraftCatalog, PresetsCarryTheChangesThatReproduceTheThesis) {
  auto b5 = *LoadAircraft("B5");
  EXPECT_EQ(b5.cl_alpha_per_rad, 4.0);  // thesis 5.5
  EXPECT_EQ(b5.pitch_gain, 0.12);
  EXPECT_EQ(b5.wing_area_ft2, 5000.0);  // the listing's SNEW
  EXPECT_EQ(LoadAircraft("b5-literal")->wing_area_ft2, 6000.0);
  auto b747 = *LoadAircraft("B747");
  EXPECT_NEAR(b747.air_density_slug_ft3 * b747.wing_area_ft2, 12.65, 1e-9);  // DESIGN §3
  EXPECT_DOUBLE_EQ(b747.mass_slug(), 564000.0 / 32.2);
  auto literal = *LoadAircraft("B747-literal");
  EXPECT_EQ(literal.air_density_slug_ft3, 0.0012);
  EXPECT_DOUBLE_EQ(literal.mass_slug(), 500000.0 / 32.2);
}

TEST(AircraftCatalog, UnknownNamesListWhatIsShipped) {
  auto set = LoadAircraft("B999");
  ASSERT_FALSE(set.ok());
  EXPECT_NE(set.status().message().find("B999"), std::string::npos);
  EXPECT_NE(set.status().message().find("B747"), std::string::npos);
  EXPECT_EQ(LoadAircraft("/nonexistent/file.params").status().code(), ErrorCode::kNotFound);
}

TEST(AircraftCatalog, MalformedFilesNameTheLine) {
  const auto error = [](std::string_view text) { return ParseAircraft(text, "my.params").status().message(); };
  EXPECT_EQ(error("S = 5000\nCLAX = 1\n"), "my.params:2: unknown listing constant 'CLAX'");
  EXPECT_EQ(error("# comment\nS = five\n"), "my.params:2: S: 'five' is not a number");
  EXPECT_EQ(error("S = 1\nS = 2\n"), "my.params:2: S is given twice");
  EXPECT_NE(error("TMX = 1\n").find("flight setting"), std::string::npos);
  EXPECT_NE(error("SNEW = 1\n").find("write S"), std::string::npos);
  EXPECT_NE(error("S = nan\n").find("my.params:1"), std::string::npos);
  EXPECT_NE(error("S = -1\n").find("S must be positive"), std::string::npos);
  EXPECT_NE(error("just words\n").find("my.params:1"), std::string::npos);
}

TEST(AircraftCatalog, FormattedSetsParseBackToTheSameValues) {
  AircraftParameters set = *LoadAircraft("B747-literal");
  set.cl_alpha_per_rad = 1.0 / 3.0;
  auto back = ParseAircraft(FormatAircraft(set, "test"), "formatted");
  ASSERT_TRUE(back.ok()) << back.status().message();
  for (const auto& spec : AircraftSpecs()) EXPECT_EQ((*back).*(spec.member), set.*(spec.member));
  EXPECT_EQ(back->mass_override_slug, set.mass_override_slug);
}

}  // namespace
}  // namespace augur::plant
