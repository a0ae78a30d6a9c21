#include "augur/service/watch_rows.h"

#include <algorithm>

namespace augur::service {

Result<WatchRows> WatchRows::Create(const library::LoadedModel& model, double max_gap_s,
                                    wire_names::DecisionMode mode) {
  const double interval = model.model.sampling_interval_s();
  const bool averages = mode != wire_names::DecisionMode::kThesis;
  AUGUR_ASSIGN_OR_RETURN(auto resampler,
                         GridResampler::Create(interval, std::max(max_gap_s, interval),
                                               averages ? RowValue::kIntervalMean : RowValue::kNearest));
  return WatchRows(model, std::move(resampler), averages);
}

std::vector<GridRow> WatchRows::Push(const TelemetrySample& sample) {
  if (averages_ && noise_.Observe(sample)) noisy_ = ReadsAsNoisy(*model_, noise_.levels());
  std::vector<GridRow> rows = resampler_.Push(sample);
  for (auto& row : rows) {
    if (!noisy_) row.sample = row.nearest;
    row.noisy = noisy_;
  }
  return rows;
}

}  // namespace augur::service
