#include "augur/reasoning/quality.h"

#include <cmath>
#include <string>

namespace augur::reasoning {
namespace {

double NLog2N(double n) { return n > 0 ? n * std::log2(n) : 0.0; }

}  // namespace

double ComplexityWeight(QualityMeasure measure, const MaskShape& s) {
  const double table = static_cast<double>(s.n_var) * s.n_compl / s.candidate_rows;
  return measure == QualityMeasure::kFormula34 ? table * s.active_rows : table;
}

double NormalizedEntropyReduction(double h_m, int output_levels) {
  return 1.0 - h_m / std::log2(static_cast<double>(output_levels));
}

MaskQuality QualityOf(QualityMeasure measure, const MaskShape& shape, double h_m, int output_levels,
                      double observation_ratio) {
  MaskQuality out{};
  out.h_m = h_m;
  out.h_r = NormalizedEntropyReduction(h_m, output_levels);
  if (measure == QualityMeasure::kObservationRatio) {
    out.complexity_weight = observation_ratio > 0 ? 1.0 / observation_ratio : INFINITY;
    out.q = out.h_r * observation_ratio;
  } else {
    out.complexity_weight = ComplexityWeight(measure, shape);
    out.q = out.h_r / out.complexity_weight;
  }
  return out;
}

double MaskEntropy(const BehaviourTable& table) {
  if (table.windows() == 0) return 0.0;
  double sum = 0.0;
  for (std::size_t s = 0; s < table.input_states(); ++s) {
    const auto n_i = table.InputCount(static_cast<BehaviourTable::InputState>(s));
    if (n_i == 0) continue;
    sum += NLog2N(n_i);
    for (auto n_io : table.OutputCounts(static_cast<BehaviourTable::InputState>(s))) sum -= NLog2N(n_io);
  }
  return sum / static_cast<double>(table.windows());
}

double ObservationRatio(std::span<const std::uint32_t> input_state_counts, double legal_states) {
  if (legal_states <= 0) return 0.0;
  double weighted = 0.0;
  for (auto n : input_state_counts) weighted += n >= 5 ? 5.0 : static_cast<double>(n);
  return weighted / (5.0 * legal_states);
}

Result<MaskQuality> EvaluateMask(const Mask& mask, const QualitativeSeries& series, int candidate_rows,
                                 QualityMeasure measure) {
  if (candidate_rows < mask.rows())
    return Status::InvalidArgument("the candidate has " + std::to_string(candidate_rows) +
                                   " rows, fewer than the mask's " + std::to_string(mask.rows()));
  AUGUR_ASSIGN_OR_RETURN(auto table, BehaviourTable::Build(mask, series));
  if (table.windows() == 0)
    return Status::InvalidArgument("the series of " + std::to_string(series.rows()) +
                                   " rows is too short for a mask of depth " + std::to_string(mask.depth()));
  double legal = 1.0;
  for (const auto& cell : mask.inputs()) legal *= series.levels(cell.column);
  std::vector<std::uint32_t> input_counts;
  for (std::size_t s = 0; s < table.input_states(); ++s)
    input_counts.push_back(table.InputCount(static_cast<BehaviourTable::InputState>(s)));
  const MaskShape shape{series.columns(), mask.complexity(), mask.active_rows(), candidate_rows};
  return QualityOf(measure, shape, MaskEntropy(table), series.levels(mask.output().column),
                   ObservationRatio(input_counts, legal));
}

}  // namespace augur::reasoning
