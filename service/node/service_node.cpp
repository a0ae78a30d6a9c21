#include "service_node.h"

#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <optional>
#include <thread>
#include <variant>
#include <vector>

#include "augur.h"
#include "augur/dds_calls.h"
#include "augur/printable.h"
#include "augur/wire_qos.h"
#include "augur/service/fleet.h"
#include "wire_messages.h"

namespace augur::service::node {
namespace {

using Clock = std::chrono::steady_clock;

// Samples taken per loan, and loans per turn of the loop before the periodic work
// gets its turn, so a flood cannot starve the feed checks and the health.
constexpr int kTakeBatch = 256;
constexpr int kBatchesPerTurn = 16;
// After a take that found samples, the next waits this long since it began: under load
// each take finds many samples, instead of the receive thread waking the ingest thread
// for each one (a wake-up costs both threads more than the sample's monitoring).
constexpr auto kMinTakeInterval = std::chrono::microseconds(250);
// How often feeds are checked besides the reader's missed deadlines.
constexpr auto kFeedCheckPeriod = std::chrono::milliseconds(500);
// Every aircraft's status is republished once per status_period_s, a slice every
// kStatusSlice, so a large fleet's republishing never holds up an alarm in one burst.
constexpr auto kStatusSlice = std::chrono::milliseconds(100);

double WallSeconds() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

// Wall time of the last refused new aircraft, 0 when none.
double RefusedUtc(const std::optional<Fleet::Refusal>& refusal, Clock::time_point now) {
  return refusal ? WallSeconds() - std::chrono::duration<double>(now - refusal->when).count() : 0;
}

Clock::duration Seconds(double s) { return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s)); }

}  // namespace

void LogLine(std::string_view line) {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y-%m-%dT%H:%M:%SZ", &utc);
  const std::string shown = Printable(line);
  std::fprintf(stderr, "%s augur-service: %s\n", stamp, shown.c_str());
}

namespace {

// The models and rules of a library that failed validation and are not used, each
// with what is wrong.
void LogSkipped(const library::LibrarySnapshot& snapshot) {
  for (const auto& skipped : snapshot.skipped) LogLine("library: skipped " + skipped.reason);
  for (const auto& skipped : snapshot.skipped_rules) LogLine("library: skipped " + skipped.reason);
}

}  // namespace

struct ServiceNode::Impl {
  ServiceConfig config;
  DecisionMode mode;
  library::LibraryReader library;
  Fleet fleet;

  dds_entity_t participant = 0;
  dds_entity_t reader = 0, telemetry_condition = 0, stop_guard = 0, waitset = 0;
  dds_entity_t alarm_writer = 0, hypotheses_writer = 0, status_writer = 0, health_writer = 0;

  const std::int32_t process_id = static_cast<std::int32_t>(::getpid());
  double up_since_utc_s = WallSeconds();
  double status_budget = 0;       // statuses due but not yet republished
  std::int64_t samples_taken = 0;
  std::int64_t errors = 0;
  std::string last_error;
  double last_error_utc_s = 0;

  IngestBoard board{IngestReport{}};
  // The health thread's own: the previous health, its failures to publish one.
  struct {
    std::optional<MonotonicTime> published;
    std::int64_t samples_taken = 0;
    double samples_per_s = 0;
    std::int64_t errors = 0;
    std::string last_error;
    double last_error_utc_s = 0;
  } health;

  Impl(ServiceConfig c, DecisionMode m, library::LibraryReader l, FleetConfig f)
      : config(std::move(c)), mode(m), library(std::move(l)), fleet(library.snapshot(), std::move(f)) {}
  ~Impl() {
    if (participant > 0) dds_delete(participant);  // and every entity in it
  }

