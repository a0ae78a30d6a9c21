// The tests' own Telemetry publisher: a third party that knows nothing of Augur but the
// IDL and the shared QoS, writing whatever samples a test makes, good or hostile.
//
// Thread safety: one test thread.
#pragma once

#include <dds/dds.h>
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "augur.h"
#include "augur/wire_qos.h"

namespace augur::testing {

// A Telemetry writer in `participant` that keeps every sample until acknowledged, so
// nothing is lost on the test's side, once it has matched the service's reader: the
// reader is VOLATILE, and what is written before the match never reaches it. A write
// may wait up to 10 s for the reader's acknowledgements: on a loaded machine a flood
// outruns the service's reader for longer than the shared QoS's AUGUR_WIRE_MAX_BLOCKING.
inline dds_entity_t ThirdPartyWriter(dds_entity_t participant) {
  dds_qos_t* qos = augur_wire_telemetry_qos();
  dds_qset_history(qos, DDS_HISTORY_KEEP_ALL, 0);
  dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_SECS(10));
  const dds_entity_t topic =
      dds_create_topic(participant, &augur_wire_Telemetry_desc, AUGUR_WIRE_TELEMETRY_TOPIC, qos, nullptr);
  const dds_entity_t writer = dds_create_writer(participant, topic, qos, nullptr);
  dds_delete_qos(qos);
  EXPECT_GT(writer, 0) << dds_strretcode(writer);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  dds_publication_matched_status_t matched{};
  while (dds_get_publication_matched_status(writer, &matched) == 0 && matched.current_count == 0 &&
         std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  EXPECT_GT(matched.current_count, 0u) << "no Telemetry reader matched the test's writer in 10 s";
  return writer;
}

// A sample of `aircraft` at `time_s` with finite values: the counts are what is checked.
inline augur_wire_Telemetry TelemetryAt(int aircraft, double time_s) {
  augur_wire_Telemetry t{};
  t.aircraft_id = aircraft;
  t.time_s = time_s;
  t.lift_lbf = 10000;
  t.airspeed_ft_s = 800;
  return t;
}

}  // namespace augur::testing
