// The monitor's state machine (aircraft_monitor.h) over sample streams: every
// transition of both modes, jitter, gaps and bad samples. The streams are the plant's
// B4 in normal flight (INPT=4, CINT=1 s, seed 555), its accidents, and hand-made
// changes to them; every expected time is computed by hand from the configuration, the
// models' sampling intervals (B4 6 s, B747 11 s, B5 19 s, B13 16 s, B14 12 s) and the
// grid anchored at t = 0 (grid_resampler.h): a row at k·interval is emitted by the first
// sample at or after it, so with samples on whole seconds a row's time is the time of
// the sample that completes it.
#include "augur/service/aircraft_monitor.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <ostream>
#include <random>
#include <set>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "plant_flights.h"

// Names in gtest's messages, beside each enum (the wire's are augur/wire_names.h's).
namespace augur::wire_names {
[[maybe_unused]] static void PrintTo(MonitorState state, std::ostream* os) { *os << Words(state); }
[[maybe_unused]] static void PrintTo(Verdict verdict, std::ostream* os) { *os << Words(verdict); }
}  // namespace augur::wire_names

namespace augur::service {

[[maybe_unused]] static void PrintTo(RejectCause cause, std::ostream* os) { *os << RejectCauseName(cause); }

namespace {

using testing::Flight;
using testing::Fly;
using testing::LearnedLibrary;
using testing::LearnLibrary;
using testing::OnlyB4;
using Kind = MonitorEvent::Kind;
using Snapshot = std::shared_ptr<const library::LibrarySnapshot>;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// ---- Libraries -------------------------------------------------------------------

// The thesis's five models, learned from the plant once per test program.
Snapshot Library() {
  static const Snapshot library = std::make_shared<const library::LibrarySnapshot>(LearnedLibrary());
  return library;
}

double IntervalOf(const library::LibrarySnapshot& library, const std::string& model) {
  for (const auto& m : library.models)
    if (m.stored.name() == model) return m.model.sampling_interval_s();
  ADD_FAILURE() << "no model " << model;
  return 0;
}

// ---- Streams ----------------------------------------------------------------------

const std::vector<TelemetrySample>& NormalFlight(double duration_s) { return Flight("", 0, duration_s); }
// Thesis 5.6: broken at 6000 s.
const std::vector<TelemetrySample>& Accident(const std::string& broken, double duration_s) {
  return Flight(broken, 6000, duration_s);
}

// The samples with from_s <= t < to_s.
std::vector<TelemetrySample> Between(const std::vector<TelemetrySample>& samples, double from_s, double to_s = kInf) {
  std::vector<TelemetrySample> out;
  for (const auto& s : samples)
    if (s.time_s >= from_s && s.time_s < to_s) out.push_back(s);
  return out;
}

// A dead feed: the samples with from_s < t < to_s are lost.
std::vector<TelemetrySample> WithGap(std::vector<TelemetrySample> samples, double from_s, double to_s) {
  std::erase_if(samples, [&](const TelemetrySample& s) { return s.time_s > from_s && s.time_s < to_s; });
  return samples;
}

// A hand-made step from from_s on (up to to_s) in the three outputs the models read
// (l, v, γ), far beyond the outer limits of every model's recoding (B4: about ±11,000
// lbf, ±7 ft/s, ±0.012 rad): every output saturates.
std::vector<TelemetrySample> WithSaturatingStep(std::vector<TelemetrySample> samples, double from_s,
                                                double to_s = kInf) {
  for (auto& s : samples)
    if (s.time_s >= from_s && s.time_s < to_s) {
      s.lift_lbf += 60000;
      s.airspeed_ft_s += 40;
      s.flight_path_rad += 0.06;
    }
  return samples;
}

// Every sample restamped k + δ, δ uniform in ±amplitude_s (seeded): samples about 1 s
// apart (0.4..1.6 s), each still the nearest to its own whole second.
std::vector<TelemetrySample> Jittered(std::vector<TelemetrySample> samples, double amplitude_s) {
  std::mt19937_64 random(42);
  std::uniform_real_distribution<double> jitter(-amplitude_s, amplitude_s);
  for (auto& s : samples) s.time_s += jitter(random);
  return samples;
}

// A sample of the normal flight, restamped: for hand-made streams of a few samples.
TelemetrySample SampleAt(double time_s, AircraftId aircraft = 0) {
  TelemetrySample s = NormalFlight(200)[100];
  s.time_s = time_s;
  s.aircraft_id = aircraft;
  return s;
}

// ---- Running a monitor --------------------------------------------------------------

MonitorConfig ThesisMode() {
  MonitorConfig config;
  config.detector.mode = DecisionMode::kThesis;
  return config;
}
MonitorConfig AugurMode() { return MonitorConfig{}; }  // the default mode

AircraftMonitor Monitor(const MonitorConfig& config, Snapshot library = Library(), AircraftId aircraft = 0) {
  auto monitor = AircraftMonitor::Create(aircraft, std::move(library), config);
  EXPECT_TRUE(monitor.ok()) << monitor.status().message();
  return std::move(monitor).value();
}

struct MonitorRun {
  std::vector<MonitorEvent> events;
  std::vector<MonitorState> states;  // every state entered, in order

