// What the console reads off the wire, as plain C++ values: one record per sample of
// Alarm, Hypotheses, MonitorStatus, ServiceHealth and Telemetry (idl/augur.idl, whose
// comments define every field). DDS-free: wire_copy.h converts the generated C structs
// into these, so the model (fleet_view.h), the views and the tests never see DDS.
//
// The enums are the wire's (augur/wire_names.h, held to the generated enumerators), and
// each has the one lowercase name the console prints for it (--follow, --json, the
// views), from that header's table.
//
// Thread safety: plain values.
#pragma once

#include <array>
#include <chrono>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "augur/telemetry_channels.h"
#include "augur/wire_names.h"

namespace augur::console {

using AircraftId = std::int32_t;
using ServiceId = std::int32_t;

// The console's two clocks (DESIGN §7): when a sample arrived, by the console's
// monotonic clock (data ages), and by the wall clock (what the operator reads).
using MonotonicTime = std::chrono::steady_clock::time_point;
using WallTime = std::chrono::system_clock::time_point;
struct Arrival {
  MonotonicTime monotonic;
  WallTime wall;
};

using DecisionMode = wire_names::DecisionMode;
using MonitorState = wire_names::MonitorState;
using RejectCause = wire_names::RejectCause;
using Verdict = wire_names::Verdict;
using AlarmState = wire_names::AlarmState;
using FeedState = wire_names::FeedState;

// "thesis", "augur"; "warming_up", "nominal", ...; "non_finite", ...; "accepted",
// "put_aside", ...; "clear", "raised", ...; "live", "stale", "lost".
using wire_names::Name;

// One output's share of the evidence behind an alarm (wire AlarmOutput).
struct AlarmOutputRecord {
  std::string output;             // a Telemetry field name, e.g. lift_lbf
  int measured_level = 0;         // 1..n; 0 / n+1 the saturation levels
  int saturation = 0;             // -1 below, 0 within, +1 above the learned range
  int forecast_error_levels = 0;  // MODE_THESIS
  bool guessed_forecast = false;  // MODE_THESIS
  double surprise_bits = 0;       // MODE_AUGUR
};

struct AlarmRecord {
  AircraftId aircraft = 0;
  AlarmState state = AlarmState::kClear;
  double since_s = 0;   // sample time
  double raised_s = 0;  // sample time; 0 while clear
  DecisionMode mode = DecisionMode::kAugur;
  std::string watching_model;
  bool saturation_alarm = false;     // MODE_THESIS
  double filter_average_levels = 0;  // MODE_THESIS
  double surprise_cusum_bits = 0;    // MODE_AUGUR
  std::vector<AlarmOutputRecord> outputs;
  std::string recognised_model;
  double recognition_confidence = 0;  // 0..1
};

struct HypothesisRecord {
  std::string model;
  int priority_position = 0;  // 1-based
  Verdict verdict = Verdict::kNotTried;
  std::vector<std::string> reasons;
  bool ruled_out = false;
  int rows = 0;
  double score_bits = 0;             // MODE_AUGUR, bits per row
  double excess_surprise_bits = 0;   // MODE_AUGUR
  double level_divergence_bits = 0;  // MODE_AUGUR
  double excitation_factor = 0;      // MODE_AUGUR, dimensionless
  int alarms = 0;                    // MODE_THESIS
  int error_sum_levels = 0;          // MODE_THESIS
  std::string strategy;              // empty when the library has none
};

struct HypothesesRecord {
  AircraftId aircraft = 0;
  int consultation = 0;  // 1, 2, ... per aircraft since its service started monitoring it
  double time_s = 0;     // sample time
  DecisionMode mode = DecisionMode::kAugur;
  bool complete = false;
  bool recognised = false;
  std::string recognised_model;
  double confidence = 0;  // 0..1
  int models_consulted = 0;
  std::vector<HypothesisRecord> ranked;  // best first
};

struct StatusRecord {
  AircraftId aircraft = 0;
  ServiceId service_id = 0;
  MonitorState state = MonitorState::kWarmingUp;
  double state_since_s = 0;  // sample time
  DecisionMode mode = DecisionMode::kAugur;
  std::string current_model;
  std::int64_t samples_seen = 0;
  std::vector<std::pair<RejectCause, std::int64_t>> rejected;  // causes never seen are left out
  std::int64_t gaps = 0;
  double last_sample_time_s = 0;  // sample time
  FeedState feed = FeedState::kLive;
  double data_age_s = 0;  // the service's monotonic clock, when it published
};

struct HealthRecord {
  ServiceId service_id = 0;
  std::int32_t process_id = 0;
  double up_since_utc_s = 0;  // wall time
  double reported_utc_s = 0;  // wall time
  std::string software_version;
  std::int64_t library_snapshot_version = 0;
  std::int32_t library_models_enabled = 0;
  std::int32_t library_models_skipped = 0;
  std::int32_t aircraft_monitored = 0;
  double ingest_samples_per_s = 0;
  std::int64_t samples_rejected = 0;
  std::int64_t errors = 0;
  std::string last_error;
  double last_error_utc_s = 0;            // wall time; 0 when none
  std::int64_t new_aircraft_refused = 0;  // samples of aircraft the service did not admit
  std::int32_t last_refused_aircraft_id = 0;
  double last_refused_utc_s = 0;  // wall time; 0 when none
  double ingest_turn_age_s = 0;   // the service's monotonic clock since its ingest last completed a turn
  double health_period_s = 0;     // how often the service reports
};

// The Telemetry channels, in the wire's field order (time_s apart), each named as its
// channel (Channel::lift_lbf): made from AUGUR_TELEMETRY_CHANNELS.
enum class Channel : std::size_t {
#define AUGUR_CONSOLE_CHANNEL_(name, ...) name,
  AUGUR_TELEMETRY_CHANNELS(AUGUR_CONSOLE_CHANNEL_)
#undef AUGUR_CONSOLE_CHANNEL_
};
inline constexpr std::size_t kChannelCount = kTelemetryChannels.size() - 1;
// kChannelNames[k]: the Telemetry field name of Channel k ("lift_lbf").
inline constexpr std::array<std::string_view, kChannelCount> kChannelNames = [] {
  std::array<std::string_view, kChannelCount> names{};
  for (std::size_t k = 0; k < kChannelCount; ++k) names[k] = kTelemetryChannels[k + 1].name;
  return names;
}();
// The channel of a Telemetry field name ("lift_lbf"); nullopt for any other name.
std::optional<Channel> ChannelNamed(std::string_view field);

struct TelemetryRecord {
  AircraftId aircraft = 0;
  double time_s = 0;                           // sample time
  std::array<double, kChannelCount> values{};  // indexed by Channel
};

}  // namespace augur::console