  Status CreateEntities();
  int TakeTelemetry();
  void Publish(const FleetOutcome& outcome);
  void Unregister(const Forgotten& aircraft);
  void Unregister(dds_entity_t writer, const void* key, const char* topic);
  void Write(const Publication& p, Clock::time_point now);
  HealthFigures Figures() const;
  void HandReport() { board.Hand({Figures(), samples_taken, Clock::now()}); }
  void RepublishStatusSlice(Clock::time_point now);
  void PollLibrary();
  void Error(const Status& status);
  void Write(dds_entity_t writer, const void* sample, const char* topic);
};

void ServiceNode::Impl::Error(const Status& status) {
  ++errors;
  last_error = status.message();
  last_error_utc_s = WallSeconds();
  LogLine("error: " + status.message());
}

void ServiceNode::Impl::Write(dds_entity_t writer, const void* sample, const char* topic) {
  if (const dds_return_t rc = dds_write(writer, sample); rc < 0) Error(DdsError(std::string("writing ") + topic, rc));
}

Status ServiceNode::Impl::CreateEntities() {
  auto p = DdsEntity(dds_create_participant(static_cast<dds_domainid_t>(config.domain()), nullptr, nullptr),
                     "creating the DDS participant on domain " + std::to_string(config.domain()) +
                         " (is CYCLONEDDS_URI a valid configuration?)");
  if (!p.ok()) return p.status();
  participant = *p;
  const auto topic = [&](const dds_topic_descriptor_t* type, const char* name, dds_qos_t* q) -> Result<dds_entity_t> {
    DdsQos qos{q};
    return DdsEntity(dds_create_topic(participant, type, name, qos.qos, nullptr), std::string("creating topic ") + name);
  };
  const auto writer = [&](dds_entity_t publisher, const dds_topic_descriptor_t* type, const char* name,
                          dds_qos_t* (*qos_of)()) -> Result<dds_entity_t> {
    auto t = topic(type, name, qos_of());
    if (!t.ok()) return t.status();
    DdsQos qos{qos_of()};
    return DdsEntity(dds_create_writer(publisher, *t, qos.qos, nullptr), std::string("creating the writer of ") + name);
  };

  // Telemetry: from the configured partitions, with the deadline after which a feed is stale.
  DdsQos subscriber_qos{dds_create_qos()};
  std::vector<const char*> partitions;
  for (const auto& name : config.partitions()) partitions.push_back(name.c_str());
  if (!partitions.empty())
    dds_qset_partition(subscriber_qos.qos, static_cast<std::uint32_t>(partitions.size()), partitions.data());
  auto subscriber = DdsEntity(dds_create_subscriber(participant, subscriber_qos.qos, nullptr), "creating the subscriber");
  if (!subscriber.ok()) return subscriber.status();
  auto telemetry = topic(&augur_wire_Telemetry_desc, AUGUR_WIRE_TELEMETRY_TOPIC, augur_wire_telemetry_qos());
  if (!telemetry.ok()) return telemetry.status();
  DdsQos reader_qos{augur_wire_telemetry_qos()};
  dds_qset_deadline(reader_qos.qos, static_cast<dds_duration_t>(config.stale_after_s() * 1e9));
  // KEEP_ALL with room for one writer history per aircraft: when the ingest thread falls
  // behind, a full aircraft's next sample is refused and stays unacknowledged, so a
  // publisher that waits for acknowledgements (augur-plant publish, augur-replay) waits
  // instead of losing it; KEEP_LAST would overwrite the oldest without a word. History
  // is not a matched policy: publishers are unaffected.
  dds_qset_history(reader_qos.qos, DDS_HISTORY_KEEP_ALL, 0);
  dds_qset_resource_limits(reader_qos.qos, DDS_LENGTH_UNLIMITED, DDS_LENGTH_UNLIMITED, AUGUR_WIRE_TELEMETRY_DEPTH);
  auto r = DdsEntity(dds_create_reader(*subscriber, *telemetry, reader_qos.qos, nullptr), "creating the Telemetry reader");
  if (!r.ok()) return r.status();
  reader = *r;

  // Alarm, Hypotheses, MonitorStatus, ServiceHealth: in the default partition, where
  // every console finds every instance's aircraft.
  auto publisher = DdsEntity(dds_create_publisher(participant, nullptr, nullptr), "creating the publisher");
  if (!publisher.ok()) return publisher.status();
  for (auto [entity, type, name, qos_of] :
       {std::tuple{&alarm_writer, &augur_wire_Alarm_desc, AUGUR_WIRE_ALARM_TOPIC, &augur_wire_alarm_qos},
        std::tuple{&hypotheses_writer, &augur_wire_Hypotheses_desc, AUGUR_WIRE_HYPOTHESES_TOPIC, &augur_wire_hypotheses_qos},
        std::tuple{&status_writer, &augur_wire_MonitorStatus_desc, AUGUR_WIRE_MONITOR_STATUS_TOPIC,
                   &augur_wire_monitor_status_qos},
        std::tuple{&health_writer, &augur_wire_ServiceHealth_desc, AUGUR_WIRE_SERVICE_HEALTH_TOPIC,
                   &augur_wire_service_health_qos}}) {
    auto w = writer(*publisher, type, name, qos_of);
    if (!w.ok()) return w.status();
    *entity = *w;
  }

  auto ws = DdsEntity(dds_create_waitset(participant), "creating the waitset");
  if (!ws.ok()) return ws.status();
  waitset = *ws;
  auto condition = DdsEntity(dds_create_readcondition(reader, DDS_ANY_STATE), "creating the read condition");
  auto guard = DdsEntity(dds_create_guardcondition(participant), "creating the stop guard");
  if (!condition.ok()) return condition.status();
  if (!guard.ok()) return guard.status();
  telemetry_condition = *condition;
  stop_guard = *guard;
  if (dds_return_t rc = dds_set_status_mask(reader, DDS_REQUESTED_DEADLINE_MISSED_STATUS); rc < 0)
    return DdsError("setting the reader's status mask", rc);
  for (auto [entity, what] : {std::pair{reader, "the reader's deadline status"},
                              std::pair{telemetry_condition, "the read condition"}, std::pair{stop_guard, "the stop guard"}})
    if (dds_return_t rc = dds_waitset_attach(waitset, entity, entity); rc < 0)
      return DdsError(std::string("attaching ") + what + " to the waitset", rc);
  return Status::Ok();
}

