// The DERIVATIVE section of the listing: the longitudinal equations of motion (thesis
// 2.2) of one aircraft under its two control laws, as a pure function of the state.
//
// Thread safety: pure functions over values.
#pragma once

#include "augur/plant/parameters.h"

namespace augur::plant {

// The integrated states of the listing.
struct State {
  double pitch_rate_rad_s = 0.0;  // Q
  double pitch_rad = 0.0;         // TH
  double airspeed_ft_s = 0.0;     // V
  double flight_path_rad = 0.0;   // GA
  double altitude_ft = 0.0;       // H
  double range_ft = 0.0;          // X
};

// What the DYNAMIC section feeds the control laws (2.12): the trim references.
struct ControlReferences {
  double elevator_trim_rad = 0.0;  // DETRIM
  double thrust_trim_lbf = 0.0;    // TRTRIM
  double pitch_trim_rad = 0.0;     // THTRIM
  double speed_trim_ft_s = 0.0;    // UTRIM
};

// One evaluation of the DERIVATIVE section: the algebraic variables and the rates.
struct Evaluation {
  double elevator_rad;  // DE
  double thrust_lbf;    // TR
  double lift_lbf;      // L
  double drag_lbf;      // D
  double alpha_rad;     // AL
  double speed_x_ft_s;  // U, the stability-axis x component of the velocity
  State rate;           // QD, Q, VD, GAD, HD, XD
};

// The constants of one parameter set in the form the derivative needs, computed once
// per set rather than in every evaluation.
class AircraftModel {
 public:
  explicit AircraftModel(const AircraftParameters& p);

  Evaluation Evaluate(const ControlReferences& refs, const State& x) const;
  State Rates(const ControlReferences& refs, const State& x) const { return Evaluate(refs, x).rate; }

  // `steps` classical RK4 steps of `h_s` from `x` with the references held fixed: the
  // integration between two communication instants.
  State Integrate(const ControlReferences& refs, const State& x, double h_s, int steps) const;

  const AircraftParameters& parameters() const { return p_; }

 private:
  Evaluation EvaluateInline(const ControlReferences& refs, const State& x) const;

  AircraftParameters p_;
  // Reciprocals and products of the constants, so an evaluation divides only once.
  double inverse_mass_per_slug_;
  double inverse_inertia_per_slug_ft2_;
  double half_density_area_;    // 0.5·RO·S: QP·S = half_density_area·V²
  double half_chord_ft_;        // CBAR/2
  double inverse_gad_inertia_;  // 1 / (MASS + 0.25·RO·S·CBAR·CLAD): GAD's denominator is this·V
};

}  // namespace augur::plant
