// Who watches the watcher: augur-service as systemd runs it (NOTIFY_SOCKET and
// WATCHDOG_USEC in its environment, the notifications read here as systemd would), its
// ingest thread stopped by the test (stopped_thread.h) as a stuck thread would be:
// the watchdog is told only while ingest turns, ServiceHealth goes on and says how long
// ingest has been stuck, and SIGTERM stops the service quickly either way.
#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <string>
#include <variant>

#include "augur/wire_qos.h"
#include "augur_system.h"
#include "notify_socket.h"
#include "service_observer.h"
#include "stopped_thread.h"

namespace augur::testing {
namespace {

using std::chrono::milliseconds;
using std::chrono::seconds;
using Clock = std::chrono::steady_clock;

// systemd's WatchdogSec=1s: the service pings every half of it.
constexpr auto kWatchdog = milliseconds(1000);
const auto kStalledAfter =
    std::chrono::duration_cast<milliseconds>(std::chrono::duration<double>(AUGUR_WIRE_INGEST_STALLED_S));

class WatchdogTest : public AugurSystemTest {
 protected:
  ChildProcess ServiceUnderSystemd(NotifySocket& notify) {
    return ChildProcess(AUGUR_SERVICE_BIN, {"--library", Library(), "--domain", Domain(), "--health-period-s", "0.5"},
                        {{"NOTIFY_SOCKET", notify.path()},
                         {"WATCHDOG_USEC", std::to_string(std::chrono::microseconds(kWatchdog).count())}},
                        Path("service.log"));
  }
  // The time from SIGTERM to the exit, and the exit code.
  std::pair<Clock::duration, std::optional<int>> Terminate(ChildProcess& service, StoppedThread* stuck = nullptr) {
    const auto signalled = Clock::now();
    EXPECT_TRUE(service.Signal(SIGTERM));
    if (stuck) {
      EXPECT_TRUE(stuck->AwaitExit(seconds(10))) << "the service did not exit: " << service.Output();
    }
    const std::optional<int> code = service.Wait(seconds(10));
    return {Clock::now() - signalled, code};
  }
};

TEST_F(WatchdogTest, AServiceWhoseIngestTurnsPingsTheWatchdogAndStopsOnSigtermWithinTwoSeconds) {
  NotifySocket notify(Path("notify.sock"));
  ChildProcess service = ServiceUnderSystemd(notify);
  ASSERT_TRUE(notify.Await("READY=1", seconds(15))) << service.Output();
  // Three pings in 1.5 s: one per half WatchdogSec.
  for (int k = 0; k < 3; ++k) ASSERT_TRUE(notify.Await("WATCHDOG=1", kWatchdog)) << service.Output();
  ServiceObserver console(DomainId());
  const auto health = console.Health([](const SeenHealth& h) { return h.ingest_turn_age_s >= 0; }, seconds(5));
  ASSERT_TRUE(health);
  EXPECT_LT(health->ingest_turn_age_s, 0.5) << "an idle ingest thread turns at least every 100 ms";

  const auto [took, code] = Terminate(service);
  EXPECT_EQ(code, 0) << service.Output();
  EXPECT_LT(took, seconds(2));
  EXPECT_TRUE(notify.Await("STOPPING=1", seconds(1)));
}

TEST_F(WatchdogTest, AStuckIngestStopsThePingsHealthSaysHowLongAndSigtermExitsFourWithinTwoSeconds) {
  NotifySocket notify(Path("notify.sock"));
  ChildProcess service = ServiceUnderSystemd(notify);
  ASSERT_TRUE(notify.Await("READY=1", seconds(15))) << service.Output();
  ServiceObserver console(DomainId());
  ASSERT_TRUE(console.ServiceUp(service.pid(), seconds(15))) << service.Output();
  auto stopped = StoppedThread::Stop(service.pid(), "augur-ingest");
  if (auto* why = std::get_if<std::string>(&stopped)) GTEST_SKIP() << "cannot stop a thread of the service: " << *why;
  auto& ingest = *std::get<std::unique_ptr<StoppedThread>>(stopped);
  const auto stuck_at = Clock::now();

  // The health thread reports on, the age growing; the pings end once the age passes
  // AUGUR_WIRE_INGEST_STALLED_S.
  const auto stalled = console.Health(
      [](const SeenHealth& h) { return h.ingest_turn_age_s > AUGUR_WIRE_INGEST_STALLED_S; }, seconds(15));
  ASSERT_TRUE(stalled) << service.Output();
  EXPECT_EQ(stalled->ingest_samples_per_s, 0);
  EXPECT_TRUE(AwaitOutput(service, "ingest stalled: no turn completed for", seconds(2))) << service.Output();
  std::optional<NotifySocket::Message> last_ping;
  while (auto message = notify.Next(milliseconds(0)))
    if (message->text.find("WATCHDOG=1") != std::string::npos) last_ping = message;
  ASSERT_TRUE(last_ping);
  EXPECT_LE(last_ping->at - stuck_at, kStalledAfter + kWatchdog) << "pinged while stuck";
  EXPECT_FALSE(notify.Await("WATCHDOG=1", 2 * kWatchdog)) << "systemd would never restart it";

  // It turns again: the pings come back, and the log says how long the turn took.
  ingest.Resume();
  ASSERT_TRUE(notify.Await("WATCHDOG=1", kWatchdog)) << service.Output();
  EXPECT_TRUE(AwaitOutput(service, "ingest turning again: its turn took", seconds(2))) << service.Output();
  EXPECT_TRUE(console.Health([](const SeenHealth& h) { return h.ingest_turn_age_s < 0.5; }, seconds(5)));

  // Stuck when the signal comes: the service says so and exits 4 without it.
  auto again = StoppedThread::Stop(service.pid(), "augur-ingest");
  ASSERT_TRUE(std::holds_alternative<std::unique_ptr<StoppedThread>>(again));
  const auto [took, code] = Terminate(service, std::get<std::unique_ptr<StoppedThread>>(again).get());
  EXPECT_EQ(code, 4) << service.Output();
  EXPECT_LT(took, seconds(2));
  EXPECT_NE(service.Output().find("ingest did not stop within 1 s of the signal"), std::string::npos)
      << service.Output();
}

}  // namespace
}  // namespace augur::testing
