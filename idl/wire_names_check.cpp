// base/'s plain C++ mirror of the wire's enums (augur/wire_names.h) held to the
// enumerators idlc generates from augur.idl: value for value, and no enumerator left
// out of a table. Compiled with augur::wire, so a change to the IDL that the mirror
// does not follow stops the build.
#include "augur.h"
#include "augur/wire_names.h"

namespace augur::wire_names {
namespace {

template <typename Enum>
constexpr bool Is(Enum value, int generated) {
  return static_cast<int>(value) == generated;
}
template <typename Enum>
constexpr bool Ends(Enum, int last_generated) {
  return Table(Enum{}).size() == static_cast<std::size_t>(last_generated) + 1;
}

static_assert(Is(DecisionMode::kThesis, augur_wire_MODE_THESIS));
static_assert(Is(DecisionMode::kAugur, augur_wire_MODE_AUGUR));
static_assert(Ends(DecisionMode{}, augur_wire_MODE_AUGUR));

static_assert(Is(MonitorState::kWarmingUp, augur_wire_MONITOR_WARMING_UP));
static_assert(Is(MonitorState::kNominal, augur_wire_MONITOR_NOMINAL));
static_assert(Is(MonitorState::kAlarm, augur_wire_MONITOR_ALARM));
static_assert(Is(MonitorState::kStabilising, augur_wire_MONITOR_STABILISING));
static_assert(Is(MonitorState::kCollecting, augur_wire_MONITOR_COLLECTING));
static_assert(Is(MonitorState::kConsulting, augur_wire_MONITOR_CONSULTING));
static_assert(Is(MonitorState::kRecognised, augur_wire_MONITOR_RECOGNISED));
static_assert(Is(MonitorState::kUnrecognised, augur_wire_MONITOR_UNRECOGNISED));
static_assert(Ends(MonitorState{}, augur_wire_MONITOR_UNRECOGNISED));

static_assert(Is(RejectCause::kNonFinite, augur_wire_REJECT_NON_FINITE));
static_assert(Is(RejectCause::kNotIncreasing, augur_wire_REJECT_NOT_INCREASING));
static_assert(Is(RejectCause::kWrongAircraft, augur_wire_REJECT_WRONG_AIRCRAFT));
static_assert(Is(RejectCause::kRate, augur_wire_REJECT_RATE));
static_assert(Is(RejectCause::kNotALevel, augur_wire_REJECT_NOT_A_LEVEL));
static_assert(Is(RejectCause::kTimeJump, augur_wire_REJECT_TIME_JUMP));
static_assert(Is(RejectCause::kTimeRange, augur_wire_REJECT_TIME_RANGE));
static_assert(Ends(RejectCause{}, augur_wire_REJECT_TIME_RANGE));
static_assert(Table(RejectCause{}).size() <= static_cast<std::size_t>(augur_wire_MAX_REJECT_CAUSES));

static_assert(Is(Verdict::kAccepted, augur_wire_VERDICT_ACCEPTED));
static_assert(Is(Verdict::kPutAside, augur_wire_VERDICT_PUT_ASIDE));
static_assert(Is(Verdict::kRejected, augur_wire_VERDICT_REJECTED));
static_assert(Is(Verdict::kNotTried, augur_wire_VERDICT_NOT_TRIED));
static_assert(Ends(Verdict{}, augur_wire_VERDICT_NOT_TRIED));

static_assert(Is(AlarmState::kClear, augur_wire_ALARM_CLEAR));
static_assert(Is(AlarmState::kRaised, augur_wire_ALARM_RAISED));
static_assert(Is(AlarmState::kRecognised, augur_wire_ALARM_RECOGNISED));
static_assert(Is(AlarmState::kUnrecognised, augur_wire_ALARM_UNRECOGNISED));
static_assert(Ends(AlarmState{}, augur_wire_ALARM_UNRECOGNISED));

static_assert(Is(FeedState::kLive, augur_wire_FEED_LIVE));
static_assert(Is(FeedState::kStale, augur_wire_FEED_STALE));
static_assert(Is(FeedState::kLost, augur_wire_FEED_LOST));
static_assert(Ends(FeedState{}, augur_wire_FEED_LOST));

}  // namespace
}  // namespace augur::wire_names
