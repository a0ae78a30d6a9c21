// A publisher's end of the DDS "Telemetry" topic (idl/augur.idl), shared by Augur's
// publishers (augur-plant publish, augur-replay) as the target augur::telemetry_writer,
// which needs only augur::wire. One participant on a domain, a publisher in one
// partition, the topic and a writer, owned together and deleted together (the
// participant's deletion deletes everything in it). The topic and the writer take the
// QoS of augur_wire_telemetry_qos() unchanged, so a reader that asks for the shared QoS
// (the service) matches; the partition is set on the publisher, not on the writer.
//
// Cyclone's writer keeps at most AUGUR_WIRE_TELEMETRY_DEPTH samples per aircraft
// (KEEP_LAST) and never blocks: the 65th sample pushes out the oldest even when a reader
// has not acknowledged it, and a reader that needs it again (it discovered the writer a
// moment after the writer discovered it, or a datagram was lost) then gets a gap.
// Write() therefore waits for every matched reader to acknowledge before the history
// could overflow (kAckEvery), so a flight published as fast as possible arrives
// complete. It counts the samples of every aircraft the writer carries: the history is
// per aircraft, so a fleet on one writer waits at least as often as one aircraft needs.
// Acknowledgements answer the writer's heartbeats, which Cyclone sends every 100 ms by
// default (Internal/HeartbeatInterval): at full speed that wait, not the plant, sets
// the pace (some 400 samples/s on loopback); paced at 100x real time or slower it costs
// nothing.
//
// WaitForReader() and Write()'s wait for acknowledgements return early when `stop`
// becomes true; they look at it every kStopCheck, so a signal handler may set it. The
// linger (WaitForAcks) does not look at it.
//
// Thread safety: one thread uses an object; `stop` may be set from anywhere.
#pragma once

#include <dds/dds.h>

#include <atomic>
#include <chrono>
#include <cstdint>
#include <string>

#include "augur.h"
#include "augur/status.h"
#include "augur/wire_qos.h"

namespace augur::publishing {

// How a wait ended.
enum class WaitOutcome { kDone, kTimedOut, kStopped };

class TelemetryWriter {
 public:
  static constexpr std::chrono::milliseconds kStopCheck{100};
  // Samples written between two waits for acknowledgements: the writer's history, less a
  // margin.
  static constexpr std::uint32_t kAckEvery = AUGUR_WIRE_TELEMETRY_DEPTH - 4;
  // A write that waits this long for acknowledgements fails: the readers are stuck.
  static constexpr std::chrono::seconds kAckPatience{30};

  // Creates the participant (the configuration is Cyclone's usual: CYCLONEDDS_URI), the
  // publisher in `partition` ("" is the default partition), the topic and the writer.
  // An error names the DDS call that failed and its return code.
  static Result<TelemetryWriter> Open(dds_domainid_t domain, const std::string& partition,
                                      const std::atomic<bool>& stop);

  TelemetryWriter(TelemetryWriter&& other) noexcept;
  TelemetryWriter& operator=(TelemetryWriter&& other) noexcept;
  TelemetryWriter(const TelemetryWriter&) = delete;
  TelemetryWriter& operator=(const TelemetryWriter&) = delete;
  ~TelemetryWriter();

  // Waits until at least one reader of the topic matched the writer.
  Result<WaitOutcome> WaitForReader(std::chrono::nanoseconds patience);
  // Writes one sample; after every kAckEvery samples first waits for the readers to
  // acknowledge those before it (kStopped: `stop` was set during that wait and nothing
  // was written).
  Result<WaitOutcome> Write(const augur_wire_Telemetry& sample);
  // Waits until every matched reader acknowledged every sample written: the linger at
  // the end of a flight, which `stop` does not cut short (kDone or kTimedOut).
  Result<WaitOutcome> WaitForAcks(std::chrono::nanoseconds patience);
  // The readers matched now.
  Result<std::uint32_t> MatchedReaders() const;
  // Those that ask for RELIABLE delivery: services, not consoles.
  Result<std::uint32_t> ReliableReaders() const;

 private:
  TelemetryWriter(dds_entity_t participant, const std::atomic<bool>& stop) : participant_(participant), stop_(&stop) {}
  Result<WaitOutcome> AwaitAcks(std::chrono::nanoseconds patience, bool interruptible);

  dds_entity_t participant_ = 0;  // owns the rest; 0 once moved from
  dds_entity_t writer_ = 0;
  dds_entity_t waitset_ = 0;  // the writer's status condition (publication matched)
  const std::atomic<bool>* stop_;
  std::uint32_t unacknowledged_ = 0;  // written since the last wait for acknowledgements
};

}  // namespace augur::publishing
