// A Telemetry feed as Augur's publishers run it (augur-plant publish, augur-replay):
// the writer of telemetry_writer.h on a domain and partition, a wait for the first
// reader, each sample written when its sample time is due on the monotonic clock at
// --speed (or as fast as the readers acknowledge), SIGINT / SIGTERM ending it early, and
// a linger for the last acknowledgements. The options that set it up are shared too, so
// every publisher takes the same flags with the same meaning.
//
//   auto feed = Feed::Open(settings);                 // waits for a reader
//   for (each sample in time order)
//     if (auto sent = feed->Send(sample); !sent.ok() || *sent == WaitOutcome::kStopped) break;
//   Status lingered = feed->Finish();                 // the readers have everything
//
// Thread safety: a Feed installs process-wide handlers for SIGINT and SIGTERM while it
// lives (and restores the previous ones when it goes): one Feed per process at a time,
// used by one thread.
#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "augur.h"
#include "augur/cli.h"
#include "augur/publishing/telemetry_writer.h"
#include "augur/status.h"
#include "augur/wire_qos.h"

namespace augur::publishing {

struct FeedSettings {
  std::uint32_t domain = 0;          // DDS domain id, 0..kMaxDomain
  std::string partition;             // "" = the default partition
  std::optional<double> speed;       // sample seconds per wall second; none = as fast as acknowledged
  double wait_for_service_s = 10.0;  // 0 = write without waiting for a reader
  double linger_s = 5.0;             // 0 = do not wait for acknowledgements at the end
  double max_time_jump_s = AUGUR_WIRE_DEFAULT_MAX_TIME_JUMP_S;  // as the service's setting

  static constexpr std::uint32_t kMaxDomain = 232;
  static constexpr double kMaxWait_s = 1e6;

  // "domain 7 partition 'fleet'", for messages.
  std::string Where() const;
};

// --domain, --partition, --speed, --wait-for-service, --linger, --max-time-jump-s.
std::vector<cli::Option> FeedOptions();
// Whether augur-service takes `time_s` after `previous_s` (none: the first sample),
// wire_qos.h: within ±AUGUR_WIRE_MAX_TIME_S and at most max_time_jump_s after the one
// before. Publishers check their times with it before they publish anything.
Status CheckSampleTime(std::optional<double> previous_s, double time_s, const FeedSettings& settings);
// An error names the flag and the value (exit 2).
Result<FeedSettings> FeedSettingsFromArguments(const cli::Arguments& args);
// The integer value of --`option` in [low, high], `fallback` when it is not given; an
// error names the option ("--aircraft-id: 'seven' is not a number", "--domain must be an
// integer in 0..232, not 1.5").
Result<std::int64_t> IntegerOption(const cli::Arguments& args, std::string_view option, std::int64_t fallback,
                                   std::int64_t low, std::int64_t high);
// An int32 written as an integer ("7", "-3"); an error otherwise.
Result<std::int32_t> ParseInt32(std::string_view text);

class Feed {
 public:
  // Installs the signal handlers, opens the writer and waits up to wait_for_service_s
  // for a reader (a signal during the wait returns a stopped Feed). Errors: a DDS call
  // (named, with its return code); FailedPrecondition when no reader matched in time,
  // naming the domain and the partition.
  static Result<Feed> Open(const FeedSettings& settings);

  Feed(Feed&&) noexcept;
  Feed& operator=(Feed&&) noexcept;
  ~Feed();

  // Writes `sample` once it is due: the first at once, each later one
  // (time_s - first time_s) / speed after the first on the monotonic clock, so a late
  // write is caught up, never accumulated. The caller sends samples in time order.
  // kStopped: a signal came first and nothing was written.
  Result<WaitOutcome> Send(const augur_wire_Telemetry& sample);
  // The linger: waits up to linger_s for every matched reader to acknowledge every
  // sample; an error if they did not. Signals do not cut it short.
  Status Finish();

  bool stopped() const;
  // "SIGINT" or "SIGTERM" once stopped.
  std::string StoppedBy() const;

 private:
  class SignalGuard;
  using Clock = std::chrono::steady_clock;
  Feed(FeedSettings settings, std::unique_ptr<SignalGuard> signals, TelemetryWriter writer);

  FeedSettings settings_;
  std::unique_ptr<SignalGuard> signals_;  // outlives the writer: declared first
  TelemetryWriter writer_;
  std::optional<Clock::time_point> start_;  // when the first sample was written
  double first_time_s_ = 0;
};

}  // namespace augur::publishing
