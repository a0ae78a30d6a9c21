#include "data_model.h"

#include <algorithm>
#include <cstdio>

#include "augur/service/excitation.h"
#include "augur/service/grid_resampler.h"
#include "augur/service/model_reader.h"

namespace augur::service {
namespace {

// The first `count` consecutive rows (no gap among them) of the samples at `interval_s`.
Result<std::vector<GridRow>> ConsecutiveRows(std::span<const TelemetrySample> samples, double interval_s,
                                             double max_gap_s, std::size_t count) {
  AUGUR_ASSIGN_OR_RETURN(auto resampler, GridResampler::Create(interval_s, std::max(max_gap_s, interval_s)));
  std::vector<GridRow> rows;
  for (const auto& sample : samples) {
    for (auto& row : resampler.Push(sample)) {
      if (row.after_gap) rows.clear();
      rows.push_back(std::move(row));
      if (rows.size() == count) return rows;
    }
  }
  return rows;
}

// Each row's measured channels as the mean of the samples within `span_s` / 2 of its
// instant (the collection is in time order). Offline, so centred: no lag.
void CentredMeans(std::span<const TelemetrySample> samples, double span_s, std::vector<GridRow>& rows) {
  for (auto& row : rows) {
    const auto first = std::lower_bound(samples.begin(), samples.end(), row.time_s - span_s / 2,
                                        [](const TelemetrySample& s, double t) { return s.time_s < t; });
    TelemetrySample sum;
    int count = 0;
    for (auto it = first; it != samples.end() && it->time_s <= row.time_s + span_s / 2; ++it, ++count)
      for (const auto& channel : MeasuredChannels()) sum.*channel.member += (*it).*channel.member;
    if (count > 0)
      for (const auto& channel : MeasuredChannels()) row.sample.*channel.member = sum.*channel.member / count;
  }
}

}  // namespace

Result<std::optional<reasoning::QualitativeSeries>> DataModel(const library::LoadedModel& model,
                                                              std::span<const TelemetrySample> collected,
                                                              RowRange range, double max_gap_s,
                                                              const NoiseLevels* noise, bool scale_excitation,
                                                              ModelEvidence& evidence, std::vector<double>* mean_out) {
  AUGUR_ASSIGN_OR_RETURN(auto reader, ModelReader::Create(model));
  const double interval = model.model.sampling_interval_s();
  AUGUR_ASSIGN_OR_RETURN(auto rows,
                         ConsecutiveRows(collected, interval, max_gap_s, static_cast<std::size_t>(range.max_rows)));
  if (noise && ReadsAsNoisy(model, *noise)) CentredMeans(collected, interval / 2, rows);
  if (rows.size() < static_cast<std::size_t>(range.min_rows)) {
    evidence.verdict = Verdict::kNotTried;
    char text[96];
    std::snprintf(text, sizeof text, "only %zu consecutive rows at %g s; it needs %d", rows.size(), interval,
                  range.min_rows);
    evidence.reasons.emplace_back(text);
    return std::optional<reasoning::QualitativeSeries>();
  }
  evidence.rows = static_cast<int>(rows.size());
  std::vector<std::vector<double>> values;
  for (const auto& row : rows) values.push_back(reader.Values(row.sample));
  const std::vector<double> mean = reader.MeanOf(values);
  if (scale_excitation) {
    std::vector<TelemetrySample> samples;
    for (const auto& row : rows) samples.push_back(row.sample);
    const ExcitationScale scale = MeasureExcitation(model.stored, samples);
    if (!scale.explanation.empty()) evidence.reasons.push_back(scale.explanation);
    evidence.excitation_factor = scale.factor;
    for (auto& row : values) reader.ScaleOutputs(row, mean, scale.factor);
  }
  if (mean_out) *mean_out = mean;
  AUGUR_ASSIGN_OR_RETURN(auto series, reader.RecodeRows(values, mean));
  return std::optional<reasoning::QualitativeSeries>(std::move(series));
}

}  // namespace augur::service
