#include "augur/reasoning/model_checks.h"

#include <string>

namespace augur::reasoning {

Result<std::vector<OutputCheck>> CheckOutputs(const SourceModel& model, const QualitativeSeries& recoded,
                                              const Eigen::Array<bool, Eigen::Dynamic, Eigen::Dynamic>& guessed,
                                              const ModelCheckLimits& limits) {
  if (recoded.columns() != model.size())
    return Status::InvalidArgument("the recoded data have " + std::to_string(recoded.columns()) +
                                   " columns, the source model " + std::to_string(model.size()));
  if (recoded.rows() == 0) return Status::InvalidArgument("model checks on an empty series");
  const auto outputs = model.output_columns();
  if (guessed.size() != 0 && guessed.cols() != static_cast<Eigen::Index>(outputs.size()))
    return Status::InvalidArgument("the guessed flags have " + std::to_string(guessed.cols()) + " columns for " +
                                   std::to_string(outputs.size()) + " outputs");
  std::vector<OutputCheck> out;
  for (std::size_t k = 0; k < outputs.size(); ++k) {
    const int column = outputs[k];
    const int n = recoded.levels(column);
    int saturated = 0, central = 0;
    for (Level level : recoded.column(column)) {
      saturated += (level == 0 || level == n + 1) ? 1 : 0;
      central += (n % 2 == 1 && level == (n + 1) / 2) ? 1 : 0;
    }
    const double rows = recoded.rows();
    OutputCheck check{column, saturated / rows, std::nullopt, 0, false, false};
    if (n % 2 == 1) check.central_share = central / rows;
    if (guessed.size() != 0)
      check.guessed_forecasts = static_cast<int>(guessed.col(static_cast<Eigen::Index>(k)).count());
    check.saturated = check.saturated_share > limits.max_saturated_share;
    check.non_varying = check.central_share && *check.central_share > limits.max_central_share;
    out.push_back(check);
  }
  return out;
}

}  // namespace augur::reasoning
