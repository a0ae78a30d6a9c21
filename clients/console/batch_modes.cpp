// --follow and --once (modes.h).
#include <pthread.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <iostream>

#include "augur/atomic_file.h"
#include "augur/cli.h"
#include "augur/printable.h"
#include "json_report.h"
#include "memory_screen.h"
#include "modes.h"
#include "render.h"

namespace augur::console {
namespace {

using Clock = std::chrono::steady_clock;

// The longest a wait on DDS lasts before the signals and the deadline are checked.
constexpr auto kPollSlice = std::chrono::milliseconds(100);

std::chrono::milliseconds Until(Clock::time_point deadline) {
  const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now());
  return std::clamp(left, std::chrono::milliseconds(0), std::chrono::milliseconds(kPollSlice));
}

Clock::time_point After(double seconds) {
  return Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
}

}  // namespace

sigset_t BlockStopSignals() {
  sigset_t signals;
  sigemptyset(&signals);
  sigaddset(&signals, SIGINT);
  sigaddset(&signals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);
  return signals;
}

bool StopRequested(const sigset_t& signals) {
  const timespec now{0, 0};
  return sigtimedwait(&signals, nullptr, &now) > 0;
}

int DdsFailure(const Status& status) {  // may quote a --partition: shown Printable
  std::cerr << "augur-console: " << Printable(status.message()) << "\n";
  return cli::kExitFailure;
}

int RunFollow(const ModeOptions& options, const sigset_t& stop) {
  auto subscriber = ConsoleSubscriber::Create(options.subscriber);
  if (!subscriber.ok()) return DdsFailure(subscriber.status());
  FleetView fleet(options.fleet);
  const std::optional<Clock::time_point> deadline =
      options.wait_s ? std::optional<Clock::time_point>(After(*options.wait_s)) : std::nullopt;
  // A reader that went away (a closed pipe) ends the run; SIGPIPE would end it unclean.
  std::signal(SIGPIPE, SIG_IGN);
  while (!StopRequested(stop) && (!deadline || Clock::now() < *deadline)) {
    auto events = (*subscriber)->Poll(fleet, deadline ? Until(*deadline) : kPollSlice);
    if (!events.ok()) return DdsFailure(events.status());
    for (const Event& event : *events) {
      const std::string line = FollowLine(event) + "\n";
      if (std::fputs(line.c_str(), stdout) < 0 || std::fflush(stdout) != 0) {
        if (errno == EPIPE) return cli::kExitOk;
        std::cerr << "augur-console: writing to standard output failed\n";
        return cli::kExitFailure;
      }
    }
  }
  return cli::kExitOk;
}

int RunOnce(const ModeOptions& options, const sigset_t& stop) {
  auto subscriber = ConsoleSubscriber::Create(options.subscriber);
  if (!subscriber.ok()) return DdsFailure(subscriber.status());
  FleetView fleet(options.fleet);
  // The late-joiner history arrives as the readers match the service's writers.
  const Clock::time_point deadline = After(options.wait_s.value_or(2.0));
  while (Clock::now() < deadline) {
    if (StopRequested(stop)) return cli::kExitOk;
    auto events = (*subscriber)->Poll(fleet, Until(deadline));
    if (!events.ok()) return DdsFailure(events.status());
  }
  const auto now = Clock::now();
  if (options.json) {
    std::cout << JsonReport(fleet, now) << "\n";
  } else {
    const RenderContext context{now, std::chrono::system_clock::now(),
                                "domain " + std::to_string(options.subscriber.domain), false, false};
    // Tall enough for the title, the service lines (3 at most), the headings, every aircraft.
    MemoryScreen screen(120, static_cast<int>(fleet.aircraft().size()) + 6, false);
    Render(fleet, UiState{}, context, screen);
    std::cout << screen.Text();
  }
  if (Status s = FlushStandardOutput(); !s.ok()) return DdsFailure(s);
  return cli::kExitOk;
}

}  // namespace augur::console
