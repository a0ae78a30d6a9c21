#include "publish_command.h"

#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <limits>
#include <thread>

#include "augur/plant/parameters.h"
#include "telemetry_writer.h"

namespace augur::plant::tool {
namespace {

using Clock = std::chrono::steady_clock;

// Set by the SIGINT / SIGTERM handler, read by the flight loop and the waits. Nothing
// else happens in the handler (no DDS call, no output).
static_assert(std::atomic<bool>::is_always_lock_free, "the stop flag is set from a signal handler");
std::atomic<bool> g_stop{false};
volatile std::sig_atomic_t g_signal = 0;

extern "C" void OnStopSignal(int signal) {
  g_signal = signal;
  g_stop.store(true);
}

// Installs OnStopSignal for SIGINT and SIGTERM while it lives. SA_RESETHAND: a second
// signal takes the default action, so a stuck linger can still be interrupted.
class StopOnSignals {
 public:
  StopOnSignals() {
    g_stop.store(false);
    g_signal = 0;
    struct sigaction action {};
    action.sa_handler = OnStopSignal;
    sigemptyset(&action.sa_mask);
    action.sa_flags = SA_RESETHAND;
    sigaction(SIGINT, &action, &previous_int_);
    sigaction(SIGTERM, &action, &previous_term_);
  }
  ~StopOnSignals() {
    sigaction(SIGINT, &previous_int_, nullptr);
    sigaction(SIGTERM, &previous_term_, nullptr);
  }
  StopOnSignals(const StopOnSignals&) = delete;
  StopOnSignals& operator=(const StopOnSignals&) = delete;

 private:
  struct sigaction previous_int_ {};
  struct sigaction previous_term_ {};
};

Result<double> NumberOf(const cli::Arguments& args, std::string_view option, double fallback) {
  const auto text = args.Value(option);
  if (!text) return fallback;
  auto value = ParseNumber(*text);
  if (!value.ok()) return value.status().WithContext("--" + std::string(option));
  return *value;
}

Result<std::int64_t> IntegerOf(const cli::Arguments& args, std::string_view option, std::int64_t fallback,
                               std::int64_t low, std::int64_t high) {
  auto value = NumberOf(args, option, static_cast<double>(fallback));
  if (!value.ok()) return value.status();
  if (*value != std::floor(*value) || *value < static_cast<double>(low) || *value > static_cast<double>(high))
    return Status::InvalidArgument("--" + std::string(option) + " must be an integer in " + std::to_string(low) +
                                   ".." + std::to_string(high) + ", not " + *args.Value(option));
  return static_cast<std::int64_t>(*value);
}

Result<double> SecondsOf(const cli::Arguments& args, std::string_view option, double fallback) {
  auto value = NumberOf(args, option, fallback);
  if (!value.ok()) return value.status();
  if (*value < 0 || *value > PublishSettings::kMaxWait_s)
    return Status::InvalidArgument("--" + std::string(option) + " must be a number of seconds in 0.." +
                                   std::to_string(static_cast<long>(PublishSettings::kMaxWait_s)) + ", not " +
                                   *args.Value(option));
  return *value;
}

std::chrono::nanoseconds Nanoseconds(double seconds) {
  // Clamped far beyond any flight, so the conversion cannot overflow.
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
      std::chrono::duration<double>(std::min(seconds, 1e9)));
}

std::string Where(const PublishSettings& settings) {
  return "domain " + std::to_string(settings.domain) + " partition '" + settings.partition + "'" +
         (settings.partition.empty() ? " (the default)" : "");
}

std::string SignalName(int signal) {
  if (signal == SIGINT) return "SIGINT";
  if (signal == SIGTERM) return "SIGTERM";
  return "signal " + std::to_string(signal);
}

// Sleeps until `due` unless `stop` is set first (looked at every kStopCheck).
bool SleepUntil(Clock::time_point due) {
  for (;;) {
    if (g_stop.load()) return false;
    const Clock::time_point now = Clock::now();
    if (now >= due) return true;
    std::this_thread::sleep_until(std::min(due, now + TelemetryWriter::kStopCheck));
  }
}

}  // namespace

std::vector<cli::Option> PublishOptions() {
  return {
      {"aircraft-id", "N", "the aircraft's Telemetry key, an int32 (default 1)"},
      {"domain", "N", "DDS domain id, 0..232 (default 0)"},
      {"partition", "NAME", "the publisher's DDS partition (default: the default partition)"},
      {"speed", "X|max", "sample seconds per wall second, 100 = 100x real time (default max: as fast as the readers acknowledge)"},
      {"wait-for-service", "SECONDS", "wait for a Telemetry reader before the first sample, 0 = do not (default 10)"},
      {"linger", "SECONDS", "after the last sample, wait for every reader to acknowledge (default 5)"},
      {"progress", "", "one line on stderr per 1000 s of flight: time, samples written"},
  };
}

