// The enums of the DDS wire (idl/augur.idl) as plain C++, each with one table of its
// names: the value, the wire name (the IDL enumerator without its prefix, in lower
// case: "warming_up"), which --follow and --json print, and the words for people
// ("warming up"), which the service's log and the console's views show. The words are
// the wire name with a blank for each "_", unless the table holds them beside it
// (RejectCause's: "non-finite channel").
//
// The service's core and the client model use these enums as their own (the core's
// RejectCause, the monitor's causes without the service's REJECT_RATE, maps onto this
// one); idl/wire_names_check.cpp holds them to the generated enumerators, value for
// value. No DDS: a console's model and the core include this without the wire.
//
// Thread safety: constants.
#pragma once

#include <array>
#include <cstddef>
#include <span>
#include <string_view>

namespace augur::wire_names {

enum class DecisionMode { kThesis, kAugur };
enum class MonitorState {
  kWarmingUp,
  kNominal,
  kAlarm,
  kStabilising,
  kCollecting,
  kConsulting,
  kRecognised,
  kUnrecognised,
};
enum class RejectCause { kNonFinite, kNotIncreasing, kWrongAircraft, kRate, kNotALevel, kTimeJump, kTimeRange };
enum class Verdict { kAccepted, kPutAside, kRejected, kNotTried };
enum class AlarmState { kClear, kRaised, kRecognised, kUnrecognised };
enum class FeedState { kLive, kStale, kLost };

// A name's words, held by value so that words made from the wire name at compile time
// have storage of their own; always ends in '\0'.
class ShortText {
 public:
  static constexpr std::size_t kCapacity = 31;

  // A text longer than kCapacity stops the build where a table holds it.
  constexpr ShortText(std::string_view text) : size_(text.size()) {  // NOLINT: implicit by design
    if (text.size() > kCapacity) throw "longer than ShortText::kCapacity";
    for (std::size_t i = 0; i < text.size(); ++i) text_[i] = text[i];
  }
  // The wire name with a blank for each "_".
  static constexpr ShortText Spaced(std::string_view wire) {
    ShortText words(wire);
    for (std::size_t i = 0; i < words.size_; ++i)
      if (words.text_[i] == '_') words.text_[i] = ' ';
    return words;
  }
  constexpr std::string_view view() const { return {text_, size_}; }

 private:
  char text_[kCapacity + 1]{};
  std::size_t size_;
};

template <typename Enum>
struct EnumName {
  constexpr EnumName(Enum v, std::string_view wire_name)
      : value(v), wire(wire_name), words(ShortText::Spaced(wire_name)) {}
  constexpr EnumName(Enum v, std::string_view wire_name, std::string_view people)
      : value(v), wire(wire_name), words(people) {}

  Enum value;
  std::string_view wire;
  ShortText words;
};

// One table per enum, in the order of its enumerators.
inline constexpr std::array kDecisionModeNames{
    EnumName{DecisionMode::kThesis, "thesis"},
    EnumName{DecisionMode::kAugur, "augur"},
};
inline constexpr std::array kMonitorStateNames{
    EnumName{MonitorState::kWarmingUp, "warming_up"},  EnumName{MonitorState::kNominal, "nominal"},
    EnumName{MonitorState::kAlarm, "alarm"},           EnumName{MonitorState::kStabilising, "stabilising"},
    EnumName{MonitorState::kCollecting, "collecting"}, EnumName{MonitorState::kConsulting, "consulting"},
    EnumName{MonitorState::kRecognised, "recognised"}, EnumName{MonitorState::kUnrecognised, "unrecognised"},
};
inline constexpr std::array kRejectCauseNames{
    EnumName{RejectCause::kNonFinite, "non_finite", "non-finite channel"},
    EnumName{RejectCause::kNotIncreasing, "not_increasing", "time not increasing"},
    EnumName{RejectCause::kWrongAircraft, "wrong_aircraft", "another aircraft's id"},
    EnumName{RejectCause::kRate, "rate", "faster than the rate limit"},
    EnumName{RejectCause::kNotALevel, "not_a_level"},
    EnumName{RejectCause::kTimeJump, "time_jump"},
    EnumName{RejectCause::kTimeRange, "time_range", "time out of range"},
};
inline constexpr std::array kVerdictNames{
    EnumName{Verdict::kAccepted, "accepted"},
    EnumName{Verdict::kPutAside, "put_aside"},
    EnumName{Verdict::kRejected, "rejected"},
    EnumName{Verdict::kNotTried, "not_tried"},
};
inline constexpr std::array kAlarmStateNames{
    EnumName{AlarmState::kClear, "clear"},
    EnumName{AlarmState::kRaised, "raised"},
    EnumName{AlarmState::kRecognised, "recognised"},
    EnumName{AlarmState::kUnrecognised, "unrecognised"},
};
inline constexpr std::array kFeedStateNames{
    EnumName{FeedState::kLive, "live"},
    EnumName{FeedState::kStale, "stale"},
    EnumName{FeedState::kLost, "lost"},
};

constexpr std::span<const EnumName<DecisionMode>> Table(DecisionMode) { return kDecisionModeNames; }
constexpr std::span<const EnumName<MonitorState>> Table(MonitorState) { return kMonitorStateNames; }
constexpr std::span<const EnumName<RejectCause>> Table(RejectCause) { return kRejectCauseNames; }
constexpr std::span<const EnumName<Verdict>> Table(Verdict) { return kVerdictNames; }
constexpr std::span<const EnumName<AlarmState>> Table(AlarmState) { return kAlarmStateNames; }
constexpr std::span<const EnumName<FeedState>> Table(FeedState) { return kFeedStateNames; }

template <typename Enum>
concept WireEnum = requires(Enum value) {
  Table(value);
};

// Each table's row k is the enumerator of value k.
template <WireEnum Enum>
constexpr bool InOrder() {
  const auto table = Table(Enum{});
  for (std::size_t k = 0; k < table.size(); ++k)
    if (static_cast<std::size_t>(table[k].value) != k) return false;
  return true;
}
static_assert(InOrder<DecisionMode>() && InOrder<MonitorState>() && InOrder<RejectCause>() && InOrder<Verdict>() &&
              InOrder<AlarmState>() && InOrder<FeedState>());

// "warming_up"; "?" for a value outside the enumerators.
template <WireEnum Enum>
constexpr std::string_view Name(Enum value) {
  const auto table = Table(value);
  const auto k = static_cast<std::size_t>(value);
  return k < table.size() ? table[k].wire : "?";
}

// "warming up"; "?" for a value outside the enumerators. Its data() is a C string.
template <WireEnum Enum>
constexpr std::string_view Words(Enum value) {
  const auto table = Table(value);
  const auto k = static_cast<std::size_t>(value);
  return k < table.size() ? table[k].words.view() : "?";
}

}  // namespace augur::wire_names
