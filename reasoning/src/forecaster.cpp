#include "augur/reasoning/forecaster.h"

#include <algorithm>
#include <string>

namespace augur::reasoning {

Forecaster::Forecaster(const SourceModel& model, std::vector<BehaviourTable> tables, QualitativeSeries past,
                       std::uint64_t seed)
    : tables_(std::move(tables)), past_(std::move(past)), random_state_(seed) {
  for (int c = 0; c < model.size(); ++c) is_output_.push_back(model.is_output(c));
  for (const auto& table : tables_) output_levels_.push_back(model.variable(table.mask().output().column).levels);
  scratch_row_.resize(static_cast<std::size_t>(model.size()));
}

Result<Forecaster> Forecaster::Create(const SourceModel& model, std::vector<Mask> masks, QualitativeSeries past,
                                      std::uint64_t seed) {
  if (past.columns() != model.size())
    return Status::InvalidArgument("the past has " + std::to_string(past.columns()) + " columns, the source model " +
                                   std::to_string(model.size()));
  for (int c = 0; c < model.size(); ++c)
    if (past.levels(c) != model.variable(c).levels)
      return Status::InvalidArgument("column '" + model.variable(c).name +
                                     "' has a different number of levels in the past");
  const auto outputs = model.output_columns();
  if (masks.size() != outputs.size())
    return Status::InvalidArgument("got " + std::to_string(masks.size()) + " masks for " +
                                   std::to_string(outputs.size()) + " outputs");
  std::sort(masks.begin(), masks.end(),
            [](const Mask& a, const Mask& b) { return a.output().column < b.output().column; });
  std::vector<BehaviourTable> tables;
  for (std::size_t k = 0; k < masks.size(); ++k) {
    if (masks[k].output().column != outputs[k])
      return Status::InvalidArgument("output '" + model.variable(outputs[k]).name +
                                     "' has no mask (or another output has two)");
    if (masks[k].columns() != model.size())
      return Status::InvalidArgument("mask has the wrong shape for the source model");
    if (past.rows() < masks[k].depth())
      return Status::FailedPrecondition("the past has " + std::to_string(past.rows()) + " rows; a mask of depth " +
                                        std::to_string(masks[k].depth()) + " needs more");
    AUGUR_ASSIGN_OR_RETURN(auto table, BehaviourTable::Build(masks[k], past));
    tables.push_back(std::move(table));
  }
  return Forecaster(model, std::move(tables), std::move(past), seed);
}

std::uint64_t Forecaster::NextRandom() {
  // SplitMix64, the same stream as the plant's (DESIGN §3), so guesses are reproducible.
  random_state_ += 0x9E3779B97F4A7C15ULL;
  std::uint64_t z = random_state_;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

Status Forecaster::CheckRow(std::span<const int> row, bool outputs_too) const {
  if (static_cast<int>(row.size()) != past_.columns())
    return Status::InvalidArgument("a row has " + std::to_string(row.size()) + " values, expected " +
                                   std::to_string(past_.columns()));
  for (int c = 0; c < past_.columns(); ++c) {
    if (is_output_[c] && !outputs_too) continue;
    if (row[c] < 0 || row[c] > past_.levels(c) + 1)
      return Status::InvalidArgument("level " + std::to_string(row[c]) + " in column " + std::to_string(c) +
                                     " is outside 0.." + std::to_string(past_.levels(c) + 1));
  }
  return Status::Ok();
}

Result<std::vector<OutputForecast>> Forecaster::Forecast(std::span<const int> row) {
  AUGUR_RETURN_IF_ERROR(CheckRow(row, /*outputs_too=*/false));
  std::vector<OutputForecast> out;
  out.reserve(tables_.size());
  for (std::size_t k = 0; k < tables_.size(); ++k) {
    const auto& table = tables_[k];
    const int column = table.mask().output().column;
    AUGUR_ASSIGN_OR_RETURN(auto state, table.InputStateFor(past_, row));
    const std::uint32_t seen = table.InputCount(state);
    if (seen == 0) {
      const int n = output_levels_[k];
      const double u = static_cast<double>(NextRandom() >> 11) * 0x1.0p-53;
      out.push_back({column, 1 + std::min(n - 1, static_cast<int>(u * n)), 1.0 / n, true});
      continue;
    }
    const auto counts = table.OutputCounts(state);
    // max_element returns the first maximum: ties go to the lowest level.
    const auto best = std::max_element(counts.begin(), counts.end());
    out.push_back({column, static_cast<int>(best - counts.begin()),
                   static_cast<double>(*best) / static_cast<double>(seen), false});
  }
  return out;
}

Status Forecaster::AppendRow(std::span<const int> row) {
  AUGUR_RETURN_IF_ERROR(past_.Append(row));
  for (auto& table : tables_) AUGUR_RETURN_IF_ERROR(table.Extend(past_));
  return Status::Ok();
}

Result<EnnustusStep> Forecaster::Ennustus(std::span<const int> measured_row) {
  AUGUR_RETURN_IF_ERROR(CheckRow(measured_row, /*outputs_too=*/true));
  AUGUR_ASSIGN_OR_RETURN(auto forecasts, Forecast(measured_row));
  EnnustusStep step{std::move(forecasts), {}, {}};
  step.error.reserve(step.forecasts.size());
  step.saturation.reserve(step.forecasts.size());
  for (std::size_t k = 0; k < step.forecasts.size(); ++k) {
    const int column = step.forecasts[k].column;
    const int measured = measured_row[column];
    step.error.push_back(step.forecasts[k].level - measured);
    step.saturation.push_back(measured == 0 ? -1 : measured == output_levels_[k] + 1 ? 1 : 0);
  }
  AUGUR_RETURN_IF_ERROR(AppendRow(measured_row));
  return step;
}

Result<std::vector<OutputForecast>> Forecaster::Frc(std::span<const int> input_row) {
  AUGUR_ASSIGN_OR_RETURN(auto forecasts, Forecast(input_row));
  std::copy(input_row.begin(), input_row.end(), scratch_row_.begin());
  for (const auto& f : forecasts) scratch_row_[f.column] = f.level;
  AUGUR_RETURN_IF_ERROR(AppendRow(scratch_row_));
  return forecasts;
}

namespace {

enum class Mode { kEnnustus, kFrc };

Result<ForecastRun> Run(Mode mode, const SourceModel& model, const QualitativeSeries& past,
                        const QualitativeSeries& future, std::vector<Mask> masks, std::uint64_t seed) {
  if (future.columns() != model.size())
    return Status::InvalidArgument("the future has " + std::to_string(future.columns()) +
                                   " columns, the source model " + std::to_string(model.size()));
  AUGUR_ASSIGN_OR_RETURN(auto forecaster, Forecaster::Create(model, std::move(masks), past, seed));
  const auto outputs = model.output_columns();
  const int n = future.rows(), m = static_cast<int>(outputs.size());
  ForecastRun run{Eigen::MatrixXi::Zero(n, m), Eigen::MatrixXd::Zero(n, m),
                  Eigen::Array<bool, Eigen::Dynamic, Eigen::Dynamic>::Constant(n, m, false),
                  Eigen::MatrixXi::Zero(n, m), Eigen::MatrixXi::Zero(n, m)};
  std::vector<int> row(static_cast<std::size_t>(model.size()));
  for (int i = 0; i < n; ++i) {
    for (int c = 0; c < model.size(); ++c) row[c] = future.at(i, c);
    std::vector<OutputForecast> forecasts;
    if (mode == Mode::kEnnustus) {
      auto step = forecaster.Ennustus(row);
      if (!step.ok()) return step.status().WithContext("future row " + std::to_string(i));
      for (int k = 0; k < m; ++k) {
        run.error(i, k) = step->error[k];
        run.saturation(i, k) = step->saturation[k];
      }
      forecasts = std::move(step->forecasts);
    } else {
      auto step = forecaster.Frc(row);
      if (!step.ok()) return step.status().WithContext("future row " + std::to_string(i));
      forecasts = std::move(*step);
    }
    for (int k = 0; k < m; ++k) {
      run.forecast(i, k) = forecasts[k].level;
      run.probability(i, k) = forecasts[k].probability;
      run.guessed(i, k) = forecasts[k].guessed;
    }
  }
  return run;
}

}  // namespace

Result<ForecastRun> Ennustus(const SourceModel& model, const QualitativeSeries& past, const QualitativeSeries& future,
                             std::vector<Mask> masks, std::uint64_t seed) {
  return Run(Mode::kEnnustus, model, past, future, std::move(masks), seed);
}

Result<ForecastRun> Frc(const SourceModel& model, const QualitativeSeries& past, const QualitativeSeries& future,
                        std::vector<Mask> masks, std::uint64_t seed) {
  return Run(Mode::kFrc, model, past, future, std::move(masks), seed);
}

}  // namespace augur::reasoning
