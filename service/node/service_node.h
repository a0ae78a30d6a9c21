// The DDS node of augur-service (DESIGN §2, §6): takes Telemetry from any publisher
// in its partitions, runs the fleet's monitors, and publishes Alarm, Hypotheses,
// MonitorStatus and ServiceHealth. It wires the library, the fleet (the DDS-free
// core), the ingest (ingest.h: the reader, the waitset, the takes) and the outbox
// (outbox.h: the writers), and does the periodic work between the turns.
//
// One ingest thread (the one that calls Run) waits on a waitset for telemetry, the
// reader's missed deadlines, the stop guard and the periodic work (feed checks, status
// republishing, library reloads), and takes the samples as loans. Everything the
// service knows lives in that thread; there are no locks on it. At the end of each
// turn it hands the figures of ServiceHealth to a second thread, the health thread
// (ingest_report.h), which publishes ServiceHealth: the report goes on while ingest is
// stuck, and says how long ago ingest last completed a turn.
//
// Thread safety: Run on the ingest thread; LastReport, PublishHealth, Linger and
// Summary on the health thread; Stop from any thread.
#pragma once

#include <functional>
#include <memory>
#include <string>

#include "augur/library/library_reader.h"
#include "augur/status.h"
#include "ingest_report.h"
#include "service_config.h"
#include "service_log.h"

namespace augur::service::node {

class ServiceNode {
 public:
  // Opens the library (a start-up error when it cannot be opened or lacks the initial
  // model) and creates the DDS entities.
  static Result<std::unique_ptr<ServiceNode>> Create(const ServiceConfig& config);
  ~ServiceNode();
  ServiceNode(const ServiceNode&) = delete;
  ServiceNode& operator=(const ServiceNode&) = delete;

  // Ingests until Stop(); then publishes every aircraft's final status. An error is a
  // failure of DDS itself.
  Status Run();
  void Stop();

  // The ingest thread's last report.
  IngestReport LastReport() const;
  // Publishes ServiceHealth from `report` as of `now` (the age of its turn, the ingest
  // rate since the previous health). A failure is logged and counted in the next one.
  void PublishHealth(const IngestReport& report, MonotonicTime now);
  // After Run returned: waits until `deadline` at most for the readers to acknowledge
  // what was published last.
  void Linger(MonotonicTime deadline);

  // One line for the log when the service stops.
  std::string Summary() const;

 private:
  struct Impl;
  explicit ServiceNode(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace augur::service::node
