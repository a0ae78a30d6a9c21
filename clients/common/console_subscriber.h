// The console's DDS edge: a participant on one domain, readers of Alarm, Hypotheses,
// MonitorStatus and ServiceHealth with the shared QoS (augur/wire_qos.h:
// TRANSIENT_LOCAL, so a console that starts after the service receives every
// aircraft's current state), optionally a Telemetry reader for the sparklines, one
// waitset over all of them; samples are taken as loans, copied (wire_copy.h) and handed
// to a FleetView.
//
// The output topics are read in the default partition, where every service instance
// writes them; Telemetry in the partitions its publishers write (default: the default
// partition). A sample without data whose instance has no writer any more
// (NOT_ALIVE_NO_WRITERS, or disposed) tells the FleetView that instance's writer is
// gone: the service, for MonitorStatus and ServiceHealth.
//
// Thread safety: one thread uses a subscriber.
#pragma once

#include <chrono>
#include <memory>
#include <string>
#include <vector>

#include "augur/status.h"
#include "events.h"
#include "fleet_view.h"

namespace augur::console {

struct SubscriberOptions {
  std::uint32_t domain = 0;
  bool telemetry = false;                         // also read Telemetry
  std::vector<std::string> telemetry_partitions;  // empty: the default partition
};

class ConsoleSubscriber {
 public:
  static Result<std::unique_ptr<ConsoleSubscriber>> Create(const SubscriberOptions& options);
  ~ConsoleSubscriber();
  ConsoleSubscriber(const ConsoleSubscriber&) = delete;
  ConsoleSubscriber& operator=(const ConsoleSubscriber&) = delete;

  // Waits up to `timeout` for a sample on any reader, then takes what the readers hold
  // (a bounded number of loans per reader, so a flood of telemetry cannot starve the
  // caller) into `fleet`. Returns the events the samples made, in the order taken. An
  // error is a failure of DDS itself.
  Result<std::vector<Event>> Poll(FleetView& fleet, std::chrono::milliseconds timeout);

 private:
  struct Impl;
  explicit ConsoleSubscriber(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace augur::console
