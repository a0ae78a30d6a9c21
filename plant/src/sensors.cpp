#include "augur/plant/sensors.h"

#include <cmath>
#include <numbers>
#include <set>

#include "shipped_files.h"
#include "text_file.h"

namespace augur::plant {
namespace {

constexpr auto kRecordMembers = TelemetryMembers<Record, &Record::t_s>();

// The sensors' stream is the flight's seed mixed once, so that it shares no draw with
// the pilot's stream (SplitMix64 of the seed itself).
constexpr std::uint64_t kSensorStreamSalt = 0x73656e736f727321ULL;  // "sensors!"

Result<std::size_t> MeasuredChannel(std::string_view name) {
  for (std::size_t i = 1; i < kTelemetryChannels.size(); ++i) {
    if (kTelemetryChannels[i].name != name) continue;
    if (kTelemetryChannels[i].levels())
      return Status::InvalidArgument(std::string(name) + " is the pilot's level, which no sensor measures");
    return i;
  }
  return Status::NotFound("unknown channel '" + std::string(name) + "' (augur-plant sensors lists them)");
}

// `name = value` of one line into the profile.
Status Set(SensorProfile& profile, std::string_view name, double value) {
  if (!std::isfinite(value) || value < 0.0) return Status::InvalidArgument(std::string(name) + " must be >= 0");
  if (name == "dropout") {
    if (value >= 1.0) return Status::InvalidArgument("dropout must be below 1 (a probability per sample)");
    profile.dropout_probability = value;
    return Status::Ok();
  }
  if (name == "jitter_s") {
    profile.jitter_s = value;
    return Status::Ok();
  }
  const auto dot = name.rfind('.');
  if (dot == std::string_view::npos)
    return Status::NotFound("unknown setting '" + std::string(name) +
                            "' (CHANNEL.sigma, CHANNEL.bias, CHANNEL.step, dropout, jitter_s)");
  AUGUR_ASSIGN_OR_RETURN(const std::size_t channel, MeasuredChannel(name.substr(0, dot)));
  ChannelSensor& sensor = profile.channels[channel];
  const std::string_view what = name.substr(dot + 1);
  if (what == "sigma") {
    sensor.sigma = value;
  } else if (what == "bias") {
    sensor.bias_bound = value;
  } else if (what == "step") {
    sensor.step = value;
  } else {
    return Status::NotFound("unknown setting '" + std::string(what) + "' of " + std::string(name.substr(0, dot)) +
                            " (sigma, bias, step)");
  }
  return Status::Ok();
}

}  // namespace

bool SensorProfile::exact() const {
  for (const auto& channel : channels)
    if (!channel.exact()) return false;
  return dropout_probability == 0.0 && jitter_s == 0.0;
}

std::vector<std::string_view> ShippedSensorNames() { return detail::NamesOf(detail::ShippedSensorsTable()); }

Result<std::string_view> ShippedSensorText(std::string_view name) {
  return detail::TextOf(detail::ShippedSensorsTable(), name, "sensor profile", ".sensors");
}

Result<SensorProfile> ParseSensors(std::string_view text, std::string_view origin) {
  SensorProfile profile;
  profile.name = std::string(origin);
  std::set<std::string, std::less<>> seen;
  for (const auto& line : detail::SettingLines(text)) {
    const std::string where = std::string(origin) + ":" + std::to_string(line.number);
    AUGUR_ASSIGN_OR_RETURN(auto assignment, ParseAssignment(line.text).WithContext(where));
    if (!seen.insert(assignment.name).second)
      return Status::InvalidArgument(where + ": " + assignment.name + " is given twice");
    AUGUR_RETURN_IF_ERROR(Set(profile, assignment.name, assignment.value).WithContext(where));
  }
  return profile;
}

Result<SensorProfile> LoadSensors(std::string_view name_or_path) {
  AUGUR_ASSIGN_OR_RETURN(auto file, detail::ShippedOrFile(name_or_path, ".sensors", ShippedSensorText, "sensor file"));
  return ParseSensors(file.text, file.origin);
}

Sensors::Sensors(const SensorProfile& profile, double flight_seed)
    : profile_(profile), random_(SplitMix64(static_cast<std::uint64_t>(flight_seed) ^ kSensorStreamSalt).Next()) {
  for (std::size_t i = 1; i < bias_.size(); ++i) {
    const double bound = profile_.channels[i].bias_bound;
    if (bound > 0.0) bias_[i] = random_.Uniform(-bound, bound);
  }
}

double Sensors::Gaussian() {
  // Box-Muller; 1 - U keeps the logarithm's argument in (0, 1].
  const double radius = std::sqrt(-2.0 * std::log(1.0 - random_.Uniform(0.0, 1.0)));
  return radius * std::cos(2.0 * std::numbers::pi * random_.Uniform(0.0, 1.0));
}

std::optional<Record> Sensors::Measure(const Record& truth) {
  if (profile_.dropout_probability > 0.0 && random_.Uniform(0.0, 1.0) < profile_.dropout_probability)
    return std::nullopt;
  Record reading = truth;
  if (profile_.jitter_s > 0.0) reading.t_s += random_.Uniform(-profile_.jitter_s, profile_.jitter_s);
  for (std::size_t i = 1; i < kRecordMembers.size(); ++i) {
    const ChannelSensor& sensor = profile_.channels[i];
    if (sensor.exact()) continue;
    double& value = reading.*(kRecordMembers[i].member);
    value += bias_[i];
    if (sensor.sigma > 0.0) value += sensor.sigma * Gaussian();
    if (sensor.step > 0.0) value = sensor.step * std::round(value / sensor.step);
  }
  return reading;
}

std::vector<Record> Measure(const SensorProfile& profile, double flight_seed, const std::vector<Record>& truth) {
  if (profile.exact()) return truth;
  Sensors sensors(profile, flight_seed);
  std::vector<Record> readings;
  readings.reserve(truth.size());
  for (const auto& record : truth)
    if (auto reading = sensors.Measure(record)) readings.push_back(*reading);
  return readings;
}

}  // namespace augur::plant
