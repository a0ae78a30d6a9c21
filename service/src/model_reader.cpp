#include "augur/service/model_reader.h"

#include <cmath>
#include <string>

#include "augur/library/model_reading.h"

namespace augur::service {

namespace v1 = ::augur::library::v1;

Result<ModelReader> ModelReader::Create(const library::LoadedModel& model) {
  std::vector<double TelemetrySample::*> channels;
  std::vector<std::optional<reasoning::Recoding>> recodings;
  std::vector<bool> deviation;
  const auto& generative = model.model;
  for (int column = 0; column < generative.source_model().size(); ++column) {
    const auto& v = model.stored.variables(column);
    auto channel = FindChannel(v.telemetry_field());
    if (!channel)
      return Status::InvalidArgument("model '" + model.stored.name() + "': variable '" + v.name() + "' reads '" +
                                     v.telemetry_field() + "', which telemetry does not carry");
    channels.push_back(*channel);
    deviation.push_back(v.preprocessing() == v1::PREPROCESSING_DEVIATION);
    if (const auto& recoding = generative.recoding(column)) {
      AUGUR_ASSIGN_OR_RETURN(auto read, library::ReadingRecoding(v, *recoding));
      recodings.emplace_back(std::move(read));
    } else {
      recodings.emplace_back(std::nullopt);
    }
  }
  return ModelReader(&model, std::move(channels), std::move(recodings), std::move(deviation));
}

std::vector<double> ModelReader::Values(const TelemetrySample& sample) const {
  std::vector<double> values(channels_.size());
  Values(sample, values);
  return values;
}

void ModelReader::Values(const TelemetrySample& sample, std::span<double> values) const {
  for (std::size_t c = 0; c < channels_.size(); ++c) values[c] = sample.*channels_[c];
}

Result<std::vector<int>> ModelReader::Recode(const std::vector<double>& values, const std::vector<double>& mean) const {
  std::vector<int> levels(values.size());
  AUGUR_RETURN_IF_ERROR(Recode(values, mean, levels));
  return levels;
}

Status ModelReader::Recode(std::span<const double> values, std::span<const double> mean, std::span<int> levels) const {
  for (std::size_t c = 0; c < values.size(); ++c) {
    const double x = deviation_[c] ? values[c] - mean[c] : values[c];
    if (recodings_[c]) {
      AUGUR_ASSIGN_OR_RETURN(auto level, recodings_[c]->LevelOf(x));
      levels[c] = level;
      continue;
    }
    const int n = model_->model.source_model().variable(static_cast<int>(c)).levels;
    if (x != std::floor(x) || x < 0 || x > n + 1)
      return Status::InvalidArgument("'" + model_->stored.variables(static_cast<int>(c)).telemetry_field() +
                                     "' = " + std::to_string(x) + " is not a level 0.." + std::to_string(n + 1));
    levels[c] = static_cast<int>(x);
  }
  return Status::Ok();
}

Result<reasoning::QualitativeSeries> ModelReader::RecodeRows(const std::vector<std::vector<double>>& rows,
                                                             const std::vector<double>& mean) const {
  auto series = reasoning::QualitativeSeries::Empty(model_->model.source_model());
  for (const auto& row : rows) {
    AUGUR_ASSIGN_OR_RETURN(auto levels, Recode(row, mean));
    AUGUR_RETURN_IF_ERROR(series.Append(levels));
  }
  return series;
}

void ModelReader::ScaleOutputs(std::span<double> values, std::span<const double> mean, double factor) const {
  for (std::size_t c = 0; c < values.size(); ++c)
    if (deviation_[c] && model_->stored.variables(static_cast<int>(c)).role() == v1::ROLE_OUTPUT)
      values[c] = mean[c] + factor * (values[c] - mean[c]);
}

std::vector<double> ModelReader::MeanOf(const std::vector<std::vector<double>>& rows) const {
  std::vector<double> mean(channels_.size(), 0.0);
  if (rows.empty()) return mean;
  for (std::size_t c = 0; c < mean.size(); ++c) {
    if (!deviation_[c]) continue;
    double sum = 0;
    for (const auto& row : rows) sum += row[c];
    mean[c] = sum / static_cast<double>(rows.size());
  }
  return mean;
}

}  // namespace augur::service