  std::vector<const MonitorEvent*> Of(Kind kind) const {
    std::vector<const MonitorEvent*> out;
    for (const auto& e : events)
      if (e.kind == kind) out.push_back(&e);
    return out;
  }
  // The events at exactly time_s, in order.
  std::vector<const MonitorEvent*> At(double time_s) const {
    std::vector<const MonitorEvent*> out;
    for (const auto& e : events)
      if (e.time_s == time_s) out.push_back(&e);
    return out;
  }
  const MonitorEvent* First(Kind kind, double after_s = -kInf) const {
    for (const auto& e : events)
      if (e.kind == kind && e.time_s > after_s) return &e;
    return nullptr;
  }
  const MonitorEvent* Entered(MonitorState state, double after_s = -kInf) const {
    for (const auto& e : events)
      if (e.kind == Kind::kStateChanged && e.state == state && e.time_s > after_s) return &e;
    return nullptr;
  }
};

// Feeds the samples; `after_each` sees the monitor after every sample.
MonitorRun Feed(AircraftMonitor& monitor, const std::vector<TelemetrySample>& samples,
                const std::function<void(const TelemetrySample&, const AircraftMonitor&)>& after_each = {}) {
  MonitorRun run;
  for (const auto& sample : samples) {
    auto events = monitor.Observe(sample);
    EXPECT_TRUE(events.ok()) << "t = " << sample.time_s << ": " << events.status().message();
    if (!events.ok()) break;
    for (auto& e : *events) {
      if (e.kind == Kind::kStateChanged) run.states.push_back(e.state);
      run.events.push_back(std::move(e));
    }
    if (after_each) after_each(sample, monitor);
  }
  return run;
}

// The events as "kind state @time" lines, for comparing runs and readable failures.
std::string Describe(const MonitorEvent& e) {
  static const char* const kKinds[] = {"state", "alarm", "hypotheses", "rejected"};
  std::string text =
      std::string(kKinds[static_cast<int>(e.kind)]) + " " + MonitorStateName(e.state) + " @" + std::to_string(e.time_s);
  if (e.hypotheses) text += e.hypotheses->recognised ? " recognised " + *e.hypotheses->recognised : " none";
  return text;
}
std::vector<std::string> Describe(const std::vector<const MonitorEvent*>& events) {
  std::vector<std::string> out;
  for (const auto* e : events) out.push_back(Describe(*e));
  return out;
}
std::vector<Kind> KindsOf(const std::vector<const MonitorEvent*>& events) {
  std::vector<Kind> out;
  for (const auto* e : events) out.push_back(e->kind);
  return out;
}

// The first grid instant k·interval at or after t.
double FirstGridInstant(double t, double interval) { return std::ceil(t / interval) * interval; }

// The time at which samples on whole seconds from `first_s` on give every model of the
// library `rows` consecutive rows at its own interval (its grid anchored at t = 0).
double RowsCompleteAt(const library::LibrarySnapshot& library, double first_s, int rows) {
  double t = 0;
  for (const auto& m : library.models) {
    const double interval = m.model.sampling_interval_s();
    t = std::max(t, FirstGridInstant(first_s, interval) + (rows - 1) * interval);
  }
  return std::ceil(t);
}

// The first of the Augur consultations at first_s + k·every_s that is at or after t.
double ConsultationAtOrAfter(double t, double first_s, double every_s) {
  return first_s + std::ceil((t - first_s) / every_s) * every_s;
}

// Thesis 5.6: B4 in normal flight (INPT=4, CINT=1 s) broken into B747 at 6000 s.
std::vector<TelemetrySample> DetectionFlight(double duration_s) { return Accident("B747", duration_s); }

// ---- The thesis's flight end to end, and the first checks ---------------------------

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
  const auto hypotheses = std::find_if(run.events.begin(), run.events.end(),
                                       [](const MonitorEvent& e) { return e.kind == MonitorEvent::Kind::kHypotheses; });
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

// ---- The models' intervals, which every hand computation below uses -----------------

TEST(AircraftMonitorStateMachine, TheHandComputationsUseTheLibrarysIntervalsAndTheConfiguredSpans) {
  const auto& library = *Library();
  EXPECT_EQ(IntervalOf(library, "B4"), 6.0);
  EXPECT_EQ(IntervalOf(library, "B747"), 11.0);
  EXPECT_EQ(IntervalOf(library, "B5"), 19.0);
  EXPECT_EQ(IntervalOf(library, "B13"), 16.0);
  EXPECT_EQ(IntervalOf(library, "B14"), 12.0);
  // The slowest model (B5) sets both spans: 30 rows and 200 + 10 rows of 19 s.
  EXPECT_EQ(SpanForRows(library, AugurScoringConfig{}.min_rows), 19.0 * 30);
  EXPECT_EQ(RequiredSpan_s(library, ConsultationConfig{}), 19.0 * 210);
  EXPECT_EQ(SpanForRows(*OnlyB4(), AugurScoringConfig{}.min_rows), 6.0 * 30);
  EXPECT_EQ(RequiredSpan_s(*OnlyB4(), ConsultationConfig{}), 6.0 * 210);
  // The wait after an alarm follows the mode.
  EXPECT_EQ(ThesisMode().stabilisation_s(), 600.0);
  EXPECT_EQ(AugurMode().stabilisation_s(), 180.0);
  MonitorConfig both = ThesisMode();
  both.consultation.stabilisation_s = 300;
  both.scoring.stabilisation_s = 120;
  EXPECT_EQ(both.stabilisation_s(), 300.0);
  both.detector.mode = DecisionMode::kAugur;
  EXPECT_EQ(both.stabilisation_s(), 120.0);
}

// ---- warming up -> nominal ---------------------------------------------------------

// The first sample at 1001 s: B4's first grid instant is 1002 s, its n-th row is at
// 1002 + (n - 1)·6 s.
void ExpectNominalAfterWarmupRows(const MonitorConfig& config, int warmup_rows) {
  auto monitor = Monitor(config);
  EXPECT_EQ(monitor.state(), MonitorState::kWarmingUp);
  EXPECT_EQ(monitor.current_model(), "B4");
  const double nominal_s = 1002 + (warmup_rows - 1) * 6.0;
  // Up to one more row: thesis mode may raise a false alarm soon after a short warm-up.
  const MonitorRun run =
      Feed(monitor, Between(NormalFlight(7200), 1001, nominal_s + 7),
           [&](const TelemetrySample& s, const AircraftMonitor& m) {
             EXPECT_EQ(m.state(), s.time_s < nominal_s ? MonitorState::kWarmingUp : MonitorState::kNominal)
                 << "t = " << s.time_s;
           });
  ASSERT_EQ(run.events.size(), 1u) << ::testing::PrintToString(Describe(run.Of(Kind::kStateChanged)));
  EXPECT_EQ(run.events[0].kind, Kind::kStateChanged);
  EXPECT_EQ(run.events[0].state, MonitorState::kNominal);
  EXPECT_EQ(run.events[0].time_s, nominal_s);
  EXPECT_EQ(monitor.current_model(), "B4");
  EXPECT_EQ(monitor.samples_seen(), static_cast<std::int64_t>(nominal_s + 7 - 1001));
}

TEST(AircraftMonitorStateMachine, AugurModeIsNominalAfterExactlyWarmupRowsOfSixSeconds) {
  MonitorConfig config = AugurMode();
  ExpectNominalAfterWarmupRows(config, config.detector.augur.warmup_rows);  // 200 rows: 2196 s
  config.detector.augur.warmup_rows = 50;
  ExpectNominalAfterWarmupRows(config, 50);  // 1296 s
}

TEST(AircraftMonitorStateMachine, ThesisModeIsNominalAfterExactlyWarmupRowsOfSixSeconds) {
  MonitorConfig config = ThesisMode();
  config.detector.thesis.warmup_rows = 300;  // 2796 s (the thesis's 990 rows: below)
  ExpectNominalAfterWarmupRows(config, 300);
}

TEST(AircraftMonitorStateMachine, ThesisModeFromTimeZeroIsNominalAt5934Seconds) {
  // Thesis 5.6: the first 990 rows of 6 s are the past; rows at 0, 6, ..., 5934 s.
  auto monitor = Monitor(ThesisMode());
  const MonitorRun run = Feed(monitor, Between(NormalFlight(7200), 0, 5940));
  ASSERT_EQ(run.events.size(), 1u);
  EXPECT_EQ(run.events[0].state, MonitorState::kNominal);
  EXPECT_EQ(run.events[0].time_s, (ThesisMode().detector.thesis.warmup_rows - 1) * 6.0);
}

// ---- nominal -> alarm -> stabilising ------------------------------------------------

// Augur mode from 4501 s: nominal at 4506 + 199·6 = 5700 s.
constexpr double kAugurStart_s = 4501, kAugurNominal_s = 5700;

TEST(AircraftMonitorStateMachine, AugurModeAlarmsOnTheFirstRowOfASaturatingStepAndStabilises) {
  auto monitor = Monitor(AugurMode());
  // The step starts between samples: the first row after it is B4's 5802 s.
  const auto samples = WithSaturatingStep(Between(NormalFlight(7200), kAugurStart_s, 5900), 5800.5);
  const MonitorRun run = Feed(monitor, samples);
  ASSERT_EQ(run.events.size(), 3u) << ::testing::PrintToString(Describe(run.Of(Kind::kStateChanged)));
  EXPECT_EQ(run.events[0].state, MonitorState::kNominal);
  EXPECT_EQ(run.events[0].time_s, kAugurNominal_s);
  const MonitorEvent& alarm = run.events[1];
  EXPECT_EQ(alarm.kind, Kind::kAlarm);
  EXPECT_EQ(alarm.state, MonitorState::kAlarm);
  EXPECT_EQ(alarm.time_s, 5802);
  ASSERT_TRUE(alarm.alarm.has_value());
  EXPECT_TRUE(alarm.alarm->alarm);
  EXPECT_EQ(alarm.alarm->time_s, 5802);
  EXPECT_EQ(alarm.alarm->saturation, (std::vector<int>{1, 1, 1}));  // l, v, γ above level n
  EXPECT_EQ(alarm.alarm->surprise_bits.size(), 3u);
  EXPECT_TRUE(alarm.alarm->errors.empty());  // no forecast errors in Augur mode
  EXPECT_GE(alarm.alarm->evidence, AugurMode().detector.augur.threshold_bits);
  EXPECT_EQ(alarm.detail, "saturated outputs under B4 (augur mode)");
  EXPECT_EQ(run.events[2].kind, Kind::kStateChanged);
  EXPECT_EQ(run.events[2].state, MonitorState::kStabilising);
  EXPECT_EQ(run.events[2].time_s, 5802);
  EXPECT_EQ(monitor.state(), MonitorState::kStabilising);
  EXPECT_EQ(run.states, (std::vector<MonitorState>{MonitorState::kNominal, MonitorState::kStabilising}));
}

TEST(AircraftMonitorStateMachine, ThesisModeAlarmsOnTheFirstRowOfASaturatingStepAndStabilises) {
  MonitorConfig config = ThesisMode();
  auto monitor = Monitor(config);
  // Nominal at 5934 s; the step from 5960.5 s: the first row after it is 5964 s.
  const auto samples = WithSaturatingStep(Between(NormalFlight(7200), 0, 6000), 5960.5);
  const MonitorRun run = Feed(monitor, samples);
  ASSERT_EQ(run.events.size(), 3u) << ::testing::PrintToString(Describe(run.Of(Kind::kStateChanged)));
  EXPECT_EQ(run.events[0].state, MonitorState::kNominal);
  EXPECT_EQ(run.events[0].time_s, 5934);
  const MonitorEvent& alarm = run.events[1];
  EXPECT_EQ(alarm.kind, Kind::kAlarm);
  EXPECT_EQ(alarm.state, MonitorState::kAlarm);
  EXPECT_EQ(alarm.time_s, 5964);
  ASSERT_TRUE(alarm.alarm.has_value());
  EXPECT_TRUE(alarm.alarm->alarm);
  EXPECT_EQ(alarm.alarm->saturation, (std::vector<int>{1, 1, 1}));
  EXPECT_EQ(alarm.alarm->errors.size(), 3u);  // the thesis's forecast errors of l, v, γ
  EXPECT_TRUE(alarm.alarm->surprise_bits.empty());
  EXPECT_EQ(alarm.detail, "saturated outputs under B4 (thesis mode)");
  EXPECT_EQ(run.events[2].state, MonitorState::kStabilising);
  EXPECT_EQ(run.events[2].time_s, 5964);
}

TEST(AircraftMonitorStateMachine, TheB747AccidentAlarmsOnItsFirstRowInBothModesWithTheEvidence) {
  for (const DecisionMode mode : {DecisionMode::kThesis, DecisionMode::kAugur}) {
    SCOPED_TRACE(DecisionModeName(mode));
    MonitorConfig config;
    config.detector.mode = mode;
    auto monitor = Monitor(config);
    const double start = mode == DecisionMode::kThesis ? 0 : kAugurStart_s;
    const MonitorRun run = Feed(monitor, Between(Accident("B747", 6100), start));
    ASSERT_EQ(run.Of(Kind::kAlarm).size(), 1u);
    // 6000 s is a grid instant whose sample is still B4's; B747's first row is 6006 s.
    EXPECT_EQ(KindsOf(run.At(6006)), (std::vector<Kind>{Kind::kAlarm, Kind::kStateChanged}));
    const MonitorEvent& alarm = *run.First(Kind::kAlarm);
    EXPECT_EQ(alarm.time_s, 6006);
    ASSERT_TRUE(alarm.alarm.has_value());
    EXPECT_EQ(alarm.alarm->time_s, 6006);
    EXPECT_EQ(alarm.alarm->saturation.size(), 3u);
    if (mode == DecisionMode::kThesis) {
      EXPECT_EQ(alarm.alarm->errors.size(), 3u);
    } else {
      EXPECT_EQ(alarm.alarm->surprise_bits.size(), 3u);
      EXPECT_GE(alarm.alarm->evidence, config.detector.augur.threshold_bits);
    }
    EXPECT_EQ(run.states.back(), MonitorState::kStabilising);
  }
}

// ---- stabilising -> collecting ------------------------------------------------------

// The step at 5800.5 s (alarm at 5802 s in Augur mode, at the thesis's nominal row of
// 5964 s from 5960.5 s) and collecting exactly stabilisation_s() after the alarm.
void ExpectCollectingAfterStabilisation(const MonitorConfig& config) {
  const bool thesis = config.detector.mode == DecisionMode::kThesis;
  const double start = thesis ? 0 : kAugurStart_s, step = thesis ? 5960.5 : 5800.5;
  const double alarm_s = thesis ? 5964 : 5802;
  const double collecting_s = alarm_s + config.stabilisation_s();
  auto monitor = Monitor(config);
  std::int64_t seen_at_alarm = 0;
  const auto samples = WithSaturatingStep(Between(NormalFlight(7200), start, collecting_s + 30), step);
  const MonitorRun run = Feed(monitor, samples, [&](const TelemetrySample& s, const AircraftMonitor& m) {
    if (s.time_s == alarm_s) seen_at_alarm = m.samples_seen();
    if (s.time_s >= alarm_s) {
      EXPECT_EQ(m.state(), s.time_s < collecting_s ? MonitorState::kStabilising : MonitorState::kCollecting)
          << "t = " << s.time_s;
    }
  });
  const MonitorEvent* collecting = run.Entered(MonitorState::kCollecting);
  ASSERT_NE(collecting, nullptr);
  EXPECT_EQ(collecting->time_s, collecting_s);
  // Nothing happens in between; the samples are still counted.
  for (const auto& e : run.events)
    if (e.time_s > alarm_s) {
      EXPECT_EQ(&e, collecting) << Describe(e);
    }
  EXPECT_EQ(monitor.samples_seen(), seen_at_alarm + static_cast<std::int64_t>(collecting_s + 30 - 1 - alarm_s));
}

TEST(AircraftMonitorStateMachine, ThesisModeCollectsExactlyConsultationStabilisationSAfterTheAlarm) {
  ExpectCollectingAfterStabilisation(ThesisMode());  // 600 s
  MonitorConfig config = ThesisMode();
  config.consultation.stabilisation_s = 250;
  config.scoring.stabilisation_s = 17;  // Augur's: not used in thesis mode
  ExpectCollectingAfterStabilisation(config);
}

TEST(AircraftMonitorStateMachine, AugurModeCollectsExactlyScoringStabilisationSAfterTheAlarm) {
  ExpectCollectingAfterStabilisation(AugurMode());  // 180 s
  MonitorConfig config = AugurMode();
  config.scoring.stabilisation_s = 75;
  config.consultation.stabilisation_s = 17;  // the thesis's: not used in Augur mode
  ExpectCollectingAfterStabilisation(config);
}

TEST(AircraftMonitorStateMachine, ZeroStabilisationCollectsFromTheSampleAfterTheAlarm) {
  MonitorConfig config = AugurMode();
  config.scoring.stabilisation_s = 0;
  auto monitor = Monitor(config);
  const MonitorRun run = Feed(monitor, WithSaturatingStep(Between(NormalFlight(7200), kAugurStart_s, 5810), 5800.5));
  const MonitorEvent* collecting = run.Entered(MonitorState::kCollecting);
  ASSERT_NE(collecting, nullptr);
  EXPECT_EQ(collecting->time_s, 5803);  // the alarm sample itself is not collected
}

// ---- Augur: collecting -> (provisional hypotheses) -> consulting -> recognised --------

// B747 at 6000 s, watched from 4501 s: alarm at 6006 s, collecting at 6186 s, the first
// consultation when the slowest model (B5, 19 s) has its 30 rows: 6186 + 570 = 6756 s,
// then one every 60 s.
constexpr double kB747Alarm_s = 6006, kB747Collecting_s = 6186, kB747FirstConsultation_s = 6756;

const MonitorRun& AugurB747Run() {
  static const MonitorRun run = [] {
    auto monitor = Monitor(AugurMode());
    MonitorRun r = Feed(monitor, Between(Accident("B747", 9000), kAugurStart_s));
    EXPECT_EQ(monitor.current_model(), "B747");
    return r;
  }();
  return run;
}

TEST(AircraftMonitorStateMachine, AFastFeedWhileCollectingKeepsOneSampleATwentiethOfTheShortestIntervalApart) {
  // The B747 flight at 50 Hz once collecting (each 1 s sample repeated every 20 ms): the
  // collection keeps a sample every 0.3 s at most (B4's 6 s / 20), not 50 a second,
  // so a publisher's rate cannot grow the service's memory; the first consultation
  // comes at the same instant and recognises B747 as at 1 Hz.
  std::vector<TelemetrySample> fast;
  for (const auto& s : Between(Accident("B747", kB747FirstConsultation_s + 1), kAugurStart_s)) {
    if (s.time_s <= kB747Collecting_s) {
      fast.push_back(s);
      continue;
    }
    for (int k = 0; k < 50; ++k) {
      TelemetrySample copy = s;
      copy.time_s = s.time_s - 1 + 0.02 * (k + 1);
      fast.push_back(copy);
    }
  }
  auto monitor = Monitor(AugurMode());
  const MonitorRun run = Feed(monitor, fast);
  const auto hypotheses = run.Of(Kind::kHypotheses);
  ASSERT_EQ(hypotheses.size(), 1u);  // decisive at once, as at 1 Hz
  EXPECT_EQ(hypotheses[0]->time_s, kB747FirstConsultation_s);
  EXPECT_EQ(hypotheses[0]->hypotheses->recognised, "B747");
  const MonitorEvent* decided = run.Entered(MonitorState::kConsulting);
  ASSERT_NE(decided, nullptr);
  const std::string prefix = "the library decides on ";
  ASSERT_EQ(decided->detail.rfind(prefix, 0), 0u) << decided->detail;
  const std::size_t samples = std::stoul(decided->detail.substr(prefix.size()));
  const double span_s = kB747FirstConsultation_s - kB747Collecting_s;
  EXPECT_GE(samples, static_cast<std::size_t>(span_s)) << decided->detail;  // at least the 1 Hz samples' count
  EXPECT_LE(samples, static_cast<std::size_t>(span_s / 0.3) + 2) << decided->detail;  // not 50 x 760
}

// With decisive_margin_bits, clear_lead_bits and max_operating_mismatch (which leaves
// B747 alone in question) out of reach no consultation ends
// early: a provisional ranking every minute from 6756 s until every model has its
// 200 + 10 rows (B5's from 6194 s by 6194 + 209·19 = 10165 s): the consultation of
// 10176 s decides.
TEST(AircraftMonitorStateMachine, AugurModePublishesProvisionalHypothesesEveryMinuteUntilTheDataAreComplete) {
  MonitorConfig config = AugurMode();
  config.scoring.decisive_margin_bits = 1000;
  config.scoring.clear_lead_bits = 1000;
  config.scoring.max_operating_mismatch = 1000;
  auto monitor = Monitor(config);
  const MonitorRun run = Feed(monitor, Between(Accident("B747", 10300), kAugurStart_s));
  ASSERT_NE(run.Entered(MonitorState::kCollecting), nullptr);
  EXPECT_EQ(run.Entered(MonitorState::kCollecting)->time_s, kB747Collecting_s);
  const double decided_s = ConsultationAtOrAfter(RowsCompleteAt(*Library(), kB747Collecting_s, 210),
                                                 kB747FirstConsultation_s, config.scoring.consult_every_s);
  EXPECT_EQ(decided_s, 10176);
  const auto hypotheses = run.Of(Kind::kHypotheses);
  ASSERT_EQ(hypotheses.size(), static_cast<std::size_t>((decided_s - kB747FirstConsultation_s) / 60 + 1));
  for (std::size_t i = 0; i < hypotheses.size(); ++i) {
    const MonitorEvent& e = *hypotheses[i];
    SCOPED_TRACE(Describe(e));
    EXPECT_EQ(e.time_s, kB747FirstConsultation_s + static_cast<double>(i) * config.scoring.consult_every_s);
    ASSERT_TRUE(e.hypotheses.has_value());
    ASSERT_EQ(e.hypotheses->ranked.size(), 5u);
    // Each model is scored on its rows so far at its own interval, at most 210.
    for (const auto& m : e.hypotheses->ranked) {
      const double interval = IntervalOf(*Library(), m.model);
      const double first_row_s = FirstGridInstant(kB747Collecting_s, interval);
      const int rows = static_cast<int>(std::floor((e.time_s - first_row_s) / interval)) + 1;
      EXPECT_EQ(m.rows, std::min(rows, 210)) << m.model;
      EXPECT_NE(m.verdict, Verdict::kNotTried) << m.model;
    }
    if (i + 1 < hypotheses.size()) {  // provisional: the state stays collecting
      EXPECT_EQ(e.state, MonitorState::kCollecting);
      EXPECT_FALSE(e.hypotheses->recognised.has_value());
      EXPECT_FALSE(e.hypotheses->complete);
      EXPECT_EQ(e.detail.rfind("provisional", 0), 0u) << e.detail;
    } else {
      EXPECT_EQ(e.state, MonitorState::kConsulting);
      EXPECT_TRUE(e.hypotheses->complete);
      EXPECT_EQ(e.hypotheses->recognised, "B747");
    }
  }
  // Nothing else between collecting and the decision; then recognised, and the 4000 s
  // collected hold B747's 200 rows of warm-up (by 8382 s): nominal at once.
  for (const auto& e : run.events) {
    if (e.time_s > kB747Collecting_s && e.time_s < decided_s) {
      EXPECT_EQ(e.kind, Kind::kHypotheses) << Describe(e);
    }
  }
  EXPECT_EQ(KindsOf(run.At(decided_s)),
            (std::vector<Kind>{Kind::kStateChanged, Kind::kHypotheses, Kind::kStateChanged, Kind::kStateChanged}));
  EXPECT_EQ(run.states,
            (std::vector<MonitorState>{MonitorState::kNominal, MonitorState::kStabilising, MonitorState::kCollecting,
                                       MonitorState::kConsulting, MonitorState::kRecognised, MonitorState::kNominal}));
  EXPECT_EQ(run.Entered(MonitorState::kNominal, decided_s - 1)->time_s, decided_s);
  EXPECT_EQ(monitor.current_model(), "B747");
  EXPECT_EQ(monitor.state(), MonitorState::kNominal);
}

TEST(AircraftMonitorStateMachine, AugurModeRecognisesB747AndWatchesOnWithTheAdoptedModel) {
  const MonitorRun& run = AugurB747Run();
  const MonitorEvent* consulting = run.Entered(MonitorState::kConsulting);
  ASSERT_NE(consulting, nullptr);
  const double decided_s = consulting->time_s;
  EXPECT_EQ(ConsultationAtOrAfter(decided_s, kB747FirstConsultation_s, 60), decided_s);
  // consulting -> the ranking -> recognised -> nominal with the adopted model, at once.
  const auto at = run.At(decided_s);
  ASSERT_EQ(at.size(), 4u) << ::testing::PrintToString(Describe(at));
  EXPECT_EQ(at[0]->kind, Kind::kStateChanged);
  EXPECT_EQ(at[0]->state, MonitorState::kConsulting);
  EXPECT_EQ(at[1]->kind, Kind::kHypotheses);
  EXPECT_EQ(at[1]->state, MonitorState::kConsulting);
  ASSERT_TRUE(at[1]->hypotheses.has_value());
  EXPECT_EQ(at[1]->hypotheses->recognised, "B747");
  EXPECT_EQ(at[1]->hypotheses->ranked.front().model, "B747");
  EXPECT_EQ(at[1]->hypotheses->ranked.front().verdict, Verdict::kAccepted);
  EXPECT_GT(at[1]->hypotheses->confidence, 0.0);
  EXPECT_EQ(at[2]->kind, Kind::kStateChanged);
  EXPECT_EQ(at[2]->state, MonitorState::kRecognised);
  EXPECT_EQ(at[2]->detail, "adopting B747");
  EXPECT_EQ(at[3]->kind, Kind::kStateChanged);
  // The first consultation decides: B4's operating point moved and B747 is the only
  // model whose condition puts the aircraft where it flies. B747's warm-up of
  // adopted_warmup_rows (60) starts with the collected samples (from 6186 s): its rows
  // at 11 s from 6193 s, 60 of them by 6193 + 59·11 = 6842 s, after the decision: it
  // warms up on until then, and forecasts from there.
  EXPECT_EQ(decided_s, kB747FirstConsultation_s);
  const double warm_s = FirstGridInstant(kB747Collecting_s, 11) + (MonitorConfig{}.adopted_warmup_rows - 1) * 11;
  EXPECT_EQ(warm_s, 6842);
  EXPECT_EQ(at[3]->state, MonitorState::kWarmingUp);
  ASSERT_NE(run.Entered(MonitorState::kNominal, decided_s), nullptr);
  EXPECT_EQ(run.Entered(MonitorState::kNominal, decided_s)->time_s, warm_s);
  EXPECT_EQ(run.Entered(MonitorState::kNominal, decided_s)->detail,
            "the normal flight is learned; forecasting with B747");
  // B747 watches its own accident without alarm up to 9000 s.
  EXPECT_EQ(run.Of(Kind::kAlarm).size(), 1u);
  EXPECT_EQ(run.states,
            (std::vector<MonitorState>{MonitorState::kNominal, MonitorState::kStabilising, MonitorState::kCollecting,
                                       MonitorState::kConsulting, MonitorState::kRecognised, MonitorState::kWarmingUp,
                                       MonitorState::kNominal}));
}

// ---- Augur: the watch goes on after its alarm ---------------------------------------

// A glitch of one row: the outputs saturated in the sample of 5802 s, B4's row there
// (exact telemetry: the watch reads the nearest samples), a healthy flight around it.
std::vector<TelemetrySample> WithGlitch(const std::vector<TelemetrySample>& samples) {
  return WithSaturatingStep(samples, 5802, 5803);
}

// The watch judges on after the false alarm without another one; once B4's first
// min_rows (40) rows of the collection (from 5982 s, its rows from 5982 s to 6216 s)
// are scored and accepted, the monitor is back to nominal with B4: no consultation
// was published, the aircraft was never called unrecognised.
TEST(AircraftMonitorStateMachine, AFalseAlarmReturnsToNominalWithTheWatchingModelOnceItFitsTheDataAgain) {
  auto monitor = Monitor(AugurMode());
  const MonitorRun run = Feed(monitor, WithGlitch(Between(NormalFlight(7200), kAugurStart_s)));
  ASSERT_EQ(run.Of(Kind::kAlarm).size(), 1u) << ::testing::PrintToString(Describe(run.Of(Kind::kAlarm)));
  EXPECT_EQ(run.First(Kind::kAlarm)->time_s, 5802);
  const MonitorEvent* back = run.Entered(MonitorState::kNominal, 5802);
  ASSERT_NE(back, nullptr);
  const MonitorConfig config = AugurMode();
  const double collecting_s = 5802 + config.scoring.stabilisation_s;
  EXPECT_GE(back->time_s, FirstGridInstant(collecting_s, 6) + (config.scoring.min_rows - 1) * 6.0);
  EXPECT_LE(back->time_s, 5802 + 600);  // within ten minutes of the false alarm
  EXPECT_NE(back->detail.find("the alarm was false; B4 forecasts again"), std::string::npos) << back->detail;
  EXPECT_TRUE(run.Of(Kind::kHypotheses).empty());
  EXPECT_EQ(run.states, (std::vector<MonitorState>{MonitorState::kNominal, MonitorState::kStabilising,
                                                   MonitorState::kCollecting, MonitorState::kNominal}));
  EXPECT_EQ(monitor.current_model(), "B4");
  EXPECT_EQ(monitor.state(), MonitorState::kNominal);
}

// Without the return (return_rows out of reach) the same false alarm keeps the monitor
// collecting until the library decides: the return is what shortens the blind time.
TEST(AircraftMonitorStateMachine, WithoutTheReturnAFalseAlarmWaitsForTheConsultation) {
  MonitorConfig config = AugurMode();
  config.return_rows = 1'000'000;
  auto monitor = Monitor(config);
  const MonitorRun run = Feed(monitor, WithGlitch(Between(NormalFlight(7200), kAugurStart_s, 6600)));
  EXPECT_EQ(run.Entered(MonitorState::kNominal, 5802), nullptr);
  EXPECT_EQ(monitor.state(), MonitorState::kCollecting);
}

// The B747 accident of 6000 s, 198 s after a false alarm: B4's watch, quiet since
// 5802 s (more than new_change_rows), alarms on the accident's first row (6006 s) as
// a new change; the stabilisation and the collection start again from it, and B747 is
// recognised from data of the accident alone.
TEST(AircraftMonitorStateMachine, AnAccidentAfterAFalseAlarmIsANewChangeThatRestartsTheCollection) {
  auto monitor = Monitor(AugurMode());
  const MonitorRun run = Feed(monitor, WithGlitch(Between(Accident("B747", 9000), kAugurStart_s)));
  const auto alarms = run.Of(Kind::kAlarm);
  ASSERT_GE(alarms.size(), 2u);
  EXPECT_EQ(alarms[0]->time_s, 5802);
  EXPECT_EQ(alarms[1]->time_s, kB747Alarm_s);
  EXPECT_EQ(alarms[1]->detail.rfind("a new change while collecting: ", 0), 0u) << alarms[1]->detail;
  const MonitorEvent* collecting = run.Entered(MonitorState::kCollecting, kB747Alarm_s);
  ASSERT_NE(collecting, nullptr);
  EXPECT_EQ(collecting->time_s, kB747Collecting_s);
  const MonitorEvent* recognised = run.Entered(MonitorState::kRecognised);
  ASSERT_NE(recognised, nullptr);
  EXPECT_EQ(recognised->detail, "adopting B747");
  EXPECT_EQ(monitor.current_model(), "B747");
}

// ---- thesis: one consultation ------------------------------------------------------

TEST(AircraftMonitorStateMachine, ThesisModeConsultsOnceWhenRequiredSpanIsCollected) {
  auto monitor = Monitor(ThesisMode());
  // Alarm 6006 s, collecting 6606 s, consulting 6606 + 19·210 = 10596 s.
  const MonitorRun run = Feed(monitor, Between(Accident("B747", 11000), 0));
  const double consult_s = 6006 + 600 + RequiredSpan_s(*Library(), ThesisMode().consultation);
  EXPECT_EQ(consult_s, 10596);
  const auto hypotheses = run.Of(Kind::kHypotheses);
  ASSERT_EQ(hypotheses.size(), 1u);
  const MonitorEvent& h = *hypotheses[0];
  EXPECT_EQ(h.time_s, consult_s);
  EXPECT_EQ(h.state, MonitorState::kConsulting);
  ASSERT_TRUE(h.hypotheses.has_value());
  EXPECT_TRUE(h.hypotheses->complete);
  ASSERT_EQ(h.hypotheses->ranked.size(), 5u);
  for (const auto& e : h.hypotheses->ranked) {
    EXPECT_NE(e.verdict, Verdict::kNotTried) << e.model;  // every model has its 210 rows
    EXPECT_EQ(e.alarm_vector.size(), 10u) << e.model;
  }
  // consulting -> the ranking -> recognised (-> watching) or unrecognised, at once.
  const auto at = run.At(consult_s);
  ASSERT_GE(at.size(), 3u);
  EXPECT_EQ(at[0]->state, MonitorState::kConsulting);
  EXPECT_EQ(at[1]->kind, Kind::kHypotheses);
  if (h.hypotheses->recognised) {
    EXPECT_EQ(at[2]->state, MonitorState::kRecognised);
    EXPECT_EQ(monitor.current_model(), *h.hypotheses->recognised);
  } else {
    EXPECT_EQ(at.size(), 3u);
    EXPECT_EQ(at[2]->state, MonitorState::kUnrecognised);
    EXPECT_EQ(monitor.current_model(), "B4");
  }
}

// ---- consulting -> unrecognised -> collecting again --------------------------------

TEST(AircraftMonitorStateMachine, AugurModeWithOnlyB4IsUnrecognisedOnB747AndConsultsAgainOnFreshData) {
  auto monitor = Monitor(AugurMode(), OnlyB4());
  const MonitorRun run = Feed(monitor, Between(Accident("B747", 9000), kAugurStart_s));
  // Collecting at 6186 s; B4 is scored from 30 rows of 6 s, at 6186 + 180 = 6366 s. The
  // B747 flies 170 central widths of airspeed slower than B4's trim: B4 is ruled out,
  // and no other model is in question, so that first consultation is final.
  const double decided_s = kB747Collecting_s + 30 * 6;
  EXPECT_EQ(decided_s, 6366);
  const MonitorEvent* unrecognised = run.Entered(MonitorState::kUnrecognised);
  ASSERT_NE(unrecognised, nullptr);
  EXPECT_EQ(unrecognised->time_s, decided_s);
  const auto at = run.At(decided_s);
  ASSERT_EQ(at.size(), 3u) << ::testing::PrintToString(Describe(at));
  EXPECT_EQ(at[0]->state, MonitorState::kConsulting);
  EXPECT_EQ(at[1]->kind, Kind::kHypotheses);
  EXPECT_FALSE(at[1]->hypotheses->recognised.has_value());
  EXPECT_TRUE(at[1]->hypotheses->complete);         // final on 30 rows, not 210
  ASSERT_EQ(at[1]->hypotheses->ranked.size(), 5u);  // B4 and the four disabled models
  EXPECT_EQ(at[1]->hypotheses->ranked.front().model, "B4");
  EXPECT_TRUE(at[1]->hypotheses->ranked.front().ruled_out);
  EXPECT_EQ(at[1]->hypotheses->ranked.front().rows, 31);  // its rows at 6 s from 6186 to 6366 s
  EXPECT_NE(at[1]->detail.find("B4's operating point moved, and the aircraft is not where any other model"),
            std::string::npos)
      << at[1]->detail;
  EXPECT_EQ(at[2]->state, MonitorState::kUnrecognised);
  EXPECT_EQ(run.Of(Kind::kHypotheses).front()->time_s, decided_s);
  // Fresh data from 6367 s: decided again at 6367 + 180 = 6547 s, then every 181 s;
  // the state stays unrecognised.
  const MonitorEvent* again = run.First(Kind::kHypotheses, decided_s);
  ASSERT_NE(again, nullptr);
  EXPECT_EQ(again->time_s, decided_s + 1 + 30 * 6);
  EXPECT_EQ(again->state, MonitorState::kConsulting);
  EXPECT_TRUE(again->hypotheses->complete);
  EXPECT_EQ(again->hypotheses->ranked.front().rows, 30);
  EXPECT_EQ(KindsOf(run.At(again->time_s)),
            (std::vector<Kind>{Kind::kStateChanged, Kind::kHypotheses, Kind::kStateChanged}));
  EXPECT_EQ(run.At(again->time_s)[2]->state, MonitorState::kUnrecognised);
  EXPECT_EQ(monitor.state(), MonitorState::kUnrecognised);
  EXPECT_EQ(monitor.current_model(), "B4");
  EXPECT_EQ(run.Of(Kind::kAlarm).size(), 1u);
}

TEST(AircraftMonitorStateMachine, ThesisModeWithOnlyB4IsUnrecognisedOnB747AndConsultsAgainOnFreshData) {
  auto monitor = Monitor(ThesisMode(), OnlyB4());
  const MonitorRun run = Feed(monitor, Between(Accident("B747", 9200), 0));
  // Alarm 6006 s, collecting 6606 s, B4's 210 rows of 6 s: 6606 + 1260 = 7866 s; fresh
  // data from 7867 s: again at 7867 + 1260 = 9127 s.
  const auto hypotheses = run.Of(Kind::kHypotheses);
  ASSERT_EQ(hypotheses.size(), 2u);
  for (const double t : {7866.0, 9127.0}) {
    SCOPED_TRACE(t);
    const auto at = run.At(t);
    ASSERT_EQ(at.size(), 3u) << ::testing::PrintToString(Describe(at));
    EXPECT_EQ(at[0]->state, MonitorState::kConsulting);
    EXPECT_EQ(at[1]->kind, Kind::kHypotheses);
    EXPECT_FALSE(at[1]->hypotheses->recognised.has_value());
    // Thesis 5.7: B4's recoding of γ saturates on B747 data.
    EXPECT_EQ(at[1]->hypotheses->ranked.front().model, "B4");
    EXPECT_EQ(at[1]->hypotheses->ranked.front().verdict, Verdict::kRejected);
    EXPECT_EQ(at[2]->state, MonitorState::kUnrecognised);
  }
  EXPECT_EQ(monitor.state(), MonitorState::kUnrecognised);
}

// A jammed flap moves B4's trim and leaves its dynamics: B4 is ruled out for its moved
// operating point, and every accident of the library would have put the aircraft
// elsewhere, so the first consultation, on 30 rows of B5's 19 s, already calls it
// unrecognised.
TEST(AircraftMonitorStateMachine, AugurModeCallsFlapJamOutsideTheLibraryOnItsFirstConsultation) {
  auto monitor = Monitor(AugurMode());
  const MonitorRun run = Feed(monitor, Between(Accident("FLAPJAM", 12000), kAugurStart_s));
  const MonitorEvent* alarm = run.First(Kind::kAlarm);
  ASSERT_NE(alarm, nullptr);
  EXPECT_GT(alarm->time_s, 6000);
  // Collecting from the alarm + 180 s; the first consultation once B5 has 30 rows of 19 s.
  const double collecting_s = alarm->time_s + 180;
  ASSERT_NE(run.Entered(MonitorState::kCollecting), nullptr);
  EXPECT_EQ(run.Entered(MonitorState::kCollecting)->time_s, collecting_s);
  const double decided_s = collecting_s + 30 * 19;
  const MonitorEvent* unrecognised = run.Entered(MonitorState::kUnrecognised);
  ASSERT_NE(unrecognised, nullptr) << "recognised " << monitor.current_model();
  EXPECT_EQ(unrecognised->time_s, decided_s);
  const MonitorEvent* decision = run.First(Kind::kHypotheses);
  ASSERT_NE(decision, nullptr);
  EXPECT_EQ(decision->time_s, decided_s);
  const ConsultationResult& h = *decision->hypotheses;
  EXPECT_FALSE(h.recognised.has_value());
  EXPECT_TRUE(h.complete);  // final, on 30 rows of B5 and not its 210
  EXPECT_NE(decision->detail.find("unrecognised: B4's operating point moved, and the aircraft is not where any "
                                  "other model of the library puts it: a change outside the library"),
            std::string::npos)
      << decision->detail;
  for (const auto& e : h.ranked) {
    EXPECT_TRUE(e.ruled_out) << e.model;
    if (e.model != "B4") {
      EXPECT_TRUE(std::any_of(e.reasons.begin(), e.reasons.end(), [](const std::string& r) {
        return r.starts_with("the aircraft is not where this condition puts it");
      })) << e.model;
    }
  }
  // The next consultation, on fresh data from the sample after the decision, says the same.
  const MonitorEvent* again = run.First(Kind::kHypotheses, decided_s);
  ASSERT_NE(again, nullptr);
  EXPECT_EQ(again->time_s, decided_s + 1 + 570);
  EXPECT_FALSE(again->hypotheses->recognised.has_value());
  EXPECT_TRUE(again->hypotheses->complete);
  EXPECT_EQ(monitor.state(), MonitorState::kUnrecognised);
  EXPECT_EQ(monitor.current_model(), "B4");
}

// With outside_lead_bits and max_operating_mismatch out of reach the flap jam waits for
// every model's 210 rows.
TEST(AircraftMonitorStateMachine, WithoutTheOutsideRulesFlapJamIsUnrecognisedOnCompleteData) {
  MonitorConfig config = AugurMode();
  config.scoring.outside_lead_bits = 1000;
  config.scoring.max_operating_mismatch = 1000;
  auto monitor = Monitor(config);
  const MonitorRun run = Feed(monitor, Between(Accident("FLAPJAM", 12000), kAugurStart_s));
  const MonitorEvent* alarm = run.First(Kind::kAlarm);
  ASSERT_NE(alarm, nullptr);
  const double collecting_s = alarm->time_s + 180;
  const double first_s = collecting_s + 570;
  const double decided_s = ConsultationAtOrAfter(RowsCompleteAt(*Library(), collecting_s, 210), first_s, 60);
  const MonitorEvent* unrecognised = run.Entered(MonitorState::kUnrecognised);
  ASSERT_NE(unrecognised, nullptr) << "recognised " << monitor.current_model();
  EXPECT_EQ(unrecognised->time_s, decided_s);
  for (const auto* e : run.Of(Kind::kHypotheses)) {
    if (e->time_s >= decided_s) break;
    EXPECT_EQ(e->state, MonitorState::kCollecting) << Describe(*e);
    EXPECT_FALSE(e->hypotheses->recognised.has_value()) << Describe(*e);
  }
  EXPECT_EQ(run.At(decided_s)[1]->detail, "no model accepted");
}

// ---- jitter -------------------------------------------------------------------------

TEST(AircraftMonitorStateMachine, JitteredSamplesGiveTheDecisionsOfRegularOnes) {
  const auto regular = Between(Accident("B747", 9000), kAugurStart_s);
  const auto jittered = Jittered(regular, 0.3);
  auto a = Monitor(AugurMode());
  auto b = Monitor(AugurMode());
  const MonitorRun ra = Feed(a, regular);
  const MonitorRun rb = Feed(b, jittered);
  ASSERT_EQ(ra.events.size(), rb.events.size());
  for (std::size_t i = 0; i < ra.events.size(); ++i) {
    const MonitorEvent &x = ra.events[i], &y = rb.events[i];
    SCOPED_TRACE(Describe(x) + " | " + Describe(y));
    EXPECT_EQ(x.kind, y.kind);
    EXPECT_EQ(x.state, y.state);
    // Row times (nominal after a warm-up, alarm) are grid instants; the others, the
    // adopted model's watch included, are sample times.
    const bool adopted = x.detail.rfind("watching with", 0) == 0;
    const bool row_time = x.kind == Kind::kAlarm || (x.state == MonitorState::kNominal && !adopted) ||
                          x.state == MonitorState::kStabilising;
    if (row_time) {
      EXPECT_EQ(x.time_s, y.time_s);
    } else {
      EXPECT_NEAR(x.time_s, y.time_s, 1.3);  // the first sample at or after the same instant
    }
    if (x.hypotheses && y.hypotheses) {
      EXPECT_EQ(x.hypotheses->recognised, y.hypotheses->recognised);
    }
  }
  EXPECT_EQ(a.current_model(), b.current_model());
  EXPECT_EQ(b.rejected(RejectCause::kNotIncreasing), 0);
}

TEST(AircraftMonitorStateMachine, ThesisModeReadsJitteredSamplesOnItsGrid) {
  auto regular = Monitor(ThesisMode());
  auto jittered = Monitor(ThesisMode());
  // From 1 s: jitter cannot move the first sample across the grid instant 0.
  const auto samples = Between(Accident("B747", 6100), 1);
  const MonitorRun ra = Feed(regular, samples);
  const MonitorRun rb = Feed(jittered, Jittered(samples, 0.3));
  EXPECT_EQ(Describe(rb.Of(Kind::kStateChanged)), Describe(ra.Of(Kind::kStateChanged)));
  EXPECT_EQ(Describe(rb.Of(Kind::kAlarm)), Describe(ra.Of(Kind::kAlarm)));
  ASSERT_NE(rb.Entered(MonitorState::kNominal), nullptr);
  EXPECT_EQ(rb.Entered(MonitorState::kNominal)->time_s, 6 + 989 * 6);
  ASSERT_NE(rb.First(Kind::kAlarm), nullptr);
  EXPECT_EQ(rb.First(Kind::kAlarm)->time_s, 6006);
}

// ---- gaps ---------------------------------------------------------------------------

TEST(AircraftMonitorStateMachine, AGapInNominalRaisesNoAlarmAndTheRowsGoOnAfterIt) {
  // Nominal at 5700 s; the feed dead from 5760 s for 30 s, 200 s (the B747 accident of
  // 6000 s after it still alarms on its first row, 6006 s) or an hour (normal flight).
  for (const double gap_s : {30.0, 200.0, 3600.0}) {
    SCOPED_TRACE(gap_s);
    const bool accident = gap_s < 240;
    const auto& flight = accident ? Accident("B747", 6100) : NormalFlight(9600);
    auto monitor = Monitor(AugurMode());
    const MonitorRun run = Feed(monitor, WithGap(Between(flight, kAugurStart_s), 5760, 5760 + gap_s),
                                [&](const TelemetrySample& s, const AircraftMonitor& m) {
                                  if (s.time_s >= kAugurNominal_s && s.time_s < 6006) {
                                    EXPECT_EQ(m.state(), MonitorState::kNominal);
                                  }
                                });
    std::vector<std::string> expected = {"state nominal @" + std::to_string(kAugurNominal_s)};
    if (accident) {
      expected.push_back("alarm alarm @" + std::to_string(kB747Alarm_s));
      expected.push_back("state stabilising @" + std::to_string(kB747Alarm_s));
    }
    std::vector<const MonitorEvent*> all;
    for (const auto& e : run.events) all.push_back(&e);
    EXPECT_EQ(Describe(all), expected);
  }
}

TEST(AircraftMonitorStateMachine, AfterAGapInNominalTheFirstRowsAreNotJudged) {
  // One saturated row alarms (B4's 5802 s) ...
  const auto flight = Between(NormalFlight(7200), kAugurStart_s, 5900);
  auto plain = Monitor(AugurMode());
  const MonitorRun alarmed = Feed(plain, WithSaturatingStep(flight, 5802, 5803));
  ASSERT_NE(alarmed.First(Kind::kAlarm), nullptr);
  EXPECT_EQ(alarmed.First(Kind::kAlarm)->time_s, 5802);
  // ... but not as the first row after a gap: the masks' windows (depth 2) restart there.
  auto gapped = Monitor(AugurMode());
  const MonitorRun run = Feed(gapped, WithSaturatingStep(WithGap(flight, 5760, 5802), 5802, 5803));
  EXPECT_EQ(run.First(Kind::kAlarm), nullptr) << Describe(*run.First(Kind::kAlarm));
  EXPECT_EQ(gapped.state(), MonitorState::kNominal);
}

TEST(AircraftMonitorStateMachine, AGapWhileCollectingRestartsTheAugurRows) {
  // Only B4, collecting from 6186 s, consultations every minute from 6366 s (B4's
  // operating point may move as far as it likes: no early decision); the feed dead from
  // 7000 to 7100 s. The gap breaks the rows: the collection starts again at 7100 s, so
  // the next consultation waits for B4's 30 rows after it, at 7100 + 30·6 = 7280 s,
  // then every minute; 210 rows by 7104 + 209·6 = 8358 s, decided at 8360 s.
  MonitorConfig config = AugurMode();
  config.scoring.max_operating_mismatch = 1000;
  auto monitor = Monitor(config, OnlyB4());
  const MonitorRun run = Feed(monitor, WithGap(Between(Accident("B747", 9000), kAugurStart_s), 7000, 7100));
  const double decided_s = ConsultationAtOrAfter(RowsCompleteAt(*OnlyB4(), 7100, 210), 7280, 60);
  EXPECT_EQ(decided_s, 8360);
  const MonitorEvent* after_gap = run.First(Kind::kHypotheses, 6999);
  ASSERT_NE(after_gap, nullptr);
  EXPECT_EQ(after_gap->time_s, 7280);
  EXPECT_EQ(after_gap->hypotheses->ranked.front().rows, 30);
  const MonitorEvent* consulting = run.Entered(MonitorState::kConsulting);
  ASSERT_NE(consulting, nullptr);
  EXPECT_EQ(consulting->time_s, decided_s);
  const MonitorEvent* decision = run.First(Kind::kHypotheses, decided_s - 1);
  ASSERT_NE(decision, nullptr);
  EXPECT_EQ(decision->time_s, decided_s);
  EXPECT_TRUE(decision->hypotheses->complete);
  EXPECT_EQ(decision->hypotheses->ranked.front().rows, 210);
  for (const auto* e : run.Of(Kind::kHypotheses)) {
    if (e->time_s < decided_s) {
      EXPECT_EQ(e->state, MonitorState::kCollecting) << Describe(*e);
      EXPECT_FALSE(e->hypotheses->complete) << Describe(*e);
    }
  }
}

// A gap restarts the thesis's collection too: no consultation on broken rows. After
// the gap at 7000-7100 s, B4's rows from 7104 s are complete at 8358 s, due at 7100 +
// 1260 = 8360 s.
TEST(AircraftMonitorStateMachine, AGapWhileCollectingRestartsTheThesisCollection) {
  auto monitor = Monitor(ThesisMode(), OnlyB4());
  const MonitorRun run = Feed(monitor, WithGap(Between(Accident("B747", 9200), 0), 7000, 7100));
  const MonitorEvent* decision = run.First(Kind::kHypotheses);
  ASSERT_NE(decision, nullptr);
  EXPECT_EQ(decision->time_s, 7100 + 1260);  // not 6606 + 1260: counted from the gap
  EXPECT_NE(decision->hypotheses->ranked.front().verdict, Verdict::kNotTried);
}

// ---- bad samples --------------------------------------------------------------------

TEST(AircraftMonitorStateMachine, ANonFiniteChannelIsRejectedCountedAndChangesNothing) {
  auto monitor = Monitor(AugurMode(), Library(), 7);
  ASSERT_TRUE(monitor.Observe(SampleAt(10, 7)).ok());
  int expected = 0;
  const auto check = [&](TelemetrySample bad, const std::string& detail) {
    SCOPED_TRACE(detail);
    const MonitorState state = monitor.state();
    const std::int64_t seen = monitor.samples_seen();
    auto events = monitor.Observe(bad);
    ASSERT_TRUE(events.ok());
    ASSERT_EQ(events->size(), 1u);  // no other event
    const MonitorEvent& e = events->front();
    EXPECT_EQ(e.kind, Kind::kSampleRejected);
    EXPECT_EQ(e.rejected, RejectCause::kNonFinite);
    EXPECT_EQ(e.state, state);
    EXPECT_FALSE(e.alarm.has_value());
    EXPECT_FALSE(e.hypotheses.has_value());
    EXPECT_EQ(e.detail, detail);
    EXPECT_EQ(monitor.rejected(RejectCause::kNonFinite), ++expected);
    EXPECT_EQ(monitor.state(), state);
    EXPECT_EQ(monitor.samples_seen(), seen);
    EXPECT_EQ(monitor.last_sample_time_s(), 10.0);
  };
  TelemetrySample s = SampleAt(11, 7);
  s.lift_lbf = kNaN;
  check(s, "lift_lbf is not finite");
  s = SampleAt(11, 7);
  s.airspeed_ft_s = -kInf;
  check(s, "airspeed_ft_s is not finite");
  s = SampleAt(11, 7);
  s.pde = kInf;  // an input channel the models read too
  check(s, "pde is not finite");
  s = SampleAt(11, 7);
  s.range_ft = kNaN;  // a channel no model reads: still rejected
  check(s, "range_ft is not finite");
  s = SampleAt(kNaN, 7);
  check(s, "t_s is not finite");
  EXPECT_EQ(monitor.rejected(RejectCause::kNotIncreasing), 0);
  EXPECT_EQ(monitor.rejected(RejectCause::kWrongAircraft), 0);
  // The time of a rejected sample is not taken: the good sample at 11 s is accepted.
  auto good = monitor.Observe(SampleAt(11, 7));
  ASSERT_TRUE(good.ok());
  EXPECT_TRUE(good->empty());
  EXPECT_EQ(monitor.samples_seen(), 2);
  EXPECT_EQ(monitor.last_sample_time_s(), 11.0);
}

// pde and ptr are perturbation levels that models learned from them read as they come
// (the listing's PDE and PTR, 1..3): anything but a whole level 0..4 (0 unknown, 4 the
// saturation level above 3) would make such a model fail on the row, so such a sample
// is refused.
TEST(AircraftMonitorStateMachine, ALevelChannelAModelReadsThatIsNotALevelIsRejectedCountedAndChangesNothing) {
  static const Snapshot levels_library = std::make_shared<const library::LibrarySnapshot>(LearnLibrary({"pde", "ptr"}));
  auto monitor = Monitor(AugurMode(), levels_library, 7);
  ASSERT_TRUE(monitor.Observe(SampleAt(10, 7)).ok());
  int expected = 0;
  for (const auto& [field, value, detail] : {std::tuple{&TelemetrySample::pde, 1.5, "pde = 1.5 is not a level 0..4"},
                                             std::tuple{&TelemetrySample::pde, 5.0, "pde = 5 is not a level 0..4"},
                                             std::tuple{&TelemetrySample::ptr, -1.0, "ptr = -1 is not a level 0..4"}}) {
    SCOPED_TRACE(detail);
    TelemetrySample bad = SampleAt(11, 7);
    bad.*field = value;
    auto events = monitor.Observe(bad);
    ASSERT_TRUE(events.ok()) << events.status().message();
    ASSERT_EQ(events->size(), 1u);
    EXPECT_EQ(events->front().kind, Kind::kSampleRejected);
    EXPECT_EQ(events->front().rejected, RejectCause::kNotALevel);
    EXPECT_EQ(events->front().detail, detail);
    EXPECT_EQ(monitor.rejected(RejectCause::kNotALevel), ++expected);
    EXPECT_EQ(monitor.samples_seen(), 1);
    EXPECT_EQ(monitor.last_sample_time_s(), 10.0);
  }
  // Unknown (0) and every whole level are taken.
  double t = 11;
  for (const double level : {0.0, 1.0, 3.0, 4.0}) {
    TelemetrySample good = SampleAt(t++, 7);
    good.pde = good.ptr = level;
    auto events = monitor.Observe(good);
    ASSERT_TRUE(events.ok()) << level << ": " << events.status().message();
    EXPECT_TRUE(events->empty()) << level;
  }
  EXPECT_EQ(monitor.samples_seen(), 5);
  EXPECT_EQ(monitor.rejected(RejectCause::kNonFinite), 0);
}

// The thesis's library reads the pilot's inputs as the trims: levels a publisher sends,
// or makes up, are not read, and so not refused.
TEST(AircraftMonitorStateMachine, LevelsNoModelReadsAreTakenAsTheyCome) {
  auto monitor = Monitor(AugurMode(), Library(), 7);
  double t = 10;
  for (const double level : {0.0, 1.5, 2.5, -1.0, 7.0}) {
    TelemetrySample sample = SampleAt(t++, 7);
    sample.pde = sample.ptr = level;
    auto events = monitor.Observe(sample);
    ASSERT_TRUE(events.ok()) << level << ": " << events.status().message();
    EXPECT_TRUE(events->empty()) << level;
  }
  EXPECT_EQ(monitor.samples_seen(), 5);
  EXPECT_EQ(monitor.rejected(RejectCause::kNotALevel), 0);
}

TEST(AircraftMonitorStateMachine, NonFiniteSamplesInEveryStateLeaveTheDecisionsUnchanged) {
  // The B4-only run of above, with a NaN sample half a second after every sample of
  // every 97th second: warming up, nominal, stabilising, collecting, unrecognised.
  const auto clean = Between(Accident("B747", 8000), kAugurStart_s);
  std::vector<TelemetrySample> dirty;
  int injected = 0;
  for (const auto& s : clean) {
    dirty.push_back(s);
    if (static_cast<long>(s.time_s) % 97 == 0) {
      TelemetrySample bad = s;
      bad.time_s += 0.5;
      bad.flight_path_rad = kNaN;
      dirty.push_back(bad);
      ++injected;
    }
  }
  auto a = Monitor(AugurMode(), OnlyB4());
  auto b = Monitor(AugurMode(), OnlyB4());
  const MonitorRun ra = Feed(a, clean);
  const MonitorRun rb = Feed(b, dirty);
  std::vector<const MonitorEvent*> kept;
  std::set<MonitorState> states_rejected_in;
  for (const auto& e : rb.events) {
    if (e.kind == Kind::kSampleRejected) {
      EXPECT_EQ(e.rejected, RejectCause::kNonFinite);
      states_rejected_in.insert(e.state);
    } else {
      kept.push_back(&e);
    }
  }
  std::vector<const MonitorEvent*> all;
  for (const auto& e : ra.events) all.push_back(&e);
  EXPECT_EQ(Describe(kept), Describe(all));
  EXPECT_EQ(b.rejected(RejectCause::kNonFinite), injected);
  EXPECT_EQ(b.samples_seen(), a.samples_seen());
  EXPECT_EQ(b.samples_seen(), static_cast<std::int64_t>(clean.size()));
  EXPECT_EQ(states_rejected_in,
            (std::set<MonitorState>{MonitorState::kWarmingUp, MonitorState::kNominal, MonitorState::kStabilising,
                                    MonitorState::kCollecting, MonitorState::kUnrecognised}));
}

TEST(AircraftMonitorStateMachine, TimeGoingBackwardsOrRepeatedIsRejectedAsNotIncreasing) {
  auto monitor = Monitor(AugurMode());
  ASSERT_TRUE(monitor.Observe(SampleAt(10)).ok());
  ASSERT_TRUE(monitor.Observe(SampleAt(11)).ok());
  int expected = 0;
  for (const double t : {11.0, 10.0, 9.5, -3.0, 11.0, 10.999}) {
    SCOPED_TRACE(t);
    auto events = monitor.Observe(SampleAt(t));
    ASSERT_TRUE(events.ok());
    ASSERT_EQ(events->size(), 1u);
    EXPECT_EQ(events->front().kind, Kind::kSampleRejected);
    EXPECT_EQ(events->front().rejected, RejectCause::kNotIncreasing);
    EXPECT_EQ(events->front().time_s, t);
    EXPECT_EQ(events->front().state, MonitorState::kWarmingUp);
    EXPECT_EQ(monitor.rejected(RejectCause::kNotIncreasing), ++expected);
  }
  EXPECT_EQ(monitor.samples_seen(), 2);
  EXPECT_EQ(monitor.last_sample_time_s(), 11.0);
  EXPECT_EQ(monitor.rejected(RejectCause::kNonFinite), 0);
  // Time going on again is accepted.
  auto events = monitor.Observe(SampleAt(11.001));
  ASSERT_TRUE(events.ok());
  EXPECT_TRUE(events->empty());
  EXPECT_EQ(monitor.samples_seen(), 3);
}

TEST(AircraftMonitorStateMachine, TimeGoingBackwardsInNominalLeavesTheDecisionsUnchanged) {
  // The flight replayed with a stale sample (5 s old) after every 50th: nominal at 5700
  // s and the B747 alarm at 6006 s as without.
  const auto clean = Between(Accident("B747", 6100), kAugurStart_s);
  std::vector<TelemetrySample> dirty;
  int stale = 0;
  for (std::size_t i = 0; i < clean.size(); ++i) {
    dirty.push_back(clean[i]);
    if (i % 50 == 49) dirty.push_back(clean[i - 5]), ++stale;
  }
  auto monitor = Monitor(AugurMode());
  const MonitorRun run = Feed(monitor, dirty);
  EXPECT_EQ(monitor.rejected(RejectCause::kNotIncreasing), stale);
  EXPECT_EQ(monitor.samples_seen(), static_cast<std::int64_t>(clean.size()));
  EXPECT_EQ(run.Of(Kind::kSampleRejected).size(), static_cast<std::size_t>(stale));
  ASSERT_NE(run.Entered(MonitorState::kNominal), nullptr);
  EXPECT_EQ(run.Entered(MonitorState::kNominal)->time_s, kAugurNominal_s);
  ASSERT_EQ(run.Of(Kind::kAlarm).size(), 1u);
  EXPECT_EQ(run.Of(Kind::kAlarm)[0]->time_s, kB747Alarm_s);
}

// One sample's verdict: the cause it was refused for, or nullopt when accepted.
std::optional<RejectCause> Refusal(AircraftMonitor& monitor, double time_s) {
  auto events = monitor.Observe(SampleAt(time_s));
  EXPECT_TRUE(events.ok()) << time_s << ": " << events.status().message();
  for (const auto& e : *events)
    if (e.kind == Kind::kSampleRejected) return e.rejected;
  return std::nullopt;
}

TEST(AircraftMonitorStateMachine, ATimeBeyondTheRepresentableRangeIsRefusedAndChangesNothing) {
  auto monitor = Monitor(AugurMode());
  // The first sample of a feed has no time to be compared with: only its range counts.
  auto first = monitor.Observe(SampleAt(-1e300));
  ASSERT_TRUE(first.ok());
  ASSERT_EQ(first->size(), 1u);
  EXPECT_EQ(first->front().rejected, RejectCause::kTimeRange);
  EXPECT_EQ(first->front().detail, "t = -1e+300 s is beyond ±1e+10 s");
  EXPECT_EQ(Refusal(monitor, 0), std::nullopt);
  for (const double t : {1e300, 2.4e11, -2.4e11, 1.0000001e10})
    EXPECT_EQ(Refusal(monitor, t), RejectCause::kTimeRange) << t;
  EXPECT_EQ(monitor.rejected(RejectCause::kTimeRange), 5);
  EXPECT_EQ(monitor.rejected(RejectCause::kTimeJump), 0);
  EXPECT_EQ(monitor.samples_seen(), 1);
  EXPECT_EQ(Refusal(monitor, 1), std::nullopt);
}

TEST(AircraftMonitorStateMachine, ASampleMoreThanMaxTimeJumpAheadIsRefusedAndTheFeedGoesOn) {
  auto monitor = Monitor(AugurMode());  // max_time_jump_s 3600
  ASSERT_EQ(Refusal(monitor, 10), std::nullopt);
  auto events = monitor.Observe(SampleAt(10 + 3600.5));
  ASSERT_TRUE(events.ok());
  ASSERT_EQ(events->size(), 1u);
  EXPECT_EQ(events->front().rejected, RejectCause::kTimeJump);
  EXPECT_EQ(events->front().detail, "t = 3610.5 s is 3600.5 s after 10 s (max_time_jump_s 3600)");
  for (double t = 11; t <= 20; ++t) EXPECT_EQ(Refusal(monitor, t), std::nullopt) << t;
  EXPECT_EQ(monitor.samples_seen(), 11);
  EXPECT_EQ(monitor.rejected(RejectCause::kTimeJump), 1);
  EXPECT_EQ(monitor.rejected(RejectCause::kNotIncreasing), 0);
  EXPECT_EQ(monitor.time_base_restarts(), 0);
}

TEST(AircraftMonitorStateMachine, AfterAnAcceptedSampleAheadTheRealFeedLosesTwoSamplesThenItsTimeBaseRestarts) {
  auto monitor = Monitor(AugurMode());
  for (const double t : {10.0, 11.0, 11.0 + 1800}) ASSERT_EQ(Refusal(monitor, t), std::nullopt) << t;  // a gap
  EXPECT_EQ(Refusal(monitor, 12), RejectCause::kNotIncreasing);
  EXPECT_EQ(Refusal(monitor, 13), RejectCause::kNotIncreasing);
  auto third = monitor.Observe(SampleAt(14));  // kRestartSamples = 3 in a row, 1 s apart
  ASSERT_TRUE(third.ok());
  ASSERT_EQ(third->size(), 1u);
  EXPECT_EQ(third->front().kind, Kind::kTimeBaseRestarted);
  EXPECT_EQ(third->front().detail,
            "3 samples in a row agree on t = 14 s, after 1811 s: the feed's time base restarted");
  EXPECT_EQ(monitor.last_sample_time_s(), 14.0);
  for (double t = 15; t <= 30; ++t) EXPECT_EQ(Refusal(monitor, t), std::nullopt) << t;
  EXPECT_EQ(monitor.time_base_restarts(), 1);
  EXPECT_EQ(monitor.rejected(RejectCause::kNotIncreasing), 2);
  EXPECT_EQ(monitor.samples_seen(), 4 + 16);
}

TEST(AircraftMonitorStateMachine, ThreeSamplesInARowOnAFarTimeBaseRestartItAndOthersDoNot) {
  auto monitor = Monitor(AugurMode());
  ASSERT_EQ(Refusal(monitor, 10), std::nullopt);
  // Far samples between real ones never make a run; nor do far ones further apart than
  // the watch's gap (6 s).
  for (double t = 11; t < 15; ++t) {
    EXPECT_EQ(Refusal(monitor, 1e6 + t), RejectCause::kTimeJump);
    EXPECT_EQ(Refusal(monitor, t), std::nullopt);
  }
  for (const double t : {2e6, 2e6 + 7, 2e6 + 14}) EXPECT_EQ(Refusal(monitor, t), RejectCause::kTimeJump);
  EXPECT_EQ(monitor.time_base_restarts(), 0);
  // A publisher whose clock really moved on: the third sample is taken.
  EXPECT_EQ(Refusal(monitor, 5e6), RejectCause::kTimeJump);
  EXPECT_EQ(Refusal(monitor, 5e6 + 1), RejectCause::kTimeJump);
  EXPECT_EQ(Refusal(monitor, 5e6 + 2), std::nullopt);
  EXPECT_EQ(Refusal(monitor, 5e6 + 3), std::nullopt);
  EXPECT_EQ(monitor.time_base_restarts(), 1);
  EXPECT_EQ(monitor.last_sample_time_s(), 5e6 + 3);
}

TEST(AircraftMonitorStateMachine, APublisherWhoseClockStartsAgainIsStillWatchedAndTheAccidentAlarms) {
  // The B747 flight whose publisher restarts at 5000 s with its clock 1998 s back (a
  // whole number of B4's 6 s rows, so the grid reads the same samples): two samples
  // refused, the time base restarts on the third, the watch's windows restart as after
  // a gap, and the accident's alarm comes on the same row, 1998 s earlier by the clock.
  constexpr double kShift_s = 1998;
  std::vector<TelemetrySample> restarted = Between(Accident("B747", 6100), kAugurStart_s, 5000);
  for (auto s : Between(Accident("B747", 6100), 5000)) {
    s.time_s -= kShift_s;
    restarted.push_back(s);
  }
  auto monitor = Monitor(AugurMode());
  const MonitorRun run = Feed(monitor, restarted);
  EXPECT_EQ(monitor.rejected(RejectCause::kNotIncreasing), 2);
  ASSERT_EQ(run.Of(Kind::kTimeBaseRestarted).size(), 1u);
  EXPECT_EQ(run.Of(Kind::kTimeBaseRestarted)[0]->time_s, 5002 - kShift_s);
  ASSERT_EQ(run.Of(Kind::kAlarm).size(), 1u);
  EXPECT_EQ(run.Of(Kind::kAlarm)[0]->time_s, kB747Alarm_s - kShift_s);
}

TEST(AircraftMonitorStateMachine, AnotherAircraftsSampleIsRejectedWhateverElseIsWrongWithIt) {
  auto monitor = Monitor(AugurMode(), Library(), 7);
  ASSERT_TRUE(monitor.Observe(SampleAt(10, 7)).ok());
  TelemetrySample other = SampleAt(12, 8);
  TelemetrySample other_nan = SampleAt(13, 8);
  other_nan.lift_lbf = kNaN;
  TelemetrySample other_old = SampleAt(5, 0);
  int expected = 0;
  for (const auto& s : {other, other_nan, other_old}) {
    auto events = monitor.Observe(s);
    ASSERT_TRUE(events.ok());
    ASSERT_EQ(events->size(), 1u);
    EXPECT_EQ(events->front().rejected, RejectCause::kWrongAircraft);
    EXPECT_EQ(events->front().detail, "sample of aircraft " + std::to_string(s.aircraft_id));
    EXPECT_EQ(monitor.rejected(RejectCause::kWrongAircraft), ++expected);
  }
  EXPECT_EQ(monitor.rejected(RejectCause::kNonFinite), 0);
  EXPECT_EQ(monitor.rejected(RejectCause::kNotIncreasing), 0);
  EXPECT_EQ(monitor.samples_seen(), 1);
  EXPECT_EQ(monitor.last_sample_time_s(), 10.0);
  // Aircraft 7's own sample at 12 s is still in order.
  auto events = monitor.Observe(SampleAt(12, 7));
  ASSERT_TRUE(events.ok());
  EXPECT_TRUE(events->empty());
  EXPECT_EQ(monitor.aircraft(), 7);
}

// ---- configuration -----------------------------------------------------------------

struct BadField {
  const char* field;  // the name the error must carry
  std::function<void(MonitorConfig&)> spoil;
};

TEST(AircraftMonitorStateMachine, TheDefaultConfigurationsAreValid) {
  EXPECT_TRUE(AugurMode().Validate().ok());
  EXPECT_TRUE(ThesisMode().Validate().ok());
  EXPECT_TRUE(AugurScoringConfig{}.Validate().ok());
}

TEST(AircraftMonitorStateMachine, ConfigurationErrorsNameTheField) {
  const std::vector<BadField> bad = {
      {"initial model", [](MonitorConfig& c) { c.initial_model.clear(); }},
      {"detector.thesis.warmup_rows", [](MonitorConfig& c) { c.detector.thesis.warmup_rows = 0; }},
      {"detector.augur.warmup_rows", [](MonitorConfig& c) { c.detector.augur.warmup_rows = 2; }},
      {"consultation.stabilisation_s", [](MonitorConfig& c) { c.consultation.stabilisation_s = -1; }},
      {"consultation.stabilisation_s", [](MonitorConfig& c) { c.consultation.stabilisation_s = kNaN; }},
      {"consultation.stabilisation_s", [](MonitorConfig& c) { c.consultation.stabilisation_s = kInf; }},
      {"max_gap_s", [](MonitorConfig& c) { c.max_gap_s = 0; }},
      {"max_gap_s", [](MonitorConfig& c) { c.max_gap_s = -6; }},
      {"max_gap_s", [](MonitorConfig& c) { c.max_gap_s = kNaN; }},
      {"scoring.floor", [](MonitorConfig& c) { c.scoring.floor = 0; }},
      {"scoring.floor", [](MonitorConfig& c) { c.scoring.floor = 1; }},
      {"scoring.level_weight", [](MonitorConfig& c) { c.scoring.level_weight = -1; }},
      {"scoring.level_weight", [](MonitorConfig& c) { c.scoring.level_weight = kNaN; }},
      {"scoring.accept_bits", [](MonitorConfig& c) { c.scoring.accept_bits = kInf; }},
      {"scoring.early_accept_bits", [](MonitorConfig& c) { c.scoring.early_accept_bits = kNaN; }},
      {"scoring.decisive_margin_bits", [](MonitorConfig& c) { c.scoring.decisive_margin_bits = -0.5; }},
      {"scoring.min_rows", [](MonitorConfig& c) { c.scoring.min_rows = 2; }},
      {"scoring.max_operating_shift", [](MonitorConfig& c) { c.scoring.max_operating_shift = 0; }},
      {"scoring.stabilisation_s", [](MonitorConfig& c) { c.scoring.stabilisation_s = -1; }},
      {"scoring.stabilisation_s", [](MonitorConfig& c) { c.scoring.stabilisation_s = kInf; }},
      {"scoring.consult_every_s", [](MonitorConfig& c) { c.scoring.consult_every_s = 0; }},
      {"scoring.consult_every_s", [](MonitorConfig& c) { c.scoring.consult_every_s = kInf; }},
  };
  for (const auto& [field, spoil] : bad) {
    for (MonitorConfig config : {AugurMode(), ThesisMode()}) {
      spoil(config);
      SCOPED_TRACE(std::string(field) + " in " + DecisionModeName(config.detector.mode) + " mode");
      const Status status = config.Validate();
      ASSERT_FALSE(status.ok());
      EXPECT_NE(status.message().find(field), std::string::npos) << status.message();
      // The monitor refuses it with the same message.
      auto monitor = AircraftMonitor::Create(0, Library(), config);
      ASSERT_FALSE(monitor.ok());
      EXPECT_EQ(monitor.status().message(), status.message());
      // The scoring's own check names its fields the same way.
      if (std::string(field).starts_with("scoring.")) {
        const Status scoring = config.scoring.Validate();
        ASSERT_FALSE(scoring.ok());
        EXPECT_EQ(scoring.message(), status.message());
      }
    }
  }
}

TEST(AircraftMonitorStateMachine, TheLibraryAndTheInitialModelAreChecked) {
  EXPECT_FALSE(AircraftMonitor::Create(0, nullptr, AugurMode()).ok());
  MonitorConfig config;
  config.initial_model = "B99";
  auto monitor = AircraftMonitor::Create(0, Library(), config);
  ASSERT_FALSE(monitor.ok());
  EXPECT_NE(monitor.status().message().find("'B99'"), std::string::npos);
  config.initial_model = "B747";  // disabled in the B4-only library
  EXPECT_FALSE(AircraftMonitor::Create(0, OnlyB4(), config).ok());
  EXPECT_TRUE(AircraftMonitor::Create(0, Library(), config).ok());
}

// The consultation's row counts are checked by name.
TEST(AircraftMonitorStateMachine, ConsultationRowErrorsNameTheField) {
  MonitorConfig config;
  config.consultation.past_rows = 2;
  EXPECT_NE(config.Validate().message().find("consultation.past_rows"), std::string::npos)
      << config.Validate().message();
  config = MonitorConfig{};
  config.consultation.future_rows = 0;
  EXPECT_NE(config.Validate().message().find("consultation.future_rows"), std::string::npos)
      << config.Validate().message();
}

// scoring.min_rows above the consultation's past + future rows (210) could never be
// met: refused when the monitor is created, not at its first consultation.
TEST(AircraftMonitorStateMachine, MinRowsAboveTheConsultationsRowsIsRefusedAtCreation) {
  MonitorConfig config;
  config.scoring.min_rows = 211;
  const Status status = config.Validate();
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.message().find("scoring.min_rows"), std::string::npos) << status.message();
}

// The Augur detector's settings are checked by name; a NaN threshold or drift would
// otherwise silence the detector.
TEST(AircraftMonitorStateMachine, AugurDetectorErrorsNameTheField) {
  const std::vector<BadField> bad = {
      {"detector.augur.floor", [](MonitorConfig& c) { c.detector.augur.floor = 0; }},
      {"detector.augur.prior_weight", [](MonitorConfig& c) { c.detector.augur.prior_weight = -1; }},
      {"detector.augur.threshold_bits", [](MonitorConfig& c) { c.detector.augur.threshold_bits = kNaN; }},
      {"detector.augur.drift_bits", [](MonitorConfig& c) { c.detector.augur.drift_bits = kNaN; }},
  };
  for (const auto& [field, spoil] : bad) {
    MonitorConfig config;
    spoil(config);
    const Status status = config.Validate();
    EXPECT_FALSE(status.ok()) << field;
    EXPECT_NE(status.message().find(field), std::string::npos) << field << ": " << status.message();
  }
}

}  // namespace
}  // namespace augur::service
