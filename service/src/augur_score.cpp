#include "augur_score.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "augur/service/model_reader.h"
#include "augur/service/transition_model.h"
#include "data_model.h"

namespace augur::service {
namespace {

// The mean surprise per row of the data under the masks' training behaviour, minus
// the same on the model's normal flight; none when no row has the depth every mask reads.
Result<std::optional<double>> ExcessSurprise(const library::LoadedModel& model,
                                             const reasoning::QualitativeSeries& series, double floor) {
  const auto& source = model.model.source_model();
  AUGUR_ASSIGN_OR_RETURN(auto masks,
                         TransitionModel::CreateAll(model, reasoning::QualitativeSeries::Empty(source), 0.0, floor));
  double baseline = 0;
  int depth = 0;
  for (const auto& t : masks) {
    baseline += t.normal_surprise_bits();
    depth = std::max(depth, t.depth());
  }
  double bits = 0;
  int judged = 0;
  AUGUR_RETURN_IF_ERROR(
      WalkRows(source, series, depth, [&](int, const reasoning::QualitativeSeries& past, std::span<const int> row) {
        for (const auto& t : masks) {
          AUGUR_ASSIGN_OR_RETURN(auto state, t.StateFor(past, row));
          bits -= std::log2(t.PriorProbability(state, row[static_cast<std::size_t>(t.output_column())]));
        }
        ++judged;
        return Status::Ok();
      }));
  if (judged == 0) return std::optional<double>();
  return std::optional<double>(bits / judged - baseline);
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
    for (std::size_t l = 0; l < seen.size(); ++l)
      seen_total += seen[l], normal_total += normal[l], kinds += seen[l] > 0;
    double kl = 0;
    for (std::size_t l = 0; l < seen.size(); ++l)
      if (seen[l] > 0) kl += seen[l] / seen_total * std::log2((seen[l] / seen_total) / (normal[l] / normal_total));
    divergence += std::max(0.0, kl - (kinds - 1) / (2.0 * seen_total * std::log(2.0)));
    evidence.outputs.push_back(
        {source.variable(column).name, (seen[0] + seen.back()) / seen_total,
         n % 2 ? std::optional<double>(seen[static_cast<std::size_t>((n + 1) / 2)] / seen_total) : std::nullopt, 0, 0});
  }
  return divergence;
}

// The outputs whose mean moved from the watched model's operating point by more than
// `max_shift` central-level widths (an output without a central level is not checked),
// as reasons; `largest` receives the largest move.
std::vector<std::string> OperatingShifts(const library::LoadedModel& model, const TelemetrySample& before,
                                         const std::vector<double>& after, double factor, double max_shift,
                                         double& largest) {
  std::vector<std::string> moved;
  ForEachDeviationOutput(model, [&](int c, const library::v1::Variable& v, Channel channel, double width) {
    const double shift = factor * (after[static_cast<std::size_t>(c)] - before.*channel) / width;
    largest = std::max(largest, std::abs(shift));
    if (std::abs(shift) > max_shift) {
      char text[160];
      std::snprintf(text, sizeof text, "its operating point moved: %s by %+.1f central-level widths since the alarm",
                    v.name().c_str(), shift);
      moved.emplace_back(text);
    }
  });
  return moved;
}

// The outputs whose mean since the alarm is not where `model`'s condition puts the
// aircraft: the watched operating point moved by the difference of the two models'
// normal flights, within `max_mismatch` of `model`'s central-level widths; as reasons.
std::vector<std::string> MisplacedOutputs(const library::LoadedModel& model, const OperatingPoint& watched,
                                          const std::vector<double>& after, double max_mismatch) {
  std::vector<std::string> misplaced;
  ForEachDeviationOutput(model, [&](int c, const library::v1::Variable& v, Channel channel, double width) {
    const auto learned = std::find_if(watched.learned_means.begin(), watched.learned_means.end(),
                                      [&](const auto& m) { return m.first == channel; });
    if (!v.has_normal_mean() || learned == watched.learned_means.end()) return;
    const double expected = watched.mean.*channel + (v.normal_mean() - learned->second);
    const double mismatch = (after[static_cast<std::size_t>(c)] - expected) / width;
    if (std::abs(mismatch) > max_mismatch) {
      char text[200];
      std::snprintf(text, sizeof text,
                    "the aircraft is not where this condition puts it: %s %+.1f central-level widths from it",
                    v.name().c_str(), mismatch);
      misplaced.emplace_back(text);
    }
  });
  return misplaced;
}

}  // namespace

