#include "records.h"

namespace augur::console {

std::string_view Name(DecisionMode mode) { return mode == DecisionMode::kThesis ? "thesis" : "augur"; }

std::string_view Name(MonitorState state) {
  switch (state) {
    case MonitorState::kWarmingUp: return "warming_up";
    case MonitorState::kNominal: return "nominal";
    case MonitorState::kAlarm: return "alarm";
    case MonitorState::kStabilising: return "stabilising";
    case MonitorState::kCollecting: return "collecting";
    case MonitorState::kConsulting: return "consulting";
    case MonitorState::kRecognised: return "recognised";
    case MonitorState::kUnrecognised: return "unrecognised";
  }
  return "?";
}

std::string_view Name(RejectCause cause) {
  switch (cause) {
    case RejectCause::kNonFinite: return "non_finite";
    case RejectCause::kNotIncreasing: return "not_increasing";
    case RejectCause::kWrongAircraft: return "wrong_aircraft";
    case RejectCause::kRate: return "rate";
    case RejectCause::kNotALevel: return "not_a_level";
    case RejectCause::kTimeJump: return "time_jump";
    case RejectCause::kTimeRange: return "time_range";
  }
  return "?";
}

std::string_view Name(Verdict verdict) {
  switch (verdict) {
    case Verdict::kAccepted: return "accepted";
    case Verdict::kPutAside: return "put_aside";
    case Verdict::kRejected: return "rejected";
    case Verdict::kNotTried: return "not_tried";
  }
  return "?";
}

std::string_view Name(AlarmState state) {
  switch (state) {
    case AlarmState::kClear: return "clear";
    case AlarmState::kRaised: return "raised";
    case AlarmState::kRecognised: return "recognised";
    case AlarmState::kUnrecognised: return "unrecognised";
  }
  return "?";
}

std::string_view Name(FeedState feed) {
  switch (feed) {
    case FeedState::kLive: return "live";
    case FeedState::kStale: return "stale";
    case FeedState::kLost: return "lost";
  }
  return "?";
}

std::optional<Channel> ChannelNamed(std::string_view field) {
  for (std::size_t k = 0; k < kChannelCount; ++k)
    if (kChannelNames[k] == field) return static_cast<Channel>(k);
  return std::nullopt;
}

}  // namespace augur::console
