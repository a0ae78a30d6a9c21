// IngestWatch: how the health thread (service_node.h) judges the ingest thread, from
// the monotonic time the ingest thread last completed a turn. A turn is bounded (one
// batch of takes, the periodic work, a wait of at most 100 ms), so a turn older than
// `stalled_after` means ingest is stuck: nothing is monitored while it lasts.
//
// Judge says:
// - the age of the last completed turn (0 when it ended after `now`);
// - stalled: the age is beyond stalled_after;
// - ping: systemd's watchdog is due a WATCHDOG=1, at most once per `ping_every` and
//   never while stalled, so systemd restarts a service whose ingest is stuck; never
//   without a watchdog (ping_every nullopt);
// - change: a line for the log when ingest stalls, and when it completes a turn again
//   (with how long that turn took).
// Handed `now`, never reads a clock (DESIGN §7).
//
// Thread safety: a value owned by one thread.
#pragma once

#include <chrono>
#include <optional>
#include <string>

#include "augur/service/fleet.h"

namespace augur::service::node {

class IngestWatch {
 public:
  using Duration = std::chrono::steady_clock::duration;

  IngestWatch(Duration stalled_after, std::optional<Duration> ping_every)
      : stalled_after_(stalled_after), ping_every_(ping_every) {}

  struct Judgement {
    Duration age{};
    bool stalled = false;
    bool ping = false;
    std::optional<std::string> change;
  };
  Judgement Judge(MonotonicTime last_turn, MonotonicTime now);

  // When the next ping is due, for the health thread to wake by then: nullopt without a
  // watchdog, and while stalled (none is due until ingest turns again).
  std::optional<MonotonicTime> next_ping() const;

 private:
  Duration stalled_after_;
  std::optional<Duration> ping_every_;
  std::optional<MonotonicTime> last_ping_;
  std::optional<MonotonicTime> stalled_turn_;  // the last turn before the stall, while it lasts
};

}  // namespace augur::service::node
