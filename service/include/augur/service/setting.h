// A numeric setting described once: the name people give it, the member of a settings
// struct it sets, its unit, the values it takes and one line of help. Its default is
// the member's initialiser, read from a default-constructed struct. A table of them
// gives the reading of KNOB=VALUE, the one validation, the --help lines and the
// printed values, so nothing else repeats a setting's name, default or range
// (monitor_settings.h: the monitor's knobs; service/node/service_settings.h: the
// service's own settings).
//
// Thread safety: immutable values and pure functions.
#pragma once

#include <cmath>
#include <limits>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <variant>

#include "augur/status.h"

namespace augur::service {

inline constexpr double kUnbounded = std::numeric_limits<double>::infinity();

// The values a setting takes: low..high, an open end refusing the bound itself. An
// infinite end is no bound; a closed one takes infinity itself (a check that infinity
// switches off, as augur-eval --compare does). NaN is never taken.
struct SettingRange {
  double low = -kUnbounded;
  double high = kUnbounded;
  bool low_open = true;
  bool high_open = true;
  bool zero_means_never = false;  // 0 is taken too, outside low..high
  std::string_view low_reason;    // what the lower bound is, for the error of a value below it

  bool Contains(double value) const;
  // "10..86400 s", "at least 3 rows", "more than 0 and less than 1",
  // "0 (never) or 10..2592000 s", "any finite number of bits".
  std::string Text(std::string_view unit) const;
};

constexpr SettingRange Bounds(double low, bool low_open, double high, bool high_open) {
  SettingRange range;
  range.low = low;
  range.low_open = low_open;
  range.high = high;
  range.high_open = high_open;
  return range;
}
constexpr SettingRange Between(double low, double high) { return Bounds(low, false, high, false); }
constexpr SettingRange AtLeast(double low) { return Bounds(low, false, kUnbounded, true); }
constexpr SettingRange MoreThan(double low) { return Bounds(low, true, kUnbounded, true); }
constexpr SettingRange Inside(double low, double high) { return Bounds(low, true, high, true); }
constexpr SettingRange AnyFinite() { return {}; }
constexpr SettingRange OrInfinity(SettingRange range) { return range.high_open = false, range; }
constexpr SettingRange OrZeroForNever(SettingRange range) { return range.zero_means_never = true, range; }
constexpr SettingRange Because(SettingRange range, std::string_view low_reason) {
  return range.low_reason = low_reason, range;
}

// The shortest text that reads back as the same double: "0.01", "20", "1e+10".
std::string SettingNumber(double value);

// Reads and writes one member of Config.
template <class T, class Config>
struct MemberAccess {
  T& (*of)(Config&);
  const T& (*read)(const Config&);
};

// Where a setting's value lives: a double or an int member, by its path in Config.
template <class Config>
struct SettingMember {
  std::string_view path;  // "scoring.floor"
  std::variant<MemberAccess<double, Config>, MemberAccess<int, Config>> access;
};

// The access of a member from its two lambdas, for Config and for const Config (clang
// does not convert one generic lambda to both function pointers).
template <class Config, class Of, class Read>
constexpr auto AccessMember(Of of, Read read) {
  using T = std::remove_reference_t<decltype(of(std::declval<Config&>()))>;
  return MemberAccess<T, Config>{+of, +read};
}

// The member `path` of Config, named as written: AUGUR_SETTING_MEMBER(MonitorConfig, scoring.floor).
// clang-format off
#define AUGUR_SETTING_MEMBER(Config, path)                                                      \
  ::augur::service::SettingMember<Config> {                                                     \
    #path, ::augur::service::AccessMember<Config>(                                              \
               /* NOLINTNEXTLINE(bugprone-macro-parentheses): Config is a type */               \
               [](Config& config) -> auto& { return config.path; },                             \
               [](const Config& config) -> auto& { return config.path; })                       \
  }
// clang-format on

// "SUBJECT must be RANGE (is VALUE)", or the reason of the lower bound for a value below it.
Status CheckSettingValue(std::string_view subject, const SettingRange& range, std::string_view unit, double value);

template <class Config>
struct Setting {
  std::string_view group;  // a heading of the help (the monitor's Detector, Scoring, Thesis); may be empty
  std::string_view name;   // as people write it: `tune: "threshold_bits=25"`, `stale_after_s: 30`
  SettingMember<Config> member;
  std::string_view unit;  // "s", "bits", "rows"; empty for a plain number
  SettingRange range;
  std::string_view help;  // one line, without the range and the default

  bool integer() const { return member.access.index() == 1; }

  double Of(const Config& config) const {
    return std::visit([&](const auto& access) { return static_cast<double>(access.read(config)); }, member.access);
  }

  double Default() const { return Of(Config{}); }

  // Sets the member; an integer setting takes integers of at most 1e9. The range is
  // Check's, once every source has had its say.
  Status Set(Config& config, double value) const {
    if (const auto* access = std::get_if<MemberAccess<double, Config>>(&member.access))
      return access->of(config) = value, Status::Ok();
    if (!(std::abs(value) <= 1e9) || value != std::floor(value))
      return Status::InvalidArgument(std::string(name) + " must be an integer of at most 1e9");
    std::get<MemberAccess<int, Config>>(member.access).of(config) = static_cast<int>(value);
    return Status::Ok();
  }

  // A value given for the setting: "stale_after_s must be 10..86400 s (is 5)".
  Status CheckValue(double value) const { return CheckSettingValue(name, range, unit, value); }

  // The member of a whole configuration: its error also says where the member lives,
  // "min_rows (scoring.min_rows) must be at least 3 rows (is 2)".
  Status Check(const Config& config) const {
    if (member.path == name) return CheckValue(Of(config));
    return CheckSettingValue(std::string(name) + " (" + std::string(member.path) + ")", range, unit, Of(config));
  }

  // "the help, RANGE (default D)", with the unit after each number.
  std::string Describe() const {
    const std::string unit_suffix = unit.empty() ? "" : " " + std::string(unit);
    return std::string(help) + ", " + range.Text(unit) + " (default " + SettingNumber(Default()) + unit_suffix + ")";
  }
};

}  // namespace augur::service
