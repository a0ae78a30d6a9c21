// The reading side of the node (service_node.h): the Telemetry reader in the
// configured partitions, its waitset with the stop guard, and the takes. Each sample
// taken goes to the fleet, and what the fleet says changed to the outbox; a sample
// that says its writer left (no live writer) tells the fleet the feed is lost.
//
// One turn of the ingest thread's loop: wait until telemetry arrives, the reader
// misses a deadline (stale_after_s without a sample of some aircraft), Stop, or the
// node's next periodic work is due; then take what the reader holds, as loans, in a
// bounded number of batches, so a flood cannot starve the periodic work. After a take
// that found samples the next one waits kMinTakeInterval (250 us) since it began:
// under load each take finds many samples, instead of the receive thread waking the
// ingest thread for each one (a wake-up costs both threads more than the sample's
// monitoring). A second topic read (the operators' AlarmCommand, DESIGN §2) belongs
// here too: its reader and read condition on this waitset, its takes in Turn.
//
// Thread safety: Turn and samples_taken on the ingest thread, which owns the fleet and
// the outbox's ingest side; Stop from any thread. The entities belong to the node's
// participant, which deletes them.
#pragma once

#include <dds/dds.h>

#include <cstdint>

#include "augur/service/fleet.h"
#include "augur/status.h"
#include "outbox.h"
#include "service_config.h"
#include "service_log.h"

namespace augur::service::node {

class Ingest {
 public:
  static Result<Ingest> Create(dds_entity_t participant, const ServiceConfig& config, ServiceErrors& errors);

  struct Turned {
    bool stopped = false;          // Stop was called: nothing was taken
    bool deadline_missed = false;  // some feed may be stale: check the feeds now
  };
  // Waits until `due` at most, then takes. An error is a failure of DDS itself.
  Result<Turned> Turn(MonotonicTime due, Fleet& fleet, Outbox& outbox);
  void Stop() const;

  // Valid samples taken since the start.
  std::int64_t samples_taken() const { return samples_taken_; }

 private:
  Ingest(dds_entity_t reader, dds_entity_t stop_guard, dds_entity_t waitset, ServiceErrors& errors)
      : reader_(reader), stop_guard_(stop_guard), waitset_(waitset), errors_(&errors) {}
  int Take(Fleet& fleet, Outbox& outbox);

  dds_entity_t reader_;
  dds_entity_t stop_guard_;
  dds_entity_t waitset_;
  ServiceErrors* errors_;
  bool took_ = false;          // the last take found samples
  MonotonicTime last_take_{};  // when it began
  std::int64_t samples_taken_ = 0;
};

}  // namespace augur::service::node
