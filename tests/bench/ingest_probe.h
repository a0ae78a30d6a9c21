// The bench's end of the wire (augur-bench-ingest): one participant in the bench's
// domain with two Telemetry writers (one sends a datagram per sample, the other batches
// like ddsperf) and a reader of Alarm, MonitorStatus and
// ServiceHealth, each with the QoS of augur/wire_qos.h.
//
// The writer's history is KEEP_ALL instead of the shared KEEP_LAST
// AUGUR_WIRE_TELEMETRY_DEPTH. History is not a matched (request/offer) policy, so the
// writer still matches the service's reader; KEEP_ALL makes a write wait for the
// acknowledgements (up to the shared max_blocking_time, then DDS_RETCODE_TIMEOUT and the
// bench writes the sample again) instead of pushing unacknowledged samples out of the
// history. Nothing is then lost on the bench's side: every sample the service does not
// count was lost at the service (its reader keeps AUGUR_WIRE_TELEMETRY_DEPTH per
// aircraft), and a service that falls behind slows the writes down instead.
//
// A thread of the probe takes every Alarm and ServiceHealth sample as it arrives and
// stamps it with the steady clock (the alarm latency), and keeps every health report
// (its ingest rate, integrated, is what the service took). MonitorStatus is taken on
// request: its readers keep the last sample per aircraft, which is what is counted.
//
// Thread safety: the probe is used by one thread; its own thread only fills the
// histories, under a lock.
#pragma once

#include <dds/dds.h>

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <map>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "augur.h"
#include "augur/wire_qos.h"

namespace augur::bench {

using Clock = std::chrono::steady_clock;

struct SeenHealth {
  int process_id;
  double reported_utc_s;
  double ingest_samples_per_s;  // over the service's previous report period
  std::int64_t samples_rejected, errors;
  int aircraft;
  Clock::time_point received;
};

struct SeenAlarm {
  int aircraft;
  augur_wire_AlarmState state;
  double raised_s;
  dds_time_t source_ns;  // wall clock of the service's write
  Clock::time_point received;
};

struct SeenStatus {
  int aircraft;
  augur_wire_MonitorState state;
  std::int64_t samples_seen, rejected, gaps;
};

class Probe {
 public:
  explicit Probe(dds_domainid_t domain) {
    participant_ = Check(dds_create_participant(domain, nullptr, nullptr), "creating the participant");
    dds_qos_t* telemetry_qos = augur_wire_telemetry_qos();
    const dds_entity_t topic = Check(
        dds_create_topic(participant_, &augur_wire_Telemetry_desc, AUGUR_WIRE_TELEMETRY_TOPIC, telemetry_qos, nullptr),
        "creating the Telemetry topic");
    dds_qset_history(telemetry_qos, DDS_HISTORY_KEEP_ALL, 0);  // see the header comment
    writer_ = Check(dds_create_writer(participant_, topic, telemetry_qos, nullptr), "creating the Telemetry writer");
    // Cyclone 0.10 fixes a writer's batching when the writer is created: a write then
    // only queues the sample, and dds_write_flush (or a full datagram) sends the queue.
    dds_write_set_batch(true);
    batched_writer_ =
        Check(dds_create_writer(participant_, topic, telemetry_qos, nullptr), "creating the batching Telemetry writer");
    dds_write_set_batch(false);
    dds_delete_qos(telemetry_qos);
    for (dds_entity_t writer : {writer_, batched_writer_})
      Check(dds_set_status_mask(writer, DDS_PUBLICATION_MATCHED_STATUS), "the writer's status mask");
    alarm_ = Reader(&augur_wire_Alarm_desc, AUGUR_WIRE_ALARM_TOPIC, augur_wire_alarm_qos);
    status_ = Reader(&augur_wire_MonitorStatus_desc, AUGUR_WIRE_MONITOR_STATUS_TOPIC, augur_wire_monitor_status_qos);
    health_ = Reader(&augur_wire_ServiceHealth_desc, AUGUR_WIRE_SERVICE_HEALTH_TOPIC, augur_wire_service_health_qos);
    waitset_ = Check(dds_create_waitset(participant_), "creating the waitset");
    guard_ = Check(dds_create_guardcondition(participant_), "creating the guard");
    for (dds_entity_t reader : {alarm_, health_}) {
      const dds_entity_t condition = Check(dds_create_readcondition(reader, DDS_ANY_STATE), "a read condition");
      Check(dds_waitset_attach(waitset_, condition, reader), "attaching a read condition");
    }
    Check(dds_waitset_attach(waitset_, guard_, 0), "attaching the guard");
    thread_ = std::thread([this] { Listen(); });
  }
  ~Probe() {
    dds_set_guardcondition(guard_, true);
    thread_.join();
    dds_delete(participant_);
  }
  Probe(const Probe&) = delete;
  Probe& operator=(const Probe&) = delete;

  // A datagram per write, or (`batched`) writes queued until dds_write_flush.
  dds_entity_t writer(bool batched = false) const { return batched ? batched_writer_ : writer_; }

