#include "augur/plant/parameters.h"

#include <cmath>
#include <string>

#include "augur/number_text.h"

namespace augur::plant {
namespace {

using A = AircraftParameters;
using F = FlightSettings;

constexpr ParameterSpec<A> kAircraftSpecs[] = {
    {"IY", &A::pitch_inertia_slug_ft2, "slug ft2", "pitch moment of inertia", "IYNEW"},
    {"CBAR", &A::mean_chord_ft, "ft", "mean aerodynamic chord", "CBARNW"},
    {"WT", &A::weight_lbf, "lb", "weight", "WTNEW"},
    {"G", &A::gravity_ft_s2, "ft/s2", "gravity"},
    {"S", &A::wing_area_ft2, "ft2", "wing area", "SNEW"},
    {"RO", &A::air_density_slug_ft3, "slug/ft3", "air density"},
    {"CMZ", &A::cm0, "", "pitching moment coefficient at zero alpha", "CMZNEW"},
    {"CLZ", &A::cl0, "", "lift coefficient at zero alpha", "CLZNEW"},
    {"CDZ", &A::cd0, "", "drag coefficient at zero alpha", "CDZNEW"},
    {"CMAL", &A::cm_alpha_per_rad, "1/rad", "moment derivative in alpha", "CMALNW"},
    {"CLAL", &A::cl_alpha_per_rad, "1/rad", "lift derivative in alpha", "CLALNW"},
    {"CDAL", &A::cd_alpha_per_rad, "1/rad", "drag derivative in alpha", "CDALNW"},
    {"CMDE", &A::cm_elevator_per_rad, "1/rad", "moment derivative in elevator", "CMDENW"},
    {"CLDE", &A::cl_elevator_per_rad, "1/rad", "lift derivative in elevator", "CLDENW"},
    {"CDDE", &A::cd_elevator_per_rad, "1/rad", "drag derivative in elevator", "CDDENW"},
    {"CMAD", &A::cm_alpha_rate_per_rad_s, "1/(rad/s)", "moment derivative in alpha rate", "CMADNW"},
    {"CLAD", &A::cl_alpha_rate_per_rad_s, "1/(rad/s)", "lift derivative in alpha rate", "CLADNW"},
    {"CMQ", &A::cm_pitch_rate_per_rad_s, "1/(rad/s)", "moment derivative in pitch rate", "CMQNEW"},
    {"CLQ", &A::cl_pitch_rate_per_rad_s, "1/(rad/s)", "lift derivative in pitch rate", "CLQNEW"},
    {"VZ", &A::initial_airspeed_ft_s, "ft/s", "initial airspeed", "VZNEW"},
    {"HZ", &A::initial_altitude_ft, "ft", "initial altitude"},
    {"XZ", &A::initial_range_ft, "ft", "initial range"},
    {"QZ", &A::initial_pitch_rate_rad_s, "rad/s", "initial pitch rate"},
    {"THZ", &A::initial_pitch_rad, "rad", "initial pitch angle", "THZNEW"},
    {"GAZ", &A::initial_flight_path_rad, "rad", "initial flight-path angle", "GAZNEW"},
    {"ALZ", &A::initial_alpha_rad, "rad", "initial angle of attack (not read by the model)", "ALZNEW"},
    {"DEZ", &A::elevator_reference_rad, "rad", "elevator reference", "DEZNEW"},
    {"TRZ", &A::thrust_reference_lbf, "lb", "thrust reference", "TRZNEW"},
    {"KTH", &A::pitch_gain, "rad/rad", "pitch feedback gain into the elevator", "KTHNEW"},
    {"KU", &A::speed_gain_lbf_per_ft_s, "lb/(ft/s)", "speed feedback gain into thrust", "KUNEW"},
    {"DDE", &A::elevator_pulse_rad, "rad", "elevator pulse size (INPT 2, 4)", "DDENEW"},
    {"DTR", &A::thrust_pulse_lbf, "lb", "thrust pulse size (INPT 2, 4)", "DTRNEW"},
    {"SINT", &A::pulse_interval_s, "s", "mean pulse interval of the shaken flight", "SINTNW"},
};

constexpr ParameterSpec<F> kFlightSpecs[] = {
    {"TMX", &F::duration_s, "s", "length of the flight"},
    {"CINT", &F::communication_interval_s, "s", "communication (recording) interval"},
    {"SEED", &F::seed, "", "seed of the random stream"},
    {"TBREAK", &F::accident_time_s, "s", "time of the accident"},
    {"INPT", &F::driving_function, "", "driving function 0..4"},
    {"ERMX", &F::trim_error_max, "", "largest accepted weighted trim error"},
    {"K1", &F::trim_gain_flight_path, "", "trim correction of GAZ per VD"},
    {"K2", &F::trim_gain_pitch, "", "trim correction of THZ per GAD"},
    {"K3", &F::trim_gain_elevator, "", "trim correction of DEZ per QD"},
    {"KEVD", &F::trim_weight_airspeed, "", "trim error weight of VD"},
    {"KEQD", &F::trim_weight_pitch_rate, "", "trim error weight of QD"},
    {"KEGAD", &F::trim_weight_flight_path, "", "trim error weight of GAD"},
    {"DETRIM", &F::elevator_trim_rad, "rad", "elevator trim during the trim phase"},
    {"THTRIM", &F::pitch_trim_rad, "rad", "pitch reference of the elevator loop"},
    {"TRTRIM", &F::thrust_trim_lbf, "lb", "thrust trim during the trim phase"},
    {"UTRIM", &F::speed_trim_ft_s, "ft/s", "speed reference of the thrust loop"},
    {"DDE1", &F::elevator_step1_rad, "rad", "first elevator step (INPT 1)"},
    {"DDE2", &F::elevator_step2_rad, "rad", "second elevator step (INPT 1)"},
    {"DDE3", &F::elevator_step3_rad, "rad", "third elevator step (INPT 1)"},
    {"TDE1", &F::elevator_step1_time_s, "s", "time of the first elevator step"},
    {"TDE2", &F::elevator_step2_time_s, "s", "time of the second elevator step"},
    {"TDE3", &F::elevator_step3_time_s, "s", "time of the third elevator step"},
    {"DTR1", &F::thrust_step1_lbf, "lb", "first thrust step (INPT 1)"},
    {"DTR2", &F::thrust_step2_lbf, "lb", "second thrust step (INPT 1)"},
    {"DTR3", &F::thrust_step3_lbf, "lb", "third thrust step (INPT 1)"},
    {"TTR1", &F::thrust_step1_time_s, "s", "time of the first thrust step"},
    {"TTR2", &F::thrust_step2_time_s, "s", "time of the second thrust step"},
    {"TTR3", &F::thrust_step3_time_s, "s", "time of the third thrust step"},
    {"TPULSE", &F::first_pulse_time_s, "s", "time of the first pulse (INPT 2, 4)"},
    {"DELTA", &F::normal_pulse_interval_s, "s", "mean pulse interval (INPT 4)"},
    {"DELTA1", &F::pulse_spread_low, "", "lowest pulse interval factor"},
    {"DELTA2", &F::pulse_spread_high, "", "highest pulse interval factor"},
    {"WDE", &F::elevator_frequency_rad_s, "rad/s", "elevator perturbation frequency (INPT 3)"},
    {"WTR", &F::thrust_frequency_rad_s, "rad/s", "thrust perturbation frequency (INPT 3)"},
};

template <class Set>
const ParameterSpec<Set>* Find(std::span<const ParameterSpec<Set>> specs, std::string_view name) {
  for (const auto& spec : specs)
    if (spec.name == name) return &spec;
  return nullptr;
}

Status CheckFinite(std::string_view name, double value) {
  if (std::isfinite(value)) return Status::Ok();
  return Status::InvalidArgument(std::string(name) + " must be a finite number");
}

}  // namespace

std::span<const ParameterSpec<A>> AircraftSpecs() { return kAircraftSpecs; }
std::span<const ParameterSpec<F>> FlightSpecs() { return kFlightSpecs; }

Result<ResolvedName> ResolveParameterName(std::string_view name) {
  if (name == "MASS" || Find(AircraftSpecs(), name)) return ResolvedName{ParameterKind::kAircraft, name};
  if (Find(FlightSpecs(), name)) return ResolvedName{ParameterKind::kFlight, name};
  for (const auto& spec : AircraftSpecs())
    if (!spec.broken_name.empty() && spec.broken_name == name)
      return ResolvedName{ParameterKind::kBrokenAircraft, spec.name};
  return Status::NotFound("unknown listing constant '" + std::string(name) + "'");
}

Status SetAircraftParameter(A& set, std::string_view name, double value) {
  AUGUR_RETURN_IF_ERROR(CheckFinite(name, value));
  if (name == "MASS") {
    set.mass_override_slug = value;
    return Status::Ok();
  }
  const auto* spec = Find(AircraftSpecs(), name);
  if (!spec) return Status::NotFound("unknown aircraft parameter '" + std::string(name) + "'");
  set.*(spec->member) = value;
  return Status::Ok();
}

std::optional<double> GetAircraftParameter(const A& set, std::string_view name) {
  if (name == "MASS") return set.mass_slug();
  const auto* spec = Find(AircraftSpecs(), name);
  if (!spec) return std::nullopt;
  return set.*(spec->member);
}

Status SetFlightSetting(F& settings, std::string_view name, double value) {
  AUGUR_RETURN_IF_ERROR(CheckFinite(name, value));
  const auto* spec = Find(FlightSpecs(), name);
  if (!spec) return Status::NotFound("unknown flight setting '" + std::string(name) + "'");
  settings.*(spec->member) = value;
  return Status::Ok();
}

Status A::Validate() const {
  for (const auto& spec : AircraftSpecs()) AUGUR_RETURN_IF_ERROR(CheckFinite(spec.name, this->*(spec.member)));
  const std::pair<std::string_view, double> positive[] = {
      {"IY", pitch_inertia_slug_ft2}, {"CBAR", mean_chord_ft}, {"WT", weight_lbf},
      {"G", gravity_ft_s2},           {"S", wing_area_ft2},    {"RO", air_density_slug_ft3},
      {"VZ", initial_airspeed_ft_s},  {"MASS", mass_slug()},   {"SINT", pulse_interval_s}};
  for (const auto& [name, value] : positive)
    if (!(value > 0.0))
      return Status::InvalidArgument(std::string(name) + " must be positive, got " + FormatNumber(value));
  return Status::Ok();
}

Status F::Validate() const {
  for (const auto& spec : FlightSpecs()) AUGUR_RETURN_IF_ERROR(CheckFinite(spec.name, this->*(spec.member)));
  if (!(communication_interval_s > 0.0))
    return Status::InvalidArgument("CINT must be positive, got " + FormatNumber(communication_interval_s));
  if (duration_s < 0.0) return Status::InvalidArgument("TMX must not be negative, got " + FormatNumber(duration_s));
  // A recording has one row per instant: refuse flights no machine holds in memory.
  if (duration_s / communication_interval_s > kMaxInstants)
    return Status::InvalidArgument("TMX/CINT = " + FormatNumber(duration_s / communication_interval_s) +
                                   " instants, more than the " + FormatNumber(kMaxInstants) + " a flight may have");
  if (driving_function != std::floor(driving_function) || driving_function < 0.0 || driving_function > 4.0)
    return Status::InvalidArgument("INPT must be one of 0, 1, 2, 3, 4, got " + FormatNumber(driving_function));
  if (seed != std::floor(seed) || seed < 0.0 || seed >= 18446744073709551616.0)
    return Status::InvalidArgument("SEED must be a non-negative integer, got " + FormatNumber(seed));
  if (!(trim_error_max >= 0.0)) return Status::InvalidArgument("ERMX must not be negative");
  if (!(normal_pulse_interval_s > 0.0))
    return Status::InvalidArgument("DELTA must be positive, got " + FormatNumber(normal_pulse_interval_s));
  if (!(pulse_spread_low >= 0.0) || !(pulse_spread_high >= pulse_spread_low))
    return Status::InvalidArgument("the pulse spread must satisfy 0 <= DELTA1 <= DELTA2, got " +
                                   FormatNumber(pulse_spread_low) + " and " + FormatNumber(pulse_spread_high));
  return Status::Ok();
}

Result<Assignment> ParseAssignment(std::string_view text) {
  const auto eq = text.find('=');
  if (eq == std::string_view::npos) return Status::InvalidArgument("'" + std::string(text) + "' is not NAME=VALUE");
  std::string_view name = text.substr(0, eq);
  while (!name.empty() && name.back() == ' ') name.remove_suffix(1);
  while (!name.empty() && name.front() == ' ') name.remove_prefix(1);
  if (name.empty()) return Status::InvalidArgument("'" + std::string(text) + "' has no name");
  auto value = ParseNumber(text.substr(eq + 1));
  if (!value.ok()) return value.status().WithContext(name);
  return Assignment{std::string(name), *value};
}

}  // namespace augur::plant
