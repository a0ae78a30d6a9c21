// Linearization of the plant (thesis 4.3): the Jacobian of (GA, Q, TH, V) with the
// open-loop integrators H and X frozen, its eigenvalues and time constants, and the
// sampling interval they suggest for masks of depth 2.
//
// Thread safety: pure functions over values.
#pragma once

#include <Eigen/Dense>
#include <complex>
#include <optional>
#include <vector>

#include "augur/plant/aircraft_model.h"
#include "augur/plant/flight.h"
#include "augur/status.h"

namespace augur::plant {

struct Linearization {
  Eigen::Matrix4d a;                              // rows and columns: GA, Q, TH, V
  std::vector<std::complex<double>> eigenvalues;  // slowest first, +imag before -imag
  std::vector<double> time_constants_s;           // -1/Re, one per mode, slowest first
  std::optional<double> sampling_interval_s;      // round(slowest τ / 2); none if unstable
};

// Central differences at the given state with the given references held fixed.
Linearization Linearize(const AircraftModel& model, const ControlReferences& refs, const State& x);

// The point a broken model settles at after the accident: the scenario's flight made
// undriven, with the accident at t = 0, flown until the transients are over and then
// refined to the exact equilibrium of (GA, Q, TH, V) by Newton's method.
struct OperatingPoint {
  AircraftModel model;
  ControlReferences references;
  State state;
};
Result<OperatingPoint> SettleAfterAccident(const Scenario& scenario);

}  // namespace augur::plant
