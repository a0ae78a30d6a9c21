// What augur-service says about itself: its log on stderr, and the errors ServiceHealth
// counts (DESIGN §7: nothing goes wrong silently).
//
// LogLine writes one line with the wall-clock time in front, Printable: it may quote
// what a library or the wire holds (a skipped model's reason, an error), and stays one
// line. A ServiceErrors counts the errors of the thread that owns it, logs each, and
// keeps the last one with its wall time for the next ServiceHealth.
//
// Thread safety: LogLine and WallSeconds from any thread (one write per line); a
// ServiceErrors is owned by one thread (the node's is the ingest thread's).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "augur/status.h"

namespace augur::service::node {

void LogLine(std::string_view line);

// Seconds since 1970 UTC, as ServiceHealth's *_utc_s figures are.
double WallSeconds();

class ServiceErrors {
 public:
  // Counts `error` and logs it ("error: ...").
  void Count(const Status& error);

  std::int64_t count() const { return count_; }
  const std::string& last() const { return last_; }
  double last_utc_s() const { return last_utc_s_; }  // 0 when none

 private:
  std::int64_t count_ = 0;
  std::string last_;
  double last_utc_s_ = 0;
};

}  // namespace augur::service::node
