// The sensor model: the shipped profiles' figures come out of the readings as the
// statistics of their draws (a sample standard deviation of n draws is within
// ~sigma/sqrt(2n) of sigma, a mean within sigma/sqrt(n) of the bias), and bad profile
// files are refused naming the file and line.
#include "augur/plant/sensors.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "scenarios.h"

namespace augur::plant {
namespace {

using testing::Fly;
using testing::ShakenFlight;

SensorProfile Shipped(std::string_view name) {
  auto profile = LoadSensors(name);
  EXPECT_TRUE(profile.ok()) << profile.status().message();
  return profile.ok() ? *profile : SensorProfile{};
}

struct Residuals {
  double mean = 0.0, deviation = 0.0;
};

// The readings minus the truth of one channel, where both have the sample.
Residuals ResidualsOf(const std::vector<Record>& truth, const std::vector<Record>& readings, double Record::*channel) {
  std::vector<double> r;
  std::size_t k = 0;
  for (const auto& reading : readings) {
    while (k < truth.size() && std::abs(truth[k].t_s - reading.t_s) > 0.05) ++k;
    if (k == truth.size()) break;
    r.push_back(reading.*channel - truth[k].*channel);
  }
  Residuals out;
  for (double x : r) out.mean += x / static_cast<double>(r.size());
  for (double x : r) out.deviation += (x - out.mean) * (x - out.mean) / static_cast<double>(r.size() - 1);
  out.deviation = std::sqrt(out.deviation);
  return out;
}

// A 4,000-sample shaken flight at CINT 1 s.
std::vector<Record> LongFlight(double seed) {
  Scenario s = ShakenFlight(seed);
  s.settings.duration_s = 3999.0;
  s.settings.communication_interval_s = 1.0;
  return Fly(s);
}

TEST(Sensors, TheExactProfileReadsThePlantUnchanged) {
  const auto truth = LongFlight(555);
  const auto readings = Measure(Shipped("exact"), 555, truth);
  ASSERT_EQ(readings.size(), truth.size());
  for (std::size_t i = 0; i < truth.size(); ++i) {
    EXPECT_EQ(readings[i].t_s, truth[i].t_s);
    EXPECT_EQ(readings[i].lift_lbf, truth[i].lift_lbf);
    EXPECT_EQ(readings[i].alpha_rad, truth[i].alpha_rad);
  }
  EXPECT_TRUE(Shipped("exact").exact());
}

TEST(Sensors, TypicalNoiseHasTheProfilesStandardDeviationsAndLeavesTrimsAndLevelsExact) {
  const auto truth = LongFlight(9001);
  const auto readings = Measure(Shipped("typical"), 9001, truth);
  ASSERT_EQ(readings.size(), truth.size());  // no dropouts
  // n = 4000: the sample deviation's own deviation is sigma/sqrt(8000) ~ 1.1 %; 5 % is 4.5 of it.
  const struct {
    double Record::*channel;
    double sigma;
  } expected[] = {{&Record::lift_lbf, 1000},          {&Record::drag_lbf, 150},     {&Record::airspeed_ft_s, 0.8},
                  {&Record::flight_path_rad, 0.0009}, {&Record::pitch_rad, 0.0005}, {&Record::pitch_rate_rad_s, 0.0005},
                  {&Record::alpha_rad, 0.0017},       {&Record::altitude_ft, 3},    {&Record::elevator_rad, 0.0005},
                  {&Record::thrust_lbf, 165}};
  for (const auto& e : expected) {
    const Residuals r = ResidualsOf(truth, readings, e.channel);
    EXPECT_NEAR(r.deviation, e.sigma, 0.05 * e.sigma);
    EXPECT_NEAR(r.mean, 0.0, 4 * e.sigma / std::sqrt(4000.0));  // no bias
  }
  for (std::size_t i = 0; i < truth.size(); ++i) {
    EXPECT_EQ(readings[i].t_s, truth[i].t_s);  // no jitter
    EXPECT_EQ(readings[i].elevator_trim_rad, truth[i].elevator_trim_rad);
    EXPECT_EQ(readings[i].thrust_trim_lbf, truth[i].thrust_trim_lbf);
    EXPECT_EQ(readings[i].pde, truth[i].pde);
    EXPECT_EQ(readings[i].ptr, truth[i].ptr);
  }
}

TEST(Sensors, TheSameSeedGivesTheSameReadingsAndTheSensorsDrawNothingFromThePilot) {
  const auto truth = LongFlight(31);
  const auto a = Measure(Shipped("poor"), 31, truth);
  const auto b = Measure(Shipped("poor"), 31, truth);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i].lift_lbf, b[i].lift_lbf);
  const auto other = Measure(Shipped("poor"), 32, truth);
  EXPECT_NE(ResidualsOf(truth, a, &Record::lift_lbf).mean, ResidualsOf(truth, other, &Record::lift_lbf).mean);
  // The pilot's inputs of a seed are those of the flight, whatever is measured after.
  const auto again = LongFlight(31);
  for (std::size_t i = 0; i < truth.size(); ++i) EXPECT_EQ(again[i].pde, truth[i].pde);
}

