// How one library model reads telemetry: each variable's channel, whether its mean is
// removed, and its recoding as the library says the monitor reads it (model_reading.h:
// saturation levels, the set points' reach).
//
// Thread safety: an immutable value.
#pragma once

#include <optional>
#include <span>
#include <vector>

#include "augur/library/snapshot.h"
#include "augur/reasoning/recoding.h"
#include "augur/service/telemetry.h"
#include "augur/status.h"

namespace augur::service {

class ModelReader {
 public:
  // Every variable must read a channel the telemetry carries.
  // The reader refers to `model`, which must outlive it (a monitor keeps alive the
  // library snapshot its watch reads): one copy per library, not per aircraft.
  static Result<ModelReader> Create(const library::LoadedModel& model);
  static Result<ModelReader> Create(const library::LoadedModel&& model) = delete;

  // The variables' raw values in one sample.
  std::vector<double> Values(const TelemetrySample& sample) const;
  // The same into `values` (one per variable), for a caller that reads row after row.
  void Values(const TelemetrySample& sample, std::span<double> values) const;
  // One level per variable, after removing `mean` (per variable; only those with
  // deviation preprocessing use it). A levels field must hold an integer 0..n+1.
  Result<std::vector<int>> Recode(const std::vector<double>& values, const std::vector<double>& mean) const;
  // The same into `levels` (one per value).
  Status Recode(std::span<const double> values, std::span<const double> mean, std::span<int> levels) const;
  // The rows recoded into a data model (one row per element of `rows`).
  Result<reasoning::QualitativeSeries> RecodeRows(const std::vector<std::vector<double>>& rows,
                                                  const std::vector<double>& mean) const;
  // The outputs recoded as deviations, scaled about their mean by `factor` (excitation.h).
  void ScaleOutputs(std::span<double> values, std::span<const double> mean, double factor) const;
  // The mean of each deviation variable over `rows` (0 for the others).
  std::vector<double> MeanOf(const std::vector<std::vector<double>>& rows) const;

  int variables() const { return static_cast<int>(channels_.size()); }
  const library::LoadedModel& model() const { return *model_; }

 private:
  ModelReader(const library::LoadedModel* model, std::vector<double TelemetrySample::*> channels,
              std::vector<std::optional<reasoning::Recoding>> recodings, std::vector<bool> deviation)
      : model_(model),
        channels_(std::move(channels)),
        recodings_(std::move(recodings)),
        deviation_(std::move(deviation)) {}

  const library::LoadedModel* model_;
  std::vector<double TelemetrySample::*> channels_;
  std::vector<std::optional<reasoning::Recoding>> recodings_;
  std::vector<bool> deviation_;
};

// Each output `model` recodes as a deviation from a Telemetry channel with a central
// level (n - 1 >= 2 inner landmarks; level n/2 + 1 lies between the middle two):
// visit(column, variable, channel, the central level's width), in column order.
template <class Visit>
void ForEachDeviationOutput(const library::LoadedModel& model, Visit visit) {
  for (int c = 0; c < model.stored.variables_size(); ++c) {
    const auto& v = model.stored.variables(c);
    const auto channel = FindChannel(v.telemetry_field());
    if (v.role() != library::v1::ROLE_OUTPUT || v.preprocessing() != library::v1::PREPROCESSING_DEVIATION ||
        v.inner_landmarks_size() < 2 || !channel)
      continue;
    const int middle = v.inner_landmarks_size() / 2;
    visit(c, v, *channel, v.inner_landmarks(middle) - v.inner_landmarks(middle - 1));
  }
}

}  // namespace augur::service
