#include "augur/plant/flight.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "augur/plant/recording.h"
#include "scenarios.h"

namespace augur::plant {
namespace {

using testing::Accident;
using testing::ElevatorStep;
using testing::Fly;
using testing::ShakenFlight;
using testing::ThrustStep;

double Max(const std::vector<Record>& r, double Record::*m) {
  return (*std::max_element(r.begin(), r.end(), [m](auto& a, auto& b) { return a.*m < b.*m; })).*m;
}
double Min(const std::vector<Record>& r, double Record::*m) {
  return (*std::min_element(r.begin(), r.end(), [m](auto& a, auto& b) { return a.*m < b.*m; })).*m;
}

TEST(Trim, DefaultInitialConditionsAreAlreadyTrimmed) {
  auto flight = Flight::Start(Scenario{});
  ASSERT_TRUE(flight.ok());
  const auto& passes = flight->trim().passes;
  ASSERT_EQ(passes.size(), 1u);  // accepted at once: no correction
  EXPECT_TRUE(passes[0].accepted);
  EXPECT_NEAR(passes[0].weighted_error, 1.2e-10, 0.1e-10);  // DESIGN §3: ≈ 1.2e-10 <= ERMX
  EXPECT_EQ(passes[0].flight_path_rad, 0.0);                // GAZ untouched
  EXPECT_EQ(passes[0].pitch_rad, -0.000055);                // THZ untouched
}

TEST(Trim, UntrimmedInitialConditionsAreCorrectedUntilTheErrorIsWithinErmx) {
  Scenario s;
  s.aircraft.initial_flight_path_rad = 0.01;  // climbing at the start: GAD and VD far from 0
  auto flight = Flight::Start(s);
  ASSERT_TRUE(flight.ok()) << flight.status().message();
  const auto& passes = flight->trim().passes;
  ASSERT_GT(passes.size(), 1u);
  EXPECT_GT(passes.front().weighted_error, 0.1);
  EXPECT_LE(passes.back().weighted_error, 0.1);  // ERMX
  // Each correction is the listing's: GAZ += K1·VD, THZ += K2·GAD.
  EXPECT_NEAR(passes[0].flight_path_rad, 0.01 + 0.02 * passes[0].airspeed_rate_ft_s2, 1e-15);
  EXPECT_NEAR(passes[0].pitch_rad, -0.000055 - passes[0].flight_path_rate_rad_s, 1e-15);
}

TEST(Flight, ShakenFlightOf15000SecondsAtCint6Has2501Records) {
  const auto records = Fly(ShakenFlight(555));
  ASSERT_EQ(records.size(), 2501u);  // t = 0, 6, ..., 15000 (DESIGN §3)
  EXPECT_EQ(records.back().t_s, 15000.0);
  EXPECT_EQ(records[1000].t_s, 6000.0);  // instants are k·CINT, no drift
}

TEST(Flight, ShakenFlightLevelsAreUniformOverOneTwoThree) {
  const auto records = Fly(ShakenFlight(555));
  for (double Record::*level : {&Record::pde, &Record::ptr}) {
    double count[3] = {0, 0, 0};
    for (const auto& r : records) {
      ASSERT_TRUE(r.*level == 1.0 || r.*level == 2.0 || r.*level == 3.0) << r.*level;
      count[static_cast<int>(r.*level) - 1] += 1;
    }
    const double expected = static_cast<double>(records.size()) / 3.0;
    double chi2 = 0;
    for (double c : count) chi2 += (c - expected) * (c - expected) / expected;
    EXPECT_LT(chi2, 13.8);  // chi-square, 2 degrees of freedom, p = 0.001
  }
}

TEST(Flight, AnAmplitudeChangeScalesTheLaterPulsesAroundTheSameTrimAndDrawsTheSamePilot) {
  // B4's DDE = 0.001 rad, DTR = 3000 lbf around DEZ, TRZ: the pulses after 6000 s are
  // 1.5 times those sizes, the pulses before and the levels (the same draws) unchanged.
  const Scenario plain = ShakenFlight(555);
  Scenario harder = plain;
  harder.amplitude_changes = {{6000, 1.5}};
  const auto a = Fly(plain), b = Fly(harder);
  ASSERT_EQ(a.size(), b.size());
  const auto level_two = std::find_if(a.begin(), a.end(), [](const Record& r) { return r.pde == 2; });
  ASSERT_NE(level_two, a.end());
  const double dez = level_two->elevator_trim_rad;
  int later_pulses = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(b[i].pde, a[i].pde);
    EXPECT_EQ(b[i].ptr, a[i].ptr);
    const bool changed = b[i].elevator_trim_rad != a[i].elevator_trim_rad;
    if (a[i].t_s < 6000) {
      EXPECT_FALSE(changed) << a[i].t_s;
    }
    if (a[i].pde == 2) {
      EXPECT_NEAR(b[i].elevator_trim_rad, dez, 1e-12);
    }
    if (a[i].t_s > 7000 && a[i].pde != 2) {
      EXPECT_NEAR(b[i].elevator_trim_rad - dez, 1.5 * (a[i].elevator_trim_rad - dez), 1e-12) << a[i].t_s;
      ++later_pulses;
    }
  }
  EXPECT_GT(later_pulses, 100);
  harder.amplitude_changes = {{6000, 1.5}, {5000, 1.0}};
  EXPECT_FALSE(Simulate(harder).ok());
  harder.amplitude_changes = {{6000, 0.0}};
  EXPECT_FALSE(Simulate(harder).ok());
}

TEST(Flight, SameSeedGivesByteIdenticalRecordingsOtherSeedsOtherPulses) {
  const std::string a = FormatCsv(Fly(ShakenFlight(555)));
  const std::string b = FormatCsv(Fly(ShakenFlight(555)));
  EXPECT_EQ(a, b);
  const auto r555 = Fly(ShakenFlight(555)), r556 = Fly(ShakenFlight(556));
  int differing = 0;
  for (std::size_t i = 0; i < r555.size(); ++i) differing += r555[i].pde != r556[i].pde;
  EXPECT_GT(differing, 1000);  // independent levels differ in about 2/3 of the rows
}

TEST(Flight, FirstPulseDrawsFollowTheSplitMix64Stream) {
  // DESIGN §3: per pulse the draws are the TPULSE increment, PDE, PTR, from SEED.
  SplitMix64 stream(555);
  const double tpulse = 6.0 * stream.Uniform(0.9, 1.1);
  const double pde = std::trunc(stream.Uniform(1, 3.9999));
  const double ptr = std::trunc(stream.Uniform(1, 3.9999));
  const auto records = Fly(ShakenFlight(555));
  EXPECT_EQ(records[0].pde, pde);
  EXPECT_EQ(records[0].ptr, ptr);
  EXPECT_NEAR(records[0].elevator_trim_rad, 0.027886 + (pde - 2) * 0.001, 1e-15);
  EXPECT_NEAR(records[0].thrust_trim_lbf, 33005.5 + (ptr - 2) * 3000, 1e-9);
  // The second pulse comes at the first instant at or after TPULSE, with the next draws.
  stream.Uniform(0.9, 1.1);
  const double pde2 = std::trunc(stream.Uniform(1, 3.9999));
  const auto k = static_cast<std::size_t>(std::ceil(tpulse / 6.0));
  EXPECT_EQ(records[k].pde, pde2);
  EXPECT_EQ(records[k - 1].pde, pde);
}

TEST(Flight, SplitMix64MatchesItsReferenceOutput) {
  // Reference values of SplitMix64 seeded with 0 (Vigna's splitmix64.c).
  SplitMix64 stream(0);
  EXPECT_EQ(stream.Next(), 0xE220A8397B1DCDAFULL);
  EXPECT_EQ(stream.Next(), 0x6E789E6AA1B965F4ULL);
  EXPECT_EQ(stream.Next(), 0x06C45D188009454FULL);
}

TEST(Flight, RecordsAlgebraicsBeforeAndReferencesAfterTheDynamicSection) {
  // At t = 10 s the step of DETRIM is made by DYNAMIC: the record shows the new trim
  // reference, but the elevator of the derivative evaluated before it (still trimmed).
  const auto records = Fly(ElevatorStep());
  const Record& at_step = records[100];
  ASSERT_DOUBLE_EQ(at_step.t_s, 10.0);
  EXPECT_NEAR(at_step.elevator_trim_rad, 0.027886 - 0.001, 1e-15);
  EXPECT_NEAR(at_step.elevator_rad, 0.027886, 1e-5);  // the 1e-3 step is not in it yet
  EXPECT_LT(records[101].elevator_rad, 0.0275);       // one instant later the step is felt
}

TEST(Flight, ElevatorStepMakesLiftPeak4349PoundsAboveTrimAt12Point8Seconds) {
  const auto records = Fly(ElevatorStep());  // figure 2.3: -0.001 rad at 10 s
  const auto peak =
      std::max_element(records.begin(), records.end(), [](auto& a, auto& b) { return a.lift_lbf < b.lift_lbf; });
  EXPECT_NEAR(peak->lift_lbf - records[0].lift_lbf, 4349, 5);
  EXPECT_NEAR(peak->t_s, 12.8, 0.15);
}

TEST(Flight, ThrustStepOf3000PoundsEndsClimbingAt0Point0061Radians) {
  const auto records = Fly(ThrustStep());  // figure 2.4: +3000 lb at 10 s
  EXPECT_NEAR(records.back().flight_path_rad, 0.0061, 0.0002);
}

TEST(Flight, HarmonicFlightStaysWithinTheThesisRanges) {
  Scenario s;  // DESIGN §3: INPT=3, TMX=15600, CINT=6, WDE=0.1, WTR=0.05
  s.settings.driving_function = 3;
  s.settings.duration_s = 15600.0;
  s.settings.communication_interval_s = 6.0;
  const auto r = Fly(s);
  EXPECT_NEAR(Min(r, &Record::lift_lbf), 4.9685e5, 0.0005e5);
  EXPECT_NEAR(Max(r, &Record::lift_lbf), 5.0349e5, 0.0005e5);
  EXPECT_NEAR(Min(r, &Record::drag_lbf), 32838, 1);
  EXPECT_NEAR(Max(r, &Record::drag_lbf), 33298, 1);
  EXPECT_NEAR(Min(r, &Record::flight_path_rad), -0.0052, 0.00005);
  EXPECT_NEAR(Max(r, &Record::flight_path_rad), 0.0087, 0.00005);
}

TEST(Flight, B747AccidentHalvesTheSpeedAndSettlesInAbout100Seconds) {
  const auto r = Fly(Accident("B747", 1000, 3000, 1));
  const Record& before = r[999];
  const Record& after = r.back();
  EXPECT_NEAR(after.airspeed_ft_s / 500.0, 0.49, 0.005);  // thesis 5.4, DESIGN §3
  EXPECT_NEAR(after.thrust_lbf / 33006.0, 0.69, 0.005);
  EXPECT_NEAR(after.flight_path_rad, -0.058, 0.001);
  EXPECT_NEAR(after.drag_lbf / before.drag_lbf, 1.68, 0.01);
  EXPECT_NEAR(after.elevator_trim_rad, -0.0366, 1e-12);  // the new DEZ
  // Settled after about 100 s: large transients first, within 2% afterwards.
  double late = 0, early = 0;
  for (const auto& x : r) {
    const double deviation = std::abs(x.airspeed_ft_s / after.airspeed_ft_s - 1.0);
    if (x.t_s >= 1100) late = std::max(late, deviation);
    if (x.t_s >= 1040 && x.t_s <= 1060) early = std::max(early, deviation);
  }
  EXPECT_LT(late, 0.02);
  EXPECT_GT(early, 0.05);
}

TEST(Flight, AccidentAtTbreakFirstShowsAtTheNextInstant) {
  // DESIGN §5: TBREAK = 6000 s at CINT = 6 s: the record at 6000 is still B4's flight,
  // the one at 6006 is the first of the broken aircraft.
  Scenario normal;
  normal.settings.duration_s = 6012.0;
  Scenario broken = Accident("B747", 6000, 6012, 6);
  const auto a = Fly(normal), b = Fly(broken);
  ASSERT_EQ(a.size(), 1003u);
  EXPECT_EQ(a[1000].lift_lbf, b[1000].lift_lbf);
  EXPECT_NE(a[1001].lift_lbf, b[1001].lift_lbf);
}

TEST(Flight, Rk4ErrorFallsSixteenfoldWhenTheStepHalves) {
  const auto final_pitch = [](double h_max) {
    Scenario s = ElevatorStep();
    s.settings.communication_interval_s = 2.0;
    s.settings.duration_s = 40.0;
    s.h_max_s = h_max;
    return Fly(s).back().pitch_rate_rad_s;
  };
  const double exact = final_pitch(0.01);
  const double e1 = std::abs(final_pitch(0.4) - exact);
  const double e2 = std::abs(final_pitch(0.2) - exact);
  const double e3 = std::abs(final_pitch(0.1) - exact);
  EXPECT_NEAR(e1 / e2, 16.0, 3.0);  // fourth order: 2^4
  EXPECT_NEAR(e2 / e3, 16.0, 3.0);
}

TEST(Flight, StepIsCintOverTheCeilingOfCintOverHmax) {
  // h = CINT / ceil(CINT / h_max): h_max = 0.4 and 0.42 both give 15 steps of 0.4 s
  // per 6 s interval, h_max = 0.3 gives 20 steps of 0.3 s.
  const auto fly = [](double h_max) {
    Scenario s = ShakenFlight(7);
    s.settings.duration_s = 600;
    s.h_max_s = h_max;
    return FormatCsv(Fly(s));
  };
  EXPECT_EQ(fly(0.4), fly(0.42));
  EXPECT_NE(fly(0.4), fly(0.3));
}

TEST(Flight, DivergenceIsAnErrorNotARecordingOfNaN) {
  Scenario s = ElevatorStep();
  s.aircraft.cm_alpha_per_rad = +5.0;  // statically unstable airframe
  s.aircraft.pitch_gain = 0.0;
  s.settings.communication_interval_s = 1.0;
  s.settings.duration_s = 20000.0;
  auto records = Simulate(s);
  ASSERT_FALSE(records.ok());
  EXPECT_NE(records.status().message().find("diverged"), std::string::npos);
}

TEST(Scenario, RejectsWhatCannotBeFlown) {
  const auto message = [](const Scenario& s) { return s.Validate().message(); };
  Scenario s;
  s.settings.communication_interval_s = 0.0;
  EXPECT_NE(message(s).find("CINT"), std::string::npos);
  s = Scenario{};
  s.settings.duration_s = -1.0;
  EXPECT_NE(message(s).find("TMX"), std::string::npos);
  s = Scenario{};
  s.settings.driving_function = 5.0;
  EXPECT_NE(message(s).find("INPT"), std::string::npos);
  s = Scenario{};
  s.settings.seed = 1.5;
  EXPECT_NE(message(s).find("SEED"), std::string::npos);
  s = Scenario{};
  s.aircraft.wing_area_ft2 = std::nan("");
  EXPECT_NE(message(s).find("S must be a finite number"), std::string::npos);
  s = Scenario{};
  s.h_max_s = 0.0;
  EXPECT_NE(message(s).find("h_max"), std::string::npos);
  s = Scenario{};
  s.h_max_s = 1e-12;  // 6e12 steps per interval would overflow the step count
  EXPECT_NE(message(s).find("RK4 steps per interval"), std::string::npos);
  s = Scenario{};
  s.settings.duration_s = 1e13;
  s.settings.communication_interval_s = 1;
  EXPECT_NE(message(s).find("instants"), std::string::npos);
  s = Scenario{};
  s.settings.normal_pulse_interval_s = 0;
  EXPECT_NE(message(s).find("DELTA must be positive"), std::string::npos);
  s = Scenario{};
  s.settings.pulse_spread_low = 1.2;  // above DELTA2 = 1.1
  EXPECT_NE(message(s).find("DELTA1 <= DELTA2"), std::string::npos);
  s = Scenario{};
  s.aircraft.pulse_interval_s = -6;
  EXPECT_NE(message(s).find("SINT must be positive"), std::string::npos);
  s = Scenario{};
  s.settings.accident_time_s = 100.0;  // without a broken model there is no accident
  EXPECT_TRUE(s.Validate().ok());
}

}  // namespace
}  // namespace augur::plant
