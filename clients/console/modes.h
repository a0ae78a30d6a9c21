// The three ways augur-console runs (main.cpp picks one): the interactive views on a
// terminal, --follow (a line per event on stdout), --once (the current state, as JSON
// or as the fleet table). Each returns the process's exit code: 0 done, 1 DDS failed.
//
// SIGINT and SIGTERM end every mode cleanly: they are blocked before DDS starts its
// threads (BlockStopSignals) and polled between waits (StopRequested).
//
// Thread safety: each runs on the main thread.
#pragma once

#include <signal.h>

#include <optional>
#include <string>

#include "console_subscriber.h"
#include "fleet_view.h"

namespace augur::console {

struct ModeOptions {
  SubscriberOptions subscriber;
  FleetView::Settings fleet;
  std::optional<double> wait_s;  // --wait
  bool json = false;             // --once: JSON instead of the table
};

// Blocks SIGINT and SIGTERM in this thread (and the threads it starts).
sigset_t BlockStopSignals();
// Whether one of them arrived (consumes it).
bool StopRequested(const sigset_t& signals);

int RunInteractive(const ModeOptions& options, const sigset_t& stop);
int RunFollow(const ModeOptions& options, const sigset_t& stop);
int RunOnce(const ModeOptions& options, const sigset_t& stop);

// "augur-console: <message>" on stderr; returns 1.
int DdsFailure(const Status& status);

}  // namespace augur::console
