// A Telemetry reader for the publisher tests: a participant in the test's domain on the
// loopback configuration, readers with the service's QoS (augur/wire_qos.h) and a take
// that waits on a waitset until enough samples came.
//
// Thread safety: one test thread.
#pragma once

#include <dds/dds.h>
#include <gtest/gtest.h>

#include <chrono>
#include <vector>

#include "augur.h"
#include "augur/wire_qos.h"

namespace augur::testing {

class TelemetryReader {
 public:
  // `keep_all` makes the reader's own history unbounded, so a missing sample is the
  // writer's doing, not this reader's.
  TelemetryReader(dds_domainid_t domain, bool keep_all = true) {
    participant_ = dds_create_participant(domain, nullptr, nullptr);
    EXPECT_GT(participant_, 0) << dds_strretcode(participant_);
    dds_qos_t* qos = augur_wire_telemetry_qos();
    const dds_entity_t topic =
        dds_create_topic(participant_, &augur_wire_Telemetry_desc, AUGUR_WIRE_TELEMETRY_TOPIC, qos, nullptr);
    if (keep_all) dds_qset_history(qos, DDS_HISTORY_KEEP_ALL, 0);
    reader_ = dds_create_reader(participant_, topic, qos, nullptr);
    dds_delete_qos(qos);
    EXPECT_GT(reader_, 0) << dds_strretcode(reader_);
  }
  ~TelemetryReader() {
    if (participant_ > 0) dds_delete(participant_);
  }
  TelemetryReader(const TelemetryReader&) = delete;
  TelemetryReader& operator=(const TelemetryReader&) = delete;

  // Takes samples as they arrive until `wanted` came or `patience` passed.
  std::vector<augur_wire_Telemetry> TakeUntil(std::size_t wanted, std::chrono::seconds patience) {
    std::vector<augur_wire_Telemetry> received;
    const dds_entity_t condition = dds_create_readcondition(reader_, DDS_ANY_STATE);
    const dds_entity_t waitset = dds_create_waitset(participant_);
    dds_waitset_attach(waitset, condition, 0);
    const dds_time_t deadline = dds_time() + std::chrono::nanoseconds(patience).count();
    while (received.size() < wanted) {
      void* buffer[64] = {};
      dds_sample_info_t infos[64];
      const dds_return_t n = dds_take(reader_, buffer, infos, 64, 64);
      EXPECT_GE(n, 0) << dds_strretcode(n);
      if (n < 0) break;
      for (dds_return_t i = 0; i < n; ++i)
        if (infos[i].valid_data) received.push_back(*static_cast<const augur_wire_Telemetry*>(buffer[i]));
      if (n > 0) {
        dds_return_loan(reader_, buffer, n);
        continue;
      }
      if (dds_time() >= deadline) break;
      dds_waitset_wait_until(waitset, nullptr, 0, deadline);
    }
    dds_delete(waitset);
    dds_delete(condition);
    return received;
  }

 private:
  dds_entity_t participant_ = 0;
  dds_entity_t reader_ = 0;
};

}  // namespace augur::testing