// Takes what the reader holds, as loans, a bounded number of batches per turn; returns
// the samples taken.
int ServiceNode::Impl::TakeTelemetry() {
  int taken = 0;
  std::array<void*, kTakeBatch> samples{};
  std::array<dds_sample_info_t, kTakeBatch> infos{};
  for (int batch = 0; batch < kBatchesPerTurn; ++batch) {
    samples[0] = nullptr;  // ask for a loan
    const dds_return_t n = dds_take(reader, samples.data(), infos.data(), kTakeBatch, kTakeBatch);
    if (n <= 0) {
      if (n < 0) Error(DdsError("taking Telemetry", n));
      return taken;
    }
    taken += n;
    const Clock::time_point arrived = Clock::now();
    for (dds_return_t i = 0; i < n; ++i) {
      const auto& wire = *static_cast<const augur_wire_Telemetry*>(samples[i]);
      if (infos[i].valid_data) {
        ++samples_taken;
        Publish(fleet.Ingest(FromWire(wire), arrived));
      }
      // Every sample says its instance's state: a writer that left while samples of it
      // were still waiting brings no sample of its own (the invalid one carries the key).
      if (infos[i].instance_state == DDS_NOT_ALIVE_NO_WRITERS_INSTANCE_STATE) Publish(fleet.FeedLost(wire.aircraft_id));
    }
    if (dds_return_t rc = dds_return_loan(reader, samples.data(), n); rc < 0) {
      Error(DdsError("returning the Telemetry loan", rc));
      return taken;
    }
    if (n < kTakeBatch) return taken;
  }
  return taken;
}

