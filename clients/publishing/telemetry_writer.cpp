#include "augur/publishing/telemetry_writer.h"

#include <algorithm>
#include <array>
#include <utility>

#include "augur/dds_calls.h"

namespace augur::publishing {
namespace {

using Clock = std::chrono::steady_clock;

// The slice of the time left to wait before `stop` is looked at again.
dds_duration_t Slice(Clock::time_point deadline) {
  const auto left = std::chrono::duration_cast<std::chrono::nanoseconds>(deadline - Clock::now());
  return std::clamp<dds_duration_t>(left.count(), 0, std::chrono::nanoseconds(TelemetryWriter::kStopCheck).count());
}

}  // namespace

Result<TelemetryWriter> TelemetryWriter::Open(dds_domainid_t domain, const std::string& partition,
                                              const std::atomic<bool>& stop) {
  const dds_entity_t participant = dds_create_participant(domain, nullptr, nullptr);
  if (participant < 0) return DdsError("dds_create_participant (domain " + std::to_string(domain) + ")", participant);
  TelemetryWriter writer(participant, stop);  // from here on, deletes the participant on error

  dds_qos_t* qos = augur_wire_telemetry_qos();
  const dds_entity_t topic =
      dds_create_topic(participant, &augur_wire_Telemetry_desc, AUGUR_WIRE_TELEMETRY_TOPIC, qos, nullptr);
  if (topic < 0) {
    dds_delete_qos(qos);
    return DdsError("dds_create_topic (" AUGUR_WIRE_TELEMETRY_TOPIC ")", topic);
  }
  dds_qos_t* publisher_qos = dds_create_qos();
  if (!partition.empty()) dds_qset_partition1(publisher_qos, partition.c_str());
  const dds_entity_t publisher = dds_create_publisher(participant, publisher_qos, nullptr);
  dds_delete_qos(publisher_qos);
  if (publisher < 0) {
    dds_delete_qos(qos);
    return DdsError("dds_create_publisher (partition '" + partition + "')", publisher);
  }
  writer.writer_ = dds_create_writer(publisher, topic, qos, nullptr);
  dds_delete_qos(qos);
  if (writer.writer_ < 0) return DdsError("dds_create_writer (" AUGUR_WIRE_TELEMETRY_TOPIC ")", writer.writer_);

  if (const dds_return_t rc = dds_set_status_mask(writer.writer_, DDS_PUBLICATION_MATCHED_STATUS); rc < 0)
    return DdsError("dds_set_status_mask", rc);
  writer.waitset_ = dds_create_waitset(participant);
  if (writer.waitset_ < 0) return DdsError("dds_create_waitset", writer.waitset_);
  if (const dds_return_t rc = dds_waitset_attach(writer.waitset_, writer.writer_, writer.writer_); rc < 0)
    return DdsError("dds_waitset_attach", rc);
  return writer;
}

TelemetryWriter::TelemetryWriter(TelemetryWriter&& other) noexcept
    : participant_(std::exchange(other.participant_, 0)),
      writer_(other.writer_),
      waitset_(other.waitset_),
      stop_(other.stop_),
      unacknowledged_(other.unacknowledged_) {}

TelemetryWriter& TelemetryWriter::operator=(TelemetryWriter&& other) noexcept {
  if (this != &other) {
    if (participant_ > 0) dds_delete(participant_);
    participant_ = std::exchange(other.participant_, 0);
    writer_ = other.writer_;
    waitset_ = other.waitset_;
    stop_ = other.stop_;
    unacknowledged_ = other.unacknowledged_;
  }
  return *this;
}

TelemetryWriter::~TelemetryWriter() {
  if (participant_ > 0) dds_delete(participant_);
}

Result<std::uint32_t> TelemetryWriter::MatchedReaders() const {
  dds_publication_matched_status_t status{};
  if (const dds_return_t rc = dds_get_publication_matched_status(writer_, &status); rc < 0)
    return DdsError("dds_get_publication_matched_status", rc);
  return status.current_count;
}

Result<std::uint32_t> TelemetryWriter::ReliableReaders() const {
  std::array<dds_instance_handle_t, 64> handles{};
  const dds_return_t n = dds_get_matched_subscriptions(writer_, handles.data(), handles.size());
  if (n < 0) return DdsError("dds_get_matched_subscriptions", n);
  std::uint32_t reliable = 0;
  for (dds_return_t i = 0; i < std::min<dds_return_t>(n, static_cast<dds_return_t>(handles.size())); ++i) {
    dds_builtintopic_endpoint_t* reader =
        dds_get_matched_subscription_data(writer_, handles[static_cast<std::size_t>(i)]);
    if (!reader) continue;  // gone meanwhile
    dds_reliability_kind_t kind{};
    dds_duration_t blocking = 0;
    if (dds_qget_reliability(reader->qos, &kind, &blocking) && kind == DDS_RELIABILITY_RELIABLE) ++reliable;
    dds_builtintopic_free_endpoint(reader);
  }
  return reliable;
}

Result<WaitOutcome> TelemetryWriter::WaitForReader(std::chrono::nanoseconds patience) {
  const Clock::time_point deadline = Clock::now() + patience;
  for (;;) {
    // Reading the status resets its trigger, so the waitset wakes on the next change.
    // Only a RELIABLE reader is a service: a console's sparklines read best-effort.
    AUGUR_ASSIGN_OR_RETURN(auto matched, MatchedReaders());
    AUGUR_ASSIGN_OR_RETURN(auto reliable, matched > 0 ? ReliableReaders() : Result<std::uint32_t>(0u));
    if (reliable >= 1) return WaitOutcome::kDone;
    if (stop_->load()) return WaitOutcome::kStopped;
    if (Clock::now() >= deadline) return WaitOutcome::kTimedOut;
    if (const dds_return_t rc = dds_waitset_wait(waitset_, nullptr, 0, Slice(deadline)); rc < 0)
      return DdsError("dds_waitset_wait", rc);
  }
}

Result<WaitOutcome> TelemetryWriter::AwaitAcks(std::chrono::nanoseconds patience, bool interruptible) {
  const Clock::time_point deadline = Clock::now() + patience;
  for (;;) {
    const dds_return_t rc = dds_wait_for_acks(writer_, Slice(deadline));
    if (rc == DDS_RETCODE_OK) {
      unacknowledged_ = 0;
      return WaitOutcome::kDone;
    }
    if (rc != DDS_RETCODE_TIMEOUT) return DdsError("dds_wait_for_acks", rc);
    if (interruptible && stop_->load()) return WaitOutcome::kStopped;
    if (Clock::now() >= deadline) return WaitOutcome::kTimedOut;
  }
}

Result<WaitOutcome> TelemetryWriter::WaitForAcks(std::chrono::nanoseconds patience) {
  return AwaitAcks(patience, /*interruptible=*/false);
}

Result<WaitOutcome> TelemetryWriter::Write(const augur_wire_Telemetry& sample) {
  if (unacknowledged_ >= kAckEvery) {
    AUGUR_ASSIGN_OR_RETURN(auto acked, AwaitAcks(kAckPatience, /*interruptible=*/true));
    if (acked == WaitOutcome::kStopped) return WaitOutcome::kStopped;
    if (acked == WaitOutcome::kTimedOut) {
      auto readers = MatchedReaders();
      return Status::Internal("dds_wait_for_acks: " + std::string(dds_strretcode(DDS_RETCODE_TIMEOUT)) + ": " +
                              (readers.ok() ? std::to_string(*readers) : std::string("the")) +
                              " matched reader(s) did not acknowledge the last " + std::to_string(unacknowledged_) +
                              " samples within " + std::to_string(kAckPatience.count()) + " s");
    }
  }
  if (const dds_return_t rc = dds_write(writer_, &sample); rc < 0) return DdsError("dds_write", rc);
  ++unacknowledged_;
  return WaitOutcome::kDone;
}

}  // namespace augur::publishing
