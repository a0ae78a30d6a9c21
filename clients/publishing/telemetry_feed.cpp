#include "augur/publishing/telemetry_feed.h"

#include <algorithm>
#include <atomic>
#include <charconv>
#include <cmath>
#include <csignal>
#include <limits>
#include <thread>
#include <utility>

#include "augur/number_text.h"

namespace augur::publishing {
namespace {

// Set by the SIGINT / SIGTERM handler, read by the feed's waits. Nothing else happens
// in the handler (no DDS call, no output).
static_assert(std::atomic<bool>::is_always_lock_free, "the stop flag is set from a signal handler");
std::atomic<bool> g_stop{false};
volatile std::sig_atomic_t g_signal = 0;

extern "C" void OnStopSignal(int signal) {
  g_signal = signal;
  g_stop.store(true);
}

// A finite number, the whole text.
Result<double> ParseFinite(std::string_view text) {
  if (text.size() > 1 && text.front() == '+') text.remove_prefix(1);
  double value = 0.0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || error != std::errc() || end != text.data() + text.size() || !std::isfinite(value))
    return Status::InvalidArgument("'" + std::string(text) + "' is not a number");
  return value;
}

Result<double> NumberOf(const cli::Arguments& args, std::string_view option, double fallback) {
  const auto text = args.Value(option);
  if (!text) return fallback;
  auto value = ParseFinite(*text);
  if (!value.ok()) return value.status().WithContext("--" + std::string(option));
  return *value;
}

Result<double> SecondsOf(const cli::Arguments& args, std::string_view option, double fallback) {
  AUGUR_ASSIGN_OR_RETURN(auto value, NumberOf(args, option, fallback));
  if (value < 0 || value > FeedSettings::kMaxWait_s)
    return Status::InvalidArgument("--" + std::string(option) + " must be a number of seconds in 0.." +
                                   std::to_string(static_cast<long>(FeedSettings::kMaxWait_s)) + ", not " +
                                   *args.Value(option));
  return value;
}

std::chrono::nanoseconds Nanoseconds(double seconds) {
  // Clamped far beyond any flight, so the conversion cannot overflow.
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::duration<double>(std::min(seconds, 1e9)));
}

}  // namespace

// Installs OnStopSignal for SIGINT and SIGTERM while it lives. SA_RESETHAND: a second
// signal takes the default action, so a stuck linger can still be interrupted.
class Feed::SignalGuard {
 public:
  SignalGuard() {
    g_stop.store(false);
    g_signal = 0;
    struct sigaction action {};
    action.sa_handler = OnStopSignal;
    sigemptyset(&action.sa_mask);
    action.sa_flags = SA_RESETHAND;
    sigaction(SIGINT, &action, &previous_int_);
    sigaction(SIGTERM, &action, &previous_term_);
  }
  ~SignalGuard() {
    sigaction(SIGINT, &previous_int_, nullptr);
    sigaction(SIGTERM, &previous_term_, nullptr);
  }
  SignalGuard(const SignalGuard&) = delete;
  SignalGuard& operator=(const SignalGuard&) = delete;

 private:
  struct sigaction previous_int_ {};
  struct sigaction previous_term_ {};
};

std::string FeedSettings::Where() const {
  return "domain " + std::to_string(domain) + " partition '" + partition + "'" +
         (partition.empty() ? " (the default)" : "");
}

std::vector<cli::Option> FeedOptions() {
  return {
      {"domain", "N", "DDS domain id, 0..232 (default 0)"},
      {"partition", "NAME", "the publisher's DDS partition (default: the default partition)"},
      {"speed", "X|max",
       "sample seconds per wall second, 100 = 100x real time (default max: as fast as the readers acknowledge)"},
      {"wait-for-service", "SECONDS", "wait for a Telemetry reader before the first sample, 0 = do not (default 10)"},
      {"linger", "SECONDS", "after the last sample, wait for every reader to acknowledge (default 5)"},
      {"max-time-jump-s", "SECONDS",
       "refuse samples further apart than this, as augur-service does with its max_time_jump_s (default 3600)"},
  };
}

Status CheckSampleTime(std::optional<double> previous_s, double time_s, const FeedSettings& settings) {
  if (!(std::abs(time_s) <= AUGUR_WIRE_MAX_TIME_S))
    return Status::InvalidArgument("t = " + FormatSignificant(time_s, 10) + " s is beyond ±" +
                                   FormatSignificant(AUGUR_WIRE_MAX_TIME_S, 10) +
                                   " s, the sample times augur-service takes");
  if (previous_s && time_s - *previous_s > settings.max_time_jump_s)
    return Status::InvalidArgument(
        "t = " + FormatSignificant(time_s, 10) + " s is " + FormatSignificant(time_s - *previous_s, 10) +
        " s after the previous sample, more than --max-time-jump-s " + FormatSignificant(settings.max_time_jump_s, 10) +
        " (augur-service refuses such a jump)");
  return Status::Ok();
}

