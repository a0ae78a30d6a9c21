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

ExcitationTracker::ExcitationTracker(const library::v1::Model& model, int window_rows)
    : window_rows_(static_cast<std::size_t>(std::max(window_rows, 1))) {
  for (const auto& e : model.excitation())
    if (const auto member = FindChannel(e.telemetry_field()); member && e.rms_deviation() > 0)
      channels_.push_back({*member, e.rms_deviation(), 0, 0, 0, {}});
}

double ExcitationTracker::Observe(const TelemetrySample& sample) {
  ++rows_;
  double log_sum = 0;
  int excited = 0;
  for (auto& c : channels_) {
    const double x = sample.*c.member;
    c.total += x;
    if (c.window.size() < window_rows_) {
      c.window.push_back(x);
    } else {
      const double old = c.window[next_];
      c.window_sum -= old;
      c.window_squares -= old * old;
      c.window[next_] = x;
    }
    c.window_sum += x;
    c.window_squares += x * x;
    const double n = static_cast<double>(c.window.size()), centre = c.total / static_cast<double>(rows_);
    const double squares = c.window_squares - 2 * centre * c.window_sum + n * centre * centre;
    const double rms = std::sqrt(std::max(0.0, squares) / n);
    if (!(rms > 1e-3 * c.training_rms)) continue;
    log_sum += std::log(c.training_rms / rms);
    ++excited;
  }
  next_ = (next_ + 1) % window_rows_;
  if (excited == 0) return 1.0;
  return std::clamp(std::exp(log_sum / excited), kMinExcitationFactor, kMaxExcitationFactor);
}

}  // namespace augur::service
