// The wire over Cyclone DDS, in one process (idl/augur.idl, augur/wire_qos.h): a
// Telemetry sample written and read with the shared QoS arrives with every channel as
// written, a NaN channel included (the service rejects it, not the wire); a console
// that joins late still receives the current Alarm, status and health of every
// instance and the consultations not yet unregistered (TRANSIENT_LOCAL, KEEP_LAST 1);
// a writer that exceeds a bound is refused.
//
// Each test runs on the loopback-only configuration (deploy/cyclonedds-loopback.xml) in
// a domain id derived from the process id, so tests that ctest runs in parallel (one
// process each) do not hear each other; matches and data are waited for on a waitset,
// never by sleeping.
#include <dds/dds.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <string_view>
#include <vector>

#include "augur.h"
#include "augur/wire_qos.h"
#include "test_domain.h"

namespace {

constexpr dds_duration_t kPatience = DDS_SECS(2);

using augur::testing::TestDomain;

template <std::size_t N>
void Copy(char (&to)[N], std::string_view from) {
  std::snprintf(to, N, "%.*s", static_cast<int>(from.size()), from.data());
}

// Lets a sequence field refer to an array the test owns (not released by DDS).
template <typename Sequence, typename Element, std::size_t N>
void Refer(Sequence& sequence, Element (&elements)[N]) {
  sequence._maximum = static_cast<std::uint32_t>(N);
  sequence._length = static_cast<std::uint32_t>(N);
  sequence._buffer = elements;
  sequence._release = false;
}

// Samples taken from a reader, with the memory DDS allocated inside them.
template <typename T>
struct Taken {
  Taken(const dds_topic_descriptor_t& of_type, std::size_t capacity)
      : type(of_type), samples(capacity), infos(capacity) {}
  ~Taken() {
    for (auto& sample : samples) dds_sample_free(&sample, &type, DDS_FREE_CONTENTS);
  }
  Taken(const Taken&) = delete;
  Taken& operator=(const Taken&) = delete;

  const dds_topic_descriptor_t& type;
  std::vector<T> samples;
  std::vector<dds_sample_info_t> infos;
  std::size_t count = 0;  // samples with valid data, at the front
};

using QosFactory = dds_qos_t* (*)();

class WireTest : public ::testing::Test {
 protected:
  void SetUp() override {
    setenv("CYCLONEDDS_URI", "file://" AUGUR_LOOPBACK_CONFIG, 1);
    participant_ = dds_create_participant(TestDomain(), nullptr, nullptr);
    ASSERT_GT(participant_, 0) << "participant on " << AUGUR_LOOPBACK_CONFIG << ": " << dds_strretcode(participant_);
  }
  void TearDown() override {
    if (participant_ > 0) dds_delete(participant_);  // and every entity created in it
  }

  // The topic, a writer and a reader all take the one QoS the shared factory makes.
  dds_entity_t Topic(const dds_topic_descriptor_t& type, const char* name, QosFactory qos_of_topic) {
    dds_qos_t* qos = qos_of_topic();
    const dds_entity_t topic = dds_create_topic(participant_, &type, name, qos, nullptr);
    dds_delete_qos(qos);
    EXPECT_GT(topic, 0) << name << ": " << dds_strretcode(topic);
    return topic;
  }
  dds_entity_t Writer(dds_entity_t topic, QosFactory qos_of_topic) {
    dds_qos_t* qos = qos_of_topic();
    const dds_entity_t writer = dds_create_writer(participant_, topic, qos, nullptr);
    dds_delete_qos(qos);
    EXPECT_GT(writer, 0) << dds_strretcode(writer);
    return writer;
  }
  dds_entity_t Reader(dds_entity_t topic, QosFactory qos_of_topic) {
    dds_qos_t* qos = qos_of_topic();
    const dds_entity_t reader = dds_create_reader(participant_, topic, qos, nullptr);
    dds_delete_qos(qos);
    EXPECT_GT(reader, 0) << dds_strretcode(reader);
    return reader;
  }