TEST(Sensors, PoorSensorsHaveAFlightBiasWithinOneTypicalSigmaDropoutsAndJitter) {
  const auto truth = LongFlight(4242);
  const auto readings = Measure(Shipped("poor"), 4242, truth);
  // 0.5 % of 4000: 20 expected, Poisson-like deviation ~4.5; 5..40 is beyond 3 of it.
  const auto lost = static_cast<double>(truth.size() - readings.size());
  EXPECT_GE(lost, 5);
  EXPECT_LE(lost, 40);
  const Residuals lift = ResidualsOf(truth, readings, &Record::lift_lbf);
  EXPECT_LE(std::abs(lift.mean), 1000 + 4 * 2000 / std::sqrt(3900.0));
  EXPECT_NEAR(lift.deviation, 2000, 0.05 * 2000);
  // Jitter uniform in +-20 ms: every stamp within it, their deviation 20/sqrt(3) ms.
  std::vector<double> offsets;
  for (const auto& r : readings) offsets.push_back(r.t_s - std::round(r.t_s));
  double sum2 = 0.0;
  for (double o : offsets) {
    EXPECT_LE(std::abs(o), 0.02);
    sum2 += o * o;
  }
  EXPECT_NEAR(std::sqrt(sum2 / static_cast<double>(offsets.size())), 0.02 / std::sqrt(3.0), 0.001);
}

TEST(Sensors, AQuantisedChannelReadsWholeStepsAndStaysWithinHalfAStepOfTheTruth) {
  auto profile = ParseSensors("alpha_rad.step = 0.001\n", "steps.sensors");
  ASSERT_TRUE(profile.ok()) << profile.status().message();
  const auto truth = LongFlight(7);
  const auto readings = Measure(*profile, 7, truth);
  for (std::size_t i = 0; i < truth.size(); ++i) {
    EXPECT_NEAR(readings[i].alpha_rad / 0.001, std::round(readings[i].alpha_rad / 0.001), 1e-9);
    EXPECT_LE(std::abs(readings[i].alpha_rad - truth[i].alpha_rad), 0.0005 + 1e-12);
    EXPECT_EQ(readings[i].lift_lbf, truth[i].lift_lbf);
  }
}

TEST(Sensors, ABadProfileIsRefusedNamingTheFileLineAndWhatIsWrong) {
  const auto error = [](std::string_view text) {
    auto profile = ParseSensors(text, "mine.sensors");
    return profile.ok() ? std::string("accepted") : profile.status().message();
  };
  EXPECT_EQ(error("# a comment\nlift.sigma = 3\n"),
            "mine.sensors:2: unknown channel 'lift' (augur-plant sensors lists them)");
  EXPECT_EQ(error("pde.sigma = 1\n"), "mine.sensors:1: pde is the pilot's level, which no sensor measures");
  EXPECT_EQ(error("lift_lbf.sigma = -1\n"), "mine.sensors:1: lift_lbf.sigma must be >= 0");
  EXPECT_EQ(error("lift_lbf.noise = 1\n"), "mine.sensors:1: unknown setting 'noise' of lift_lbf (sigma, bias, step)");
  EXPECT_EQ(error("dropout = 1\n"), "mine.sensors:1: dropout must be below 1 (a probability per sample)");
  EXPECT_EQ(error("jitter_s = 0.1\njitter_s = 0.2\n"), "mine.sensors:2: jitter_s is given twice");
  EXPECT_EQ(error("bias = 2\n"),
            "mine.sensors:1: unknown setting 'bias' (CHANNEL.sigma, CHANNEL.bias, CHANNEL.step, dropout, jitter_s)");
  auto unknown = LoadSensors("noisy");
  ASSERT_FALSE(unknown.ok());
  EXPECT_EQ(unknown.status().message(),
            "unknown sensor profile 'noisy' (shipped: exact, poor, typical; or give a .sensors file)");
}

TEST(Sensors, AProfileFileIsReadFromItsPath) {
  const auto path =
      std::filesystem::temp_directory_path() / ("augur-sensors-" + std::to_string(::getpid()) + ".sensors");
  std::ofstream(path) << "lift_lbf.sigma = 10\ndropout = 0.25\n";
  auto profile = LoadSensors(path.string());
  std::filesystem::remove(path);
  ASSERT_TRUE(profile.ok()) << profile.status().message();
  std::size_t lift = 0;
  while (kTelemetryChannels[lift].name != "lift_lbf") ++lift;
  EXPECT_EQ(profile->channels[lift].sigma, 10.0);
  EXPECT_EQ(profile->dropout_probability, 0.25);
  EXPECT_FALSE(profile->exact());
}

}  // namespace
}  // namespace augur::plant
