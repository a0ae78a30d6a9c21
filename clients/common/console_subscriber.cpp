#include "console_subscriber.h"

#include <dds/dds.h>

#include <algorithm>
#include <array>
#include <tuple>

#include "augur.h"
#include "augur/dds_calls.h"
#include "augur/wire_qos.h"
#include "wire_copy.h"

namespace augur::console {
namespace {

// Samples per loan, and loans per reader per Poll.
constexpr int kTakeBatch = 64;
constexpr int kBatchesPerPoll = 16;

// Every sample, with data or not, says its instance's state: a writer that left while
// a sample of it was still unread brings no sample of its own.
bool WriterGone(const dds_sample_info_t& info) {
  return info.instance_state == DDS_NOT_ALIVE_NO_WRITERS_INSTANCE_STATE ||
         info.instance_state == DDS_NOT_ALIVE_DISPOSED_INSTANCE_STATE;
}

// The sparklines' Telemetry: BEST_EFFORT, so a console never takes part in a
// publisher's acknowledgements (a suspended console must not stall a flight) and a
// publisher's wait for the service is not satisfied by a console.
dds_qos_t* SparklineTelemetryQos() {
  dds_qos_t* qos = augur_wire_telemetry_qos();
  dds_qset_reliability(qos, DDS_RELIABILITY_BEST_EFFORT, 0);
  return qos;
}

Arrival Now() { return {std::chrono::steady_clock::now(), std::chrono::system_clock::now()}; }

}  // namespace

struct ConsoleSubscriber::Impl {
  dds_entity_t participant = 0;
  dds_entity_t alarm = 0, hypotheses = 0, status = 0, health = 0, telemetry = 0;
  dds_entity_t waitset = 0;

  ~Impl() {
    if (participant > 0) dds_delete(participant);  // and every entity in it
  }

  Result<dds_entity_t> Reader(dds_entity_t subscriber, const dds_topic_descriptor_t* type, const char* name,
                              dds_qos_t* (*qos_of)()) {
    DdsQos qos{qos_of()};
    AUGUR_ASSIGN_OR_RETURN(auto topic, DdsEntity(dds_create_topic(participant, type, name, qos.qos, nullptr),
                                                 std::string("creating topic ") + name));
    AUGUR_ASSIGN_OR_RETURN(auto reader, DdsEntity(dds_create_reader(subscriber, topic, qos.qos, nullptr),
                                                  std::string("creating the reader of ") + name));
    AUGUR_ASSIGN_OR_RETURN(auto condition, DdsEntity(dds_create_readcondition(reader, DDS_ANY_STATE),
                                                     std::string("creating the read condition of ") + name));
    if (dds_return_t rc = dds_waitset_attach(waitset, condition, reader); rc < 0)
      return DdsError(std::string("attaching the reader of ") + name + " to the waitset", rc);
    return reader;
  }

