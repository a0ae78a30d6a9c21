#include "augur/service/consultation.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "augur/reasoning/alarm_filter.h"
#include "augur/reasoning/forecaster.h"
#include "augur/reasoning/model_checks.h"
#include "augur/service/excitation.h"
#include "augur/service/grid_resampler.h"
#include "augur/service/model_reader.h"
#include "augur/service/transition_model.h"

namespace augur::service {
namespace {

std::string Percent(double share) {
  char buffer[16];
  std::snprintf(buffer, sizeof buffer, "%.1f %%", 100.0 * share);
  return buffer;
}

// The first `count` consecutive rows (no gap among them) of the samples at `interval_s`.
Result<std::vector<GridRow>> ConsecutiveRows(std::span<const TelemetrySample> samples, double interval_s,
                                             double max_gap_s, std::size_t count) {
  auto resampler = GridResampler::Create(interval_s, std::max(max_gap_s, interval_s));
  if (!resampler.ok()) return resampler.status();
  std::vector<GridRow> rows;
  for (const auto& sample : samples) {
    for (auto& row : resampler->Push(sample)) {
      if (row.after_gap) rows.clear();
      rows.push_back(std::move(row));
      if (rows.size() == count) return rows;
    }
  }
  return rows;
}

// The model's data model of the collected samples: its first consecutive rows at its
// own interval (at least `min_rows`, at most `max_rows`), deviations from their mean
// (thesis 5.7: the post-accident mean), recoded with its landmarks and saturation
// levels. With `scale_excitation` the outputs' deviations are first scaled to the
// model's training excitation. None, with the reason in `evidence`, when the samples
// do not give enough rows. `mean`, when given, receives the variables' mean.
struct RowRange {
  int min_rows, max_rows;
};
Result<std::optional<reasoning::QualitativeSeries>> DataModel(const library::LoadedModel& model,
                                                              std::span<const TelemetrySample> collected,
                                                              RowRange range, double max_gap_s, bool scale_excitation,
                                                              ModelEvidence& evidence,
                                                              std::vector<double>* mean_out = nullptr) {
  auto reader = ModelReader::Create(model);
  if (!reader.ok()) return reader.status();
  const double interval = model.model.sampling_interval_s();
  auto rows = ConsecutiveRows(collected, interval, max_gap_s, static_cast<std::size_t>(range.max_rows));
  if (!rows.ok()) return rows.status();
  if (rows->size() < static_cast<std::size_t>(range.min_rows)) {
    evidence.verdict = Verdict::kNotTried;
    char text[96];
    std::snprintf(text, sizeof text, "only %zu consecutive rows at %g s; it needs %d", rows->size(), interval,
                  range.min_rows);
    evidence.reasons.push_back(text);
    return std::optional<reasoning::QualitativeSeries>();
  }
  evidence.rows = static_cast<int>(rows->size());
  std::vector<std::vector<double>> values;
  for (const auto& row : *rows) values.push_back(reader->Values(row.sample));
  const std::vector<double> mean = reader->MeanOf(values);
  if (scale_excitation) {
    std::vector<TelemetrySample> samples;
    for (const auto& row : *rows) samples.push_back(row.sample);
    const ExcitationScale scale = MeasureExcitation(model.stored, samples);
    if (!scale.explanation.empty()) evidence.reasons.push_back(scale.explanation);
    evidence.excitation_factor = scale.factor;
    for (auto& row : values)
      for (std::size_t c = 0; c < row.size(); ++c)
        if (model.stored.variables(static_cast<int>(c)).role() == library::v1::ROLE_OUTPUT)
          row[c] = mean[c] + scale.factor * (row[c] - mean[c]);
  }
  if (mean_out) *mean_out = mean;
  auto series = reader->RecodeRows(values, mean);
  if (!series.ok()) return series.status();
  return std::optional<reasoning::QualitativeSeries>(std::move(series).value());
}

// Tries one model on the collected data with the thesis's rules.
Result<ModelEvidence> Try(const library::LoadedModel& model, std::span<const TelemetrySample> collected,
                          const ConsultationConfig& config) {
  ModelEvidence evidence{model.stored.name(), 0, Verdict::kRejected, {}, 0, 0, {}, {}};
  const int rows = config.past_rows + config.future_rows;
  auto series = DataModel(model, collected, {rows, rows}, config.max_gap_s, /*scale_excitation=*/false, evidence);
  if (!series.ok()) return series.status();
  if (!*series) return evidence;
  const auto& source = model.model.source_model();
  auto past = (*series)->Slice(0, config.past_rows);
  auto future = (*series)->Slice(config.past_rows, config.future_rows);
  if (!past.ok()) return past.status();
  if (!future.ok()) return future.status();
  std::vector<reasoning::Mask> masks(model.model.masks().begin(), model.model.masks().end());
  auto run = reasoning::Ennustus(source, *past, *future, std::move(masks), config.seed);
  if (!run.ok()) return run.status();
  auto alarms = reasoning::FilterAlarms(run->error, run->saturation);
  if (!alarms.ok()) return alarms.status();
  evidence.alarm_vector = reasoning::AlarmVector(*alarms);
  evidence.alarms = static_cast<int>(std::count(evidence.alarm_vector.begin(), evidence.alarm_vector.end(), 1));
  evidence.error_sum = run->error.cwiseAbs().sum();
  auto checks = reasoning::CheckOutputs(source, **series, run->guessed,
                                        {config.max_saturated_share, config.max_central_share});
  if (!checks.ok()) return checks.status();

  bool rejected = false;
  for (std::size_t i = 0; i < checks->size(); ++i) {
    const auto& check = (*checks)[i];
    const std::string name = source.variable(check.column).name;
    evidence.outputs.push_back({name, check.saturated_share, check.central_share, check.guessed_forecasts,
                                run->error.col(static_cast<Eigen::Index>(i)).cwiseAbs().sum()});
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
  if (rejected) {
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

// The mean surprise per row of the data under the masks' training behaviour, minus
// the same on the model's normal flight.
Result<double> ExcessSurprise(const library::LoadedModel& model, const reasoning::QualitativeSeries& series,
                              double floor) {
  const auto& source = model.model.source_model();
  auto past = reasoning::QualitativeSeries::Empty(source);
  std::vector<TransitionModel> masks;
  double baseline = 0;
  for (std::size_t i = 0; i < model.model.masks().size(); ++i) {
    auto t = TransitionModel::Create(model, i, past, 0.0, floor);
    if (!t.ok()) return t.status();
    baseline += t->normal_surprise_bits();
    masks.push_back(std::move(t).value());
  }
  double bits = 0;
  int judged = 0;
  std::vector<int> row(static_cast<std::size_t>(source.size()));
  for (int r = 0; r < series.rows(); ++r) {
    for (int c = 0; c < source.size(); ++c) row[static_cast<std::size_t>(c)] = series.at(r, c);
    if (past.rows() >= model.model.masks().front().depth()) {
      for (const auto& t : masks) {
        auto state = t.StateFor(past, row);
        if (!state.ok()) return state.status();
        bits -= std::log2(t.PriorProbability(*state, row[static_cast<std::size_t>(t.output_column())]));
      }
      ++judged;
    }
    AUGUR_RETURN_IF_ERROR(past.Append(row));
  }
  return (judged ? bits / judged : 0.0) - baseline;
}

// Σ_outputs KL(levels seen ‖ the normal flight's levels), bits, each bias-corrected for
// the rows seen; the shares of saturated and central levels go into `evidence`.
double LevelDivergence(const library::LoadedModel& model, const reasoning::QualitativeSeries& series,
                       ModelEvidence& evidence) {
  const auto& source = model.model.source_model();
  double divergence = 0;
  for (int column : source.output_columns()) {
    const auto& v = model.stored.variables(column);
    const int n = source.variable(column).levels;
    std::vector<double> seen(static_cast<std::size_t>(n) + 2, 0.0), normal(seen.size(), 1.0);  // +1 smoothing
    for (int r = 0; r < series.rows(); ++r) seen[series.at(r, column)] += 1;
    for (int level = 0; level < v.normal_level_counts_size(); ++level)
      normal[static_cast<std::size_t>(level)] += static_cast<double>(v.normal_level_counts(level));
    double seen_total = 0, normal_total = 0;
    int kinds = 0;
    for (std::size_t l = 0; l < seen.size(); ++l) seen_total += seen[l], normal_total += normal[l], kinds += seen[l] > 0;
    double kl = 0;
    for (std::size_t l = 0; l < seen.size(); ++l)
      if (seen[l] > 0) kl += seen[l] / seen_total * std::log2((seen[l] / seen_total) / (normal[l] / normal_total));
    divergence += std::max(0.0, kl - (kinds - 1) / (2.0 * seen_total * std::log(2.0)));
    evidence.outputs.push_back({source.variable(column).name, (seen[0] + seen.back()) / seen_total,
                                n % 2 ? std::optional<double>(seen[static_cast<std::size_t>((n + 1) / 2)] / seen_total)
                                      : std::nullopt,
                                0, 0});
  }
  return divergence;
}

// The outputs whose mean moved from the watched model's operating point by more than
// `max_shift` central-level widths (the span of the inner landmarks), as reasons.
std::vector<std::string> OperatingShifts(const library::LoadedModel& model, const std::vector<double>& before,
                                         const std::vector<double>& after, double factor, double max_shift) {
  std::vector<std::string> moved;
  for (int c = 0; c < model.stored.variables_size(); ++c) {
    const auto& v = model.stored.variables(c);
    if (v.role() != library::v1::ROLE_OUTPUT || v.preprocessing() != library::v1::PREPROCESSING_DEVIATION ||
        v.inner_landmarks_size() < 2 || static_cast<std::size_t>(c) >= before.size())
      continue;
    const double width = v.inner_landmarks(v.inner_landmarks_size() - 1) - v.inner_landmarks(0);
    const double shift = factor * (after[static_cast<std::size_t>(c)] - before[static_cast<std::size_t>(c)]) / width;
    if (std::abs(shift) > max_shift) {
      char text[160];
      std::snprintf(text, sizeof text, "its operating point moved: %s by %+.1f central-level widths since the alarm",
                    v.name().c_str(), shift);
      moved.push_back(text);
    }
  }
  return moved;
}

// Augur's score of one model on the collected data.
Result<ModelEvidence> Score(const library::LoadedModel& model, std::span<const TelemetrySample> collected,
                            const ConsultationConfig& config, const AugurScoringConfig& scoring,
                            const std::optional<OperatingPoint>& watched) {
  ModelEvidence evidence{model.stored.name(), 0, Verdict::kRejected, {}, 0, 0, {}, {}};
  std::vector<double> mean;
  auto data = DataModel(model, collected, {scoring.min_rows, config.past_rows + config.future_rows}, config.max_gap_s,
                        scoring.scale_excitation, evidence, &mean);
  if (!data.ok()) return data.status();
  if (!*data) return evidence;
  auto excess = ExcessSurprise(model, **data, scoring.floor);
  if (!excess.ok()) return excess.status();
  evidence.excess_surprise_bits = *excess;
  evidence.level_divergence_bits = LevelDivergence(model, **data, evidence);
  evidence.score_bits = evidence.excess_surprise_bits + scoring.level_weight * evidence.level_divergence_bits;
  char text[160];
  std::snprintf(text, sizeof text, "score %.2f bits/row over %d rows: surprise %+.2f over its normal flight, level divergence %.3f",
                evidence.score_bits, evidence.rows, evidence.excess_surprise_bits, evidence.level_divergence_bits);
  evidence.reasons.push_back(text);
  std::vector<std::string> moved;
  if (watched && watched->model == model.stored.name())
    moved = OperatingShifts(model, ModelReader::Create(model)->Values(watched->mean), mean, evidence.excitation_factor,
                            scoring.max_operating_shift);
  evidence.ruled_out = !moved.empty();
  evidence.verdict = evidence.score_bits <= scoring.accept_bits && !evidence.ruled_out ? Verdict::kAccepted : Verdict::kRejected;
  if (evidence.score_bits > scoring.accept_bits) {
    std::snprintf(text, sizeof text, "above the acceptance of %.2f bits/row", scoring.accept_bits);
    evidence.reasons.push_back(text);
  }
  for (auto& reason : moved) evidence.reasons.push_back(std::move(reason));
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

const char* VerdictName(Verdict verdict) {
  switch (verdict) {
    case Verdict::kAccepted: return "accepted";
    case Verdict::kPutAside: return "put aside";
    case Verdict::kRejected: return "rejected";
    default: return "not tried";
  }
}

double RequiredSpan_s(const library::LibrarySnapshot& library, const ConsultationConfig& config) {
  // rows - 1 intervals between the rows, and up to one more before the first grid
  // instant of the model's grid (anchored at t = 0) after the collection starts.
  double span = 0;
  for (const auto& model : library.models)
    span = std::max(span, model.model.sampling_interval_s() * (config.past_rows + config.future_rows));
  return span;
}

namespace {

// Judges every model of the priority list with `judge`, then ranks them with `before`.
template <class Judge, class Before>
Result<ConsultationResult> Consult(const library::LibrarySnapshot& library,
                                   const library::ConsultationContext& context, Judge judge, Before before) {
  const library::PriorityList priority = library::Prioritise(library.all, library.rules, context);
  ConsultationResult result;
  int position = 0;
  for (const auto& ranked : priority.order) {
    ++position;
    const auto loaded = std::find_if(library.models.begin(), library.models.end(),
                                     [&](const auto& m) { return m.stored.name() == ranked.name; });
    if (loaded == library.models.end()) {
      result.ranked.push_back({ranked.name, position, Verdict::kNotTried, {"it did not load"}, 0, 0, {}, {}});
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
  if (!(floor > 0 && floor < 1)) return Status::InvalidArgument("scoring.floor must be in (0, 1)");
  if (!(level_weight >= 0)) return Status::InvalidArgument("scoring.level_weight must not be negative");
  if (!std::isfinite(accept_bits)) return Status::InvalidArgument("scoring.accept_bits must be finite");
  if (!std::isfinite(early_accept_bits)) return Status::InvalidArgument("scoring.early_accept_bits must be finite");
  if (!(decisive_margin_bits >= 0)) return Status::InvalidArgument("scoring.decisive_margin_bits must not be negative");
  if (min_rows < 3) return Status::InvalidArgument("scoring.min_rows must be at least 3");
  if (!(max_operating_shift > 0)) return Status::InvalidArgument("scoring.max_operating_shift must be positive");
  if (!(stabilisation_s >= 0) || !std::isfinite(stabilisation_s))
    return Status::InvalidArgument("scoring.stabilisation_s must not be negative");
  if (!(consult_every_s > 0) || !std::isfinite(consult_every_s))
    return Status::InvalidArgument("scoring.consult_every_s must be positive");
  return Status::Ok();
}

double SpanForRows(const library::LibrarySnapshot& library, int rows) {
  double span = 0;
  for (const auto& model : library.models) span = std::max(span, model.model.sampling_interval_s() * rows);
  return span;
}

Result<ConsultationResult> ConsultAugur(std::span<const TelemetrySample> collected,
                                        const library::LibrarySnapshot& library,
                                        const library::ConsultationContext& context,
                                        const ConsultationConfig& config, const AugurScoringConfig& scoring,
                                        const std::optional<OperatingPoint>& watched) {
  AUGUR_RETURN_IF_ERROR(scoring.Validate());
  if (scoring.min_rows > config.past_rows + config.future_rows)
    return Status::InvalidArgument("scoring.min_rows must not exceed the consultation's past + future rows");
  auto result = Consult(
      library, context, [&](const library::LoadedModel& m) { return Score(m, collected, config, scoring, watched); },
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
    if (e.priority_position == 0) continue;  // excluded by a rule
    if (e.verdict == Verdict::kNotTried) all_tried = false;
    if (e.verdict == Verdict::kNotTried || e.rows < full_rows) result->complete = false;
  }
  if (ranked.empty() || ranked.front().verdict != Verdict::kAccepted || !all_tried) return result;
  // The lead over the best other model still in question.
  const auto runner_up = std::find_if(ranked.begin() + 1, ranked.end(), [](const ModelEvidence& e) {
    return e.verdict != Verdict::kNotTried && !e.ruled_out;
  });
  const double margin = runner_up != ranked.end() ? runner_up->score_bits - ranked.front().score_bits
                                                  : scoring.decisive_margin_bits;
  const bool early = margin >= scoring.decisive_margin_bits && ranked.front().score_bits <= scoring.early_accept_bits;
  if (early || result->complete) {
    result->recognised = ranked.front().model;
    result->confidence = 1.0 - std::exp(-std::max(0.0, margin));  // the lead, bits per row, mapped to 0..1
  }
  return result;
}

}  // namespace augur::service
