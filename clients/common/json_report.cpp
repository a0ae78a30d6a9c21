#include "json_report.h"

#include "augur/json.h"

namespace augur::console {
namespace {

std::string_view Name(Freshness freshness) {
  switch (freshness) {
    case Freshness::kLive: return "live";
    case Freshness::kStale: return "stale";
    case Freshness::kLost: return "lost";
    case Freshness::kGone: return "gone";
    case Freshness::kUnknown: return "unknown";
  }
  return "unknown";
}

void WriteAlarm(json::Writer& w, const AlarmRecord& a) {
  w.BeginObject();
  w.Key("state").String(Name(a.state));
  w.Key("since_s").Number(a.since_s);
  w.Key("raised_s").Number(a.raised_s);
  w.Key("mode").String(Name(a.mode));
  w.Key("watching_model").String(a.watching_model);
  w.Key("saturation_alarm").Bool(a.saturation_alarm);
  w.Key("filter_average_levels").Number(a.filter_average_levels);
  w.Key("surprise_cusum_bits").Number(a.surprise_cusum_bits);
  w.Key("recognised_model").String(a.recognised_model);
  w.Key("confidence").Number(a.recognition_confidence);
  w.Key("outputs").BeginArray();
  for (const auto& o : a.outputs) {
    w.BeginObject();
    w.Key("output").String(o.output);
    w.Key("measured_level").Int(o.measured_level);
    w.Key("saturation").Int(o.saturation);
    w.Key("forecast_error_levels").Int(o.forecast_error_levels);
    w.Key("guessed_forecast").Bool(o.guessed_forecast);
    w.Key("surprise_bits").Number(o.surprise_bits);
    w.EndObject();
  }
  w.EndArray();
  w.EndObject();
}

void WriteHypotheses(json::Writer& w, const HypothesesRecord& h) {
  w.BeginObject();
  w.Key("consultation").Int(h.consultation);
  w.Key("time_s").Number(h.time_s);
  w.Key("mode").String(Name(h.mode));
  w.Key("complete").Bool(h.complete);
  w.Key("recognised").Bool(h.recognised);
  w.Key("recognised_model").String(h.recognised_model);
  w.Key("confidence").Number(h.confidence);
  w.Key("models_consulted").Int(h.models_consulted);
  w.Key("ranked").BeginArray();
  for (const auto& m : h.ranked) {
    w.BeginObject();
    w.Key("model").String(m.model);
    w.Key("priority_position").Int(m.priority_position);
    w.Key("verdict").String(Name(m.verdict));
    w.Key("score_bits").Number(m.score_bits);
    w.Key("excess_surprise_bits").Number(m.excess_surprise_bits);
    w.Key("level_divergence_bits").Number(m.level_divergence_bits);
    w.Key("excitation_factor").Number(m.excitation_factor);
    w.Key("alarms").Int(m.alarms);
    w.Key("error_sum_levels").Int(m.error_sum_levels);
    w.Key("ruled_out").Bool(m.ruled_out);
    w.Key("rows").Int(m.rows);
    w.Key("reasons").BeginArray();
    for (const auto& reason : m.reasons) w.String(reason);
    w.EndArray();
    w.Key("strategy").String(m.strategy);
    w.EndObject();
  }
  w.EndArray();
  w.EndObject();
}

void WriteAircraft(json::Writer& w, const AircraftView& a, MonotonicTime now) {
  w.BeginObject();
  w.Key("id").Int(a.id);
  const StatusRecord* s = a.status ? &*a.status : nullptr;
  const auto null_or = [&](auto write) {
    if (s)
      write();
    else
      w.Null();
  };
  w.Key("service_id");
  null_or([&] { w.Int(s->service_id); });
  w.Key("gone").Bool(a.status_gone);
  w.Key("freshness").String(Name(FreshnessOf(a)));
  w.Key("state");
  null_or([&] { w.String(Name(s->state)); });
  w.Key("state_since_s");
  null_or([&] { w.Number(s->state_since_s); });
  w.Key("mode");
  null_or([&] { w.String(Name(s->mode)); });
  w.Key("feed");
  null_or([&] { w.String(Name(s->feed)); });
  w.Key("data_age_s");
  null_or([&] { w.Number(*DataAge_s(a, now)); });
  w.Key("current_model");
  null_or([&] { w.String(s->current_model); });
  w.Key("samples_seen");
  null_or([&] { w.Int(s->samples_seen); });
  w.Key("rejected");
  null_or([&] {
    w.BeginObject();
    for (const auto& [cause, n] : s->rejected) w.Key(Name(cause)).Int(n);
    w.EndObject();
  });
  w.Key("gaps");
  null_or([&] { w.Int(s->gaps); });
  w.Key("last_sample_time_s");
  null_or([&] { w.Number(s->last_sample_time_s); });
  w.Key("alarm");
  if (a.alarm)
    WriteAlarm(w, *a.alarm);
  else
    w.Null();
  w.Key("hypotheses");
  if (a.hypotheses)
    WriteHypotheses(w, *a.hypotheses);
  else
    w.Null();
  w.EndObject();
}

std::string_view Name(ServiceFreshness freshness) {
  switch (freshness) {
    case ServiceFreshness::kLive: return "live";
    case ServiceFreshness::kStalled: return "stalled";
    case ServiceFreshness::kStale: return "stale";
    case ServiceFreshness::kGone: return "gone";
  }
  return "live";
}

void WriteService(json::Writer& w, const ServiceView& s, MonotonicTime now) {
  const HealthRecord& h = s.health;
  w.BeginObject();
  w.Key("service_id").Int(h.service_id);
  w.Key("gone").Bool(s.gone);
  w.Key("process_id").Int(h.process_id);
  w.Key("software_version").String(h.software_version);
  w.Key("up_since_utc_s").Number(h.up_since_utc_s);
  w.Key("reported_utc_s").Number(h.reported_utc_s);
  w.Key("library_snapshot_version").Int(h.library_snapshot_version);
  w.Key("library_models_enabled").Int(h.library_models_enabled);
  w.Key("library_models_skipped").Int(h.library_models_skipped);
  w.Key("aircraft_monitored").Int(h.aircraft_monitored);
  w.Key("ingest_samples_per_s").Number(h.ingest_samples_per_s);
  w.Key("samples_rejected").Int(h.samples_rejected);
  w.Key("errors").Int(h.errors);
  w.Key("last_error").String(h.last_error);
  w.Key("last_error_utc_s").Number(h.last_error_utc_s);
  w.Key("new_aircraft_refused").Int(h.new_aircraft_refused);
  w.Key("last_refused_aircraft_id").Int(h.last_refused_aircraft_id);
  w.Key("last_refused_utc_s").Number(h.last_refused_utc_s);
  w.Key("ingest_turn_age_s").Number(h.ingest_turn_age_s);
  w.Key("health_period_s").Number(h.health_period_s);
  w.Key("freshness").String(Name(FreshnessOf(s, now)));
  w.Key("health_age_s").Number(HealthAge_s(s, now));
  w.EndObject();
}

}  // namespace

std::string JsonReport(const FleetView& fleet, MonotonicTime now) {
  json::Writer w;
  w.BeginObject();
  w.Key("aircraft").BeginArray();
  for (const AircraftView* a : fleet.Sorted()) WriteAircraft(w, *a, now);
  w.EndArray();
  w.Key("services").BeginArray();
  for (const auto& [id, s] : fleet.services()) WriteService(w, s, now);
  w.EndArray();
  w.Key("unreadable_samples").Int(fleet.unreadable());
  w.EndObject();
  return w.str();
}

}  // namespace augur::console