  // Whether `readers` readers matched the writer within kPatience.
  bool Matched(dds_entity_t writer, std::uint32_t readers) {
    dds_set_status_mask(writer, DDS_PUBLICATION_MATCHED_STATUS);
    const dds_entity_t waitset = dds_create_waitset(participant_);
    dds_waitset_attach(waitset, writer, 0);
    const dds_time_t deadline = dds_time() + kPatience;
    dds_publication_matched_status_t status{};
    for (;;) {
      dds_get_publication_matched_status(writer, &status);
      if (status.current_count >= readers || dds_time() >= deadline) break;
      dds_waitset_wait_until(waitset, nullptr, 0, deadline);
    }
    dds_delete(waitset);
    return status.current_count >= readers;
  }

  // Takes samples with data until `wanted` arrived or `patience` passed.
  template <typename T>
  void TakeUntil(dds_entity_t reader, Taken<T>& taken, std::size_t wanted, dds_duration_t patience = kPatience) {
    const dds_entity_t condition = dds_create_readcondition(reader, DDS_ANY_STATE);
    const dds_entity_t waitset = dds_create_waitset(participant_);
    dds_waitset_attach(waitset, condition, 0);
    const dds_time_t deadline = dds_time() + patience;
    while (taken.count < wanted && taken.count < taken.samples.size()) {
      void* buffer[1] = {&taken.samples[taken.count]};
      const dds_return_t n = dds_take(reader, buffer, &taken.infos[taken.count], 1, 1);
      ASSERT_GE(n, 0) << dds_strretcode(n);
      if (n == 1) {
        if (taken.infos[taken.count].valid_data) ++taken.count;
        continue;
      }
      if (dds_time() >= deadline) break;
      dds_waitset_wait_until(waitset, nullptr, 0, deadline);
    }
    dds_delete(waitset);
    dds_delete(condition);
  }

