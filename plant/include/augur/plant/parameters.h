// The constants of the thesis's ACSL listing, by their listing names.
//
// AircraftParameters are what the accident switch (the listing's B1 block) replaces:
// airframe, aerodynamics, initial conditions, control gains and pulse sizes. One set
// describes one condition of the aircraft (B4 cruise, B747, B5, ...); sets are data
// files (see aircraft_catalog.h). FlightSettings are the rest of the listing's
// constants: run control, the trim phase and the driving functions (INPT 0..4).
//
// Every constant is reachable by its listing name through the spec tables below, so
// files, `--set NAME=VALUE` and error messages all speak the listing's language.
//
// Thread safety: plain values; the spec tables are immutable.
#pragma once

#include <array>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "augur/status.h"

namespace augur::plant {

struct AircraftParameters {
  // Airplane constants.
  double pitch_inertia_slug_ft2 = 27'000'000.0;  // IY
  double mean_chord_ft = 27.3;                   // CBAR
  double weight_lbf = 500'000.0;                 // WT
  double gravity_ft_s2 = 32.2;                   // G
  double wing_area_ft2 = 6000.0;                 // S
  double air_density_slug_ft3 = 0.0012;          // RO, 20000 ft
  // MASS: the listing computes WT/G once, at initialisation. A set may pin it instead,
  // as the literal listing does for a broken model whose WT changes but MASS does not.
  std::optional<double> mass_override_slug;

  // Aerodynamic coefficients.
  double cm0 = 0.039;                      // CMZ
  double cl0 = 0.5455;                     // CLZ
  double cd0 = 0.036667;                   // CDZ
  double cm_alpha_per_rad = -0.74;         // CMAL
  double cl_alpha_per_rad = 5.2;           // CLAL
  double cd_alpha_per_rad = 0.26;          // CDAL
  double cm_elevator_per_rad = -1.4;       // CMDE
  double cl_elevator_per_rad = 0.36;       // CLDE
  double cd_elevator_per_rad = 0.0;        // CDDE
  double cm_alpha_rate_per_rad_s = -8.0;   // CMAD
  double cl_alpha_rate_per_rad_s = 2.0;    // CLAD
  double cm_pitch_rate_per_rad_s = -22.0;  // CMQ
  double cl_pitch_rate_per_rad_s = 5.5;    // CLQ

  // Initial conditions and control references.
  double initial_airspeed_ft_s = 500.1375;   // VZ
  double initial_altitude_ft = 20000.0;      // HZ
  double initial_range_ft = 0.0;             // XZ
  double initial_pitch_rate_rad_s = 0.0;     // QZ
  double initial_pitch_rad = -0.000055;      // THZ
  double initial_flight_path_rad = 0.0;      // GAZ
  double initial_alpha_rad = -0.000055;      // ALZ (listed, never read by the model)
  double elevator_reference_rad = 0.027886;  // DEZ
  double thrust_reference_lbf = 33005.5;     // TRZ

  // Feedback gains.
  double pitch_gain = 0.25;               // KTH, rad elevator per rad pitch
  double speed_gain_lbf_per_ft_s = 40.0;  // KU

  // Pulse sizes and interval of the shaken flight (INPT 2, 4).
  double elevator_pulse_rad = 0.001;  // DDE
  double thrust_pulse_lbf = 3000.0;   // DTR
  double pulse_interval_s = 6.0;      // SINT

  double mass_slug() const { return mass_override_slug.value_or(weight_lbf / gravity_ft_s2); }

  // Positive airframe constants and pulse interval, finite values everywhere; names the
  // first offender.
  Status Validate() const;
};

// Which driving function perturbs the trimmed flight (the listing's INPT switch).
enum class DrivingFunction {
  kUndriven = 0,     // undisturbed cruise
  kSteps = 1,        // up to three steps in each control reference
  kShaken = 2,       // random steps every SINT·UNIF(DELTA1, DELTA2) s
  kHarmonic = 3,     // sine perturbations of frequencies WDE, WTR
  kNormalSteps = 4,  // random steps every DELTA·UNIF(DELTA1, DELTA2) s
};

struct FlightSettings {
  // Run control.
  double duration_s = 12000.0;            // TMX
  double communication_interval_s = 6.0;  // CINT
  double seed = 555.0;                    // SEED
  double accident_time_s = 30000.0;       // TBREAK
  double driving_function = 0.0;          // INPT

