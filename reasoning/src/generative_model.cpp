#include "augur/reasoning/generative_model.h"

#include <algorithm>
#include <cmath>

namespace augur::reasoning {

Result<GenerativeModel> GenerativeModel::Create(SourceModel model, double sampling_interval_s,
                                                std::vector<VariableRecoding> recodings,
                                                const std::vector<Mask>& masks) {
  if (!std::isfinite(sampling_interval_s) || sampling_interval_s <= 0)
    return Status::InvalidArgument("the sampling interval must be a positive number of seconds");

  std::vector<std::optional<Recoding>> by_column(static_cast<std::size_t>(model.size()));
  for (auto& r : recodings) {
    auto column = model.column(r.variable);
    if (!column.ok()) return column.status().WithContext("recoding");
    if (by_column[*column]) return Status::InvalidArgument("variable '" + r.variable + "' has two recodings");
    if (r.recoding.levels() != model.variable(*column).levels)
      return Status::InvalidArgument("the recoding of '" + r.variable + "' has " + std::to_string(r.recoding.levels()) +
                                     " levels, the variable " + std::to_string(model.variable(*column).levels));
    by_column[*column] = std::move(r.recoding);
  }
  const auto outputs = model.output_columns();
  for (int column : outputs)
    if (!by_column[column])
      return Status::InvalidArgument("output '" + model.variable(column).name + "' has no recoding");

  if (masks.size() != outputs.size())
    return Status::InvalidArgument("got " + std::to_string(masks.size()) + " masks for " +
                                   std::to_string(outputs.size()) + " outputs");
  std::vector<Mask> validated;
  for (const auto& mask : masks) {
    // Revalidated against this model: a mask made for another source model may differ.
    AUGUR_ASSIGN_OR_RETURN(auto again, Mask::Create(model, mask.matrix()));
    validated.push_back(std::move(again));
  }
  std::sort(validated.begin(), validated.end(),
            [](const Mask& a, const Mask& b) { return a.output().column < b.output().column; });
  for (std::size_t k = 0; k < outputs.size(); ++k)
    if (validated[k].output().column != outputs[k])
      return Status::InvalidArgument("output '" + model.variable(outputs[k]).name +
                                     "' has no mask (or another output has two)");
  return GenerativeModel(std::move(model), sampling_interval_s, std::move(by_column), std::move(validated));
}

}  // namespace augur::reasoning