void ServiceNode::Impl::Publish(const FleetOutcome& outcome) {
  for (const auto& line : outcome.log) LogLine(line);
  if (outcome.error) Error(*outcome.error);
  for (const Forgotten& aircraft : outcome.forgotten) Unregister(aircraft);
  for (const Publication& p : outcome.publish) Write(p, Clock::now());
}

void ServiceNode::Impl::Write(const Publication& p, Clock::time_point now) {
  if (const auto* alarm = std::get_if<AlarmRecord>(&p.record)) {
    const AlarmMessage message(p.aircraft, *alarm, mode);
    Write(alarm_writer, &message.sample(), "Alarm");
  } else if (const auto* hypotheses = std::get_if<HypothesesRecord>(&p.record)) {
    const HypothesesMessage message(p.aircraft, *hypotheses, mode);
    Write(hypotheses_writer, &message.sample(), "Hypotheses");
    // Only the latest consultation stays an instance: late consoles get it alone.
    if (hypotheses->consultation > 1) {
      augur_wire_Hypotheses older{};
      older.aircraft_id = p.aircraft;
      older.consultation = hypotheses->consultation - 1;
      if (dds_return_t rc = dds_unregister_instance(hypotheses_writer, &older); rc < 0)
        Error(DdsError("unregistering an older Hypotheses instance", rc));
    }
  } else {
    const StatusMessage message(p.aircraft, std::get<StatusRecord>(p.record), config.service_id(), mode, now);
    Write(status_writer, &message.sample(), "MonitorStatus");
  }
}

// A forgotten aircraft's instances leave the writers' histories: consoles see them gone
// and a late console does not receive them. Its MonitorStatus and Alarm were written
// when it was first heard; its Hypotheses only if it was consulted.
void ServiceNode::Impl::Unregister(const Forgotten& aircraft) {
  augur_wire_MonitorStatus status{};
  status.aircraft_id = aircraft.aircraft;
  Unregister(status_writer, &status, "MonitorStatus");
  augur_wire_Alarm alarm{};
  alarm.aircraft_id = aircraft.aircraft;
  Unregister(alarm_writer, &alarm, "Alarm");
  if (aircraft.consultations == 0) return;
  augur_wire_Hypotheses hypotheses{};
  hypotheses.aircraft_id = aircraft.aircraft;
  hypotheses.consultation = aircraft.consultations;
  Unregister(hypotheses_writer, &hypotheses, "Hypotheses");
}

void ServiceNode::Impl::Unregister(dds_entity_t writer, const void* key, const char* topic) {
  if (dds_return_t rc = dds_unregister_instance(writer, key); rc < 0)
    Error(DdsError(std::string("unregistering a forgotten aircraft's ") + topic, rc));
}

void ServiceNode::Impl::RepublishStatusSlice(Clock::time_point now) {
  // The share of the fleet due in this slice, its fraction carried to the next.
  status_budget += std::chrono::duration<double>(kStatusSlice).count() / config.status_period_s() *
                   static_cast<double>(fleet.order().size());
  const auto count = std::min(fleet.order().size(), static_cast<std::size_t>(status_budget));
  status_budget -= static_cast<double>(count);
  for (const Publication& p : fleet.StatusRound(count)) Write(p, now);
}

// The figures of ServiceHealth that the ingest thread knows; those left 0 are the
// health thread's (PublishHealth).
HealthFigures ServiceNode::Impl::Figures() const {
  const auto in_use = fleet.library();  // the snapshot the monitors use
  const auto& snapshot = *in_use;
  return {config.service_id(), process_id, up_since_utc_s, 0, snapshot.version,
          static_cast<std::int32_t>(snapshot.models.size()), static_cast<std::int32_t>(snapshot.skipped.size()),
          static_cast<std::int32_t>(fleet.aircraft().size()), 0, fleet.samples_rejected(), errors, last_error,
          last_error_utc_s, fleet.new_aircraft_refused(), fleet.last_refused() ? fleet.last_refused()->aircraft : 0,
          RefusedUtc(fleet.last_refused(), Clock::now()), 0, config.health_period_s()};
}

