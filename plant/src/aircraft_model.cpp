#include "augur/plant/aircraft_model.h"

#include <cmath>

namespace augur::plant {
namespace {

struct SinCos {
  double sin, cos;
};

// sin and cos of an angle. The model's angles (alpha, flight path) stay mostly below
// 0.1 rad, where the Taylor series to x^9 / x^10 is exact to a small fraction of an
// ulp (the next terms are below 3e-18 relative) and several times faster than libm; it
// also makes flights independent of the libm version. Larger angles use libm. The
// polynomials are evaluated in Estrin's form: the integrator is latency bound.
SinCos SmallAngleSinCos(double x) {
  if (std::abs(x) > 0.1) return {std::sin(x), std::cos(x)};
  const double x2 = x * x, x4 = x2 * x2, x8 = x4 * x4;
  // Taylor coefficients 1/k!, folded at compile time (a division here would cost more
  // than the whole polynomial).
  constexpr double c2 = 1.0 / 2, c3 = 1.0 / 6, c4 = 1.0 / 24, c5 = 1.0 / 120, c6 = 1.0 / 720, c7 = 1.0 / 5040,
                   c8 = 1.0 / 40320, c9 = 1.0 / 362880, c10 = 1.0 / 3628800;
  const double sin_over_x = (1.0 - c3 * x2) + x4 * ((c5 - c7 * x2) + c9 * x4);
  const double cos = (1.0 - c2 * x2) + x4 * ((c4 - c6 * x2) + c8 * x4) - c10 * x8 * x2;
  return {x * sin_over_x, cos};
}

State Add(const State& x, const State& r, double h) {
  return State{x.pitch_rate_rad_s + h * r.pitch_rate_rad_s, x.pitch_rad + h * r.pitch_rad,
               x.airspeed_ft_s + h * r.airspeed_ft_s,       x.flight_path_rad + h * r.flight_path_rad,
               x.altitude_ft + h * r.altitude_ft,           x.range_ft + h * r.range_ft};
}

// x + h/6·(k1 + 2·k2 + 2·k3 + k4), state by state.
State Rk4Combine(const State& x, const State& k1, const State& k2, const State& k3, const State& k4, double h) {
  const double w = h / 6.0;
  const auto c = [w](double x0, double a, double b, double c3, double d) {
    return x0 + w * (a + 2.0 * b + 2.0 * c3 + d);
  };
  return State{
      c(x.pitch_rate_rad_s, k1.pitch_rate_rad_s, k2.pitch_rate_rad_s, k3.pitch_rate_rad_s, k4.pitch_rate_rad_s),
      c(x.pitch_rad, k1.pitch_rad, k2.pitch_rad, k3.pitch_rad, k4.pitch_rad),
      c(x.airspeed_ft_s, k1.airspeed_ft_s, k2.airspeed_ft_s, k3.airspeed_ft_s, k4.airspeed_ft_s),
      c(x.flight_path_rad, k1.flight_path_rad, k2.flight_path_rad, k3.flight_path_rad, k4.flight_path_rad),
      c(x.altitude_ft, k1.altitude_ft, k2.altitude_ft, k3.altitude_ft, k4.altitude_ft),
      c(x.range_ft, k1.range_ft, k2.range_ft, k3.range_ft, k4.range_ft)};
}

}  // namespace

AircraftModel::AircraftModel(const AircraftParameters& p)
    : p_(p),
      inverse_mass_per_slug_(1.0 / p.mass_slug()),
      inverse_inertia_per_slug_ft2_(1.0 / p.pitch_inertia_slug_ft2),
      half_density_area_(0.5 * p.air_density_slug_ft3 * p.wing_area_ft2),
      half_chord_ft_(0.5 * p.mean_chord_ft),
      inverse_gad_inertia_(1.0 / (p.mass_slug() + 0.25 * p.air_density_slug_ft3 * p.wing_area_ft2 * p.mean_chord_ft *
                                                      p.cl_alpha_rate_per_rad_s)) {}

// Written in the listing's order and with its names' meaning; the flight-path rate GAD
// is the listing's closed form of (2.10b) with the alpha-rate term Q - GAD moved left.
// Forced inline so the integrator, which needs only the rates, drops the rest.
[[gnu::always_inline]] inline Evaluation AircraftModel::EvaluateInline(const ControlReferences& refs,
                                                                       const State& x) const {
  const double q = x.pitch_rate_rad_s, th = x.pitch_rad, v = x.airspeed_ft_s, ga = x.flight_path_rad;
  const double de = refs.elevator_trim_rad + p_.pitch_gain * (th - refs.pitch_trim_rad);
  const double al = th - ga;
  const auto [sin_al, cos_al] = SmallAngleSinCos(al);
  const auto [sin_ga, cos_ga] = SmallAngleSinCos(ga);
  const double u = v * cos_al;
  const double tr = refs.thrust_trim_lbf + p_.speed_gain_lbf_per_ft_s * (u - refs.speed_trim_ft_s);
  const double inverse_v = 1.0 / v;
  const double qps = half_density_area_ * v * v;           // QP·S
  const double chord_over_v = half_chord_ft_ * inverse_v;  // CBAR/(2V)

  const double gad = (qps * (p_.cl0 + al * p_.cl_alpha_per_rad + de * p_.cl_elevator_per_rad +
                             chord_over_v * (p_.cl_alpha_rate_per_rad_s + p_.cl_pitch_rate_per_rad_s) * q) -
                      p_.weight_lbf * cos_ga + tr * sin_al) *
                     inverse_gad_inertia_ * inverse_v;
  const double cd = p_.cd0 + p_.cd_alpha_per_rad * al + p_.cd_elevator_per_rad * de;
  const double cl = p_.cl0 + p_.cl_alpha_per_rad * al + p_.cl_elevator_per_rad * de +
                    chord_over_v * (p_.cl_alpha_rate_per_rad_s * (q - gad) + p_.cl_pitch_rate_per_rad_s * q);
  const double cm = p_.cm0 + p_.cm_alpha_per_rad * al + p_.cm_elevator_per_rad * de +
                    chord_over_v * (p_.cm_alpha_rate_per_rad_s * (q - gad) + p_.cm_pitch_rate_per_rad_s * q);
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
  e.rate.pitch_rate_rad_s = moment * inverse_inertia_per_slug_ft2_;
  e.rate.pitch_rad = q;
  e.rate.airspeed_ft_s = (tr * cos_al - drag - p_.weight_lbf * sin_ga) * inverse_mass_per_slug_;
  e.rate.flight_path_rad = gad;
  e.rate.altitude_ft = v * sin_ga;
  e.rate.range_ft = v * cos_ga;
  return e;
}

Evaluation AircraftModel::Evaluate(const ControlReferences& refs, const State& x) const {
  return EvaluateInline(refs, x);
}

State AircraftModel::Integrate(const ControlReferences& refs, const State& x0, double h, int steps) const {
  State x = x0;
  for (int i = 0; i < steps; ++i) {
    const State k1 = EvaluateInline(refs, x).rate;
    const State k2 = EvaluateInline(refs, Add(x, k1, 0.5 * h)).rate;
    const State k3 = EvaluateInline(refs, Add(x, k2, 0.5 * h)).rate;
    const State k4 = EvaluateInline(refs, Add(x, k3, h)).rate;
    x = Rk4Combine(x, k1, k2, k3, k4, h);
  }
  return x;
}

}  // namespace augur::plant
