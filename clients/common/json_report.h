// The console's picture as one JSON document, for `augur-console --once --json`:
//
//   {"aircraft": [{"id", "service_id", "gone", "freshness", "state", "state_since_s",
//                  "mode", "feed", "data_age_s", "current_model", "samples_seen",
//                  "rejected": {cause: samples}, "gaps", "last_sample_time_s",
//                  "alarm": {"state", "since_s", "raised_s", "mode", "watching_model",
//                            "saturation_alarm", "filter_average_levels",
//                            "surprise_cusum_bits", "recognised_model", "confidence",
//                            "outputs": [{"output", "measured_level", "saturation",
//                                         "forecast_error_levels", "guessed_forecast",
//                                         "surprise_bits"}]} | null,
//                  "hypotheses": {"consultation", "time_s", "mode", "complete",
//                                 "recognised", "recognised_model", "confidence",
//                                 "models_consulted",
//                                 "ranked": [{"model", "priority_position", "verdict",
//                                             "score_bits", "excess_surprise_bits",
//                                             "level_divergence_bits",
//                                             "excitation_factor", "alarms",
//                                             "error_sum_levels", "ruled_out", "rows",
//                                             "reasons": [...], "strategy"}]} | null}],
//    "services": [{"service_id", "gone", "process_id", "software_version",
//                  "up_since_utc_s", "reported_utc_s", "library_snapshot_version",
//                  "library_models_enabled", "library_models_skipped",
//                  "aircraft_monitored", "ingest_samples_per_s", "samples_rejected",
//                  "errors", "last_error", "last_error_utc_s", "new_aircraft_refused",
//                  "last_refused_aircraft_id", "last_refused_utc_s",
//                  "ingest_turn_age_s", "health_period_s", "freshness",
//                  "health_age_s"}],
//    "unreadable_samples": n}
//
// Aircraft in FleetView::Sorted() order, services by id. The fields of an aircraft
// without a status yet are null; the enums are the lowercase names of records.h;
// data_age_s is the age now (DataAge_s). `gone`: the service's writer of the status
// (of the health, for a service) is gone. A service's ingest_turn_age_s is as its last
// health said; health_age_s is the time since that health arrived; its freshness is
// live, stalled (ingest), stale (its health) or gone (ServiceFreshness).
//
// Thread safety: a pure function.
#pragma once

#include <string>

#include "fleet_view.h"

namespace augur::console {

std::string JsonReport(const FleetView& fleet, MonotonicTime now);

}  // namespace augur::console
