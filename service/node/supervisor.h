// The main thread of augur-service once the node is created (service_node.h): it
// starts the ingest thread, and is the health thread until a signal stops the service.
//
// - ServiceHealth every health_period_s (at once first), from the ingest thread's last
//   report, with the age of its last turn: a console sees a stuck ingest for what it is.
// - Under systemd: READY=1 when ingest starts; with WatchdogSec (sd_watchdog_enabled),
//   WATCHDOG=1 every half of it while ingest turns (IngestWatch), none while it is
//   stalled (AUGUR_WIRE_INGEST_STALLED_S), so systemd restarts a stuck service; STATUS=
//   says when ingest stalls and when it turns again, and so does the log.
// - SIGTERM or SIGINT (blocked in every thread, taken here by sigtimedwait): the ingest
//   thread is stopped and has kIngestStopBound to publish every aircraft's final
//   status; then the last health, and the readers' acknowledgements until
//   kLingerBound after the signal. An ingest thread that does not end in time is stuck:
//   the service says so and exits kExitIngestStuck at once, without it.
//
// Thread safety: the main thread, once.
#pragma once

#include <signal.h>

#include <chrono>

#include "service_config.h"
#include "service_node.h"

namespace augur::service::node {

// Exit codes beside augur/cli.h's 0, 1 (DDS failed while running) and 2 (bad input).
constexpr int kExitCannotStart = 3;
constexpr int kExitIngestStuck = 4;

// After SIGTERM: so the service stops in under 2 s, stuck or not.
constexpr auto kIngestStopBound = std::chrono::seconds(1);
constexpr auto kLingerBound = std::chrono::milliseconds(1500);

// Runs the service until `stop_signals` or a failure of DDS; returns the exit code (or
// exits kExitIngestStuck).
int Supervise(ServiceNode& node, const ServiceConfig& config, const sigset_t& stop_signals);

}  // namespace augur::service::node