// Augur's score of one model on the collected data.
Result<ModelEvidence> ScoreModel(const library::LoadedModel& model, std::span<const TelemetrySample> collected,
                                 const ConsultationConfig& config, const AugurScoringConfig& scoring,
                                 const std::optional<OperatingPoint>& watched, const NoiseLevels& noise) {
  ModelEvidence evidence{model.stored.name(), 0, Verdict::kRejected, {}, 0, 0, {}, {}};
  std::vector<double> mean;
  AUGUR_ASSIGN_OR_RETURN(auto data,
                         DataModel(model, collected, {scoring.min_rows, config.past_rows + config.future_rows},
                                   config.max_gap_s, &noise, scoring.scale_excitation, evidence, &mean));
  if (!data) return evidence;
  // A library learned before schema 3 lacks the figures the score is built on.
  const bool has_normal_counts = std::all_of(model.stored.masks().begin(), model.stored.masks().end(),
                                             [](const auto& m) { return m.normal_counts_size() > 0; });
  const bool has_level_counts = std::all_of(model.stored.variables().begin(), model.stored.variables().end(),
                                            [](const auto& v) { return v.normal_level_counts_size() > 0; });
  if (!has_normal_counts || !has_level_counts || model.stored.excitation().empty())
    evidence.reasons.emplace_back(
        "learned without its normal flight's behaviour or level counts or its excitation: "
        "the score is rougher; relearn the model (augur-library learn or bootstrap)");
  AUGUR_ASSIGN_OR_RETURN(auto excess, ExcessSurprise(model, *data, scoring.floor));
  if (!excess) {
    evidence.verdict = Verdict::kNotTried;
    evidence.reasons.emplace_back("no row has the past its masks read");
    return evidence;
  }
  evidence.excess_surprise_bits = *excess;
  evidence.level_divergence_bits = LevelDivergence(model, *data, evidence);
  const bool watching = watched && watched->model == model.stored.name();
  evidence.score_bits =
      evidence.excess_surprise_bits +
      (watching ? scoring.watched_level_weight : scoring.level_weight) * evidence.level_divergence_bits;
  char text[160];
  std::snprintf(text, sizeof text,
                "score %.2f bits/row over %d rows: surprise %+.2f over its normal flight, level divergence %.3f",
                evidence.score_bits, evidence.rows, evidence.excess_surprise_bits, evidence.level_divergence_bits);
  evidence.reasons.emplace_back(text);
  std::vector<std::string> moved;
  if (watched && watched->model == model.stored.name())
    moved = OperatingShifts(model, watched->mean, mean, evidence.excitation_factor, scoring.max_operating_shift,
                            evidence.operating_shift);
  else if (watched)
    moved = MisplacedOutputs(model, *watched, mean, scoring.max_operating_mismatch);
  evidence.ruled_out = !moved.empty();
  evidence.verdict =
      evidence.score_bits <= scoring.accept_bits && !evidence.ruled_out ? Verdict::kAccepted : Verdict::kRejected;
  if (evidence.score_bits > scoring.accept_bits) {
    std::snprintf(text, sizeof text, "above the acceptance of %.2f bits/row", scoring.accept_bits);
    evidence.reasons.emplace_back(text);
  }
  for (auto& reason : moved) evidence.reasons.emplace_back(std::move(reason));
  return evidence;
}

}  // namespace augur::service
