// The writing side of the node (service_node.h): the writers of Alarm, Hypotheses,
// MonitorStatus and ServiceHealth, in the default partition, where every console finds
// every instance's aircraft.
//
// Publish sends what the fleet says changed (augur/service/publication.h): its log
// lines to the log, its failure counted as an error, the instances of each forgotten
// aircraft unregistered (consoles see them gone, a late console does not receive
// them), and each Publication as its wire message (wire_messages.h) built from the
// record it carries; of an aircraft's Hypotheses only the latest consultation stays an
// instance, so late consoles get it alone. A failed write is counted and logged.
//
// Thread safety: Publish and Write on the ingest thread (the outbox's errors are that
// thread's); WriteHealth on the health thread, which writes ServiceHealth alone and
// counts its own failures; Linger once the ingest thread has ended. The entities belong
// to the node's participant, which deletes them.
#pragma once

#include <dds/dds.h>

#include <cstdint>

#include "augur/service/publication.h"
#include "augur/status.h"
#include "service_log.h"
#include "wire_messages.h"

namespace augur::service::node {

class Outbox {
 public:
  static Result<Outbox> Create(dds_entity_t participant, std::int32_t service_id, DecisionMode mode,
                               ServiceErrors& errors);

  void Publish(const FleetOutcome& outcome);
  // One publication; a status says the data's age as of `now`.
  void Write(const Publication& publication, MonotonicTime now);

  Status WriteHealth(const HealthFigures& figures);

  // Waits until `deadline` at most for the readers to acknowledge what was written last.
  void Linger(MonotonicTime deadline);

 private:
  struct Writers {
    dds_entity_t alarm, hypotheses, status, health;
  };
  Outbox(Writers writers, std::int32_t service_id, DecisionMode mode, ServiceErrors& errors)
      : writers_(writers), service_id_(service_id), mode_(mode), errors_(&errors) {}
  void Unregister(const Forgotten& aircraft);
  void Unregister(dds_entity_t writer, const void* key, const char* topic);
  void Write(dds_entity_t writer, const void* sample, const char* topic);

  Writers writers_;
  std::int32_t service_id_;
  DecisionMode mode_;
  ServiceErrors* errors_;
};

}  // namespace augur::service::node
