// The monitor's knobs (augur/service/monitor_settings.h) and the settings' ranges
// (augur/service/setting.h): every knob's default in its range, one member per knob,
// the help listing every knob with its unit, range and default, and the error of a
// value out of range naming the knob, its member, the range and the unit.
#include "augur/service/monitor_settings.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <set>
#include <string>

namespace augur::service {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

bool Contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// A value the knob takes other than its default: its default moved within the range.
double AnotherValue(const Setting<MonitorConfig>& knob) {
  const double value = knob.Default();
  for (const double candidate : {value + 1, value / 2, value * 2, value - 1})
    if (candidate != value && knob.range.Contains(candidate)) return candidate;
  ADD_FAILURE() << knob.name << ": no other value in " << knob.range.Text(knob.unit);
  return value;
}

TEST(MonitorKnobs, EveryDefaultLiesWithinItsKnobsRange) {
  for (const auto& knob : MonitorKnobs()) {
    SCOPED_TRACE(std::string(knob.name));
    const double value = knob.Default();
    EXPECT_LE(knob.range.low, value);
    EXPECT_LE(value, knob.range.high);
    EXPECT_TRUE(knob.range.Contains(value)) << knob.range.Text(knob.unit);
    EXPECT_TRUE(knob.Check(MonitorConfig{}).ok()) << knob.Check(MonitorConfig{}).message();
  }
  EXPECT_TRUE(CheckMonitorKnobs(MonitorConfig{}).ok());
}

TEST(MonitorKnobs, EachKnobHasItsOwnNameAndMemberAndHelp) {
  std::set<std::string_view> names, members;
  for (const auto& knob : MonitorKnobs()) {
    SCOPED_TRACE(std::string(knob.name));
    EXPECT_TRUE(names.insert(knob.name).second) << "a second knob of this name";
    EXPECT_TRUE(members.insert(knob.member.path).second) << "a second knob of " << knob.member.path;
    EXPECT_FALSE(knob.group.empty());
    EXPECT_FALSE(knob.help.empty());
  }
  EXPECT_EQ(names.size(), 25u);
}

TEST(MonitorKnobs, TuningAKnobChangesItsMemberAndNoOther) {
  for (const auto& knob : MonitorKnobs()) {
    SCOPED_TRACE(std::string(knob.name));
    const double value = AnotherValue(knob);
    MonitorConfig config;
    ASSERT_TRUE(TuneMonitor(config, std::string(knob.name) + "=" + SettingNumber(value)).ok());
    EXPECT_EQ(knob.Of(config), value);
    for (const auto& other : MonitorKnobs()) {
      if (other.name != knob.name) {
        EXPECT_EQ(other.Of(config), other.Default()) << other.name;
      }
    }
  }
}

TEST(MonitorKnobs, TheKnobsReachTheMembersTheirNamesSay) {
  MonitorConfig config;
  ASSERT_TRUE(TuneMonitor(config, "threshold_bits=25").ok());
  ASSERT_TRUE(TuneMonitor(config, "score_floor=0.02").ok());
  ASSERT_TRUE(TuneMonitor(config, "thesis_stabilisation_s=300").ok());
  ASSERT_TRUE(TuneMonitor(config, "past_rows=150").ok());
  EXPECT_EQ(config.detector.augur.threshold_bits, 25.0);
  EXPECT_EQ(config.scoring.floor, 0.02);
  EXPECT_EQ(config.consultation.stabilisation_s, 300.0);
  EXPECT_EQ(config.consultation.past_rows, 150);
  EXPECT_EQ(config.detector.augur.floor, MonitorConfig{}.detector.augur.floor);  // the detector's own floor
}

TEST(MonitorKnobs, AnIntegerKnobTakesOnlyIntegers) {
  MonitorConfig config;
  EXPECT_EQ(TuneMonitor(config, "min_rows=2.5").message(), "min_rows must be an integer of at most 1e9");
  EXPECT_EQ(TuneMonitor(config, "min_rows=2e9").message(), "min_rows must be an integer of at most 1e9");
  EXPECT_TRUE(TuneMonitor(config, "min_rows=50").ok());
  EXPECT_EQ(config.scoring.min_rows, 50);
}

TEST(MonitorKnobs, AValueOutOfRangeNamesTheKnobItsMemberTheRangeAndTheUnit) {
  MonitorConfig config;
  ASSERT_TRUE(TuneMonitor(config, "threshold_bits=-1").ok());  // the range is the validation's
  EXPECT_EQ(config.Validate().message(),
            "threshold_bits (detector.augur.threshold_bits) must be more than 0 bits (is -1)");
  config = MonitorConfig{};
  ASSERT_TRUE(TuneMonitor(config, "min_rows=2").ok());
  EXPECT_EQ(config.Validate().message(), "min_rows (scoring.min_rows) must be at least 3 rows (is 2)");
  config = MonitorConfig{};
  ASSERT_TRUE(TuneMonitor(config, "score_floor=1").ok());
  EXPECT_EQ(config.Validate().message(), "score_floor (scoring.floor) must be more than 0 and less than 1 (is 1)");
  config = MonitorConfig{};
  config.detector.augur.drift_bits = kNaN;
  EXPECT_EQ(config.Validate().message(),
            "drift_bits (detector.augur.drift_bits) must be any finite number of bits per row (is nan)");
  config = MonitorConfig{};
  ASSERT_TRUE(TuneMonitor(config, "adopted_warmup_rows=2").ok());  // a member of its own name
  EXPECT_EQ(config.Validate().message(), "adopted_warmup_rows must be at least 3 rows (is 2)");
}

// Below the lower bound, above the upper one, or NaN for a range without bounds.
double Outside(const SettingRange& range) {
  if (std::isfinite(range.low)) return range.low - 1;
  if (std::isfinite(range.high)) return range.high + 1;
  return kNaN;
}

TEST(MonitorKnobs, EveryKnobRefusesAValueBeyondItsRangeByName) {
  for (const auto& knob : MonitorKnobs()) {
    SCOPED_TRACE(std::string(knob.name));
    MonitorConfig config;
    ASSERT_TRUE(knob.Set(config, Outside(knob.range)).ok());
    const Status status = CheckMonitorKnobs(config);
    ASSERT_FALSE(status.ok());
    EXPECT_TRUE(status.message().starts_with(std::string(knob.name) + " ")) << status.message();
    EXPECT_TRUE(Contains(status.message(), std::string(knob.member.path))) << status.message();
    EXPECT_TRUE(Contains(status.message(), knob.range.Text(knob.unit))) << status.message();
    EXPECT_EQ(config.Validate().message(), status.message());
  }
}

TEST(MonitorKnobs, TheScoringsOwnCheckGivesTheMonitorsMessages) {
  MonitorConfig config;
  config.scoring.consult_every_s = 0;
  EXPECT_EQ(config.scoring.Validate().message(), config.Validate().message());
  EXPECT_EQ(config.scoring.Validate().message(),
            "consult_every_s (scoring.consult_every_s) must be more than 0 s (is 0)");
  // The scoring's check is the scoring's: a detector knob out of range is not its business.
  config = MonitorConfig{};
  config.detector.augur.threshold_bits = -1;
  EXPECT_TRUE(config.scoring.Validate().ok());
}

TEST(MonitorKnobs, InfinitySwitchesOffTheChecksThatTakeIt) {
  // augur-eval --compare ignores the operating point so.
  MonitorConfig config;
  config.scoring.max_operating_shift = kInf;
  EXPECT_TRUE(config.Validate().ok()) << config.Validate().message();
  config.detector.augur.threshold_bits = kInf;
  EXPECT_FALSE(config.Validate().ok());
  // Nobody can give it as KNOB=VALUE.
  EXPECT_EQ(TuneMonitor(config, "max_operating_shift=inf").message(), "max_operating_shift: 'inf' is not a number");
}

TEST(MonitorKnobs, TheHelpListsEveryKnobWithItsUnitRangeAndDefault) {
  const std::string help = MonitorKnobHelp();
  for (const auto& knob : MonitorKnobs()) {
    SCOPED_TRACE(std::string(knob.name));
    EXPECT_TRUE(Contains(help, "  " + std::string(knob.name) + " ")) << help;
    EXPECT_TRUE(Contains(help, knob.Describe() + "\n")) << help;
    EXPECT_TRUE(Contains(knob.Describe(), knob.range.Text(knob.unit)));
    EXPECT_TRUE(Contains(knob.Describe(), "(default " + SettingNumber(knob.Default())));
    EXPECT_TRUE(Contains(knob.Describe(), std::string(knob.unit))) << knob.Describe();
  }
  for (const char* group : {"Detector:\n", "Scoring:\n", "Thesis:\n"}) EXPECT_TRUE(Contains(help, group)) << help;
  EXPECT_TRUE(Contains(help, "threshold_bits")) << help;
  EXPECT_TRUE(Contains(help, "accumulated surprise that raises the alarm, more than 0 bits (default 20 bits)\n"))
      << help;
}

TEST(MonitorKnobs, TheValuesInEffectComeWithTheirRangeAndDefault) {
  MonitorConfig config;
  ASSERT_TRUE(TuneMonitor(config, "threshold_bits=25").ok());
  const std::string values = MonitorKnobValues(config, "# ");
  EXPECT_TRUE(Contains(values, "# threshold_bits=25 (more than 0 bits; default 20 bits)\n")) << values;
  EXPECT_TRUE(Contains(values, "# past_rows=200 (at least 3 rows; default 200 rows)\n")) << values;
  int lines = 0;
  for (char c : values) lines += c == '\n';
  EXPECT_EQ(lines, static_cast<int>(MonitorKnobs().size()));
}

TEST(MonitorKnobs, AnUnknownKnobListsTheKnobs) {
  MonitorConfig config;
  const Status unknown = TuneMonitor(config, "speed_bits=3");
  EXPECT_TRUE(unknown.message().starts_with("unknown knob 'speed_bits' (knobs: Detector: prior_weight, floor,"))
      << unknown.message();
  EXPECT_TRUE(Contains(unknown.message(), ". Thesis: past_rows, thesis_stabilisation_s)")) << unknown.message();
}

TEST(SettingRange, SaysWhatItTakesInWords) {
  EXPECT_EQ(Between(0, 232).Text(""), "0..232");
  EXPECT_EQ(Between(0.05, 3600).Text("s"), "0.05..3600 s");
  EXPECT_EQ(AtLeast(3).Text("rows"), "at least 3 rows");
  EXPECT_EQ(MoreThan(0).Text("s"), "more than 0 s");
  EXPECT_EQ(Inside(0, 1).Text(""), "more than 0 and less than 1");
  EXPECT_EQ(AnyFinite().Text("bits"), "any finite number of bits");
  EXPECT_EQ(AnyFinite().Text(""), "any finite number");
  EXPECT_EQ(OrZeroForNever(Between(10, 2592000)).Text("s"), "0 (never) or 10..2592000 s");
  EXPECT_EQ(OrInfinity(MoreThan(0)).Text(""), "more than 0");
}

TEST(SettingRange, TakesItsBoundsAsItsEndsSay) {
  EXPECT_TRUE(Between(0, 1).Contains(0));
  EXPECT_TRUE(Between(0, 1).Contains(1));
  EXPECT_FALSE(Inside(0, 1).Contains(0));
  EXPECT_FALSE(Inside(0, 1).Contains(1));
  EXPECT_TRUE(Inside(0, 1).Contains(0.5));
  EXPECT_FALSE(AtLeast(0).Contains(kInf));
  EXPECT_TRUE(OrInfinity(AtLeast(0)).Contains(kInf));
  EXPECT_FALSE(AnyFinite().Contains(-kInf));
  EXPECT_TRUE(AnyFinite().Contains(std::numeric_limits<double>::lowest()));
  for (const SettingRange& range : {Between(0, 1), AnyFinite(), OrInfinity(AtLeast(0)), OrZeroForNever(Between(1, 2))})
    EXPECT_FALSE(range.Contains(kNaN));
  EXPECT_TRUE(OrZeroForNever(Between(10, 20)).Contains(0));
  EXPECT_FALSE(OrZeroForNever(Between(10, 20)).Contains(5));
}

TEST(SettingRange, AValueBelowABoundWithAReasonSaysTheReason) {
  const SettingRange range = Because(Between(10, 86400), "the Telemetry deadline the publishers offer");
  EXPECT_EQ(CheckSettingValue("stale_after_s", range, "s", 5).message(),
            "stale_after_s must be at least the Telemetry deadline the publishers offer, 10 s (is 5)");
  EXPECT_EQ(CheckSettingValue("stale_after_s", range, "s", 1e6).message(),
            "stale_after_s must be 10..86400 s (is 1e+06)");
  EXPECT_EQ(CheckSettingValue("stale_after_s", range, "s", kNaN).message(),
            "stale_after_s must be 10..86400 s (is nan)");
}

}  // namespace
}  // namespace augur::service