  std::uint32_t MatchedReaders(dds_entity_t writer) const {
    dds_publication_matched_status_t matched{};
    dds_get_publication_matched_status(writer, &matched);
    return matched.current_count;
  }
  // Until both Telemetry writers match exactly `count` readers; false after `patience`.
  bool AwaitMatched(std::uint32_t count, std::chrono::milliseconds patience) const {
    const auto deadline = Clock::now() + patience;
    while (MatchedReaders(writer_) != count || MatchedReaders(batched_writer_) != count) {
      if (Clock::now() > deadline) return false;
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return true;
  }

  // The first health report since the last Forget() that `wanted` accepts.
  std::optional<SeenHealth> AwaitHealth(const std::function<bool(const SeenHealth&)>& wanted,
                                        std::chrono::milliseconds patience) {
    std::unique_lock lock(mutex_);
    std::optional<SeenHealth> found;
    arrived_.wait_for(lock, patience, [&] {
      for (const auto& h : healths_)
        if (wanted(h)) {
          found = h;
          return true;
        }
      return false;
    });
    return found;
  }
  std::vector<SeenHealth> Healths() {
    std::lock_guard lock(mutex_);
    return healths_;
  }
  std::vector<SeenAlarm> Alarms() {
    std::lock_guard lock(mutex_);
    return alarms_;
  }
  // Drops the histories and every MonitorStatus held: the next service starts afresh.
  void Forget() {
    TakeStatuses();
    std::lock_guard lock(mutex_);
    healths_.clear();
    alarms_.clear();
  }

  // Every MonitorStatus sample held now, the latest per aircraft last; how many were taken.
  std::size_t TakeStatuses(std::map<int, SeenStatus>* into = nullptr) {
    std::size_t taken = 0;
    for (;;) {
      void* samples[256] = {nullptr};
      dds_sample_info_t infos[256];
      const dds_return_t n = dds_take(status_, samples, infos, 256, 256);
      if (n <= 0) return taken;
      for (dds_return_t i = 0; i < n; ++i) {
        if (!infos[i].valid_data) continue;
        ++taken;
        if (!into) continue;
        const auto& s = *static_cast<const augur_wire_MonitorStatus*>(samples[i]);
        SeenStatus seen{s.aircraft_id, s.state, s.samples_seen, 0, s.gaps};
        for (std::uint32_t k = 0; k < s.rejected._length; ++k) seen.rejected += s.rejected._buffer[k].samples;
        (*into)[s.aircraft_id] = seen;
      }
      dds_return_loan(status_, samples, n);
    }
  }

 private:
  static dds_entity_t Check(dds_entity_t entity, const std::string& what) {
    if (entity < 0) throw std::runtime_error(what + ": " + dds_strretcode(entity));
    return entity;
  }
  dds_entity_t Reader(const dds_topic_descriptor_t* type, const char* name, dds_qos_t* (*qos_of)()) {
    dds_qos_t* qos = qos_of();
    const dds_entity_t topic = Check(dds_create_topic(participant_, type, name, qos, nullptr), name);
    const dds_entity_t reader = Check(dds_create_reader(participant_, topic, qos, nullptr), name);
    dds_delete_qos(qos);
    return reader;
  }

  void Listen() {
    dds_attach_t triggered[3];
    for (;;) {
      const dds_return_t n = dds_waitset_wait(waitset_, triggered, 3, DDS_SECS(1));
      bool stop = false;
      dds_read_guardcondition(guard_, &stop);
      if (stop || n < 0) return;
      TakeAlarms();
      TakeHealth();
    }
  }
  void TakeAlarms() {
    void* samples[64] = {nullptr};
    dds_sample_info_t infos[64];
    for (dds_return_t n; (n = dds_take(alarm_, samples, infos, 64, 64)) > 0;) {
      const Clock::time_point received = Clock::now();
      {
        std::lock_guard lock(mutex_);
        for (dds_return_t i = 0; i < n; ++i) {
          if (!infos[i].valid_data) continue;
          const auto& a = *static_cast<const augur_wire_Alarm*>(samples[i]);
          alarms_.push_back({a.aircraft_id, a.state, a.raised_s, infos[i].source_timestamp, received});
        }
      }
      dds_return_loan(alarm_, samples, n);
      samples[0] = nullptr;
    }
  }
  void TakeHealth() {
    void* samples[8] = {nullptr};
    dds_sample_info_t infos[8];
    for (dds_return_t n; (n = dds_take(health_, samples, infos, 8, 8)) > 0;) {
      const Clock::time_point received = Clock::now();
      {
        std::lock_guard lock(mutex_);
        for (dds_return_t i = 0; i < n; ++i) {
          if (!infos[i].valid_data) continue;
          const auto& h = *static_cast<const augur_wire_ServiceHealth*>(samples[i]);
          healths_.push_back({h.process_id, h.reported_utc_s, h.ingest_samples_per_s, h.samples_rejected, h.errors,
                              h.aircraft_monitored, received});
        }
      }
      arrived_.notify_all();
      dds_return_loan(health_, samples, n);
      samples[0] = nullptr;
    }
  }

  dds_entity_t participant_ = 0, writer_ = 0, batched_writer_ = 0, alarm_ = 0, status_ = 0, health_ = 0, waitset_ = 0,
               guard_ = 0;
  std::thread thread_;
  std::mutex mutex_;
  std::condition_variable arrived_;
  std::vector<SeenHealth> healths_;
  std::vector<SeenAlarm> alarms_;
};

}  // namespace augur::bench
