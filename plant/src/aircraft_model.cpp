#include "augur/plant/aircraft_model.h"

#include <cmath>

namespace augur::plant {

AircraftModel::AircraftModel(const AircraftParameters& p)
    : p_(p),
      mass_slug_(p.mass_slug()),
      half_density_area_(0.5 * p.air_density_slug_ft3 * p.wing_area_ft2),
      half_chord_ft_(0.5 * p.mean_chord_ft),
      gad_inertia_per_v_(p.mass_slug() + 0.25 * p.air_density_slug_ft3 * p.wing_area_ft2 *
                                             p.mean_chord_ft * p.cl_alpha_rate_per_rad_s) {}

// Written in the listing's order and with its names' meaning; the flight-path rate GAD
// is the listing's closed form of (2.10b) with the alpha-rate term Q - GAD moved left.
Evaluation AircraftModel::Evaluate(const ControlReferences& refs, const State& x) const {
  const double q = x.pitch_rate_rad_s, th = x.pitch_rad, v = x.airspeed_ft_s,
               ga = x.flight_path_rad;
  const double de = refs.elevator_trim_rad + p_.pitch_gain * (th - refs.pitch_trim_rad);
  const double al = th - ga;
  const double cos_al = std::cos(al), sin_al = std::sin(al);
  const double cos_ga = std::cos(ga), sin_ga = std::sin(ga);
  const double u = v * cos_al;
  const double tr = refs.thrust_trim_lbf + p_.speed_gain_lbf_per_ft_s * (u - refs.speed_trim_ft_s);
  const double qps = half_density_area_ * v * v;  // QP·S
  const double chord_over_v = half_chord_ft_ / v;  // CBAR/(2V)

  const double gad =
      (qps * (p_.cl0 + al * p_.cl_alpha_per_rad + de * p_.cl_elevator_per_rad +
              chord_over_v * (p_.cl_alpha_rate_per_rad_s + p_.cl_pitch_rate_per_rad_s) * q) -
       p_.weight_lbf * cos_ga + tr * sin_al) /
      (gad_inertia_per_v_ * v);
  const double cd = p_.cd0 + p_.cd_alpha_per_rad * al + p_.cd_elevator_per_rad * de;
  const double cl = p_.cl0 + p_.cl_alpha_per_rad * al + p_.cl_elevator_per_rad * de +
                    chord_over_v * (p_.cl_alpha_rate_per_rad_s * (q - gad) +
                                    p_.cl_pitch_rate_per_rad_s * q);
  const double cm = p_.cm0 + p_.cm_alpha_per_rad * al + p_.cm_elevator_per_rad * de +
                    chord_over_v * (p_.cm_alpha_rate_per_rad_s * (q - gad) +
                                    p_.cm_pitch_rate_per_rad_s * q);
  const double drag = qps * cd;
  const double lift = qps * cl;
  const double moment = qps * p_.mean_chord_ft * cm;  // the listing's QP·S·CBAR·CM

  Evaluation e;
  e.elevator_rad = de;
  e.thrust_lbf = tr;
  e.lift_lbf = lift;
  e.drag_lbf = drag;
  e.alpha_rad = al;
  e.speed_x_ft_s = u;
  e.rate.pitch_rate_rad_s = moment / p_.pitch_inertia_slug_ft2;
  e.rate.pitch_rad = q;
  e.rate.airspeed_ft_s = (tr * cos_al - drag - p_.weight_lbf * sin_ga) / mass_slug_;
  e.rate.flight_path_rad = gad;
  e.rate.altitude_ft = v * sin_ga;
  e.rate.range_ft = v * cos_ga;
  return e;
}

State AircraftModel::Rates(const ControlReferences& refs, const State& x) const {
  return Evaluate(refs, x).rate;
}

}  // namespace augur::plant
