// What a console sees of the service, for the tests: a participant in the test's domain
// with a reader of each output topic (Alarm, Hypotheses, MonitorStatus, ServiceHealth,
// shared QoS, so late joiners get the current state), each sample copied into a plain
// struct, and waits on a waitset for the first sample that satisfies a predicate.
//
// Thread safety: one test thread.
#pragma once

#include <dds/dds.h>
#include <gtest/gtest.h>

#include <chrono>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "augur.h"
#include "augur/wire_qos.h"

namespace augur::testing {

struct SeenAlarm {
  int aircraft;
  augur_wire_AlarmState state;
  double raised_s;
  std::string watching_model, recognised_model;
  std::size_t outputs;
};
struct SeenHypotheses {
  int aircraft, consultation;
  bool recognised, complete;
  std::string recognised_model, first;
  int models_consulted;
};
struct SeenStatus {
  int aircraft, service_id;
  augur_wire_MonitorState state;
  augur_wire_FeedState feed;
  std::string current_model;
  std::int64_t samples_seen, gaps;
  std::map<augur_wire_RejectCause, std::int64_t> rejected;
  bool alive;          // false: the instance lost its writer (the sample carries only the key)
  dds_time_t written;  // the service's source timestamp: when it wrote the sample
};
struct SeenHealth {
  int service_id, process_id, aircraft, models_enabled;
  std::int64_t library_version, samples_rejected, errors, new_aircraft_refused;
  int last_refused_aircraft;
  double ingest_samples_per_s, ingest_turn_age_s;
};

inline SeenAlarm Copy(const augur_wire_Alarm& a) {
  return {a.aircraft_id, a.state, a.raised_s, a.watching_model, a.recognised_model, a.outputs._length};
}
inline SeenHypotheses Copy(const augur_wire_Hypotheses& h) {
  return {h.aircraft_id,     h.consultation,     h.recognised,
          h.complete,        h.recognised_model, h.ranked._length > 0 ? h.ranked._buffer[0].model : "",
          h.models_consulted};
}
inline SeenStatus Copy(const augur_wire_MonitorStatus& s) {
  SeenStatus seen{s.aircraft_id, s.service_id, s.state, s.feed, s.current_model, s.samples_seen, s.gaps, {}, true, 0};
  for (std::uint32_t i = 0; i < s.rejected._length; ++i)
    seen.rejected[s.rejected._buffer[i].cause] = s.rejected._buffer[i].samples;
  return seen;
}
inline SeenHealth Copy(const augur_wire_ServiceHealth& h) {
  return {
      h.service_id,       h.process_id, h.aircraft_monitored,   h.library_models_enabled,   h.library_snapshot_version,
      h.samples_rejected, h.errors,     h.new_aircraft_refused, h.last_refused_aircraft_id, h.ingest_samples_per_s,
      h.ingest_turn_age_s};
}

class ServiceObserver {
 public:
  explicit ServiceObserver(dds_domainid_t domain) {
    participant_ = dds_create_participant(domain, nullptr, nullptr);
    EXPECT_GT(participant_, 0) << dds_strretcode(participant_);
    alarm_ = Reader(&augur_wire_Alarm_desc, AUGUR_WIRE_ALARM_TOPIC, augur_wire_alarm_qos);
    hypotheses_ = Reader(&augur_wire_Hypotheses_desc, AUGUR_WIRE_HYPOTHESES_TOPIC, augur_wire_hypotheses_qos);
    status_ = Reader(&augur_wire_MonitorStatus_desc, AUGUR_WIRE_MONITOR_STATUS_TOPIC, augur_wire_monitor_status_qos);
    health_ = Reader(&augur_wire_ServiceHealth_desc, AUGUR_WIRE_SERVICE_HEALTH_TOPIC, augur_wire_service_health_qos);
  }
  ~ServiceObserver() {
    if (participant_ > 0) dds_delete(participant_);
  }
  ServiceObserver(const ServiceObserver&) = delete;
  ServiceObserver& operator=(const ServiceObserver&) = delete;

  dds_entity_t participant() const { return participant_; }

