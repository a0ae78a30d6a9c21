#include "augur/service/excitation.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace augur::service {

ExcitationScale MeasureExcitation(const library::v1::Model& model, std::span<const TelemetrySample> samples) {
  ExcitationScale scale;
  if (model.excitation().empty() || samples.size() < 2) return scale;
  double log_sum = 0;
  int channels = 0;
  std::string unknown;
  for (const auto& e : model.excitation()) {
    const auto channel = FindChannel(e.telemetry_field());
    if (!channel) {
      unknown += (unknown.empty() ? "" : ", ") + e.telemetry_field();
      continue;
    }
    double sum = 0, squares = 0;
    for (const auto& s : samples) sum += s.**channel;
    const double mean = sum / static_cast<double>(samples.size());
    for (const auto& s : samples) squares += (s.**channel - mean) * (s.**channel - mean);
    const double rms = std::sqrt(squares / static_cast<double>(samples.size()));
    if (!(rms > 1e-6 * e.rms_deviation())) continue;  // rounding of a constant: not excited
    log_sum += std::log(e.rms_deviation() / rms);
    ++channels;
  }
  if (channels == 0) {
    scale.explanation = unknown.empty() ? "no input excitation in the data: outputs unscaled"
                                        : "telemetry carries no " + unknown + ": outputs unscaled";
    return scale;
  }
  const double measured = std::exp(log_sum / channels);
  scale.factor = std::clamp(measured, kMinExcitationFactor, kMaxExcitationFactor);
  char text[128];
  std::snprintf(text, sizeof text, "inputs at %.2fx the training excitation: outputs scaled by %.2f%s", 1.0 / measured,
                scale.factor, scale.factor != measured ? " (clamped)" : "");
  scale.explanation = text;
  return scale;
}

}  // namespace augur::service