void ServiceNode::Impl::PollLibrary() {
  auto changed = library.Poll();
  if (!changed.ok()) return Error(changed.status().WithContext("reloading the library (the previous one stays)"));
  if (!*changed) return;
  const auto snapshot = library.snapshot();
  const std::string& initial = fleet.config().monitor.initial_model;
  if (!snapshot->Find(initial)) {
    const auto* refused = snapshot->FindSkipped(initial);
    return Error(Status::FailedPrecondition("the reloaded library (version " + std::to_string(snapshot->version) +
                                            ") has no enabled " + initial + ", the initial model" +
                                            (refused ? " (" + refused->reason + ")" : "") +
                                            ": the service goes on with the previous one"));
  }
  fleet.SetLibrary(snapshot);
  LogLine("library reloaded: version " + std::to_string(snapshot->version) + ", " +
          std::to_string(snapshot->models.size()) + " models enabled, " + std::to_string(snapshot->skipped.size()) +
          " skipped");
  LogSkipped(*snapshot);
}

Result<std::unique_ptr<ServiceNode>> ServiceNode::Create(const ServiceConfig& config) {
  auto monitor = MonitorConfigFrom(config);
  if (!monitor.ok()) return monitor.status();
  auto library = library::LibraryReader::Open(config.library());
  if (!library.ok()) return library.status().WithContext("opening the library " + config.library());
  const auto& snapshot = *library->snapshot();
  LogSkipped(snapshot);
  if (const auto* refused = snapshot.FindSkipped(monitor->initial_model))
    return Status::FailedPrecondition("initial_model " + monitor->initial_model + " is refused by the library " +
                                      config.library() + ": " + refused->reason);
  if (!snapshot.Find(monitor->initial_model)) {
    std::string enabled;
    for (const auto& m : snapshot.models) enabled += (enabled.empty() ? "" : ", ") + m.stored.name();
    return Status::NotFound("initial_model " + monitor->initial_model + " is not an enabled model of the library " +
                            config.library() + " (enabled: " + (enabled.empty() ? "none" : enabled) + ")");
  }
  const DecisionMode mode = monitor->detector.mode;
  FleetConfig fleet{std::move(monitor).value(), config.max_aircraft(), config.max_aircraft_rate_hz(),
                    config.stale_after_s(), config.forget_after_s(), config.max_new_aircraft_rate_hz(),
                    config.forget_unproven_after_s()};
  auto impl = std::make_unique<Impl>(config, mode, std::move(library).value(), std::move(fleet));
  AUGUR_RETURN_IF_ERROR(impl->CreateEntities());
  impl->HandReport();  // the health thread may report before the first turn ends
  return std::unique_ptr<ServiceNode>(new ServiceNode(std::move(impl)));
}

