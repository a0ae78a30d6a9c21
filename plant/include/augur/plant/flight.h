// A flight of the plant with the ACSL execution semantics of the listing (DESIGN §3).
//
// Flight::Start trims the aircraft (the listing's trim phase) and runs the first
// communication instant; each Advance() integrates the DERIVATIVE section with
// fixed-step RK4 to the next instant t_k = k·CINT and runs the DYNAMIC section there
// (driving function, accident switch, TERMT). Every instant yields one Record, so the
// same object feeds a whole recording, a live publisher or an in-process evaluation.
//
// Thread safety: a Flight is a value owned by one thread; distinct flights are
// independent (each has its own random stream).
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "augur/plant/aircraft_model.h"
#include "augur/plant/parameters.h"
#include "augur/plant/random.h"
#include "augur/status.h"
#include "augur/telemetry_channels.h"

namespace augur::plant {

// One row of a recording: the values at one communication instant. The algebraic
// variables (elevator, thrust, lift, drag, alpha) are those of the derivative
// evaluation at t_k made before the DYNAMIC section changed the trim references or the
// parameters; the trim references and the perturbation levels are those it set.
// The members are the Telemetry channels (augur/telemetry_channels.h, with the
// listing's names), pde and ptr the perturbation levels (1..3 for INPT 2, 4).
struct Record {
  double t_s = 0.0;
  AUGUR_TELEMETRY_CHANNEL_MEMBERS
};

// A column of a recording: the CSV header, with the unit in the name, and its member.
using RecordColumn = TelemetryMember<Record>;
// The columns of a recording in their CSV order.
std::span<const RecordColumn> RecordColumns();

// From `time_s` on, the pilot's pulses (DDE, DTR of the set in force, in INPT 2, 3
// and 4) are `factor` times their size: a pilot who flies harder or more gently.
struct PilotAmplitudeChange {
  double time_s;
  double factor;
};

// Everything that determines a flight.
struct Scenario {
  AircraftParameters aircraft;               // before the accident (B4 by default)
  std::optional<AircraftParameters> broken;  // from TBREAK on, if the flight has an accident
  FlightSettings settings;
  double h_max_s = 0.1;                                 // largest RK4 step
  std::vector<PilotAmplitudeChange> amplitude_changes;  // in time order; none: the sets' sizes

  // More RK4 steps than this per communication interval is a mistake, not a flight.
  static constexpr double kMaxStepsPerInterval = 1e6;

  // The settings' and both sets' checks, 0 < h_max with at most kMaxStepsPerInterval
  // steps per interval, and amplitude changes in time order with finite positive
  // factors. Without a broken set there is no accident, whatever TBREAK says.
  Status Validate() const;
};

// One pass of the trim iteration: the rates at the trial initial conditions, their
// weighted error, and the trial values for the next pass (unchanged once accepted).
struct TrimPass {
  double airspeed_rate_ft_s2;     // VD
  double pitch_accel_rad_s2;      // QD
  double flight_path_rate_rad_s;  // GAD
  double weighted_error;          // (KEVD·VD)² + (KEQD·QD)² + (KEGAD·GAD)²
  bool accepted;                  // weighted_error <= ERMX: the flight starts
  double flight_path_rad;         // GAZ
  double pitch_rad;               // THZ
  double elevator_rad;            // DEZ
  double thrust_lbf;              // TRZ (the listing prints it; trim never changes it)
};
struct TrimReport {
  std::vector<TrimPass> passes;  // the last one is accepted
};

class Flight {
 public:
  // The trim iteration gives up after this many passes (the listing would loop forever).
  static constexpr int kMaxTrimPasses = 1000;

  // Validates the scenario, trims, and runs the DYNAMIC section at t = 0.
  static Result<Flight> Start(const Scenario& scenario);

  const Record& record() const { return record_; }
  // TERMT: the current instant is at or past TMX; Advance() must not be called.
  bool finished() const { return instant_ >= last_instant_; }
  // Integrates to the next instant and runs its DYNAMIC section. An error (and the
  // flight stops) when the state stops being finite or the airspeed positive.
  Status Advance();

  const TrimReport& trim() const { return trim_; }
  std::int64_t instant() const { return instant_; }
  std::int64_t last_instant() const { return last_instant_; }
  bool accident_happened() const { return accident_happened_; }

  // The present dynamic values, e.g. for linearization.
  const State& state() const { return state_; }
  const ControlReferences& references() const { return refs_; }
  const AircraftModel& model() const { return model_; }

 private:
  Flight(const Scenario& scenario, AircraftModel nominal);
  void RunDynamic(double t_s);
  void RunInstant();
  bool Reached(double t_s, double event_s) const { return t_s >= event_s - time_tolerance_s_; }

  FlightSettings settings_;
  AircraftModel model_;  // the parameter set in force
  std::optional<AircraftModel> broken_;
  TrimReport trim_;
  SplitMix64 random_;
  State state_;
  ControlReferences refs_;
  double pde_ = 0.0, ptr_ = 0.0;  // ACSL variables start at zero
  std::vector<PilotAmplitudeChange> amplitude_changes_;
  std::size_t next_amplitude_change_ = 0;
  double amplitude_ = 1.0;     // of the pilot's pulses
  double next_pulse_s_ = 0.0;  // TPULSE
  bool accident_happened_ = false;
  std::int64_t instant_ = 0, last_instant_ = 0;
  int substeps_ = 1;               // RK4 steps per communication interval
  double time_tolerance_s_ = 0.0;  // instants are k·CINT, events are compared loosely
  Record record_{};
};

// Flies the whole scenario: one record per communication instant, t = 0 .. TMX.
Result<std::vector<Record>> Simulate(const Scenario& scenario);

}  // namespace augur::plant
