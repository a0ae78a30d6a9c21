#include "ingest_watch.h"

#include <algorithm>

#include "augur/number_text.h"

namespace augur::service::node {
namespace {

std::string DurationText(IngestWatch::Duration d) { return FormatSeconds(std::chrono::duration<double>(d).count(), 1); }

}  // namespace

IngestWatch::Judgement IngestWatch::Judge(MonotonicTime last_turn, MonotonicTime now) {
  Judgement j;
  j.age = std::max(Duration::zero(), now - last_turn);
  j.stalled = j.age > stalled_after_;
  if (j.stalled && !stalled_turn_) {
    stalled_turn_ = last_turn;
    j.change = "ingest stalled: no turn completed for " + DurationText(j.age) +
               "; no aircraft is monitored until it turns again" +
               (ping_every_ ? "; systemd's watchdog is no longer told the service is alive" : "");
  } else if (!j.stalled && stalled_turn_) {
    j.change = "ingest turning again: its turn took " + DurationText(last_turn - *stalled_turn_);
    stalled_turn_.reset();
  }
  if (ping_every_ && !j.stalled && (!last_ping_ || now - *last_ping_ >= *ping_every_)) {
    j.ping = true;
    last_ping_ = now;
  }
  return j;
}

std::optional<MonotonicTime> IngestWatch::next_ping() const {
  if (!ping_every_ || stalled_turn_) return std::nullopt;
  if (!last_ping_) return MonotonicTime{};
  return *last_ping_ + *ping_every_;
}

}  // namespace augur::service::node