ServiceNode::ServiceNode(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
ServiceNode::~ServiceNode() = default;

void ServiceNode::Stop() { dds_set_guardcondition(impl_->stop_guard, true); }

IngestReport ServiceNode::LastReport() const { return impl_->board.Latest(); }

void ServiceNode::PublishHealth(const IngestReport& report, MonotonicTime now) {
  auto& h = impl_->health;
  // The rate over the time since the previous health: 0 while ingest is stuck.
  if (h.published && now > *h.published)
    h.samples_per_s = static_cast<double>(report.samples_taken - h.samples_taken) /
                      std::chrono::duration<double>(now - *h.published).count();
  h.published = now;
  h.samples_taken = report.samples_taken;
  HealthFigures figures = report.figures;
  figures.reported_utc_s = WallSeconds();
  figures.ingest_samples_per_s = h.samples_per_s;
  figures.ingest_turn_age_s = std::max(0.0, std::chrono::duration<double>(now - report.turned_at).count());
  figures.errors += h.errors;
  if (h.last_error_utc_s > figures.last_error_utc_s) {
    figures.last_error = h.last_error;
    figures.last_error_utc_s = h.last_error_utc_s;
  }
  const augur_wire_ServiceHealth sample = HealthSample(figures);
  if (const dds_return_t rc = dds_write(impl_->health_writer, &sample); rc < 0) {
    ++h.errors;
    h.last_error = DdsError("writing ServiceHealth", rc).message();
    h.last_error_utc_s = figures.reported_utc_s;
    LogLine("error: " + h.last_error);
  }
}

void ServiceNode::Linger(MonotonicTime deadline) {
  for (dds_entity_t writer : {impl_->alarm_writer, impl_->hypotheses_writer, impl_->status_writer, impl_->health_writer})
    (void)dds_wait_for_acks(writer, std::max<dds_duration_t>(0, std::chrono::duration_cast<std::chrono::nanoseconds>(
                                                                    deadline - Clock::now()).count()));
}

std::string ServiceNode::Summary() const {
  const HealthFigures figures = LastReport().figures;
  char rate[32];
  std::snprintf(rate, sizeof rate, "%.0f", impl_->health.samples_per_s);
  return std::to_string(figures.aircraft) + " aircraft, " + rate + " samples/s, library version " +
         std::to_string(figures.library_version) + " (" + std::to_string(figures.models_enabled) + " models), " +
         std::to_string(figures.errors + impl_->health.errors) + " errors";
}

Status ServiceNode::Run() {
  Impl& s = *impl_;
  auto now = Clock::now();
  auto next_feed_check = now + kFeedCheckPeriod;
  auto next_status = now + kStatusSlice;
  auto next_poll = now + Seconds(s.config.library_poll_s());
  std::array<dds_attach_t, 3> triggered{};
  auto last_take = now;
  bool took = false;
  for (;;) {
    now = Clock::now();
    if (took && now < last_take + kMinTakeInterval) {
      std::this_thread::sleep_until(last_take + kMinTakeInterval);
      now = Clock::now();
    }
    const auto due = std::min({next_feed_check, next_status, next_poll});
    const dds_duration_t timeout = std::max<dds_duration_t>(
        0, std::chrono::duration_cast<std::chrono::nanoseconds>(due - now).count());
    const dds_return_t n = dds_waitset_wait(s.waitset, triggered.data(), triggered.size(), timeout);
    if (n < 0) return DdsError("waiting on the waitset", n);
    bool stop = false;
    if (dds_return_t rc = dds_read_guardcondition(s.stop_guard, &stop); rc < 0)
      return DdsError("reading the stop guard", rc);
    if (stop) break;
    last_take = Clock::now();
    took = s.TakeTelemetry() > 0;
    now = Clock::now();
    if (std::find(triggered.begin(), triggered.begin() + std::max(0, n), s.reader) != triggered.begin() + std::max(0, n)) {
      dds_requested_deadline_missed_status_t missed;
      dds_get_requested_deadline_missed_status(s.reader, &missed);  // resets the status
      next_feed_check = now;
    }
    if (now >= next_feed_check) {
      s.Publish(s.fleet.CheckFeeds(now));
      next_feed_check = now + kFeedCheckPeriod;
    }
    if (now >= next_status) {
      s.RepublishStatusSlice(now);
      next_status = now + kStatusSlice;
    }
    if (now >= next_poll) {
      s.PollLibrary();
      next_poll = now + Seconds(s.config.library_poll_s());
    }
    s.HandReport();
  }
  // Stopping: every aircraft's last word (the health thread publishes the last health).
  now = Clock::now();
  for (const Publication& p : s.fleet.AllStatuses()) s.Write(p, now);
  s.HandReport();
  return Status::Ok();
}

}  // namespace augur::service::node
