// The monitor's state machine over sample streams: the thesis's B4/B747 flight, and
// hand-made bad samples.
#include "augur/service/aircraft_monitor.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <chrono>
#include <cstdio>

#include "plant_flights.h"

namespace augur::service {
namespace {

using testing::Fly;
using testing::LearnedLibrary;

std::shared_ptr<const library::LibrarySnapshot> Library() {
  return std::make_shared<const library::LibrarySnapshot>(LearnedLibrary());
}

// Thesis 5.6: B4 in normal flight (INPT=4, CINT=1 s) broken into B747 at 6000 s.
std::vector<TelemetrySample> DetectionFlight(double duration_s) {
  plant::Scenario s;
  s.broken = *plant::LoadAircraft("B747");
  s.settings.driving_function = 4;
  s.settings.communication_interval_s = 1;
  s.settings.accident_time_s = 6000;
  s.settings.duration_s = duration_s;
  return Fly(s);
}

struct MonitorRun {
  std::vector<MonitorEvent> events;
  std::vector<MonitorState> states;  // every state entered, in order
};

MonitorRun Feed(AircraftMonitor& monitor, const std::vector<TelemetrySample>& samples) {
  MonitorRun run;
  for (const auto& sample : samples) {
    auto events = monitor.Observe(sample);
    EXPECT_TRUE(events.ok()) << events.status().message();
    if (!events.ok()) break;
    for (auto& e : *events) {
      if (e.kind == MonitorEvent::Kind::kStateChanged) run.states.push_back(e.state);
      run.events.push_back(std::move(e));
    }
  }
  return run;
}

MonitorConfig ThesisMode() {
  MonitorConfig config;
  config.detector.mode = DecisionMode::kThesis;
  return config;
}

TEST(AircraftMonitor, DetectsStabilisesCollectsAndConsultsOnTheThesisFlight) {
  auto monitor = *AircraftMonitor::Create(0, Library(), ThesisMode());
  const MonitorRun run = Feed(monitor, DetectionFlight(10800));
  ASSERT_GE(run.states.size(), 5u);
  EXPECT_EQ(run.states[0], MonitorState::kNominal);  // after 990 rows of 6 s
  EXPECT_EQ(run.events[0].time_s, 5934);
  // The first alarm after the accident is on the first row after it (thesis mode may
  // raise false alarms before; each is waited out like an accident).
  const auto alarm = std::find_if(run.events.begin(), run.events.end(), [](const MonitorEvent& e) {
    return e.kind == MonitorEvent::Kind::kAlarm && e.time_s > 6000;
  });
  ASSERT_NE(alarm, run.events.end());
  EXPECT_EQ(alarm->time_s, 6006);
  ASSERT_TRUE(alarm->alarm.has_value());
  EXPECT_EQ(alarm->alarm->errors.size(), 3u);  // l, v, γ: the thesis's forecast errors
  // 600 s of stabilisation, then 19 s · 210 of data for the slowest model (B5).
  const auto hypotheses = std::find_if(run.events.begin(), run.events.end(), [](const MonitorEvent& e) {
    return e.kind == MonitorEvent::Kind::kHypotheses;
  });
  ASSERT_NE(hypotheses, run.events.end());
  EXPECT_NEAR(hypotheses->time_s, 6006 + 600 + 19 * 210, 1.0);
  EXPECT_EQ(hypotheses->hypotheses->ranked.size(), 5u);
  const MonitorState after = run.states.back();
  EXPECT_TRUE(after == MonitorState::kNominal || after == MonitorState::kWarmingUp ||
              after == MonitorState::kUnrecognised)
      << MonitorStateName(after);
  if (hypotheses->hypotheses->recognised) {
    EXPECT_EQ(monitor.current_model(), *hypotheses->hypotheses->recognised);
  }
}

TEST(AircraftMonitor, AugurModeWatchesAfterAShortWarmupAndAlarmsOnTheFirstRowAfterTheAccident) {
  auto monitor = *AircraftMonitor::Create(0, Library(), MonitorConfig{});  // Augur mode by default
  const MonitorRun run = Feed(monitor, DetectionFlight(6100));
  ASSERT_FALSE(run.events.empty());
  EXPECT_EQ(run.events[0].state, MonitorState::kNominal);
  EXPECT_EQ(run.events[0].time_s, 1194);  // 200 rows of 6 s
  const auto alarms = std::count_if(run.events.begin(), run.events.end(),
                                    [](const MonitorEvent& e) { return e.kind == MonitorEvent::Kind::kAlarm; });
  EXPECT_EQ(alarms, 1);  // no false alarm in 80 min of normal flight
  const auto alarm = std::find_if(run.events.begin(), run.events.end(),
                                  [](const MonitorEvent& e) { return e.kind == MonitorEvent::Kind::kAlarm; });
  EXPECT_EQ(alarm->time_s, 6006);
  EXPECT_EQ(alarm->alarm->surprise_bits.size(), 3u);
  EXPECT_GE(alarm->alarm->evidence, 20.0);  // the CUSUM crossed its threshold
}

TEST(AircraftMonitor, BadSamplesAreRejectedCountedAndChangeNothing) {
  auto monitor = *AircraftMonitor::Create(7, Library(), MonitorConfig{});
  TelemetrySample good;
  good.aircraft_id = 7;
  good.time_s = 10;
  good.airspeed_ft_s = 500;
  ASSERT_TRUE(monitor.Observe(good).ok());
  const MonitorState before = monitor.state();

  TelemetrySample nan = good;
  nan.time_s = 11;
  nan.lift_lbf = std::nan("");
  auto events = monitor.Observe(nan);
  ASSERT_TRUE(events.ok());
  ASSERT_EQ(events->size(), 1u);
  EXPECT_EQ(events->front().kind, MonitorEvent::Kind::kSampleRejected);
  EXPECT_EQ(events->front().detail, "lift_lbf is not finite");
  EXPECT_EQ(monitor.rejected(RejectCause::kNonFinite), 1);

  TelemetrySample back = good;
  back.time_s = 9;
  TelemetrySample repeat = good;
  TelemetrySample other = good;
  other.time_s = 12;
  other.aircraft_id = 8;
  for (const auto& s : {back, repeat}) ASSERT_TRUE(monitor.Observe(s).ok());
  ASSERT_TRUE(monitor.Observe(other).ok());
  EXPECT_EQ(monitor.rejected(RejectCause::kNotIncreasing), 2);
  EXPECT_EQ(monitor.rejected(RejectCause::kWrongAircraft), 1);
  EXPECT_EQ(monitor.samples_seen(), 1);
  EXPECT_EQ(monitor.state(), before);
  EXPECT_EQ(monitor.last_sample_time_s(), 10.0);
}

TEST(AircraftMonitor, JitteredAndGappedTelemetryIsReadOnTheModelsGrid) {
  auto samples = DetectionFlight(6100);
  for (std::size_t i = 0; i < samples.size(); ++i)
    samples[i].time_s += 0.3 * std::sin(static_cast<double>(i));  // ±0.3 s of jitter
  // A dead feed for a minute well before the accident.
  samples.erase(samples.begin() + 5000, samples.begin() + 5060);
  auto monitor = *AircraftMonitor::Create(0, Library(), ThesisMode());
  const MonitorRun run = Feed(monitor, samples);
  const auto alarm = std::find_if(run.events.begin(), run.events.end(), [](const MonitorEvent& e) {
    return e.kind == MonitorEvent::Kind::kAlarm && e.time_s > 6000;
  });
  ASSERT_NE(alarm, run.events.end());
  EXPECT_EQ(alarm->time_s, 6006);
}

TEST(AircraftMonitor, ConfigurationAndLibraryAreChecked) {
  MonitorConfig config;
  config.scoring.stabilisation_s = -1;
  EXPECT_FALSE(AircraftMonitor::Create(0, Library(), config).ok());
  config = MonitorConfig{};
  config.initial_model = "B99";
  auto monitor = AircraftMonitor::Create(0, Library(), config);
  ASSERT_FALSE(monitor.ok());
  EXPECT_NE(monitor.status().message().find("'B99'"), std::string::npos);
}


TEST(AircraftMonitorExplore, Print) {
  using clk = std::chrono::steady_clock;
  auto t0 = clk::now();
  auto f = DetectionFlight(10800);
  auto t1 = clk::now();
  auto monitor = *AircraftMonitor::Create(0, Library(), ThesisMode());
  double worst = 0, worst_t = 0; double total = 0;
  for (const auto& s : f) {
    auto a = clk::now();
    auto ev = monitor.Observe(s);
    double d = std::chrono::duration<double>(clk::now() - a).count();
    total += d;
    if (d > worst) worst = d, worst_t = s.time_s;
    for (auto& e : *ev) std::printf("%g kind %d state %s %s\n", e.time_s, (int)e.kind, MonitorStateName(e.state), e.detail.c_str());
  }
  std::printf("flight %g s; monitor total %g s, worst %g s at %g\n", std::chrono::duration<double>(t1 - t0).count(), total, worst, worst_t);
}

}  // namespace
}  // namespace augur::service