  dds_entity_t participant_ = 0;
};

// A B4 in cruise as the plant records it, every channel a different number so that
// two swapped fields cannot pass.
augur_wire_Telemetry CruiseSample() {
  augur_wire_Telemetry sample{};
  sample.aircraft_id = 7;
  sample.time_s = 6006.0;
  sample.pde = 2.0;
  sample.ptr = 3.0;
  sample.elevator_rad = -0.0123;
  sample.elevator_trim_rad = -0.0121;
  sample.thrust_lbf = 33006.5;
  sample.thrust_trim_lbf = 33006.25;
  sample.lift_lbf = 499876.125;
  sample.drag_lbf = 33001.75;
  sample.airspeed_ft_s = 500.0625;
  sample.flight_path_rad = 0.00125;
  sample.pitch_rad = 0.0471;
  sample.pitch_rate_rad_s = -0.00031;
  sample.alpha_rad = 0.0459;
  sample.altitude_ft = 30012.5;
  sample.range_ft = 3.0015e6;
  return sample;
}

TEST_F(WireTest, TelemetryArrivesWithEveryChannelAsWritten) {
  const dds_entity_t topic = Topic(augur_wire_Telemetry_desc, AUGUR_WIRE_TELEMETRY_TOPIC, augur_wire_telemetry_qos);
  const dds_entity_t writer = Writer(topic, augur_wire_telemetry_qos);
  const dds_entity_t reader = Reader(topic, augur_wire_telemetry_qos);
  ASSERT_TRUE(Matched(writer, 1)) << "the shared QoS must match itself";
  const augur_wire_Telemetry sent = CruiseSample();
  ASSERT_EQ(dds_write(writer, &sent), DDS_RETCODE_OK);

  Taken<augur_wire_Telemetry> taken(augur_wire_Telemetry_desc, 2);
  TakeUntil(reader, taken, 1);
  ASSERT_EQ(taken.count, 1u);
  const augur_wire_Telemetry& got = taken.samples[0];
  EXPECT_EQ(taken.infos[0].instance_state, DDS_IST_ALIVE);
  EXPECT_EQ(got.aircraft_id, 7);
  EXPECT_EQ(got.time_s, 6006.0);
  EXPECT_EQ(got.pde, 2.0);
  EXPECT_EQ(got.ptr, 3.0);
  EXPECT_EQ(got.elevator_rad, -0.0123);
  EXPECT_EQ(got.elevator_trim_rad, -0.0121);
  EXPECT_EQ(got.thrust_lbf, 33006.5);
  EXPECT_EQ(got.thrust_trim_lbf, 33006.25);
  EXPECT_EQ(got.lift_lbf, 499876.125);
  EXPECT_EQ(got.drag_lbf, 33001.75);
  EXPECT_EQ(got.airspeed_ft_s, 500.0625);
  EXPECT_EQ(got.flight_path_rad, 0.00125);
  EXPECT_EQ(got.pitch_rad, 0.0471);
  EXPECT_EQ(got.pitch_rate_rad_s, -0.00031);
  EXPECT_EQ(got.alpha_rad, 0.0459);
  EXPECT_EQ(got.altitude_ft, 30012.5);
  EXPECT_EQ(got.range_ft, 3.0015e6);
}

TEST_F(WireTest, NanAndInfiniteChannelsCrossTheWireBitForBit) {
  const dds_entity_t topic = Topic(augur_wire_Telemetry_desc, AUGUR_WIRE_TELEMETRY_TOPIC, augur_wire_telemetry_qos);
  const dds_entity_t writer = Writer(topic, augur_wire_telemetry_qos);
  const dds_entity_t reader = Reader(topic, augur_wire_telemetry_qos);
  ASSERT_TRUE(Matched(writer, 1));
  augur_wire_Telemetry sent = CruiseSample();
  // A quiet NaN with a payload, as a broken sensor might send it: not even the payload changes.
  const auto nan_bits = std::bit_cast<std::uint64_t>(std::numeric_limits<double>::quiet_NaN()) | 0x1234u;
  sent.lift_lbf = std::bit_cast<double>(nan_bits);
  sent.airspeed_ft_s = -std::numeric_limits<double>::infinity();
  ASSERT_EQ(dds_write(writer, &sent), DDS_RETCODE_OK);

  Taken<augur_wire_Telemetry> taken(augur_wire_Telemetry_desc, 2);
  TakeUntil(reader, taken, 1);
  ASSERT_EQ(taken.count, 1u);
  const augur_wire_Telemetry& got = taken.samples[0];
  EXPECT_TRUE(std::isnan(got.lift_lbf));
  EXPECT_EQ(std::bit_cast<std::uint64_t>(got.lift_lbf), nan_bits);
  EXPECT_EQ(got.airspeed_ft_s, -std::numeric_limits<double>::infinity());
  EXPECT_EQ(got.drag_lbf, 33001.75);  // the other channels as they were
}

// Aircraft 7's alarm of the thesis's B747 accident, as the service would write it once
// B747 is recognised: raised at 6012 s by lift and flight path, thesis mode.
struct RecognisedAlarm {
  augur_wire_AlarmOutput outputs[2]{};
  augur_wire_Alarm alarm{};
  RecognisedAlarm() {
    Copy(outputs[0].output, "lift_lbf");
    outputs[0].measured_level = 0;
    outputs[0].saturation = -1;
    outputs[0].forecast_error_levels = 2;
    outputs[0].guessed_forecast = false;
    outputs[0].surprise_bits = 0.0;
    Copy(outputs[1].output, "flight_path_rad");
    outputs[1].measured_level = 3;
    outputs[1].saturation = 0;
    outputs[1].forecast_error_levels = -1;
    outputs[1].guessed_forecast = true;
    outputs[1].surprise_bits = 0.0;
    alarm.aircraft_id = 7;
    alarm.state = augur_wire_ALARM_RECOGNISED;
    alarm.since_s = 6834.0;
    alarm.raised_s = 6012.0;
    alarm.mode = augur_wire_MODE_THESIS;
    Copy(alarm.watching_model, "B4");
    alarm.saturation_alarm = true;
    alarm.filter_average_levels = 1.6666666666666667;
    alarm.surprise_cusum_bits = 0.0;
    Refer(alarm.outputs, outputs);
    Copy(alarm.recognised_model, "B747");
    alarm.recognition_confidence = 0.8;
  }
};

TEST_F(WireTest, LateConsoleReceivesTheCurrentAlarmOfEachAircraft) {
  const dds_entity_t topic = Topic(augur_wire_Alarm_desc, AUGUR_WIRE_ALARM_TOPIC, augur_wire_alarm_qos);
  const dds_entity_t writer = Writer(topic, augur_wire_alarm_qos);
  augur_wire_Alarm raised{};
  raised.aircraft_id = 7;
  raised.state = augur_wire_ALARM_RAISED;
  raised.since_s = raised.raised_s = 6012.0;
  ASSERT_EQ(dds_write(writer, &raised), DDS_RETCODE_OK);
  const RecognisedAlarm current;  // replaces the raised one: KEEP_LAST 1 per aircraft
  ASSERT_EQ(dds_write(writer, &current.alarm), DDS_RETCODE_OK);
  augur_wire_Alarm other{};
  other.aircraft_id = 8;
  other.state = augur_wire_ALARM_CLEAR;
  ASSERT_EQ(dds_write(writer, &other), DDS_RETCODE_OK);

  const dds_entity_t late_reader = Reader(topic, augur_wire_alarm_qos);
  Taken<augur_wire_Alarm> taken(augur_wire_Alarm_desc, 4);
  TakeUntil(late_reader, taken, 2);
  TakeUntil(late_reader, taken, 3, DDS_MSECS(100));  // a replaced alarm would be a third
  ASSERT_EQ(taken.count, 2u) << "one alarm per aircraft, the last written";
  const augur_wire_Alarm& got = taken.samples[0].aircraft_id == 7 ? taken.samples[0] : taken.samples[1];
  const augur_wire_Alarm& got_other = taken.samples[0].aircraft_id == 7 ? taken.samples[1] : taken.samples[0];
  EXPECT_EQ(got_other.aircraft_id, 8);
  EXPECT_EQ(got_other.state, augur_wire_ALARM_CLEAR);

  EXPECT_EQ(got.aircraft_id, 7);
  EXPECT_EQ(got.state, augur_wire_ALARM_RECOGNISED);
  EXPECT_EQ(got.since_s, 6834.0);
  EXPECT_EQ(got.raised_s, 6012.0);  // the thesis's alarm instant
  EXPECT_EQ(got.mode, augur_wire_MODE_THESIS);
  EXPECT_STREQ(got.watching_model, "B4");
  EXPECT_TRUE(got.saturation_alarm);
  EXPECT_EQ(got.filter_average_levels, 1.6666666666666667);
  EXPECT_EQ(got.surprise_cusum_bits, 0.0);
  EXPECT_STREQ(got.recognised_model, "B747");
  EXPECT_EQ(got.recognition_confidence, 0.8);
  ASSERT_EQ(got.outputs._length, 2u);
  const augur_wire_AlarmOutput& lift = got.outputs._buffer[0];
  EXPECT_STREQ(lift.output, "lift_lbf");
  EXPECT_EQ(lift.measured_level, 0);
  EXPECT_EQ(lift.saturation, -1);
  EXPECT_EQ(lift.forecast_error_levels, 2);
  EXPECT_FALSE(lift.guessed_forecast);
  EXPECT_EQ(lift.surprise_bits, 0.0);
  const augur_wire_AlarmOutput& gamma = got.outputs._buffer[1];
  EXPECT_STREQ(gamma.output, "flight_path_rad");
  EXPECT_EQ(gamma.measured_level, 3);
  EXPECT_EQ(gamma.saturation, 0);
  EXPECT_EQ(gamma.forecast_error_levels, -1);
  EXPECT_TRUE(gamma.guessed_forecast);
  EXPECT_EQ(gamma.surprise_bits, 0.0);
}

// Consultation `number` of aircraft 7 in Augur mode: B747 accepted, B5 rejected.
struct Consultation {
  char b747_reasons[1][augur_wire_MAX_REASON_CHARS + 1]{};
  char b5_reasons[2][augur_wire_MAX_REASON_CHARS + 1]{};
  augur_wire_Hypothesis ranked[2]{};
  augur_wire_Hypotheses hypotheses{};
  explicit Consultation(std::int32_t number) {
    Copy(b747_reasons[0],
         "score 0.31 bits/row over 120 rows: surprise +0.21 over its normal flight, level divergence 0.005");
    Copy(b5_reasons[0],
         "score 4.12 bits/row over 64 rows: surprise +1.02 over its normal flight, level divergence 0.155");
    Copy(b5_reasons[1], "above the acceptance of 1.50 bits/row");
    augur_wire_Hypothesis& b747 = ranked[0];
    Copy(b747.model, "B747");
    b747.priority_position = 2;
    b747.verdict = augur_wire_VERDICT_ACCEPTED;
    Refer(b747.reasons, b747_reasons);
    b747.ruled_out = false;
    b747.rows = 120;
    b747.score_bits = 0.31;
    b747.excess_surprise_bits = 0.21;
    b747.level_divergence_bits = 0.005;
    b747.excitation_factor = 1.25;
    Copy(b747.strategy, "reduce the thrust demand; keep the airspeed above 245 ft/s");
    augur_wire_Hypothesis& b5 = ranked[1];
    Copy(b5.model, "B5");
    b5.priority_position = 1;
    b5.verdict = augur_wire_VERDICT_REJECTED;
    Refer(b5.reasons, b5_reasons);
    b5.rows = 64;
    b5.score_bits = 4.12;
    b5.excess_surprise_bits = 1.02;
    b5.level_divergence_bits = 0.155;
    b5.excitation_factor = 0.9;
    hypotheses.aircraft_id = 7;
    hypotheses.consultation = number;
    hypotheses.time_s = 6372.0 + 60.0 * number;
    hypotheses.mode = augur_wire_MODE_AUGUR;
    hypotheses.complete = false;
    hypotheses.recognised = true;
    Copy(hypotheses.recognised_model, "B747");
    hypotheses.confidence = 0.9;
    hypotheses.models_consulted = 5;
    Refer(hypotheses.ranked, ranked);
  }
};

TEST_F(WireTest, LateConsoleReceivesTheConsultationsStillRegistered) {
  const dds_entity_t topic = Topic(augur_wire_Hypotheses_desc, AUGUR_WIRE_HYPOTHESES_TOPIC, augur_wire_hypotheses_qos);
  const dds_entity_t writer = Writer(topic, augur_wire_hypotheses_qos);
  const Consultation first(1), second(2);
  ASSERT_EQ(dds_write(writer, &first.hypotheses), DDS_RETCODE_OK);
  ASSERT_EQ(dds_write(writer, &second.hypotheses), DDS_RETCODE_OK);

  // The key is (aircraft, consultation): both are instances a late console receives ...
  {
    const dds_entity_t late_reader = Reader(topic, augur_wire_hypotheses_qos);
    Taken<augur_wire_Hypotheses> taken(augur_wire_Hypotheses_desc, 3);
    TakeUntil(late_reader, taken, 2);
    ASSERT_EQ(taken.count, 2u);
    const augur_wire_Hypotheses& got = taken.samples[0].consultation == 2 ? taken.samples[0] : taken.samples[1];
    EXPECT_EQ(got.aircraft_id, 7);
    EXPECT_EQ(got.consultation, 2);
    EXPECT_EQ(got.time_s, 6492.0);
    EXPECT_EQ(got.mode, augur_wire_MODE_AUGUR);
    EXPECT_FALSE(got.complete);
    EXPECT_TRUE(got.recognised);
    EXPECT_STREQ(got.recognised_model, "B747");
    EXPECT_EQ(got.confidence, 0.9);
    EXPECT_EQ(got.models_consulted, 5);
    ASSERT_EQ(got.ranked._length, 2u);
    const augur_wire_Hypothesis& b747 = got.ranked._buffer[0];
    EXPECT_STREQ(b747.model, "B747");
    EXPECT_EQ(b747.priority_position, 2);
    EXPECT_EQ(b747.verdict, augur_wire_VERDICT_ACCEPTED);
    ASSERT_EQ(b747.reasons._length, 1u);
    EXPECT_STREQ(b747.reasons._buffer[0], first.b747_reasons[0]);
    EXPECT_FALSE(b747.ruled_out);
    EXPECT_EQ(b747.rows, 120);
    EXPECT_EQ(b747.score_bits, 0.31);
    EXPECT_EQ(b747.excess_surprise_bits, 0.21);
    EXPECT_EQ(b747.level_divergence_bits, 0.005);
    EXPECT_EQ(b747.excitation_factor, 1.25);
    EXPECT_EQ(b747.alarms, 0);
    EXPECT_EQ(b747.error_sum_levels, 0);
    EXPECT_STREQ(b747.strategy, "reduce the thrust demand; keep the airspeed above 245 ft/s");
    const augur_wire_Hypothesis& b5 = got.ranked._buffer[1];
    EXPECT_STREQ(b5.model, "B5");
    EXPECT_EQ(b5.priority_position, 1);
    EXPECT_EQ(b5.verdict, augur_wire_VERDICT_REJECTED);
    ASSERT_EQ(b5.reasons._length, 2u);
    EXPECT_STREQ(b5.reasons._buffer[0], first.b5_reasons[0]);
    EXPECT_STREQ(b5.reasons._buffer[1], "above the acceptance of 1.50 bits/row");
    EXPECT_EQ(b5.rows, 64);
    EXPECT_EQ(b5.score_bits, 4.12);
    EXPECT_EQ(b5.excess_surprise_bits, 1.02);
    EXPECT_EQ(b5.level_divergence_bits, 0.155);
    EXPECT_EQ(b5.excitation_factor, 0.9);
    EXPECT_STREQ(b5.strategy, "");
  }
  // ... until the service unregisters the older one.
  ASSERT_EQ(dds_unregister_instance(writer, &first.hypotheses), DDS_RETCODE_OK);
  const dds_entity_t later_reader = Reader(topic, augur_wire_hypotheses_qos);
  Taken<augur_wire_Hypotheses> taken(augur_wire_Hypotheses_desc, 3);
  TakeUntil(later_reader, taken, 1);
  TakeUntil(later_reader, taken, 2, DDS_MSECS(100));
  ASSERT_EQ(taken.count, 1u);
  EXPECT_EQ(taken.samples[0].consultation, 2);
}

TEST_F(WireTest, LateConsoleReceivesMonitorStatusAndServiceHealth) {
  const dds_entity_t status_topic =
      Topic(augur_wire_MonitorStatus_desc, AUGUR_WIRE_MONITOR_STATUS_TOPIC, augur_wire_monitor_status_qos);
  const dds_entity_t health_topic =
      Topic(augur_wire_ServiceHealth_desc, AUGUR_WIRE_SERVICE_HEALTH_TOPIC, augur_wire_service_health_qos);
  const dds_entity_t status_writer = Writer(status_topic, augur_wire_monitor_status_qos);
  const dds_entity_t health_writer = Writer(health_topic, augur_wire_service_health_qos);

  augur_wire_RejectedSamples rejected[2]{{augur_wire_REJECT_NON_FINITE, 3}, {augur_wire_REJECT_NOT_INCREASING, 1}};
  augur_wire_MonitorStatus status{};
  status.aircraft_id = 7;
  status.service_id = 1;
  status.state = augur_wire_MONITOR_COLLECTING;
  status.state_since_s = 6192.0;
  status.mode = augur_wire_MODE_AUGUR;
  Copy(status.current_model, "B4");
  status.samples_seen = 6300;
  Refer(status.rejected, rejected);
  status.last_sample_time_s = 6299.0;
  status.feed = augur_wire_FEED_STALE;
  status.data_age_s = 12.5;
  ASSERT_EQ(dds_write(status_writer, &status), DDS_RETCODE_OK);

  augur_wire_ServiceHealth health{};
  health.service_id = 1;
  health.process_id = 4242;
  health.up_since_utc_s = 1.7e9;
  health.reported_utc_s = 1.7e9 + 300.0;
  Copy(health.software_version, "augur 0.1.0");
  health.library_snapshot_version = 3;
  health.library_models_enabled = 5;
  health.library_models_skipped = 1;
  health.aircraft_monitored = 2;
  health.ingest_samples_per_s = 42.5;
  health.samples_rejected = 4;
  health.errors = 1;
  Copy(health.last_error, "model B13x: cannot read telemetry channel 'flap_rad'");
  health.last_error_utc_s = 1.7e9 + 12.0;
  ASSERT_EQ(dds_write(health_writer, &health), DDS_RETCODE_OK);

  const dds_entity_t status_reader = Reader(status_topic, augur_wire_monitor_status_qos);
  Taken<augur_wire_MonitorStatus> statuses(augur_wire_MonitorStatus_desc, 1);
  TakeUntil(status_reader, statuses, 1);
  ASSERT_EQ(statuses.count, 1u);
  const augur_wire_MonitorStatus& got = statuses.samples[0];
  EXPECT_EQ(got.aircraft_id, 7);
  EXPECT_EQ(got.service_id, 1);
  EXPECT_EQ(got.state, augur_wire_MONITOR_COLLECTING);
  EXPECT_EQ(got.state_since_s, 6192.0);
  EXPECT_EQ(got.mode, augur_wire_MODE_AUGUR);
  EXPECT_STREQ(got.current_model, "B4");
  EXPECT_EQ(got.samples_seen, 6300);
  ASSERT_EQ(got.rejected._length, 2u);
  EXPECT_EQ(got.rejected._buffer[0].cause, augur_wire_REJECT_NON_FINITE);
  EXPECT_EQ(got.rejected._buffer[0].samples, 3);
  EXPECT_EQ(got.rejected._buffer[1].cause, augur_wire_REJECT_NOT_INCREASING);
  EXPECT_EQ(got.rejected._buffer[1].samples, 1);
  EXPECT_EQ(got.last_sample_time_s, 6299.0);
  EXPECT_EQ(got.feed, augur_wire_FEED_STALE);
  EXPECT_EQ(got.data_age_s, 12.5);

  const dds_entity_t health_reader = Reader(health_topic, augur_wire_service_health_qos);
  Taken<augur_wire_ServiceHealth> healths(augur_wire_ServiceHealth_desc, 1);
  TakeUntil(health_reader, healths, 1);
  ASSERT_EQ(healths.count, 1u);
  const augur_wire_ServiceHealth& service = healths.samples[0];
  EXPECT_EQ(service.service_id, 1);
  EXPECT_EQ(service.process_id, 4242);
  EXPECT_EQ(service.up_since_utc_s, 1.7e9);
  EXPECT_EQ(service.reported_utc_s, 1.7e9 + 300.0);
  EXPECT_STREQ(service.software_version, "augur 0.1.0");
  EXPECT_EQ(service.library_snapshot_version, 3);
  EXPECT_EQ(service.library_models_enabled, 5);
  EXPECT_EQ(service.library_models_skipped, 1);
  EXPECT_EQ(service.aircraft_monitored, 2);
  EXPECT_EQ(service.ingest_samples_per_s, 42.5);
  EXPECT_EQ(service.samples_rejected, 4);
  EXPECT_EQ(service.errors, 1);
  EXPECT_STREQ(service.last_error, "model B13x: cannot read telemetry channel 'flap_rad'");
  EXPECT_EQ(service.last_error_utc_s, 1.7e9 + 12.0);
}

TEST_F(WireTest, WriterExceedingASequenceBoundIsRefused) {
  const dds_entity_t topic = Topic(augur_wire_Alarm_desc, AUGUR_WIRE_ALARM_TOPIC, augur_wire_alarm_qos);
  const dds_entity_t writer = Writer(topic, augur_wire_alarm_qos);
  augur_wire_AlarmOutput outputs[augur_wire_MAX_OUTPUTS + 1]{};
  augur_wire_Alarm alarm{};
  alarm.aircraft_id = 7;
  Refer(alarm.outputs, outputs);
  EXPECT_LT(dds_write(writer, &alarm), 0) << "17 outputs in a sequence of at most 16";
}

// The QoS policies every topic sets, read back from a factory's QoS.
struct TopicQos {
  dds_reliability_kind_t reliability{};
  dds_durability_kind_t durability{};
  dds_history_kind_t history{};
  std::int32_t depth = 0;
  bool autodispose = true;
};

TopicQos Read(const dds_qos_t* qos) {
  TopicQos read;
  dds_duration_t max_blocking = 0;
  EXPECT_TRUE(dds_qget_reliability(qos, &read.reliability, &max_blocking));
  EXPECT_TRUE(dds_qget_durability(qos, &read.durability));
  EXPECT_TRUE(dds_qget_history(qos, &read.history, &read.depth));
  EXPECT_TRUE(dds_qget_writer_data_lifecycle(qos, &read.autodispose));
  return read;
}

// DESIGN §6, as each factory makes it (and as both ends of a topic therefore ask).
TEST(WireQos, TelemetryIsReliableVolatileBoundedWithDeadlineAndLivelinessAndNoAutodispose) {
  dds_qos_t* qos = augur_wire_telemetry_qos();
  const TopicQos read = Read(qos);
  EXPECT_EQ(read.reliability, DDS_RELIABILITY_RELIABLE);
  EXPECT_EQ(read.durability, DDS_DURABILITY_VOLATILE);
  EXPECT_EQ(read.history, DDS_HISTORY_KEEP_LAST);
  EXPECT_EQ(read.depth, AUGUR_WIRE_TELEMETRY_DEPTH);
  EXPECT_FALSE(read.autodispose);  // a dead feed is not a finished flight
  dds_duration_t deadline = 0;
  ASSERT_TRUE(dds_qget_deadline(qos, &deadline));
  EXPECT_EQ(deadline, DDS_SECS(10));  // longer than the slowest feed's 6 s
  dds_liveliness_kind_t liveliness{};
  dds_duration_t lease = 0;
  ASSERT_TRUE(dds_qget_liveliness(qos, &liveliness, &lease));
  EXPECT_EQ(liveliness, DDS_LIVELINESS_AUTOMATIC);
  EXPECT_EQ(lease, DDS_SECS(5));
  dds_delete_qos(qos);
}

TEST(WireQos, ServiceTopicsKeepTheLastSampleOfEachInstanceForLateJoiners) {
  for (QosFactory factory : {augur_wire_alarm_qos, augur_wire_hypotheses_qos, augur_wire_monitor_status_qos,
                             augur_wire_service_health_qos}) {
    dds_qos_t* qos = factory();
    const TopicQos read = Read(qos);
    EXPECT_EQ(read.reliability, DDS_RELIABILITY_RELIABLE);
    EXPECT_EQ(read.durability, DDS_DURABILITY_TRANSIENT_LOCAL);
    EXPECT_EQ(read.history, DDS_HISTORY_KEEP_LAST);
    EXPECT_EQ(read.depth, 1);
    EXPECT_FALSE(read.autodispose);
    dds_duration_t cleanup_delay = 0;
    dds_history_kind_t history{};
    std::int32_t depth = 0, max_samples = 0, max_instances = 0, max_per_instance = 0;
    ASSERT_TRUE(dds_qget_durability_service(qos, &cleanup_delay, &history, &depth, &max_samples, &max_instances,
                                            &max_per_instance));
    EXPECT_EQ(history, DDS_HISTORY_KEEP_LAST);
    EXPECT_EQ(depth, 1);  // what Cyclone keeps for late joiners
    dds_delete_qos(qos);
  }
}

}  // namespace