  // Trim phase.
  double trim_error_max = 0.1;             // ERMX
  double trim_gain_flight_path = 0.02;     // K1
  double trim_gain_pitch = -1.0;           // K2
  double trim_gain_elevator = 3.0;         // K3
  double trim_weight_airspeed = 1.0;       // KEVD
  double trim_weight_pitch_rate = 10.0;    // KEQD
  double trim_weight_flight_path = 100.0;  // KEGAD
  double elevator_trim_rad = 0.027886;     // DETRIM, before the first instant
  double pitch_trim_rad = -0.000055;       // THTRIM
  double thrust_trim_lbf = 33005.5;        // TRTRIM, before the first instant
  double speed_trim_ft_s = 500.1375;       // UTRIM

  // INPT 1: steps of size DDEi / DTRi at times TDEi / TTRi.
  double elevator_step1_rad = -0.001;    // DDE1
  double elevator_step2_rad = 0.001;     // DDE2
  double elevator_step3_rad = 0.0;       // DDE3
  double elevator_step1_time_s = 10.0;   // TDE1
  double elevator_step2_time_s = 250.0;  // TDE2
  double elevator_step3_time_s = 0.0;    // TDE3
  double thrust_step1_lbf = 3000.0;      // DTR1
  double thrust_step2_lbf = 0.0;         // DTR2
  double thrust_step3_lbf = 0.0;         // DTR3
  double thrust_step1_time_s = 500.0;    // TTR1
  double thrust_step2_time_s = 0.0;      // TTR2
  double thrust_step3_time_s = 0.0;      // TTR3

  // INPT 2 and 4: random pulses.
  double first_pulse_time_s = 0.0;        // TPULSE
  double normal_pulse_interval_s = 20.0;  // DELTA
  double pulse_spread_low = 0.9;          // DELTA1
  double pulse_spread_high = 1.1;         // DELTA2

  // INPT 3: harmonic perturbations.
  double elevator_frequency_rad_s = 0.1;  // WDE
  double thrust_frequency_rad_s = 0.05;   // WTR

  DrivingFunction driving() const { return static_cast<DrivingFunction>(driving_function); }

  // The most communication instants a flight may have (TMX/CINT).
  static constexpr double kMaxInstants = 1e7;

  // CINT > 0, TMX >= 0 with at most kMaxInstants instants, INPT in 0..4, SEED a
  // non-negative integer, DELTA > 0, 0 <= DELTA1 <= DELTA2, all finite.
  Status Validate() const;
};

// One listing constant: its name, where it lives, its unit and what it means.
template <class Set>
struct ParameterSpec {
  std::string_view name;
  double Set::*member;
  std::string_view unit;
  std::string_view meaning;
  std::string_view broken_name = {};  // the listing's name in the broken set (SNEW, ...)
};

std::span<const ParameterSpec<AircraftParameters>> AircraftSpecs();
std::span<const ParameterSpec<FlightSettings>> FlightSpecs();

// Which table a listing name belongs to. "MASS" is an aircraft parameter; the
// listing's broken-set names (CLALNW, SNEW, ...) resolve to kBrokenAircraft.
enum class ParameterKind { kAircraft, kBrokenAircraft, kFlight };
struct ResolvedName {
  ParameterKind kind;
  std::string_view name;  // the name in its table (CLALNW -> CLAL)
};
Result<ResolvedName> ResolveParameterName(std::string_view listing_name);

// Sets one constant by listing name; unknown names and non-finite values are errors.
Status SetAircraftParameter(AircraftParameters& set, std::string_view name, double value);
Status SetFlightSetting(FlightSettings& settings, std::string_view name, double value);
std::optional<double> GetAircraftParameter(const AircraftParameters& set, std::string_view name);

// Parses "NAME=VALUE" (spaces allowed around '=').
struct Assignment {
  std::string name;
  double value;
};
Result<Assignment> ParseAssignment(std::string_view text);

}  // namespace augur::plant
