#include "supervisor.h"

#include <pthread.h>
#include <systemd/sd-daemon.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <future>
#include <optional>
#include <thread>

#include "augur/cli.h"
#include "augur/wire_qos.h"
#include "ingest_watch.h"

namespace augur::service::node {
namespace {

using Clock = std::chrono::steady_clock;

// The longest the health thread sleeps: it notices the ingest thread's end this soon.
constexpr auto kTick = std::chrono::milliseconds(200);

const auto kIngestStalledAfter =
    std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(AUGUR_WIRE_INGEST_STALLED_S));

// Half of systemd's WatchdogSec, or nullopt when systemd watches no watchdog.
std::optional<Clock::duration> WatchdogPingPeriod() {
  std::uint64_t usec = 0;
  if (sd_watchdog_enabled(0, &usec) <= 0 || usec == 0) return std::nullopt;
  return std::chrono::microseconds(usec / 2);
}

timespec Timespec(Clock::duration d) {
  const auto ns = std::chrono::duration_cast<std::chrono::nanoseconds>(std::max(Clock::duration::zero(), d)).count();
  return {static_cast<time_t>(ns / 1'000'000'000), static_cast<long>(ns % 1'000'000'000)};
}

}  // namespace

int Supervise(ServiceNode& node, const ServiceConfig& config, const sigset_t& stop_signals) {
  std::packaged_task<Status()> run([&node] {
    pthread_setname_np(pthread_self(), "augur-ingest");  // top -H, gdb, a watchdog's core dump
    return node.Run();
  });
  std::future<Status> ingest_done = run.get_future();
  std::thread ingest(std::move(run));
  sd_notify(0, "READY=1\nSTATUS=listening");

  const auto health_period =
      std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(config.health_period_s()));
  IngestWatch watch(kIngestStalledAfter, WatchdogPingPeriod());
  auto next_health = Clock::now();  // at once: a supervisor sees the service up
  std::optional<Clock::time_point> signalled;
  while (!signalled) {
    const auto now = Clock::now();
    const IngestReport report = node.LastReport();
    const IngestWatch::Judgement judgement = watch.Judge(report.turned_at, now);
    if (judgement.change) {
      LogLine(*judgement.change);
      sd_notify(0, judgement.stalled ? "STATUS=ingest stalled" : "STATUS=listening");
    }
    if (judgement.ping) sd_notify(0, "WATCHDOG=1");
    if (now >= next_health) {
      node.PublishHealth(report, now);
      next_health = now + health_period;
    }
    if (ingest_done.wait_for(Clock::duration::zero()) == std::future_status::ready) break;  // DDS failed
    const auto wake = std::min({now + kTick, next_health, watch.next_ping().value_or(now + kTick)});
    const timespec timeout = Timespec(wake - now);
    if (const int signal = sigtimedwait(&stop_signals, nullptr, &timeout); signal > 0) {
      signalled = Clock::now();
      LogLine(std::string("stopping on ") + (signal == SIGTERM ? "SIGTERM" : "SIGINT"));
      sd_notify(0, "STOPPING=1");
      node.Stop();
    }
  }

  if (signalled && ingest_done.wait_until(*signalled + kIngestStopBound) != std::future_status::ready) {
    char age[32];
    std::snprintf(age, sizeof age, "%.1f",
                  std::chrono::duration<double>(Clock::now() - node.LastReport().turned_at).count());
    LogLine("ingest did not stop within " + std::to_string(kIngestStopBound.count()) +
            " s of the signal (its last turn ended " + age + " s ago): exiting without it, no final status published");
    // The ingest thread still uses the node: nothing may be destroyed under it. The
    // kernel closes the sockets; readers see the service gone when its lease expires.
    std::fflush(nullptr);
    std::_Exit(kExitIngestStuck);
  }
  const Status outcome = ingest_done.get();
  ingest.join();
  if (!outcome.ok()) {
    LogLine("failed: " + outcome.message());
    return cli::kExitFailure;
  }
  node.PublishHealth(node.LastReport(), Clock::now());
  node.Linger(signalled.value_or(Clock::now()) + kLingerBound);
  LogLine("stopped: " + node.Summary());
  return cli::kExitOk;
}

}  // namespace augur::service::node