  // Takes up to kBatchesPerPoll loans from `reader`, handing each sample and its info
  // to `handle`.
  template <typename Wire, typename Handle>
  Status Take(dds_entity_t reader, const char* name, Handle&& handle) {
    std::array<void*, kTakeBatch> samples{};
    std::array<dds_sample_info_t, kTakeBatch> infos{};
    for (int batch = 0; batch < kBatchesPerPoll; ++batch) {
      samples[0] = nullptr;  // ask for a loan
      const dds_return_t n = dds_take(reader, samples.data(), infos.data(), kTakeBatch, kTakeBatch);
      if (n < 0) return DdsError(std::string("taking ") + name, n);
      if (n == 0) return Status::Ok();
      const Arrival arrival = Now();
      for (dds_return_t i = 0; i < n; ++i) handle(*static_cast<const Wire*>(samples[i]), infos[i], arrival);
      if (dds_return_t rc = dds_return_loan(reader, samples.data(), n); rc < 0)
        return DdsError(std::string("returning the loan of ") + name, rc);
      if (n < kTakeBatch) return Status::Ok();
    }
    return Status::Ok();
  }
};

ConsoleSubscriber::ConsoleSubscriber(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
ConsoleSubscriber::~ConsoleSubscriber() = default;

Result<std::unique_ptr<ConsoleSubscriber>> ConsoleSubscriber::Create(const SubscriberOptions& options) {
  auto impl = std::make_unique<Impl>();
  AUGUR_ASSIGN_OR_RETURN(auto participant,
                         DdsEntity(dds_create_participant(options.domain, nullptr, nullptr),
                                   "creating the DDS participant on domain " + std::to_string(options.domain) +
                                       " (is CYCLONEDDS_URI a valid configuration?)"));
  impl->participant = participant;
  AUGUR_ASSIGN_OR_RETURN(auto waitset, DdsEntity(dds_create_waitset(impl->participant), "creating the waitset"));
  impl->waitset = waitset;
  AUGUR_ASSIGN_OR_RETURN(
      auto outputs, DdsEntity(dds_create_subscriber(impl->participant, nullptr, nullptr), "creating the subscriber"));
  for (auto [entity, type, name, qos_of] :
       {std::tuple{&impl->alarm, &augur_wire_Alarm_desc, AUGUR_WIRE_ALARM_TOPIC, &augur_wire_alarm_qos},
        std::tuple{&impl->hypotheses, &augur_wire_Hypotheses_desc, AUGUR_WIRE_HYPOTHESES_TOPIC,
                   &augur_wire_hypotheses_qos},
        std::tuple{&impl->status, &augur_wire_MonitorStatus_desc, AUGUR_WIRE_MONITOR_STATUS_TOPIC,
                   &augur_wire_monitor_status_qos},
        std::tuple{&impl->health, &augur_wire_ServiceHealth_desc, AUGUR_WIRE_SERVICE_HEALTH_TOPIC,
                   &augur_wire_service_health_qos}}) {
    AUGUR_ASSIGN_OR_RETURN(auto reader, impl->Reader(outputs, type, name, qos_of));
    *entity = reader;
  }
  if (options.telemetry) {
    DdsQos subscriber_qos{dds_create_qos()};
    std::vector<const char*> partitions;
    for (const auto& p : options.telemetry_partitions) partitions.push_back(p.c_str());
    if (!partitions.empty())
      dds_qset_partition(subscriber_qos.qos, static_cast<std::uint32_t>(partitions.size()), partitions.data());
    AUGUR_ASSIGN_OR_RETURN(auto subscriber,
                           DdsEntity(dds_create_subscriber(impl->participant, subscriber_qos.qos, nullptr),
                                     "creating the Telemetry subscriber"));
    AUGUR_ASSIGN_OR_RETURN(auto reader, impl->Reader(subscriber, &augur_wire_Telemetry_desc, AUGUR_WIRE_TELEMETRY_TOPIC,
                                                     &SparklineTelemetryQos));
    impl->telemetry = reader;
  }
  return std::unique_ptr<ConsoleSubscriber>(new ConsoleSubscriber(std::move(impl)));
}

Result<std::vector<Event>> ConsoleSubscriber::Poll(FleetView& fleet, std::chrono::milliseconds timeout) {
  Impl& s = *impl_;
  const dds_return_t woke = dds_waitset_wait(s.waitset, nullptr, 0, DDS_MSECS(std::max<long long>(0, timeout.count())));
  if (woke < 0) return DdsError("waiting on the waitset", woke);
  // Each event with the source time of the sample behind it: the topics are taken one
  // after another, and sorted back into the order each service wrote them (each stamps
  // with its host's clock), a consultation's hypotheses before the alarm it
  // recognised. Equal stamps keep the take order, which is the service's write order.
  std::vector<std::pair<dds_time_t, Event>> written;
  const auto keep = [&](std::optional<Event> event, const dds_sample_info_t& info) {
    if (event) written.emplace_back(info.source_timestamp, std::move(*event));
  };
  AUGUR_RETURN_IF_ERROR(s.Take<augur_wire_MonitorStatus>(
      s.status, "MonitorStatus",
      [&](const augur_wire_MonitorStatus& w, const dds_sample_info_t& info, const Arrival& at) {
        if (info.valid_data) {
          auto record = Copy(w);
          if (!record.ok()) return fleet.CountUnreadable();
          keep(fleet.Observe(*record, at), info);
        }
        if (WriterGone(info)) keep(fleet.StatusGone(w.aircraft_id, at), info);
      }));
  AUGUR_RETURN_IF_ERROR(s.Take<augur_wire_Hypotheses>(
      s.hypotheses, "Hypotheses",
      [&](const augur_wire_Hypotheses& w, const dds_sample_info_t& info, const Arrival& at) {
        if (info.valid_data) {
          auto record = Copy(w);
          if (!record.ok()) return fleet.CountUnreadable();
          keep(fleet.Observe(*record, at), info);
        }
        if (WriterGone(info)) fleet.HypothesesGone(w.aircraft_id, w.consultation);
      }));
  AUGUR_RETURN_IF_ERROR(s.Take<augur_wire_Alarm>(
      s.alarm, "Alarm", [&](const augur_wire_Alarm& w, const dds_sample_info_t& info, const Arrival& at) {
        if (!info.valid_data) return;  // the status says when the service is gone
        auto record = Copy(w);
        if (!record.ok()) return fleet.CountUnreadable();
        keep(fleet.Observe(*record, at), info);
      }));
  AUGUR_RETURN_IF_ERROR(s.Take<augur_wire_ServiceHealth>(
      s.health, "ServiceHealth",
      [&](const augur_wire_ServiceHealth& w, const dds_sample_info_t& info, const Arrival& at) {
        if (info.valid_data)
          for (Event& event : fleet.Observe(Copy(w), at)) keep(std::move(event), info);
        if (WriterGone(info)) keep(fleet.ServiceGone(w.service_id, at), info);
      }));
  if (s.telemetry > 0)
    AUGUR_RETURN_IF_ERROR(s.Take<augur_wire_Telemetry>(
        s.telemetry, "Telemetry", [&](const augur_wire_Telemetry& w, const dds_sample_info_t& info, const Arrival&) {
          if (info.valid_data) fleet.Observe(Copy(w));
        }));
  std::stable_sort(written.begin(), written.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<Event> events;
  events.reserve(written.size());
  for (auto& [when, event] : written) events.push_back(std::move(event));
  // Last: what no sample says, a health that stopped arriving.
  for (Event& event : fleet.CheckServices({std::chrono::steady_clock::now(), std::chrono::system_clock::now()}))
    events.push_back(std::move(event));
  return events;
}

}  // namespace augur::console
