// What the ingest thread hands the health thread (service_node.h) at the end of each
// turn: the figures of ServiceHealth only it knows (the Fleet lives in the ingest
// thread, without locks), the samples it has taken since start, and when the turn
// ended. The health thread publishes the latest report on its own schedule, filling in
// what is its own (the report's wall time, the ingest rate, the turn's age), so
// ServiceHealth goes on while ingest is stuck and says for how long.
//
// Thread safety: Hand from the ingest thread, Latest from any thread; a mutex guards
// the copy (a few figures and one text per turn).
#pragma once

#include <cstdint>
#include <mutex>
#include <utility>

#include "augur/service/fleet.h"
#include "wire_messages.h"

namespace augur::service::node {

struct IngestReport {
  HealthFigures figures;  // reported_utc_s, ingest_samples_per_s, ingest_turn_age_s: the health thread's
  std::int64_t samples_taken = 0;
  MonotonicTime turned_at{};  // the end of the ingest thread's last completed turn
};

class IngestBoard {
 public:
  explicit IngestBoard(IngestReport first) : latest_(std::move(first)) {}

  void Hand(IngestReport report) {
    const std::lock_guard lock(mutex_);
    latest_ = std::move(report);
  }
  IngestReport Latest() const {
    const std::lock_guard lock(mutex_);
    return latest_;
  }

 private:
  mutable std::mutex mutex_;
  IngestReport latest_;
};

}  // namespace augur::service::node