Result<std::int32_t> ParseInt32(std::string_view text) {
  std::int32_t value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || error != std::errc() || end != text.data() + text.size())
    return Status::InvalidArgument("'" + std::string(text) + "' is not an int32");
  return value;
}

Result<std::int64_t> IntegerOption(const cli::Arguments& args, std::string_view option, std::int64_t fallback,
                                   std::int64_t low, std::int64_t high) {
  AUGUR_ASSIGN_OR_RETURN(auto value, NumberOf(args, option, static_cast<double>(fallback)));
  if (value != std::floor(value) || value < static_cast<double>(low) || value > static_cast<double>(high))
    return Status::InvalidArgument("--" + std::string(option) + " must be an integer in " + std::to_string(low) + ".." +
                                   std::to_string(high) + ", not " + *args.Value(option));
  return static_cast<std::int64_t>(value);
}

Result<FeedSettings> FeedSettingsFromArguments(const cli::Arguments& args) {
  FeedSettings settings;
  AUGUR_ASSIGN_OR_RETURN(auto domain, IntegerOption(args, "domain", settings.domain, 0, FeedSettings::kMaxDomain));
  settings.domain = static_cast<std::uint32_t>(domain);
  settings.partition = args.Value("partition").value_or("");
  if (auto text = args.Value("speed"); text && *text != "max") {
    auto speed = ParseFinite(*text);
    if (!speed.ok() || *speed <= 0)
      return Status::InvalidArgument("--speed must be a number > 0 or 'max', not " + *text);
    settings.speed = *speed;
  }
  AUGUR_ASSIGN_OR_RETURN(auto wait, SecondsOf(args, "wait-for-service", settings.wait_for_service_s));
  settings.wait_for_service_s = wait;
  AUGUR_ASSIGN_OR_RETURN(auto linger, SecondsOf(args, "linger", settings.linger_s));
  settings.linger_s = linger;
  AUGUR_ASSIGN_OR_RETURN(auto jump, SecondsOf(args, "max-time-jump-s", settings.max_time_jump_s));
  if (!(jump > 0)) return Status::InvalidArgument("--max-time-jump-s must be more than 0 seconds");
  settings.max_time_jump_s = jump;
  return settings;
}

Feed::Feed(FeedSettings settings, std::unique_ptr<SignalGuard> signals, TelemetryWriter writer)
    : settings_(std::move(settings)), signals_(std::move(signals)), writer_(std::move(writer)) {}
Feed::Feed(Feed&&) noexcept = default;
Feed& Feed::operator=(Feed&&) noexcept = default;
Feed::~Feed() = default;

Result<Feed> Feed::Open(const FeedSettings& settings) {
  auto signals = std::make_unique<SignalGuard>();
  AUGUR_ASSIGN_OR_RETURN(auto writer, TelemetryWriter::Open(settings.domain, settings.partition, g_stop));
  if (settings.wait_for_service_s > 0) {
    AUGUR_ASSIGN_OR_RETURN(auto waited, writer.WaitForReader(Nanoseconds(settings.wait_for_service_s)));
    if (waited == WaitOutcome::kTimedOut)
      return Status::FailedPrecondition("no subscriber matched on " + settings.Where() + " within " +
                                        FormatNumber(settings.wait_for_service_s) + " s");
  }
  return Feed(settings, std::move(signals), std::move(writer));
}

Result<WaitOutcome> Feed::Send(const augur_wire_Telemetry& sample) {
  if (!start_) {
    start_ = Clock::now();
    first_time_s_ = sample.time_s;
  } else if (settings_.speed) {
    // Sleeps until the sample is due, looking at the stop flag every kStopCheck.
    const Clock::time_point due = *start_ + Nanoseconds((sample.time_s - first_time_s_) / *settings_.speed);
    for (Clock::time_point now = Clock::now(); now < due; now = Clock::now()) {
      if (g_stop.load()) return WaitOutcome::kStopped;
      std::this_thread::sleep_until(std::min(due, now + TelemetryWriter::kStopCheck));
    }
  }
  if (g_stop.load()) return WaitOutcome::kStopped;
  return writer_.Write(sample);
}

Status Feed::Finish() {
  if (settings_.linger_s <= 0) return Status::Ok();
  AUGUR_ASSIGN_OR_RETURN(auto acked, writer_.WaitForAcks(Nanoseconds(settings_.linger_s)));
  if (acked == WaitOutcome::kDone) return Status::Ok();
  auto readers = writer_.MatchedReaders();
  return Status::Internal("dds_wait_for_acks: " + std::string(dds_strretcode(DDS_RETCODE_TIMEOUT)) + ": " +
                          (readers.ok() ? std::to_string(*readers) : std::string("the")) +
                          " matched reader(s) did not acknowledge the last samples within --linger " +
                          FormatNumber(settings_.linger_s) + " s");
}

bool Feed::stopped() const { return g_stop.load(); }

std::string Feed::StoppedBy() const {
  if (!g_stop.load()) return "";
  if (g_signal == SIGINT) return "SIGINT";
  if (g_signal == SIGTERM) return "SIGTERM";
  return "signal " + std::to_string(g_signal);
}

}  // namespace augur::publishing
