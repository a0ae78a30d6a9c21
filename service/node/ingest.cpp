#include "ingest.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "augur.h"
#include "augur/dds_calls.h"
#include "augur/wire_qos.h"
#include "wire_messages.h"

namespace augur::service::node {
namespace {

using Clock = std::chrono::steady_clock;

// Samples taken per loan, and loans per turn of the loop before the periodic work
// gets its turn, so a flood cannot starve the feed checks and the health.
constexpr int kTakeBatch = 256;
constexpr int kBatchesPerTurn = 16;
// After a take that found samples, the next waits this long since it began (ingest.h).
constexpr auto kMinTakeInterval = std::chrono::microseconds(250);

}  // namespace

Result<Ingest> Ingest::Create(dds_entity_t participant, const ServiceConfig& config, ServiceErrors& errors) {
  // Telemetry: from the configured partitions, with the deadline after which a feed is stale.
  DdsQos subscriber_qos{dds_create_qos()};
  std::vector<const char*> partitions;
  for (const auto& name : config.partitions()) partitions.push_back(name.c_str());
  if (!partitions.empty())
    dds_qset_partition(subscriber_qos.qos, static_cast<std::uint32_t>(partitions.size()), partitions.data());
  AUGUR_ASSIGN_OR_RETURN(auto subscriber, DdsEntity(dds_create_subscriber(participant, subscriber_qos.qos, nullptr),
                                                    "creating the subscriber"));
  DdsQos topic_qos{augur_wire_telemetry_qos()};
  AUGUR_ASSIGN_OR_RETURN(auto telemetry, DdsEntity(dds_create_topic(participant, &augur_wire_Telemetry_desc,
                                                                    AUGUR_WIRE_TELEMETRY_TOPIC, topic_qos.qos, nullptr),
                                                   std::string("creating topic ") + AUGUR_WIRE_TELEMETRY_TOPIC));
  DdsQos reader_qos{augur_wire_telemetry_qos()};
  dds_qset_deadline(reader_qos.qos, static_cast<dds_duration_t>(config.stale_after_s() * 1e9));
  // KEEP_ALL with room for one writer history per aircraft: when the ingest thread falls
  // behind, a full aircraft's next sample is refused and stays unacknowledged, so a
  // publisher that waits for acknowledgements (augur-plant publish, augur-replay) waits
  // instead of losing it; KEEP_LAST would overwrite the oldest without a word. History
  // is not a matched policy: publishers are unaffected.
  dds_qset_history(reader_qos.qos, DDS_HISTORY_KEEP_ALL, 0);
  dds_qset_resource_limits(reader_qos.qos, DDS_LENGTH_UNLIMITED, DDS_LENGTH_UNLIMITED, AUGUR_WIRE_TELEMETRY_DEPTH);
  AUGUR_ASSIGN_OR_RETURN(auto reader, DdsEntity(dds_create_reader(subscriber, telemetry, reader_qos.qos, nullptr),
                                                "creating the Telemetry reader"));

  AUGUR_ASSIGN_OR_RETURN(auto waitset, DdsEntity(dds_create_waitset(participant), "creating the waitset"));
  auto condition = DdsEntity(dds_create_readcondition(reader, DDS_ANY_STATE), "creating the read condition");
  auto guard = DdsEntity(dds_create_guardcondition(participant), "creating the stop guard");
  if (!condition.ok()) return condition.status();
  if (!guard.ok()) return guard.status();
  if (dds_return_t rc = dds_set_status_mask(reader, DDS_REQUESTED_DEADLINE_MISSED_STATUS); rc < 0)
    return DdsError("setting the reader's status mask", rc);
  // Each attached with itself as its value: Turn finds the reader among the triggered.
  for (auto [entity, what] : {std::pair{reader, "the reader's deadline status"},
                              std::pair{*condition, "the read condition"}, std::pair{*guard, "the stop guard"}})
    if (dds_return_t rc = dds_waitset_attach(waitset, entity, entity); rc < 0)
      return DdsError(std::string("attaching ") + what + " to the waitset", rc);
  return Ingest(reader, *guard, waitset, errors);
}

void Ingest::Stop() const { dds_set_guardcondition(stop_guard_, true); }

Result<Ingest::Turned> Ingest::Turn(MonotonicTime due, Fleet& fleet, Outbox& outbox) {
  auto now = Clock::now();
  if (took_ && now < last_take_ + kMinTakeInterval) {
    std::this_thread::sleep_until(last_take_ + kMinTakeInterval);
    now = Clock::now();
  }
  const dds_duration_t timeout =
      std::max<dds_duration_t>(0, std::chrono::duration_cast<std::chrono::nanoseconds>(due - now).count());
  std::array<dds_attach_t, 3> triggered{};
  const dds_return_t n = dds_waitset_wait(waitset_, triggered.data(), triggered.size(), timeout);
  if (n < 0) return DdsError("waiting on the waitset", n);
  bool stop = false;
  if (dds_return_t rc = dds_read_guardcondition(stop_guard_, &stop); rc < 0)
    return DdsError("reading the stop guard", rc);
  if (stop) return Turned{.stopped = true};
  last_take_ = Clock::now();
  took_ = Take(fleet, outbox) > 0;
  const auto end = triggered.begin() + std::max(0, n);
  const bool deadline_missed = std::find(triggered.begin(), end, reader_) != end;
  if (deadline_missed) {
    dds_requested_deadline_missed_status_t missed;
    dds_get_requested_deadline_missed_status(reader_, &missed);  // resets the status
  }
  return Turned{.deadline_missed = deadline_missed};
}

// Takes what the reader holds, as loans, a bounded number of batches per turn; returns
// the samples taken.
int Ingest::Take(Fleet& fleet, Outbox& outbox) {
  int taken = 0;
  std::array<void*, kTakeBatch> samples{};
  std::array<dds_sample_info_t, kTakeBatch> infos{};
  for (int batch = 0; batch < kBatchesPerTurn; ++batch) {
    samples[0] = nullptr;  // ask for a loan
    const dds_return_t n = dds_take(reader_, samples.data(), infos.data(), kTakeBatch, kTakeBatch);
    if (n <= 0) {
      if (n < 0) errors_->Count(DdsError("taking Telemetry", n));
      return taken;
    }
    taken += n;
    const Clock::time_point arrived = Clock::now();
    for (dds_return_t i = 0; i < n; ++i) {
      const auto& wire = *static_cast<const augur_wire_Telemetry*>(samples[i]);
      if (infos[i].valid_data) {
        ++samples_taken_;
        outbox.Publish(fleet.Ingest(FromWire(wire), arrived));
      }
      // Every sample says its instance's state: a writer that left while samples of it
      // were still waiting brings no sample of its own (the invalid one carries the key).
      if (infos[i].instance_state == DDS_NOT_ALIVE_NO_WRITERS_INSTANCE_STATE)
        outbox.Publish(fleet.FeedLost(wire.aircraft_id));
    }
    if (dds_return_t rc = dds_return_loan(reader_, samples.data(), n); rc < 0) {
      errors_->Count(DdsError("returning the Telemetry loan", rc));
      return taken;
    }
    if (n < kTakeBatch) return taken;
  }
  return taken;
}

}  // namespace augur::service::node
