// The DERIVATIVE section of the listing: the longitudinal equations of motion (thesis
// 2.2) of one aircraft under its two control laws, as a pure function of the state.
//
// Thread safety: pure functions over values.
#pragma once

#include "augur/plant/parameters.h"

namespace augur::plant {

// The integrated states of the listing.
struct State {
  double pitch_rate_rad_s = 0.0;   // Q
  double pitch_rad = 0.0;          // TH
  double airspeed_ft_s = 0.0;      // V
  double flight_path_rad = 0.0;    // GA
  double altitude_ft = 0.0;        // H
  double range_ft = 0.0;           // X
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
  double elevator_rad;          // DE
  double thrust_lbf;            // TR
  double lift_lbf;              // L
  double drag_lbf;              // D
  double alpha_rad;             // AL
  double speed_x_ft_s;          // U, the stability-axis x component of the velocity
  State rate;                   // QD, Q, VD, GAD, HD, XD
};

// The constants of one parameter set in the form the derivative needs, computed once
// per set rather than in every evaluation.
class AircraftModel {
 public:
  explicit AircraftModel(const AircraftParameters& p);

  Evaluation Evaluate(const ControlReferences& refs, const State& x) const;
  // Only the rates: the integrator's inner loop.
  State Rates(const ControlReferences& refs, const State& x) const;

  const AircraftParameters& parameters() const { return p_; }

 private:
  AircraftParameters p_;
  double mass_slug_;
  double half_density_area_;     // 0.5·RO·S: QP·S = half_density_area·V²
  double half_chord_ft_;         // CBAR/2
  double gad_inertia_per_v_;     // MASS + 0.25·RO·S·CBAR·CLAD: GAD's denominator over V
};

}  // namespace augur::plant
