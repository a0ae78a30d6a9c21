#include "service_node.h"

#include <dds/dds.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <optional>

#include "augur/dds_calls.h"
#include "augur/service/fleet.h"
#include "ingest.h"
#include "outbox.h"

namespace augur::service::node {
namespace {

using Clock = std::chrono::steady_clock;

// How often feeds are checked besides the reader's missed deadlines.
constexpr auto kFeedCheckPeriod = std::chrono::milliseconds(500);
// Every aircraft's status is republished once per status_period_s, a slice every
// kStatusSlice, so a large fleet's republishing never holds up an alarm in one burst.
constexpr auto kStatusSlice = std::chrono::milliseconds(100);

// Wall time of the last refused new aircraft, 0 when none.
double RefusedUtc(const std::optional<Fleet::Refusal>& refusal, Clock::time_point now) {
  return refusal ? WallSeconds() - std::chrono::duration<double>(now - refusal->when).count() : 0;
}

Clock::duration Seconds(double s) {
  return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s));
}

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
  ServiceErrors errors;  // the ingest thread's
  std::optional<Ingest> ingest;
  std::optional<Outbox> outbox;

  const std::int32_t process_id = static_cast<std::int32_t>(::getpid());
  double up_since_utc_s = WallSeconds();
  double status_budget = 0;  // statuses due but not yet republished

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
  HealthFigures Figures() const;
  void HandReport() { board.Hand({Figures(), ingest->samples_taken(), Clock::now()}); }
  void RepublishStatusSlice(Clock::time_point now);
  void PollLibrary();
};

Status ServiceNode::Impl::CreateEntities() {
  AUGUR_ASSIGN_OR_RETURN(
      auto p, DdsEntity(dds_create_participant(static_cast<dds_domainid_t>(config.domain()), nullptr, nullptr),
                        "creating the DDS participant on domain " + std::to_string(config.domain()) +
                            " (is CYCLONEDDS_URI a valid configuration?)"));
  participant = p;
  AUGUR_ASSIGN_OR_RETURN(auto in, Ingest::Create(participant, config, errors));
  ingest.emplace(std::move(in));
  AUGUR_ASSIGN_OR_RETURN(auto out, Outbox::Create(participant, config.service_id(), mode, errors));
  outbox.emplace(std::move(out));
  return Status::Ok();
}

void ServiceNode::Impl::RepublishStatusSlice(Clock::time_point now) {
  // The share of the fleet due in this slice, its fraction carried to the next.
  status_budget += std::chrono::duration<double>(kStatusSlice).count() / config.status_period_s() *
                   static_cast<double>(fleet.order().size());
  const auto count = std::min(fleet.order().size(), static_cast<std::size_t>(status_budget));
  status_budget -= static_cast<double>(count);
  for (const Publication& p : fleet.StatusRound(count)) outbox->Write(p, now);
}

// The figures of ServiceHealth that the ingest thread knows; those left 0 are the
// health thread's (PublishHealth).
HealthFigures ServiceNode::Impl::Figures() const {
  const auto in_use = fleet.library();  // the snapshot the monitors use
  const auto& snapshot = *in_use;
  return {config.service_id(),
          process_id,
          up_since_utc_s,
          0,
          snapshot.version,
          static_cast<std::int32_t>(snapshot.models.size()),
          static_cast<std::int32_t>(snapshot.skipped.size()),
          static_cast<std::int32_t>(fleet.aircraft().size()),
          0,
          fleet.samples_rejected(),
          errors.count(),
          errors.last(),
          errors.last_utc_s(),
          fleet.new_aircraft_refused(),
          fleet.last_refused() ? fleet.last_refused()->aircraft : 0,
          RefusedUtc(fleet.last_refused(), Clock::now()),
          0,
          config.health_period_s()};
}

void ServiceNode::Impl::PollLibrary() {
  auto changed = library.Poll();
  if (!changed.ok())
    return errors.Count(changed.status().WithContext("reloading the library (the previous one stays)"));
  if (!*changed) return;
  const auto snapshot = library.snapshot();
  const std::string& initial = fleet.config().monitor.initial_model;
  if (!snapshot->Find(initial)) {
    const auto* refused = snapshot->FindSkipped(initial);
    return errors.Count(Status::FailedPrecondition(
        "the reloaded library (version " + std::to_string(snapshot->version) + ") has no enabled " + initial +
        ", the initial model" + (refused ? " (" + refused->reason + ")" : "") +
        ": the service goes on with the previous one"));
  }
  fleet.SetLibrary(snapshot);
  LogLine("library reloaded: version " + std::to_string(snapshot->version) + ", " +
          std::to_string(snapshot->models.size()) + " models enabled, " + std::to_string(snapshot->skipped.size()) +
          " skipped");
  LogSkipped(*snapshot);
}

Result<std::unique_ptr<ServiceNode>> ServiceNode::Create(const ServiceConfig& config) {
  AUGUR_ASSIGN_OR_RETURN(auto monitor, MonitorConfigFrom(config));
  auto library = library::LibraryReader::Open(config.library());
  if (!library.ok()) return library.status().WithContext("opening the library " + config.library());
  const auto& snapshot = *library->snapshot();
  LogSkipped(snapshot);
  if (const auto* refused = snapshot.FindSkipped(monitor.initial_model))
    return Status::FailedPrecondition("initial_model " + monitor.initial_model + " is refused by the library " +
                                      config.library() + ": " + refused->reason);
  if (!snapshot.Find(monitor.initial_model)) {
    std::string enabled;
    for (const auto& m : snapshot.models) enabled += (enabled.empty() ? "" : ", ") + m.stored.name();
    return Status::NotFound("initial_model " + monitor.initial_model + " is not an enabled model of the library " +
                            config.library() + " (enabled: " + (enabled.empty() ? "none" : enabled) + ")");
  }
  const DecisionMode mode = monitor.detector.mode;
  FleetConfig fleet{std::move(monitor),
                    config.max_aircraft(),
                    config.max_aircraft_rate_hz(),
                    config.stale_after_s(),
                    config.forget_after_s(),
                    config.max_new_aircraft_rate_hz(),
                    config.forget_unproven_after_s()};
  auto impl = std::make_unique<Impl>(config, mode, std::move(library).value(), std::move(fleet));
  AUGUR_RETURN_IF_ERROR(impl->CreateEntities());
  impl->HandReport();  // the health thread may report before the first turn ends
  return std::unique_ptr<ServiceNode>(new ServiceNode(std::move(impl)));
}

ServiceNode::ServiceNode(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
ServiceNode::~ServiceNode() = default;

void ServiceNode::Stop() { impl_->ingest->Stop(); }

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
  if (const Status written = impl_->outbox->WriteHealth(figures); !written.ok()) {
    ++h.errors;
    h.last_error = written.message();
    h.last_error_utc_s = figures.reported_utc_s;
    LogLine("error: " + h.last_error);
  }
}

void ServiceNode::Linger(MonotonicTime deadline) { impl_->outbox->Linger(deadline); }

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
  for (;;) {
    AUGUR_ASSIGN_OR_RETURN(auto turned,
                           s.ingest->Turn(std::min({next_feed_check, next_status, next_poll}), s.fleet, *s.outbox));
    if (turned.stopped) break;
    now = Clock::now();
    if (turned.deadline_missed) next_feed_check = now;
    if (now >= next_feed_check) {
      s.outbox->Publish(s.fleet.CheckFeeds(now));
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
  for (const Publication& p : s.fleet.AllStatuses()) s.outbox->Write(p, now);
  s.HandReport();
  return Status::Ok();
}

}  // namespace augur::service::node