  // The first sample (taken from now on, the late-joiner history first) that `wanted`
  // accepts within `patience`; every sample taken meanwhile is kept in the history.
  std::optional<SeenAlarm> Alarm(const std::function<bool(const SeenAlarm&)>& wanted, std::chrono::seconds patience) {
    return Await<augur_wire_Alarm>(alarm_, alarms, wanted, patience);
  }
  std::optional<SeenHypotheses> Hypotheses(const std::function<bool(const SeenHypotheses&)>& wanted,
                                           std::chrono::seconds patience) {
    return Await<augur_wire_Hypotheses>(hypotheses_, hypotheses, wanted, patience);
  }
  std::optional<SeenStatus> Status(const std::function<bool(const SeenStatus&)>& wanted,
                                   std::chrono::seconds patience) {
    return Await<augur_wire_MonitorStatus>(status_, statuses, wanted, patience);
  }
  // Until the MonitorStatus instance of `aircraft` has lost its writer (the service
  // unregistered it, or is gone).
  bool StatusGone(int aircraft, std::chrono::seconds patience) {
    const std::function<bool(const SeenStatus&)> gone = [&](const SeenStatus& s) {
      return s.aircraft == aircraft && !s.alive;
    };
    return Await<augur_wire_MonitorStatus>(status_, statuses, gone, patience, /*with_gone=*/true).has_value();
  }
  std::optional<SeenHealth> Health(const std::function<bool(const SeenHealth&)>& wanted,
                                   std::chrono::seconds patience) {
    return Await<augur_wire_ServiceHealth>(health_, healths, wanted, patience);
  }

  // Whether the service process `pid` reported itself (its ServiceHealth) in time.
  bool ServiceUp(int pid, std::chrono::seconds patience) {
    return Health([&](const SeenHealth& h) { return h.process_id == pid; }, patience).has_value();
  }

  std::vector<SeenAlarm> alarms;
  std::vector<SeenHypotheses> hypotheses;
  std::vector<SeenStatus> statuses;
  std::vector<SeenHealth> healths;

 private:
  dds_entity_t Reader(const dds_topic_descriptor_t* type, const char* name, dds_qos_t* (*qos_of)()) {
    dds_qos_t* qos = qos_of();
    const dds_entity_t topic = dds_create_topic(participant_, type, name, qos, nullptr);
    const dds_entity_t reader = dds_create_reader(participant_, topic, qos, nullptr);
    dds_delete_qos(qos);
    EXPECT_GT(reader, 0) << name << ": " << dds_strretcode(reader);
    return reader;
  }

  template <typename Wire, typename Seen>
  // `with_gone`: an instance that lost its writer is seen too, as its key with `alive`
  // false (only SeenStatus has it); otherwise such samples are passed over.
  std::optional<Seen> Await(dds_entity_t reader, std::vector<Seen>& history,
                            const std::function<bool(const Seen&)>& wanted, std::chrono::seconds patience,
                            bool with_gone = false) {
    const dds_entity_t waitset = dds_create_waitset(participant_);
    const dds_entity_t condition = dds_create_readcondition(reader, DDS_ANY_STATE);
    dds_waitset_attach(waitset, condition, 0);
    const dds_time_t deadline = dds_time() + std::chrono::nanoseconds(patience).count();
    std::optional<Seen> found;
    while (!found && dds_time() < deadline) {
      void* samples[64] = {nullptr};
      dds_sample_info_t infos[64];
      const dds_return_t n = dds_take(reader, samples, infos, 64, 64);
      for (dds_return_t i = 0; i < n; ++i) {
        if (!infos[i].valid_data && !with_gone) continue;
        Seen seen = Copy(*static_cast<const Wire*>(samples[i]));  // invalid: the key, the rest zero
        if constexpr (requires { seen.alive; }) seen.alive = infos[i].valid_data;
        if constexpr (requires { seen.written; }) seen.written = infos[i].source_timestamp;
        if (infos[i].valid_data) history.push_back(seen);
        if (!found && wanted(seen)) found = seen;
      }
      if (n > 0) dds_return_loan(reader, samples, n);
      if (n <= 0 && !found) dds_waitset_wait_until(waitset, nullptr, 0, deadline);
    }
    dds_delete(condition);
    dds_delete(waitset);
    return found;
  }

  dds_entity_t participant_ = 0;
  dds_entity_t alarm_ = 0, hypotheses_ = 0, status_ = 0, health_ = 0;
};

}  // namespace augur::testing
