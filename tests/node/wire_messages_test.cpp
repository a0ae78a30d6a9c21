// The service's side of the wire (service/node/wire_messages.h): Telemetry read into
// the monitor's sample, and the Alarm, Hypotheses, MonitorStatus and ServiceHealth
// samples built from the fleet's records, with their bounded strings and sequences
// (idl/augur.idl). The library is the thesis's printed FMB4 and FMB747
// (tests/library/thesis_models.h), whose source models are known by hand.
#include "wire_messages.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cstring>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "augur/library/model_validation.h"
#include "augur/service/fleet.h"
#include "thesis_models.h"

namespace augur::service::node {
namespace {

namespace v1 = ::augur::library::v1;
using Snapshot = std::shared_ptr<const library::LibrarySnapshot>;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

library::LoadedModel Loaded(const v1::Model& stored, const v1::Model& runnable) {
  auto model = library::ToGenerativeModel(runnable);
  EXPECT_TRUE(model.ok()) << model.status().message();
  return {stored, std::move(model).value()};
}

// FMB4 and FMB747 of thesis 5.3-5.4 (outputs l, v, γ: lift_lbf, airspeed_ft_s,
// flight_path_rad), B747 with a strategy, and "B4-reordered": FMB4's source model with
// its outputs listed γ, l, v (only its stored variables are read here).
Snapshot ThesisLibrary() {
  static const Snapshot library = [] {
    library::LibrarySnapshot s;
    v1::Model b747 = library::testing::ThesisB747();
    b747.mutable_strategy()->set_text("reduce speed; keep the approach configuration");
    v1::Model reordered = library::testing::ThesisB4();
    reordered.set_name("B4-reordered");
    auto* variables = reordered.mutable_variables();  // pde, ptr, l, v, ga
    variables->SwapElements(3, 4);                    // pde, ptr, l, ga, v
    variables->SwapElements(2, 3);                    // pde, ptr, ga, l, v
    for (const v1::Model& m : {library::testing::ThesisB4(), b747}) {
      s.all.push_back(m);
      s.models.push_back(Loaded(m, m));
    }
    s.all.push_back(reordered);
    s.models.push_back(Loaded(reordered, library::testing::ThesisB4()));
    return std::make_shared<const library::LibrarySnapshot>(std::move(s));
  }();
  return library;
}

std::string Text(const char* bounded) { return bounded; }

// ---- Telemetry -----------------------------------------------------------------------

TEST(WireMessages, FromWireCopiesEveryField) {
  augur_wire_Telemetry w{};
  w.aircraft_id = 42;
  w.time_s = 1;
  w.pde = 2;
  w.ptr = 3;
  w.elevator_rad = 4;
  w.elevator_trim_rad = 5;
  w.thrust_lbf = 6;
  w.thrust_trim_lbf = 7;
  w.lift_lbf = 8;
  w.drag_lbf = 9;
  w.airspeed_ft_s = 10;
  w.flight_path_rad = 11;
  w.pitch_rad = 12;
  w.pitch_rate_rad_s = 13;
  w.alpha_rad = 14;
  w.altitude_ft = 15;
  w.range_ft = 16;
  const TelemetrySample s = FromWire(w);
  EXPECT_EQ(s.aircraft_id, 42);
  EXPECT_EQ(s.time_s, 1);
  EXPECT_EQ(s.pde, 2);
  EXPECT_EQ(s.ptr, 3);
  EXPECT_EQ(s.elevator_rad, 4);
  EXPECT_EQ(s.elevator_trim_rad, 5);
  EXPECT_EQ(s.thrust_lbf, 6);
  EXPECT_EQ(s.thrust_trim_lbf, 7);
  EXPECT_EQ(s.lift_lbf, 8);
  EXPECT_EQ(s.drag_lbf, 9);
  EXPECT_EQ(s.airspeed_ft_s, 10);
  EXPECT_EQ(s.flight_path_rad, 11);
  EXPECT_EQ(s.pitch_rad, 12);
  EXPECT_EQ(s.pitch_rate_rad_s, 13);
  EXPECT_EQ(s.alpha_rad, 14);
  EXPECT_EQ(s.altitude_ft, 15);
  EXPECT_EQ(s.range_ft, 16);
  // Every channel the monitor reads, by name, got its own value: 1..16 in column order.
  double expected = 1;
  for (const auto& channel : TelemetryChannels()) EXPECT_EQ(s.*channel.member, expected++) << channel.name;
  EXPECT_EQ(expected, 17);
}

TEST(WireMessages, FromWireCarriesANaNUnchangedForTheMonitorToReject) {
  augur_wire_Telemetry w{};
  w.lift_lbf = kNaN;
  EXPECT_TRUE(std::isnan(FromWire(w).lift_lbf));
}

// ---- Alarm ---------------------------------------------------------------------------

// A row of B4's in Augur mode: levels of pde, ptr, l, v, γ; l above its range, v below.
Judgement AugurRow(double time_s) {
  Judgement j{};
  j.time_s = time_s;
  j.alarm = true;
  j.levels = {1, 3, 4, 0, 2};
  j.saturation = {+1, -1, 0};
  j.surprise_bits = {5.5, 7.25, 0.125};
  j.evidence = 23.5;
  j.saturation_alarm = false;
  return j;
}

AlarmRecord Raised(const std::string& model, Judgement row) {
  AlarmRecord alarm;
  alarm.state = AlarmState::kRaised;
  alarm.since_s = row.time_s;
  alarm.raised_s = row.time_s;
  alarm.watching_model = model;
  if (const auto* loaded = ThesisLibrary()->Find(model))  // as the fleet records them when the alarm is raised
    for (const auto& v : loaded->stored.variables())
      if (v.role() == library::v1::ROLE_OUTPUT) alarm.output_fields.push_back(v.telemetry_field());
  alarm.evidence = std::move(row);
  return alarm;
}

TEST(WireMessages, ARaisedAlarmListsTheWatchingModelsOutputsByFieldNameWithTheirEvidence) {
  const AlarmMessage message(7, Raised("B4", AugurRow(6006)), DecisionMode::kAugur);
  const augur_wire_Alarm& a = message.sample();
  EXPECT_EQ(a.aircraft_id, 7);
  EXPECT_EQ(a.state, augur_wire_ALARM_RAISED);
  EXPECT_EQ(a.since_s, 6006);
  EXPECT_EQ(a.raised_s, 6006);
  EXPECT_EQ(a.mode, augur_wire_MODE_AUGUR);
  EXPECT_EQ(Text(a.watching_model), "B4");
  EXPECT_EQ(a.surprise_cusum_bits, 23.5);
  EXPECT_EQ(a.filter_average_levels, 0);  // thesis mode's field
  EXPECT_FALSE(a.saturation_alarm);
  EXPECT_EQ(Text(a.recognised_model), "");
  EXPECT_EQ(a.recognition_confidence, 0);
  // FMB4's outputs l, v, γ after the inputs pde, ptr: levels[2..4].
  ASSERT_EQ(a.outputs._length, 3u);
  EXPECT_EQ(a.outputs._maximum, 3u);
  const struct {
    const char* field;
    int level;
    int saturation;
    double surprise_bits;
  } expected[] = {{"lift_lbf", 4, +1, 5.5}, {"airspeed_ft_s", 0, -1, 7.25}, {"flight_path_rad", 2, 0, 0.125}};
  for (std::size_t k = 0; k < 3; ++k) {
    const augur_wire_AlarmOutput& o = a.outputs._buffer[k];
    SCOPED_TRACE(expected[k].field);
    EXPECT_EQ(Text(o.output), expected[k].field);
    EXPECT_EQ(o.measured_level, expected[k].level);
    EXPECT_EQ(static_cast<int>(o.saturation), expected[k].saturation);
    EXPECT_EQ(o.surprise_bits, expected[k].surprise_bits);
    EXPECT_EQ(o.forecast_error_levels, 0);  // thesis mode's
    EXPECT_FALSE(o.guessed_forecast);
  }
}

TEST(WireMessages, TheAlarmsOutputsFollowTheModelsOutputOrderNotTheTelemetrys) {
  // B4-reordered lists its outputs γ, l, v: the row's output columns are in that order.
  const AlarmMessage message(7, Raised("B4-reordered", AugurRow(6006)), DecisionMode::kAugur);
  const auto& outputs = message.sample().outputs;
  ASSERT_EQ(outputs._length, 3u);
  EXPECT_EQ(Text(outputs._buffer[0].output), "flight_path_rad");
  EXPECT_EQ(Text(outputs._buffer[1].output), "lift_lbf");
  EXPECT_EQ(Text(outputs._buffer[2].output), "airspeed_ft_s");
  EXPECT_EQ(outputs._buffer[0].measured_level, 4);  // the first output's level, whatever its name
}

TEST(WireMessages, AThesisModeAlarmCarriesTheForecastErrorsAndTheFilterAverage) {
  Judgement j{};
  j.time_s = 6012;
  j.alarm = true;
  j.levels = {2, 2, 3, 1, 2};
  j.saturation = {0, 0, 0};
  j.errors = {-2, 1, 0};
  j.guessed = {false, true, false};
  j.evidence = 1.6666666666666667;  // (2 + 1 + 2) / 3
  j.saturation_alarm = true;
  const AlarmMessage message(3, Raised("B4", j), DecisionMode::kThesis);
  const augur_wire_Alarm& a = message.sample();
  EXPECT_EQ(a.mode, augur_wire_MODE_THESIS);
  EXPECT_EQ(a.filter_average_levels, 1.6666666666666667);
  EXPECT_EQ(a.surprise_cusum_bits, 0);
  EXPECT_TRUE(a.saturation_alarm);
  ASSERT_EQ(a.outputs._length, 3u);
  EXPECT_EQ(a.outputs._buffer[0].forecast_error_levels, -2);
  EXPECT_EQ(a.outputs._buffer[1].forecast_error_levels, 1);
  EXPECT_TRUE(a.outputs._buffer[1].guessed_forecast);
  EXPECT_FALSE(a.outputs._buffer[0].guessed_forecast);
  EXPECT_EQ(a.outputs._buffer[0].surprise_bits, 0);
  EXPECT_EQ(a.outputs._buffer[2].measured_level, 2);
}

TEST(WireMessages, AClearAlarmHasNoRaisedTimeAndNoOutputs) {
  AlarmRecord clear;  // a newly heard aircraft's
  const AlarmMessage fresh(9, clear, DecisionMode::kAugur);
  EXPECT_EQ(fresh.sample().state, augur_wire_ALARM_CLEAR);
  EXPECT_EQ(fresh.sample().raised_s, 0);
  EXPECT_EQ(fresh.sample().outputs._length, 0u);
  EXPECT_EQ(Text(fresh.sample().watching_model), "");
  // raised_s is 0 while CLEAR whatever the record holds.
  clear.raised_s = 4000;
  clear.since_s = 3000;
  const AlarmMessage message(9, clear, DecisionMode::kAugur);
  EXPECT_EQ(message.sample().raised_s, 0);
  EXPECT_EQ(message.sample().since_s, 3000);
  EXPECT_EQ(message.sample().outputs._length, 0u);
}

TEST(WireMessages, ARecognisedAlarmNamesTheModelAndKeepsTheRaisingRow) {
  AlarmRecord alarm = Raised("B4", AugurRow(6006));
  alarm.state = AlarmState::kRecognised;
  alarm.since_s = 7486;
  alarm.recognised_model = "B747";
  alarm.confidence = 0.875;
  const AlarmMessage message(7, alarm, DecisionMode::kAugur);
  EXPECT_EQ(message.sample().state, augur_wire_ALARM_RECOGNISED);
  EXPECT_EQ(message.sample().since_s, 7486);
  EXPECT_EQ(message.sample().raised_s, 6006);
  EXPECT_EQ(Text(message.sample().recognised_model), "B747");
  EXPECT_EQ(message.sample().recognition_confidence, 0.875);
  EXPECT_EQ(message.sample().outputs._length, 3u);
}

TEST(WireMessages, AWatchingModelGoneFromTheLibraryStillListsItsOutputsByNumber) {
  const AlarmMessage message(7, Raised("B13-retired", AugurRow(6006)), DecisionMode::kAugur);
  const auto& outputs = message.sample().outputs;
  ASSERT_EQ(outputs._length, 3u);
  EXPECT_EQ(Text(outputs._buffer[0].output), "output 1");
  EXPECT_EQ(Text(outputs._buffer[2].output), "output 3");
  EXPECT_EQ(outputs._buffer[1].measured_level, 0);
}

TEST(WireMessages, ALongModelNameIsCutToTheBoundWithDots) {
  // A name of 70 characters in a string<64>: 61 of them and "...".
  const std::string name(70, 'M');
  const AlarmMessage message(7, Raised(name, AugurRow(6006)), DecisionMode::kAugur);
  EXPECT_EQ(Text(message.sample().watching_model), std::string(61, 'M') + "...");
  // 64 characters fit as they are.
  const AlarmMessage fits(7, Raised(std::string(64, 'N'), AugurRow(6006)), DecisionMode::kAugur);
  EXPECT_EQ(Text(fits.sample().watching_model), std::string(64, 'N'));
}

// ---- Hypotheses ------------------------------------------------------------------------

ModelEvidence Evidence(const std::string& model, int position, Verdict verdict, std::vector<std::string> reasons) {
  ModelEvidence e{};
  e.model = model;
  e.priority_position = position;
  e.verdict = verdict;
  e.reasons = std::move(reasons);
  return e;
}

TEST(WireMessages, HypothesesKeepTheRankingTheReasonsAndTheScores) {
  ConsultationResult result;
  result.ranked.push_back(Evidence("B747", 2, Verdict::kAccepted, {"scores 0.21 bits per row"}));
  result.ranked.push_back(Evidence("B5", 3, Verdict::kPutAside, {"scores 1.9 bits per row", "short data"}));
  result.ranked.push_back(Evidence("B4", 1, Verdict::kRejected, {"its operating point moved"}));
  result.ranked[0].rows = 61;
  result.ranked[0].score_bits = 0.21;
  result.ranked[0].excess_surprise_bits = 0.125;
  result.ranked[0].level_divergence_bits = 0.00425;
  result.ranked[0].excitation_factor = 1.5;
  result.ranked[2].ruled_out = true;
  result.ranked[1].alarms = 3;
  result.ranked[1].error_sum = 17;
  result.recognised = "B747";
  result.confidence = 0.75;
  result.complete = false;
  const HypothesesMessage message(7, HypothesesOf(4, 7186, result, *ThesisLibrary()), DecisionMode::kAugur);
  const augur_wire_Hypotheses& h = message.sample();
  EXPECT_EQ(h.aircraft_id, 7);
  EXPECT_EQ(h.consultation, 4);
  EXPECT_EQ(h.time_s, 7186);
  EXPECT_EQ(h.mode, augur_wire_MODE_AUGUR);
  EXPECT_FALSE(h.complete);
  EXPECT_TRUE(h.recognised);
  EXPECT_EQ(Text(h.recognised_model), "B747");
  EXPECT_EQ(h.confidence, 0.75);
  EXPECT_EQ(h.models_consulted, 3);
  ASSERT_EQ(h.ranked._length, 3u);
  const char* const order[] = {"B747", "B5", "B4"};
  const int positions[] = {2, 3, 1};
  const augur_wire_Verdict verdicts[] = {augur_wire_VERDICT_ACCEPTED, augur_wire_VERDICT_PUT_ASIDE,
                                         augur_wire_VERDICT_REJECTED};
  for (std::size_t i = 0; i < 3; ++i) {
    SCOPED_TRACE(order[i]);
    const augur_wire_Hypothesis& x = h.ranked._buffer[i];
    EXPECT_EQ(Text(x.model), order[i]);
    EXPECT_EQ(x.priority_position, positions[i]);
    EXPECT_EQ(x.verdict, verdicts[i]);
    ASSERT_EQ(x.reasons._length, result.ranked[i].reasons.size());
    for (std::size_t r = 0; r < x.reasons._length; ++r)
      EXPECT_EQ(Text(x.reasons._buffer[r]), result.ranked[i].reasons[r]);
  }
  EXPECT_EQ(h.ranked._buffer[0].rows, 61);
  EXPECT_EQ(h.ranked._buffer[0].score_bits, 0.21);
  EXPECT_EQ(h.ranked._buffer[0].excess_surprise_bits, 0.125);
  EXPECT_EQ(h.ranked._buffer[0].level_divergence_bits, 0.00425);
  EXPECT_EQ(h.ranked._buffer[0].excitation_factor, 1.5);
  EXPECT_TRUE(h.ranked._buffer[2].ruled_out);
  EXPECT_FALSE(h.ranked._buffer[0].ruled_out);
  EXPECT_EQ(h.ranked._buffer[1].alarms, 3);
  EXPECT_EQ(h.ranked._buffer[1].error_sum_levels, 17);
}

TEST(WireMessages, AReasonLongerThanItsBoundIsCutTo256CharactersEndingWithDots) {
  std::string long_reason;
  for (int i = 0; long_reason.size() < 300; ++i) long_reason += std::to_string(i % 10);
  ASSERT_EQ(long_reason.size(), 300u);
  ConsultationResult result;
  result.ranked.push_back(
      Evidence("B747", 1, Verdict::kAccepted, {long_reason, std::string(256, 'a'), std::string(257, 'b')}));
  const HypothesesMessage message(7, HypothesesOf(1, 7000, result, *ThesisLibrary()), DecisionMode::kAugur);
  const auto& reasons = message.sample().ranked._buffer[0].reasons;
  ASSERT_EQ(reasons._length, 3u);
  // MAX_REASON_CHARS 256: the first 253 characters and "...".
  EXPECT_EQ(augur_wire_MAX_REASON_CHARS, 256);
  EXPECT_EQ(Text(reasons._buffer[0]), long_reason.substr(0, 253) + "...");
  EXPECT_EQ(std::strlen(reasons._buffer[0]), 256u);
  EXPECT_EQ(Text(reasons._buffer[1]), std::string(256, 'a'));  // exactly the bound: whole
  EXPECT_EQ(Text(reasons._buffer[2]), std::string(253, 'b') + "...");
}

TEST(WireMessages, MoreReasonsThanTheBoundListTheFirstEight) {
  std::vector<std::string> reasons;
  for (int i = 1; i <= 10; ++i) reasons.push_back("reason " + std::to_string(i));
  ConsultationResult result;
  result.ranked.push_back(Evidence("B4", 1, Verdict::kRejected, reasons));
  result.ranked.push_back(Evidence("B747", 2, Verdict::kRejected, {"after the cut"}));
  const HypothesesMessage message(7, HypothesesOf(1, 7000, result, *ThesisLibrary()), DecisionMode::kThesis);
  const auto& first = message.sample().ranked._buffer[0].reasons;
  ASSERT_EQ(first._length, static_cast<std::uint32_t>(augur_wire_MAX_REASONS));  // 8
  EXPECT_EQ(Text(first._buffer[0]), "reason 1");
  EXPECT_EQ(Text(first._buffer[7]), "reason 8");
  // The next model's reasons are its own.
  const auto& second = message.sample().ranked._buffer[1].reasons;
  ASSERT_EQ(second._length, 1u);
  EXPECT_EQ(Text(second._buffer[0]), "after the cut");
}

TEST(WireMessages, MoreModelsThanMaxHypothesesListTheFirst64AndCountAll) {
  ConsultationResult result;
  for (int i = 1; i <= 70; ++i)
    result.ranked.push_back(
        Evidence("M" + std::to_string(i), i, Verdict::kRejected, {"reason of M" + std::to_string(i)}));
  const HypothesesMessage message(7, HypothesesOf(2, 7000, result, *ThesisLibrary()), DecisionMode::kAugur);
  const augur_wire_Hypotheses& h = message.sample();
  EXPECT_EQ(h.models_consulted, 70);
  ASSERT_EQ(h.ranked._length, static_cast<std::uint32_t>(augur_wire_MAX_HYPOTHESES));  // 64
  EXPECT_EQ(Text(h.ranked._buffer[0].model), "M1");
  EXPECT_EQ(Text(h.ranked._buffer[63].model), "M64");
  EXPECT_EQ(Text(h.ranked._buffer[63].reasons._buffer[0]), "reason of M64");
  EXPECT_FALSE(h.recognised);
  EXPECT_EQ(Text(h.recognised_model), "");
}

TEST(WireMessages, TheStrategyComesFromTheLibraryModel) {
  ConsultationResult result;
  result.ranked.push_back(Evidence("B747", 1, Verdict::kAccepted, {}));
  result.ranked.push_back(Evidence("B4", 2, Verdict::kRejected, {}));
  result.ranked.push_back(Evidence("B99", 3, Verdict::kNotTried, {}));  // not in the library
  const HypothesesMessage message(7, HypothesesOf(1, 7000, result, *ThesisLibrary()), DecisionMode::kAugur);
  const auto& ranked = message.sample().ranked;
  ASSERT_EQ(ranked._length, 3u);
  EXPECT_EQ(Text(ranked._buffer[0].strategy), "reduce speed; keep the approach configuration");
  EXPECT_EQ(Text(ranked._buffer[1].strategy), "");  // FMB4 has none
  EXPECT_EQ(Text(ranked._buffer[2].strategy), "");
  EXPECT_EQ(ranked._buffer[0].reasons._length, 0u);
  EXPECT_EQ(ranked._buffer[2].verdict, augur_wire_VERDICT_NOT_TRIED);
}

// ---- MonitorStatus ---------------------------------------------------------------------

// A sample of aircraft 5 at `time_s` (FMB4's channels near its trim).
TelemetrySample Sample(double time_s) {
  TelemetrySample s;
  s.aircraft_id = 5;
  s.time_s = time_s;
  s.pde = 2;
  s.ptr = 2;
  s.lift_lbf = 564000;
  s.airspeed_ft_s = 774;
  return s;
}

TEST(WireMessages, TheStatusListsOnlyTheRejectionCausesSeenWithTheirCounts) {
  FleetConfig config;
  config.monitor.detector.mode = DecisionMode::kThesis;  // FMB4 as printed: the thesis's detector
  config.max_aircraft_rate_hz = 3;                       // a bucket of 3 samples
  Fleet fleet(ThesisLibrary(), config);
  const MonotonicTime t0 = MonotonicTime{} + std::chrono::hours(2);
  TelemetrySample nan = Sample(2);
  nan.lift_lbf = kNaN;
  TelemetrySample nan_again = Sample(3);
  nan_again.drag_lbf = kNaN;
  // Four samples at one instant: three tokens (good, NaN, NaN), the fourth refused by
  // the rate; one second later three tokens again for the good sample of 5 s.
  for (const auto& s : {Sample(1), nan, nan_again, Sample(4)}) EXPECT_FALSE(fleet.Ingest(s, t0).error.has_value());
  EXPECT_FALSE(fleet.Ingest(Sample(5), t0 + std::chrono::seconds(1)).error.has_value());
  TelemetrySample no_level = Sample(6);
  no_level.pde = 2.5;
  EXPECT_FALSE(fleet.Ingest(no_level, t0 + std::chrono::seconds(1)).error.has_value());
  const AircraftRecord& record = *fleet.Find(5);
  ASSERT_EQ(record.refused_rate, 1);

  const StatusMessage message(record.monitor.aircraft(), StatusOf(record), 12, DecisionMode::kThesis,
                              t0 + std::chrono::milliseconds(3250));
  const augur_wire_MonitorStatus& s = message.sample();
  ASSERT_EQ(s.rejected._length, 3u);  // NaN twice, not a level once, rate once; the other causes never seen
  EXPECT_EQ(s.rejected._buffer[0].cause, augur_wire_REJECT_NON_FINITE);
  EXPECT_EQ(s.rejected._buffer[0].samples, 2);
  EXPECT_EQ(s.rejected._buffer[1].cause, augur_wire_REJECT_NOT_A_LEVEL);
  EXPECT_EQ(s.rejected._buffer[1].samples, 1);
  EXPECT_EQ(s.rejected._buffer[2].cause, augur_wire_REJECT_RATE);
  EXPECT_EQ(s.rejected._buffer[2].samples, 1);
  // The last sample arrived at t0 + 1 s; now is t0 + 3.25 s.
  EXPECT_EQ(s.data_age_s, 2.25);
  EXPECT_EQ(s.aircraft_id, 5);
  EXPECT_EQ(s.service_id, 12);
  EXPECT_EQ(s.state, augur_wire_MONITOR_WARMING_UP);
  EXPECT_EQ(s.state_since_s, 1);  // the first sample's time
  EXPECT_EQ(s.mode, augur_wire_MODE_THESIS);
  EXPECT_EQ(Text(s.current_model), "B4");
  EXPECT_EQ(s.samples_seen, 2);  // 1 s and 5 s
  EXPECT_EQ(s.gaps, 0);          // 4 s apart, max_gap_s 6
  EXPECT_EQ(s.last_sample_time_s, 5);
  EXPECT_EQ(s.feed, augur_wire_FEED_LIVE);
}

TEST(WireMessages, ACleanFeedsStatusListsNoRejectionsAndItsFeedState) {
  FleetConfig config;
  config.monitor.detector.mode = DecisionMode::kThesis;
  Fleet fleet(ThesisLibrary(), config);
  const MonotonicTime t0 = MonotonicTime{} + std::chrono::hours(2);
  EXPECT_FALSE(fleet.Ingest(Sample(1), t0).error.has_value());
  EXPECT_FALSE(fleet.Ingest(Sample(30), t0 + std::chrono::seconds(29)).error.has_value());  // a gap
  (void)fleet.FeedLost(5);
  const StatusMessage message(5, StatusOf(*fleet.Find(5)), 1, DecisionMode::kAugur, t0 + std::chrono::seconds(29));
  EXPECT_EQ(message.sample().rejected._length, 0u);
  EXPECT_EQ(message.sample().gaps, 1);
  EXPECT_EQ(message.sample().feed, augur_wire_FEED_LOST);
  EXPECT_EQ(message.sample().data_age_s, 0);
  EXPECT_EQ(message.sample().mode, augur_wire_MODE_AUGUR);
}

// ---- ServiceHealth ---------------------------------------------------------------------

TEST(WireMessages, HealthCopiesEveryFigureAndCutsALongError) {
  const std::string error(300, 'e');
  const HealthFigures figures{3,  4242, 1.7e9, 1.7e9 + 60, 9,  5,  1,          17,   250.5,
                              12, 2,    error, 1.7e9 + 30, 40, 99, 1.7e9 + 45, 0.25, 2};
  const augur_wire_ServiceHealth h = HealthSample(figures);
  EXPECT_EQ(h.service_id, 3);
  EXPECT_EQ(h.process_id, 4242);
  EXPECT_EQ(h.up_since_utc_s, 1.7e9);
  EXPECT_EQ(h.reported_utc_s, 1.7e9 + 60);
  EXPECT_EQ(Text(h.software_version), "augur " AUGUR_VERSION);
  EXPECT_EQ(h.library_snapshot_version, 9);
  EXPECT_EQ(h.library_models_enabled, 5);
  EXPECT_EQ(h.library_models_skipped, 1);
  EXPECT_EQ(h.aircraft_monitored, 17);
  EXPECT_EQ(h.ingest_samples_per_s, 250.5);
  EXPECT_EQ(h.samples_rejected, 12);
  EXPECT_EQ(h.errors, 2);
  EXPECT_EQ(Text(h.last_error), std::string(253, 'e') + "...");  // MAX_ERROR_CHARS 256
  EXPECT_EQ(h.last_error_utc_s, 1.7e9 + 30);
  EXPECT_EQ(h.new_aircraft_refused, 40);
  EXPECT_EQ(h.last_refused_aircraft_id, 99);
  EXPECT_EQ(h.last_refused_utc_s, 1.7e9 + 45);
  EXPECT_EQ(h.ingest_turn_age_s, 0.25);
  EXPECT_EQ(h.health_period_s, 2);
}

}  // namespace
}  // namespace augur::service::node
