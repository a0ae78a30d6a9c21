#include "augur/service/monitor_settings.h"

#include <algorithm>
#include <charconv>
#include <cmath>

namespace augur::service {

#define AUGUR_KNOB(path) AUGUR_SETTING_MEMBER(MonitorConfig, path)

const std::vector<Setting<MonitorConfig>>& MonitorKnobs() {
  // Group, name, member, unit, range, help. The ranges that take infinity leave the
  // check to augur-eval --compare's variants (operating point ignored); nobody can
  // give infinity as KNOB=VALUE.
  static const std::vector<Setting<MonitorConfig>> knobs = {
      {"Detector", "prior_weight", AUGUR_KNOB(detector.augur.prior_weight), "", AtLeast(0),
       "pseudo-windows of training behaviour per input state"},
      {"Detector", "floor", AUGUR_KNOB(detector.augur.floor), "", Inside(0, 1),
       "share of probability spread evenly over all levels"},
      {"Detector", "drift_bits", AUGUR_KNOB(detector.augur.drift_bits), "bits per row", AnyFinite(),
       "surprise absorbed per row beyond the expected"},
      {"Detector", "threshold_bits", AUGUR_KNOB(detector.augur.threshold_bits), "bits", MoreThan(0),
       "accumulated surprise that raises the alarm"},
      {"Detector", "noisy_threshold_bits", AUGUR_KNOB(detector.augur.noisy_threshold_bits), "bits", MoreThan(0),
       "the same on a feed read as noisy"},
      {"Detector", "warmup_rows", AUGUR_KNOB(detector.augur.warmup_rows), "rows", AtLeast(3),
       "the flight's own past before judging starts"},
      {"Detector", "excitation_rows", AUGUR_KNOB(detector.augur.excitation_rows), "rows", AtLeast(0),
       "rows over which the pilot's excitation scales the outputs to training (0: unscaled)"},
      {"Detector", "adopted_warmup_rows", AUGUR_KNOB(adopted_warmup_rows), "rows", AtLeast(3),
       "the warm-up of a model adopted after a consultation, from the data collected for it"},
      {"Detector", "return_rows", AUGUR_KNOB(return_rows), "rows", AtLeast(1),
       "rows in a row without an alarm after one that return to nominal (the alarm was false)"},
      {"Detector", "new_change_rows", AUGUR_KNOB(new_change_rows), "rows", AtLeast(1),
       "rows without an alarm after which an alarm is a new change that restarts the collection"},
      {"Scoring", "score_floor", AUGUR_KNOB(scoring.floor), "", Inside(0, 1),
       "share of probability spread evenly over all levels"},
      {"Scoring", "level_weight", AUGUR_KNOB(scoring.level_weight), "", OrInfinity(AtLeast(0)),
       "weight of the recoded levels' divergence in a model's score"},
      {"Scoring", "watched_level_weight", AUGUR_KNOB(scoring.watched_level_weight), "", OrInfinity(AtLeast(0)),
       "the same for the model that watched when the alarm came"},
      {"Scoring", "accept_bits", AUGUR_KNOB(scoring.accept_bits), "bits per row", AnyFinite(),
       "a model's score at most this is accepted"},
      {"Scoring", "early_accept_bits", AUGUR_KNOB(scoring.early_accept_bits), "bits per row", AnyFinite(),
       "the best model's score that can end a consultation early"},
      {"Scoring", "decisive_margin_bits", AUGUR_KNOB(scoring.decisive_margin_bits), "bits per row",
       OrInfinity(AtLeast(0)), "lead over the runner-up that ends a consultation early"},
      {"Scoring", "outside_lead_bits", AUGUR_KNOB(scoring.outside_lead_bits), "bits per row", OrInfinity(AtLeast(0)),
       "lead of the ruled-out watched model over every model in question that calls the change unrecognised early"},
      {"Scoring", "clear_lead_bits", AUGUR_KNOB(scoring.clear_lead_bits), "bits per row", OrInfinity(AtLeast(0)),
       "lead of an accepted model over every other tried, the ruled-out one too, that adopts it early"},
      {"Scoring", "min_rows", AUGUR_KNOB(scoring.min_rows), "rows", AtLeast(3),
       "rows a model needs before it is scored"},
      {"Scoring", "max_operating_shift", AUGUR_KNOB(scoring.max_operating_shift), "central-level widths",
       OrInfinity(MoreThan(0)), "how far the watched model's operating point may move before it is ruled out"},
      {"Scoring", "max_operating_mismatch", AUGUR_KNOB(scoring.max_operating_mismatch), "central-level widths",
       OrInfinity(MoreThan(0)),
       "how far from where another model's condition puts the aircraft the data may be before it is ruled out"},
      {"Scoring", "stabilisation_s", AUGUR_KNOB(scoring.stabilisation_s), "s", AtLeast(0),
       "after the alarm, before collecting"},
      {"Scoring", "consult_every_s", AUGUR_KNOB(scoring.consult_every_s), "s", MoreThan(0),
       "between the sequential consultations"},
      {"Thesis", "past_rows", AUGUR_KNOB(consultation.past_rows), "rows", AtLeast(3),
       "the past rows of a consultation's data model (thesis 5.7); with the future rows, the most Augur scores"},
      {"Thesis", "thesis_stabilisation_s", AUGUR_KNOB(consultation.stabilisation_s), "s", AtLeast(0),
       "after the alarm, before collecting (thesis 5.6)"},
  };
  return knobs;
}

#undef AUGUR_KNOB

Status TuneMonitor(MonitorConfig& config, std::string_view name, double value) {
  for (const auto& knob : MonitorKnobs())
    if (knob.name == name) return knob.Set(config, value);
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

Status CheckMonitorKnobs(const MonitorConfig& config, std::string_view within) {
  for (const auto& knob : MonitorKnobs())
    if (knob.member.path.starts_with(within)) AUGUR_RETURN_IF_ERROR(knob.Check(config));
  return Status::Ok();
}

std::string MonitorKnobList() {
  std::string out;
  std::string_view group;
  for (const auto& knob : MonitorKnobs()) {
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

std::string MonitorKnobHelp() {
  std::size_t width = 0;
  for (const auto& knob : MonitorKnobs()) width = std::max(width, knob.name.size());
  std::string out;
  std::string_view group;
  for (const auto& knob : MonitorKnobs()) {
    if (knob.group != group) out += std::string(group = knob.group) + ":\n";
    std::string name(knob.name);
    name.resize(width, ' ');
    out += "  " + name + "  " + knob.Describe() + "\n";
  }
  return out;
}

std::string MonitorKnobValues(const MonitorConfig& config, std::string_view line_prefix) {
  std::string out;
  for (const auto& knob : MonitorKnobs()) {
    const std::string units = knob.unit.empty() ? "" : " " + std::string(knob.unit);
    out += std::string(line_prefix) + std::string(knob.name) + "=" + SettingNumber(knob.Of(config)) + " (" +
           knob.range.Text(knob.unit) + "; default " + SettingNumber(knob.Default()) + units + ")\n";
  }
  return out;
}

}  // namespace augur::service
