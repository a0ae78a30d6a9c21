// How the fleet keeps one publisher from crowding out the others: a token bucket per
// aircraft for its samples, and the admission of aircraft ids never heard before.
//
// A flood of fake ids (anyone on the DDS domain may write any aircraft id) must not
// fill max_aircraft and keep real aircraft out. New ids are admitted at a bounded
// rate; an id refused once is remembered, and when it comes again it may use a second
// bucket of the same rate that first-time ids never touch: an aircraft that keeps
// sending gets in even while a flood of one-shot ids takes every token of the first.
// The fleet forgets an aircraft that never proved itself (fewer than kProvenSamples
// accepted samples) after forget_unproven_after_s, so fakes hold at most
// 2 x rate x forget_unproven_after_s places (fleet.h).
//
// Thread safety: values owned by one thread (the fleet's); handed `now`, never read a clock.
#pragma once

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <optional>
#include <unordered_map>
#include <utility>

#include "augur/service/telemetry.h"

namespace augur::service {

using MonotonicTime = std::chrono::steady_clock::time_point;

// Refuses what comes faster than `rate_hz`, allowing a burst of one second's samples.
class RateLimit {
 public:
  explicit RateLimit(double rate_hz) : rate_hz_(rate_hz), tokens_(std::max(1.0, rate_hz)) {}
  bool Admit(MonotonicTime now);

 private:
  double rate_hz_;
  double tokens_;
  std::optional<MonotonicTime> last_;
};

class NewAircraftAdmission {
 public:
  // Refused ids remembered for their second chance: enough for a flood of ~65,000 new
  // ids per second to leave a 1 Hz aircraft remembered between two of its samples,
  // at ~3 MiB.
  static constexpr std::size_t kRemembered = 65536;

  explicit NewAircraftAdmission(double rate_hz) : first_(rate_hz), again_(rate_hz) {}

  // Whether an id never monitored (or forgotten) may start a monitor now.
  bool Admit(AircraftId aircraft, MonotonicTime now);

 private:
  void Remember(AircraftId aircraft);

  RateLimit first_;  // ids not refused before
  RateLimit again_;  // ids refused before that came again
  // Each remembered id with the number of its refusal; the refusals oldest first, to
  // forget beyond kRemembered (an entry whose number is no longer its id's is void).
  std::unordered_map<AircraftId, std::uint64_t> refused_;
  std::deque<std::pair<AircraftId, std::uint64_t>> refusals_;
  std::uint64_t next_refusal_ = 0;
};

}  // namespace augur::service
