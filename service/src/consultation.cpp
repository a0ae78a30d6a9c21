#include "augur/service/consultation.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "augur/reasoning/alarm_filter.h"
#include "augur/reasoning/forecaster.h"
#include "augur/reasoning/model_checks.h"
#include "augur/service/monitor_settings.h"
#include "augur_score.h"
#include "data_model.h"

namespace augur::service {
namespace {

std::string Percent(double share) {
  char buffer[16];
  std::snprintf(buffer, sizeof buffer, "%.1f %%", 100.0 * share);
  return buffer;
}

// Tries one model on the collected data with the thesis's rules.
Result<ModelEvidence> Try(const library::LoadedModel& model, std::span<const TelemetrySample> collected,
                          const ConsultationConfig& config) {
  ModelEvidence evidence{model.stored.name(), 0, Verdict::kRejected, {}, 0, 0, {}, {}};
  const int rows = config.past_rows + config.future_rows;
  AUGUR_ASSIGN_OR_RETURN(auto series, DataModel(model, collected, {rows, rows}, config.max_gap_s, /*noise=*/nullptr,
                                                /*scale_excitation=*/false, evidence));
  if (!series) return evidence;
  const auto& source = model.model.source_model();
  auto past = series->Slice(0, config.past_rows);
  auto future = series->Slice(config.past_rows, config.future_rows);
  if (!past.ok()) return past.status();
  if (!future.ok()) return future.status();
  std::vector<reasoning::Mask> masks(model.model.masks().begin(), model.model.masks().end());
  AUGUR_ASSIGN_OR_RETURN(auto run, reasoning::Ennustus(source, *past, *future, std::move(masks), config.seed));
  AUGUR_ASSIGN_OR_RETURN(auto alarms, reasoning::FilterAlarms(run.error, run.saturation));
  evidence.alarm_vector = reasoning::AlarmVector(alarms);
  evidence.alarms = static_cast<int>(std::count(evidence.alarm_vector.begin(), evidence.alarm_vector.end(), 1));
  evidence.error_sum = run.error.cwiseAbs().sum();
  AUGUR_ASSIGN_OR_RETURN(auto checks, reasoning::CheckOutputs(source, *series, run.guessed,
                                                              {config.max_saturated_share, config.max_central_share}));

  bool rejected = false;
  for (std::size_t i = 0; i < checks.size(); ++i) {
    const auto& check = checks[i];
    const std::string name = source.variable(check.column).name;
    evidence.outputs.push_back({name, check.saturated_share, check.central_share, check.guessed_forecasts,
                                run.error.col(static_cast<Eigen::Index>(i)).cwiseAbs().sum()});
    if (check.saturated) {
      rejected = true;
      evidence.reasons.push_back(name + " saturates in " + Percent(check.saturated_share) + " of the rows");
    }
    if (check.non_varying) {
      rejected = true;
      evidence.reasons.push_back(name + " is overdimensioned: " + Percent(check.central_share.value_or(0)) +
                                 " of the rows in the central level");
    }
  }
  const std::string alarm_text = "the alarm fires on " + std::to_string(evidence.alarms) + " of " +
                                 std::to_string(config.future_rows) + " forecasts";
  if (rejected) {  // NOLINT(bugprone-branch-clone): rejected whatever its alarms, as the last branch says
    evidence.verdict = Verdict::kRejected;
  } else if (evidence.alarms <= config.max_alarms_accepted) {
    evidence.verdict = Verdict::kAccepted;
  } else if (evidence.alarms <= config.max_alarms_put_aside) {
    evidence.verdict = Verdict::kPutAside;
  } else {
    evidence.verdict = Verdict::kRejected;
  }
  evidence.reasons.push_back(alarm_text);
  return evidence;
}

int VerdictRank(Verdict v) {
  switch (v) {
    case Verdict::kAccepted: return 0;
    case Verdict::kPutAside: return 1;
    case Verdict::kRejected: return 2;
    default: return 3;
  }
}

}  // namespace

const char* VerdictName(Verdict verdict) { return wire_names::Words(verdict).data(); }

double RequiredSpan_s(const library::LibrarySnapshot& library, const ConsultationConfig& config) {
  return SpanForRows(library, config.past_rows + config.future_rows);
}

namespace {

// Judges every model of the priority list with `judge`, then ranks them with `before`.
template <class Judge, class Before>
Result<ConsultationResult> Consult(const library::LibrarySnapshot& library, const library::ConsultationContext& context,
                                   Judge judge, Before before) {
  const library::PriorityList priority = library::Prioritise(library.all, library.rules, context);
  ConsultationResult result;
  int position = 0;
  for (const auto& ranked : priority.order) {
    ++position;
    const library::LoadedModel* loaded = library.Find(ranked.name);
    if (!loaded) {
      result.ranked.push_back({ranked.name, position, Verdict::kNotTried, {"it did not load"}, 0, 0, {}, {}});
      result.ranked.back().ruled_out = true;
      continue;
    }
    Result<ModelEvidence> evidence = judge(*loaded);
    if (!evidence.ok()) return evidence.status().WithContext("model '" + ranked.name + "'");
    evidence->priority_position = position;
    result.ranked.push_back(std::move(evidence).value());
  }
  for (const auto& excluded : priority.excluded)
    result.ranked.push_back({excluded.name, 0, Verdict::kNotTried, excluded.reasons, 0, 0, {}, {}});
  std::stable_sort(result.ranked.begin(), result.ranked.end(), before);
  return result;
}

}  // namespace

Result<ConsultationResult> ConsultThesis(std::span<const TelemetrySample> collected,
                                         const library::LibrarySnapshot& library,
                                         const library::ConsultationContext& context,
                                         const ConsultationConfig& config) {
  if (config.past_rows < 3 || config.future_rows < 1)
    return Status::InvalidArgument("a consultation needs at least 3 past rows and 1 future row");
  auto result = Consult(
      library, context, [&](const library::LoadedModel& m) { return Try(m, collected, config); },
      [](const ModelEvidence& a, const ModelEvidence& b) {
        if (VerdictRank(a.verdict) != VerdictRank(b.verdict)) return VerdictRank(a.verdict) < VerdictRank(b.verdict);
        if (a.alarms != b.alarms) return a.alarms < b.alarms;
        return a.error_sum < b.error_sum;
      });
  if (!result.ok()) return result;
  const auto accepted = std::count_if(result->ranked.begin(), result->ranked.end(),
                                      [](const auto& e) { return e.verdict == Verdict::kAccepted; });
  if (accepted > 0) {
    const ModelEvidence& best = result->ranked.front();
    result->recognised = best.model;
    // The share of clean forecasts, halved when another model was accepted as well.
    result->confidence = (1.0 - static_cast<double>(best.alarms) / config.future_rows) * (accepted > 1 ? 0.5 : 1.0);
  }
  return result;
}

Status AugurScoringConfig::Validate() const {
  MonitorConfig config;  // the knobs are the monitor's; this checks those of its scoring
  config.scoring = *this;
  return CheckMonitorKnobs(config, "scoring.");
}

double SpanForRows(const library::LibrarySnapshot& library, int rows) {
  // rows - 1 intervals between the rows, and up to one more before the first grid
  // instant of the model's grid (anchored at t = 0) after the collection starts.
  double span = 0;
  for (const auto& model : library.models) span = std::max(span, model.model.sampling_interval_s() * rows);
  return span;
}

std::vector<std::pair<double TelemetrySample::*, double>> LearnedMeans(const library::LoadedModel& model) {
  std::vector<std::pair<double TelemetrySample::*, double>> means;
  for (const auto& v : model.stored.variables())
    if (const auto channel = FindChannel(v.telemetry_field()); channel && v.has_normal_mean())
      means.emplace_back(*channel, v.normal_mean());
  return means;
}

Result<ConsultationResult> ConsultAugur(std::span<const TelemetrySample> collected,
                                        const library::LibrarySnapshot& library,
                                        const library::ConsultationContext& context, const ConsultationConfig& config,
                                        const AugurScoringConfig& scoring,
                                        const std::optional<OperatingPoint>& watched) {
  AUGUR_RETURN_IF_ERROR(scoring.Validate());
  if (scoring.min_rows > config.past_rows + config.future_rows)
    return Status::InvalidArgument("scoring.min_rows must not exceed the consultation's past + future rows");
  const NoiseLevels noise = NoiseOf(collected, NoiseChannels(library.models));
  auto result = Consult(
      library, context,
      [&](const library::LoadedModel& m) { return ScoreModel(m, collected, config, scoring, watched, noise); },
      [](const ModelEvidence& a, const ModelEvidence& b) {
        const bool ta = a.verdict != Verdict::kNotTried, tb = b.verdict != Verdict::kNotTried;
        if (ta != tb) return ta;
        const bool aa = a.verdict == Verdict::kAccepted, ab = b.verdict == Verdict::kAccepted;
        if (aa != ab) return aa;
        return a.score_bits < b.score_bits;
      });
  if (!result.ok()) return result;
  auto& ranked = result->ranked;
  const int full_rows = config.past_rows + config.future_rows;
  bool all_tried = true;
  result->complete = true;
  for (const auto& e : ranked) {
    const bool did_not_load = e.verdict == Verdict::kNotTried && e.ruled_out;
    if (e.priority_position == 0 || did_not_load) continue;  // excluded by a rule, or it cannot be tried
    if (e.verdict == Verdict::kNotTried) all_tried = false;
    if (e.verdict == Verdict::kNotTried || e.rows < full_rows) result->complete = false;
  }
  if (!all_tried || ranked.empty()) return result;
  const auto in_question = [](const ModelEvidence& e) { return e.verdict != Verdict::kNotTried && !e.ruled_out; };
  // The watched model, ruled out for its moved operating point (the alarm stands), and
  // whether it moved beyond doubt: further than any other model may be from the data.
  const auto own = std::find_if(ranked.begin(), ranked.end(), [&](const ModelEvidence& e) {
    return watched && e.model == watched->model && e.ruled_out && e.verdict != Verdict::kNotTried;
  });
  const bool moved_far = own != ranked.end() && own->operating_shift > scoring.max_operating_mismatch;
  const auto best = std::find_if(ranked.begin(), ranked.end(), in_question);
  if (own != ranked.end() && !result->complete) {
    char text[200] = "";
    if (best == ranked.end() && moved_far)
      std::snprintf(text, sizeof text,
                    "%s's operating point moved, and the aircraft is not where any other model of the library puts "
                    "it: a change outside the library",
                    own->model.c_str());
    else if (best != ranked.end() && best->score_bits - own->score_bits >= scoring.outside_lead_bits)
      std::snprintf(text, sizeof text,
                    "%s explains the data best (%.2f bits/row, %.2f ahead of every other model) but its operating "
                    "point moved: a change outside the library",
                    own->model.c_str(), own->score_bits, best->score_bits - own->score_bits);
    if (*text) {
      result->unrecognised_because = text;
      result->complete = true;  // final: the data already say no model of the library explains them
      return result;
    }
  }
  if (ranked.front().verdict != Verdict::kAccepted) return result;
  // The lead over the best other model still in question.
  const auto runner_up = std::find_if(ranked.begin() + 1, ranked.end(), in_question);
  const double margin = runner_up != ranked.end() ? runner_up->score_bits - ranked.front().score_bits
                                                  : std::numeric_limits<double>::infinity();  // no competitor
  // The lead over every other model tried, the ruled-out one too.
  const auto second = std::find_if(ranked.begin() + 1, ranked.end(),
                                   [](const ModelEvidence& e) { return e.verdict != Verdict::kNotTried; });
  const double lead =
      second != ranked.end() ? second->score_bits - ranked.front().score_bits : std::numeric_limits<double>::infinity();
  const bool early =
      (margin >= scoring.decisive_margin_bits && ranked.front().score_bits <= scoring.early_accept_bits) ||
      lead >= scoring.clear_lead_bits ||         // accepted, and far ahead of every other explanation
      (runner_up == ranked.end() && moved_far);  // the only condition that puts the aircraft where it flies
  if (early || result->complete) {
    result->recognised = ranked.front().model;
    result->confidence = 1.0 - std::exp(-std::max(0.0, margin));  // the lead, bits per row, mapped to 0..1
  }
  return result;
}

}  // namespace augur::service