Result<PublishSettings> PublishSettingsFromArguments(const cli::Arguments& args) {
  PublishSettings settings;
  auto named = ScenarioFromArguments(args);
  if (!named.ok()) return named.status();
  settings.named = std::move(*named);

  auto aircraft_id = IntegerOf(args, "aircraft-id", settings.aircraft_id, std::numeric_limits<std::int32_t>::min(),
                               std::numeric_limits<std::int32_t>::max());
  if (!aircraft_id.ok()) return aircraft_id.status();
  settings.aircraft_id = static_cast<std::int32_t>(*aircraft_id);
  auto domain = IntegerOf(args, "domain", settings.domain, 0, PublishSettings::kMaxDomain);
  if (!domain.ok()) return domain.status();
  settings.domain = static_cast<std::uint32_t>(*domain);
  settings.partition = args.Value("partition").value_or("");

  if (auto text = args.Value("speed"); text && *text != "max") {
    auto speed = ParseNumber(*text);
    if (!speed.ok() || *speed <= 0)
      return Status::InvalidArgument("--speed must be a number > 0 or 'max', not " + *text);
    settings.speed = *speed;
  }
  auto wait = SecondsOf(args, "wait-for-service", settings.wait_for_service_s);
  if (!wait.ok()) return wait.status();
  settings.wait_for_service_s = *wait;
  auto linger = SecondsOf(args, "linger", settings.linger_s);
  if (!linger.ok()) return linger.status();
  settings.linger_s = *linger;
  settings.progress = args.Has("progress");
  return settings;
}

Status Publish(const PublishSettings& settings, std::ostream& log) {
  auto flight = Flight::Start(settings.named.scenario);
  if (!flight.ok()) return flight.status();

  const StopOnSignals stop_on_signals;
  auto writer = TelemetryWriter::Open(settings.domain, settings.partition, g_stop);
  if (!writer.ok()) return writer.status();

  if (settings.wait_for_service_s > 0) {
    auto waited = writer->WaitForReader(Nanoseconds(settings.wait_for_service_s));
    if (!waited.ok()) return waited.status();
    if (*waited == WaitOutcome::kTimedOut)
      return Status::FailedPrecondition("no subscriber matched on " + Where(settings) + " within " +
                                        FormatNumber(settings.wait_for_service_s) + " s");
  }

  // Sample k is due at start + (t_k - t_0) / speed: every due time from the first, so
  // a late write (a slow reader, a busy machine) is caught up, never accumulated.
  const Clock::time_point start = Clock::now();
  const double t0_s = flight->record().t_s;
  double t1_s = t0_s;
  std::int64_t written = 0;
  double next_progress_s = 1000.0 * (std::floor(t0_s / 1000.0) + 1.0);
  Status flight_status = Status::Ok();
  while (!g_stop.load()) {
    const Record& record = flight->record();
    if (settings.speed && !SleepUntil(start + Nanoseconds((record.t_s - t0_s) / *settings.speed))) break;
    auto wrote = writer->Write(ToTelemetry(record, settings.aircraft_id));
    if (!wrote.ok()) return wrote.status();
    if (*wrote == WaitOutcome::kStopped) break;
    ++written;
    t1_s = record.t_s;
    if (settings.progress && record.t_s >= next_progress_s) {
      log << "augur-plant publish: t = " << FormatNumber(record.t_s) << " s, " << written << " samples written\n";
      next_progress_s = 1000.0 * (std::floor(record.t_s / 1000.0) + 1.0);
    }
    if (flight->finished()) break;
    if (flight_status = flight->Advance(); !flight_status.ok()) break;
  }

  // The participant (and with it the writer) lives on until the readers have the last
  // samples, or the linger is over.
  Status linger_status = Status::Ok();
  if (settings.linger_s > 0) {
    auto acked = writer->WaitForAcks(Nanoseconds(settings.linger_s));
    if (!acked.ok()) return acked.status();
    if (*acked == WaitOutcome::kTimedOut) {
      auto readers = writer->MatchedReaders();
      linger_status = Status::Internal(
          "dds_wait_for_acks: " + std::string(dds_strretcode(DDS_RETCODE_TIMEOUT)) + ": " +
          (readers.ok() ? std::to_string(*readers) : std::string("the")) +
          " matched reader(s) did not acknowledge the last samples within --linger " +
          FormatNumber(settings.linger_s) + " s");
    }
  }
  if (g_stop.load()) log << "augur-plant publish: stopped by " << SignalName(g_signal) << "\n";
  log << "augur-plant publish: aircraft " << settings.aircraft_id << ", " << written << " samples, ";
  if (written > 0) log << FormatNumber(t0_s) << ".." << FormatNumber(t1_s) << " s, ";
  log << "domain " << settings.domain << "\n";
  if (!flight_status.ok()) return flight_status;
  return linger_status;
}

}  // namespace augur::plant::tool
