#include "outbox.h"

#include <algorithm>
#include <chrono>
#include <string>
#include <tuple>
#include <variant>

#include "augur.h"
#include "augur/dds_calls.h"
#include "augur/wire_qos.h"

namespace augur::service::node {

Result<Outbox> Outbox::Create(dds_entity_t participant, std::int32_t service_id, DecisionMode mode,
                              ServiceErrors& errors) {
  AUGUR_ASSIGN_OR_RETURN(auto publisher,
                         DdsEntity(dds_create_publisher(participant, nullptr, nullptr), "creating the publisher"));
  const auto writer = [&](const dds_topic_descriptor_t* type, const char* name,
                          dds_qos_t* (*qos_of)()) -> Result<dds_entity_t> {
    DdsQos topic_qos{qos_of()};
    AUGUR_ASSIGN_OR_RETURN(auto topic, DdsEntity(dds_create_topic(participant, type, name, topic_qos.qos, nullptr),
                                                 std::string("creating topic ") + name));
    DdsQos qos{qos_of()};
    return DdsEntity(dds_create_writer(publisher, topic, qos.qos, nullptr),
                     std::string("creating the writer of ") + name);
  };
  Writers writers{};
  for (auto [entity, type, name, qos_of] :
       {std::tuple{&writers.alarm, &augur_wire_Alarm_desc, AUGUR_WIRE_ALARM_TOPIC, &augur_wire_alarm_qos},
        std::tuple{&writers.hypotheses, &augur_wire_Hypotheses_desc, AUGUR_WIRE_HYPOTHESES_TOPIC,
                   &augur_wire_hypotheses_qos},
        std::tuple{&writers.status, &augur_wire_MonitorStatus_desc, AUGUR_WIRE_MONITOR_STATUS_TOPIC,
                   &augur_wire_monitor_status_qos},
        std::tuple{&writers.health, &augur_wire_ServiceHealth_desc, AUGUR_WIRE_SERVICE_HEALTH_TOPIC,
                   &augur_wire_service_health_qos}}) {
    AUGUR_ASSIGN_OR_RETURN(auto w, writer(type, name, qos_of));
    *entity = w;
  }
  return Outbox(writers, service_id, mode, errors);
}

void Outbox::Publish(const FleetOutcome& outcome) {
  for (const auto& line : outcome.log) LogLine(line);
  if (outcome.error) errors_->Count(*outcome.error);
  for (const Forgotten& aircraft : outcome.forgotten) Unregister(aircraft);
  for (const Publication& p : outcome.publish) Write(p, std::chrono::steady_clock::now());
}

void Outbox::Write(const Publication& p, MonotonicTime now) {
  if (const auto* alarm = std::get_if<AlarmRecord>(&p.record)) {
    const AlarmMessage message(p.aircraft, *alarm, mode_);
    Write(writers_.alarm, &message.sample(), "Alarm");
  } else if (const auto* hypotheses = std::get_if<HypothesesRecord>(&p.record)) {
    const HypothesesMessage message(p.aircraft, *hypotheses, mode_);
    Write(writers_.hypotheses, &message.sample(), "Hypotheses");
    if (hypotheses->consultation > 1) {
      augur_wire_Hypotheses older{};
      older.aircraft_id = p.aircraft;
      older.consultation = hypotheses->consultation - 1;
      if (dds_return_t rc = dds_unregister_instance(writers_.hypotheses, &older); rc < 0)
        errors_->Count(DdsError("unregistering an older Hypotheses instance", rc));
    }
  } else {
    const StatusMessage message(p.aircraft, std::get<StatusRecord>(p.record), service_id_, mode_, now);
    Write(writers_.status, &message.sample(), "MonitorStatus");
  }
}

// Its MonitorStatus and Alarm were written when it was first heard; its Hypotheses only
// if it was consulted.
void Outbox::Unregister(const Forgotten& aircraft) {
  augur_wire_MonitorStatus status{};
  status.aircraft_id = aircraft.aircraft;
  Unregister(writers_.status, &status, "MonitorStatus");
  augur_wire_Alarm alarm{};
  alarm.aircraft_id = aircraft.aircraft;
  Unregister(writers_.alarm, &alarm, "Alarm");
  if (aircraft.consultations == 0) return;
  augur_wire_Hypotheses hypotheses{};
  hypotheses.aircraft_id = aircraft.aircraft;
  hypotheses.consultation = aircraft.consultations;
  Unregister(writers_.hypotheses, &hypotheses, "Hypotheses");
}

void Outbox::Unregister(dds_entity_t writer, const void* key, const char* topic) {
  if (dds_return_t rc = dds_unregister_instance(writer, key); rc < 0)
    errors_->Count(DdsError(std::string("unregistering a forgotten aircraft's ") + topic, rc));
}

void Outbox::Write(dds_entity_t writer, const void* sample, const char* topic) {
  if (const dds_return_t rc = dds_write(writer, sample); rc < 0)
    errors_->Count(DdsError(std::string("writing ") + topic, rc));
}

Status Outbox::WriteHealth(const HealthFigures& figures) {
  const augur_wire_ServiceHealth sample = HealthSample(figures);
  if (const dds_return_t rc = dds_write(writers_.health, &sample); rc < 0) return DdsError("writing ServiceHealth", rc);
  return Status::Ok();
}

void Outbox::Linger(MonotonicTime deadline) {
  for (dds_entity_t writer : {writers_.alarm, writers_.hypotheses, writers_.status, writers_.health})
    (void)dds_wait_for_acks(
        writer,
        std::max<dds_duration_t>(
            0,
            std::chrono::duration_cast<std::chrono::nanoseconds>(deadline - std::chrono::steady_clock::now()).count()));
}

}  // namespace augur::service::node
