// The interactive console (modes.h): the views of render.h on the terminal, redrawn
// as samples arrive (at most 10 times a second, and every second for the ages) and at
// once after a key or a resize. One thread: it waits on DDS at most 50 ms at a time,
// then reads the keys, so a key is answered within 50 ms.
#include <langinfo.h>
#include <unistd.h>

#include <clocale>
#include <cstring>
#include <iostream>

#include "augur/cli.h"
#include "curses_screen.h"
#include "modes.h"
#include "render.h"

namespace augur::console {
namespace {

using Clock = std::chrono::steady_clock;

constexpr auto kDdsWait = std::chrono::milliseconds(50);
constexpr auto kMinRedraw = std::chrono::milliseconds(100);
constexpr auto kMaxRedraw = std::chrono::seconds(1);

}  // namespace

int RunInteractive(const ModeOptions& options, const sigset_t& stop) {
  if (!isatty(STDOUT_FILENO) || !isatty(STDIN_FILENO)) {
    std::cerr << "augur-console: the interactive console needs a terminal; use --follow for a line per event "
                 "or --once [--json] for the current state\n";
    return cli::kExitBadInput;
  }
  std::setlocale(LC_ALL, "");
  const bool unicode = std::strcmp(nl_langinfo(CODESET), "UTF-8") == 0;
  auto subscriber = ConsoleSubscriber::Create(options.subscriber);
  if (!subscriber.ok()) return DdsFailure(subscriber.status());
  FleetView fleet(options.fleet);
  RenderContext context{Clock::now(), std::chrono::system_clock::now(),
                        "domain " + std::to_string(options.subscriber.domain), true, options.subscriber.telemetry};
  Status failure = Status::Ok();
  {
    auto opened = CursesScreen::Open(unicode);
    if (!opened.ok()) {
      std::cerr << "augur-console: " << opened.status().message() << "\n";
      return cli::kExitFailure;
    }
    CursesScreen& screen = **opened;
    UiState state;
    bool dirty = true, urgent = true;
    Clock::time_point drawn{};
    while (!state.quit && !StopRequested(stop)) {
      auto events = (*subscriber)->Poll(fleet, kDdsWait);
      if (!events.ok()) {
        failure = events.status();
        break;
      }
      dirty = dirty || !events->empty();
      while (const auto key = screen.NextKey()) {
        context.now = Clock::now();
        if (!key->resized) state = Press(state, key->key, fleet, PageOf(fleet, state, context, screen));
        dirty = urgent = true;
      }
      if (state.view == View::kDetail) fleet.LookAt(state.detail);
      const auto now = Clock::now();
      if ((dirty && (urgent || now - drawn >= kMinRedraw)) || now - drawn >= kMaxRedraw) {
        context.now = now;
        context.wall = std::chrono::system_clock::now();
        Render(fleet, state, context, screen);
        screen.Refresh();
        drawn = now;
        dirty = urgent = false;
      }
    }
  }  // the terminal is given back here
  if (!failure.ok()) return DdsFailure(failure);
  return cli::kExitOk;
}

}  // namespace augur::console
