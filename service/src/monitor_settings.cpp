#include "augur/service/monitor_settings.h"

#include <charconv>
#include <cmath>
#include <vector>

namespace augur::service {
namespace {

// A knob reaches into one of the config's parts; the accessor returns the field.
struct KnobTarget {
  std::string_view group;
  std::string_view name;
  double* (*real)(MonitorConfig&);
  int* (*integer)(MonitorConfig&);
};

#define AUGUR_REAL(group, name, path) \
  KnobTarget { group, name, [](MonitorConfig& c) -> double* { return &c.path; }, nullptr }
#define AUGUR_INT(group, name, path) \
  KnobTarget { group, name, nullptr, [](MonitorConfig& c) -> int* { return &c.path; } }

const std::vector<KnobTarget>& Knobs() {
  static const std::vector<KnobTarget> knobs = {
      AUGUR_REAL("Detector", "prior_weight", detector.augur.prior_weight),
      AUGUR_REAL("Detector", "floor", detector.augur.floor),
      AUGUR_REAL("Detector", "drift_bits", detector.augur.drift_bits),
      AUGUR_REAL("Detector", "threshold_bits", detector.augur.threshold_bits),
      AUGUR_INT("Detector", "warmup_rows", detector.augur.warmup_rows),
      AUGUR_INT("Detector", "adopted_warmup_rows", adopted_warmup_rows),
      AUGUR_REAL("Scoring", "score_floor", scoring.floor),
      AUGUR_REAL("Scoring", "level_weight", scoring.level_weight),
      AUGUR_REAL("Scoring", "accept_bits", scoring.accept_bits),
      AUGUR_REAL("Scoring", "early_accept_bits", scoring.early_accept_bits),
      AUGUR_REAL("Scoring", "decisive_margin_bits", scoring.decisive_margin_bits),
      AUGUR_INT("Scoring", "min_rows", scoring.min_rows),
      AUGUR_REAL("Scoring", "max_operating_shift", scoring.max_operating_shift),
      AUGUR_REAL("Scoring", "stabilisation_s", scoring.stabilisation_s),
      AUGUR_REAL("Scoring", "consult_every_s", scoring.consult_every_s),
      AUGUR_INT("Thesis", "past_rows", consultation.past_rows),
      AUGUR_REAL("Thesis", "thesis_stabilisation_s", consultation.stabilisation_s),
  };
  return knobs;
}

#undef AUGUR_REAL
#undef AUGUR_INT

}  // namespace

Status TuneMonitor(MonitorConfig& config, std::string_view name, double value) {
  for (const auto& knob : Knobs()) {
    if (knob.name != name) continue;
    if (knob.real) return *knob.real(config) = value, Status::Ok();
    if (value != std::floor(value) || std::abs(value) > 1e9)
      return Status::InvalidArgument(std::string(name) + " must be an integer of at most 1e9");
    return *knob.integer(config) = static_cast<int>(value), Status::Ok();
  }
  return Status::InvalidArgument("unknown knob '" + std::string(name) + "' (knobs: " + MonitorKnobList() + ")");
}

Status TuneMonitor(MonitorConfig& config, std::string_view assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string_view::npos)
    return Status::InvalidArgument("'" + std::string(assignment) + "' is not KNOB=VALUE");
  const std::string_view name = assignment.substr(0, eq), text = assignment.substr(eq + 1);
  double value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size() || !std::isfinite(value))
    return Status::InvalidArgument(std::string(name) + ": '" + std::string(text) + "' is not a number");
  return TuneMonitor(config, name, value);
}

std::string MonitorKnobList() {
  std::string out;
  std::string_view group;
  for (const auto& knob : Knobs()) {
    if (knob.group != group) {
      if (!group.empty()) out += ". ";
      group = knob.group;
      out += std::string(group) + ": ";
    } else {
      out += ", ";
    }
    out += knob.name;
  }
  return out;
}

}  // namespace augur::service
