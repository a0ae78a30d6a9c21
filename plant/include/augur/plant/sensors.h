// The sensors between the aircraft and its telemetry: what a recording or a published
// sample holds is the plant's value as a real instrument would report it.
//
// A SensorProfile says, per Telemetry channel, the standard deviation of Gaussian noise,
// the bound of a bias drawn once per flight and a quantisation step, and for the whole
// sample a dropout probability and a time-stamp jitter. Profiles are files beside the
// aircraft sets (plant/data/sensors/: exact, typical, poor, compiled in) or the user's
// own in the same format (typical.sensors documents it).
//
// A reading is  quantise(truth + bias + N(0, sigma²), step)  and its time stamp
// t + U(-jitter, +jitter). The sensors draw from a stream of their own, derived from the
// flight's seed, so the same seed flies the same pilot inputs with any profile, and the
// same seed and profile give the same readings. The `exact` profile reads the plant
// unchanged. The pilot's levels (pde, ptr) are not measured: they pass unchanged.
//
// Thread safety: a SensorProfile is a value; a Sensors object belongs to one flight and
// one thread.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "augur/plant/flight.h"
#include "augur/plant/random.h"
#include "augur/status.h"
#include "augur/telemetry_channels.h"

namespace augur::plant {

// One channel's instrument; all zero measures exactly.
struct ChannelSensor {
  double sigma = 0.0;       // Gaussian noise, standard deviation in the channel's unit
  double bias_bound = 0.0;  // the flight's bias is uniform in [-bias_bound, bias_bound]
  double step = 0.0;        // readings are whole multiples of it; 0: not quantised

  bool exact() const { return sigma == 0.0 && bias_bound == 0.0 && step == 0.0; }
};

struct SensorProfile {
  std::string name;  // "typical", or the file's path
  // Indexed as kTelemetryChannels (0, the time, is unused: see jitter_s).
  std::array<ChannelSensor, kTelemetryChannels.size()> channels{};
  double dropout_probability = 0.0;  // each sample is lost with it
  double jitter_s = 0.0;             // each time stamp is off by up to this

  bool exact() const;
};

// The names of the shipped profiles: "exact", "poor", "typical".
std::vector<std::string_view> ShippedSensorNames();

// The text of a shipped profile; NotFound when `name` is not one.
Result<std::string_view> ShippedSensorText(std::string_view name);

// Parses a profile; errors name `origin` and the line ("mine.sensors:4: ...").
Result<SensorProfile> ParseSensors(std::string_view text, std::string_view origin);

// A shipped NAME or a FILE: an argument with a '/' or ending in ".sensors" is a path.
Result<SensorProfile> LoadSensors(std::string_view name_or_path);

// The instruments of one flight.
class Sensors {
 public:
  // Draws the flight's biases from the sensors' stream of `flight_seed`.
  Sensors(const SensorProfile& profile, double flight_seed);

  // What the instruments report of `truth`, or nothing when the sample is lost.
  std::optional<Record> Measure(const Record& truth);

 private:
  double Gaussian();

  SensorProfile profile_;
  SplitMix64 random_;
  std::array<double, kTelemetryChannels.size()> bias_{};
};

// The readings of a whole recorded flight, the lost samples left out.
std::vector<Record> Measure(const SensorProfile& profile, double flight_seed, const std::vector<Record>& truth);

}  // namespace augur::plant
