#include "augur/plant/flight.h"

#include <cmath>
#include <string>

#include "augur/number_text.h"

namespace augur::plant {
namespace {

constexpr auto kColumns = TelemetryMembers<Record, &Record::t_s>();

// Instants are k·CINT; comparisons with event times forgive rounding of that product.
constexpr double kRelativeTimeTolerance = 1e-9;

State InitialState(const AircraftParameters& p) {
  return State{p.initial_pitch_rate_rad_s, p.initial_pitch_rad,   p.initial_airspeed_ft_s,
               p.initial_flight_path_rad,  p.initial_altitude_ft, p.initial_range_ft};
}

bool Healthy(const State& x) {
  return std::isfinite(x.pitch_rate_rad_s) && std::isfinite(x.pitch_rad) && std::isfinite(x.flight_path_rad) &&
         std::isfinite(x.altitude_ft) && std::isfinite(x.range_ft) && std::isfinite(x.airspeed_ft_s) &&
         x.airspeed_ft_s > 0.0;
}

// The listing's trim phase: re-initialise from trial initial conditions until the
// weighted error of the rates is within ERMX. It corrects GAZ, THZ and DEZ in the
// nominal set and the control-law references THTRIM and UTRIM. (DETRIM keeps its
// constant value during the iteration, as in the listing.)
Result<TrimReport> Trim(AircraftParameters& p, const FlightSettings& s, ControlReferences& refs) {
  TrimReport report;
  for (int pass = 0; pass < Flight::kMaxTrimPasses; ++pass) {
    const Evaluation e = AircraftModel(p).Evaluate(refs, InitialState(p));
    const double vd = e.rate.airspeed_ft_s, qd = e.rate.pitch_rate_rad_s, gad = e.rate.flight_path_rad;
    const double error = std::pow(s.trim_weight_airspeed * vd, 2) + std::pow(s.trim_weight_pitch_rate * qd, 2) +
                         std::pow(s.trim_weight_flight_path * gad, 2);
    const bool accepted = error <= s.trim_error_max;
    if (!accepted) {
      p.initial_flight_path_rad += s.trim_gain_flight_path * vd;
      p.initial_pitch_rad += s.trim_gain_pitch * gad;
      p.elevator_reference_rad += s.trim_gain_elevator * qd;
      refs.pitch_trim_rad = p.initial_pitch_rad;
      refs.speed_trim_ft_s = e.speed_x_ft_s;
    }
    report.passes.push_back(TrimPass{vd, qd, gad, error, accepted, p.initial_flight_path_rad, p.initial_pitch_rad,
                                     p.elevator_reference_rad, p.thrust_reference_lbf});
    if (accepted) return report;
    if (!std::isfinite(error)) break;
  }
  const double last = report.passes.back().weighted_error;
  return Status::Internal("trim did not converge after " + std::to_string(report.passes.size()) +
                          " passes (weighted error " + FormatNumber(last) + " > ERMX " +
                          FormatNumber(s.trim_error_max) + ")");
}

}  // namespace

std::span<const RecordColumn> RecordColumns() { return kColumns; }

Status Scenario::Validate() const {
  AUGUR_RETURN_IF_ERROR(settings.Validate());
  AUGUR_RETURN_IF_ERROR(aircraft.Validate().WithContext("aircraft"));
  if (broken) AUGUR_RETURN_IF_ERROR(broken->Validate().WithContext("broken model"));
  if (!(h_max_s > 0.0) || !std::isfinite(h_max_s))
    return Status::InvalidArgument("the largest step h_max must be positive, got " + FormatNumber(h_max_s));
  if (settings.communication_interval_s / h_max_s > kMaxStepsPerInterval)
    return Status::InvalidArgument("CINT/h_max = " + FormatNumber(settings.communication_interval_s / h_max_s) +
                                   " RK4 steps per interval, more than " + FormatNumber(kMaxStepsPerInterval));
  for (std::size_t i = 0; i < amplitude_changes.size(); ++i) {
    const auto& change = amplitude_changes[i];
    if (!std::isfinite(change.time_s) || !(change.factor > 0.0) || !std::isfinite(change.factor))
      return Status::InvalidArgument("amplitude change " + std::to_string(i) + ": the time must be finite and the " +
                                     "factor positive, got " + FormatNumber(change.factor) + " at " +
                                     FormatNumber(change.time_s) + " s");
    if (i > 0 && change.time_s < amplitude_changes[i - 1].time_s)
      return Status::InvalidArgument("amplitude changes must be in time order");
  }
  return Status::Ok();
}

Flight::Flight(const Scenario& scenario, AircraftModel nominal)
    : settings_(scenario.settings),
      model_(std::move(nominal)),
      random_(static_cast<std::uint64_t>(scenario.settings.seed)),
      amplitude_changes_(scenario.amplitude_changes) {
  if (scenario.broken) broken_.emplace(*scenario.broken);
  const double cint = settings_.communication_interval_s;
  time_tolerance_s_ = kRelativeTimeTolerance * cint;
  last_instant_ = static_cast<std::int64_t>(std::ceil(settings_.duration_s / cint - kRelativeTimeTolerance));
  substeps_ = static_cast<int>(std::ceil(cint / scenario.h_max_s - kRelativeTimeTolerance));
  next_pulse_s_ = settings_.first_pulse_time_s;
}

Result<Flight> Flight::Start(const Scenario& scenario) {
  AUGUR_RETURN_IF_ERROR(scenario.Validate());
  AircraftParameters nominal = scenario.aircraft;
  const FlightSettings& s = scenario.settings;
  ControlReferences refs{s.elevator_trim_rad, s.thrust_trim_lbf, s.pitch_trim_rad, s.speed_trim_ft_s};
  AUGUR_ASSIGN_OR_RETURN(auto trim, Trim(nominal, s, refs));

  Flight flight(scenario, AircraftModel(nominal));
  flight.trim_ = std::move(trim);
  flight.refs_ = refs;
  flight.state_ = InitialState(nominal);
  flight.RunInstant();
  return flight;
}

// The DYNAMIC section at one communication instant.
void Flight::RunDynamic(double t) {
  const AircraftParameters& p = model_.parameters();
  const FlightSettings& s = settings_;
  const double dez = p.elevator_reference_rad, trz = p.thrust_reference_lbf;
  while (next_amplitude_change_ < amplitude_changes_.size() &&
         Reached(t, amplitude_changes_[next_amplitude_change_].time_s))
    amplitude_ = amplitude_changes_[next_amplitude_change_++].factor;
  const double dde = amplitude_ * p.elevator_pulse_rad, dtr = amplitude_ * p.thrust_pulse_lbf;
  const auto step = [&](double at_s) { return Reached(t, at_s) ? 1.0 : 0.0; };  // ACSL STEP
  const auto pulse = [&](double interval_s) {
    if (!Reached(t, next_pulse_s_)) return;
    // Draw order fixed by DESIGN §3: the interval, then PDE, then PTR.
    next_pulse_s_ += interval_s * random_.Uniform(s.pulse_spread_low, s.pulse_spread_high);
    pde_ = std::trunc(random_.Uniform(1.0, 3.9999));
    ptr_ = std::trunc(random_.Uniform(1.0, 3.9999));
    refs_.elevator_trim_rad = dez + (pde_ - 2.0) * dde;
    refs_.thrust_trim_lbf = trz + (ptr_ - 2.0) * dtr;
  };

  switch (s.driving()) {
    case DrivingFunction::kUndriven:
      refs_.elevator_trim_rad = dez;
      refs_.thrust_trim_lbf = trz;
      break;
    case DrivingFunction::kSteps:
      refs_.elevator_trim_rad = dez + s.elevator_step1_rad * step(s.elevator_step1_time_s) +
                                s.elevator_step2_rad * step(s.elevator_step2_time_s) +
                                s.elevator_step3_rad * step(s.elevator_step3_time_s);
      refs_.thrust_trim_lbf = trz + s.thrust_step1_lbf * step(s.thrust_step1_time_s) +
                              s.thrust_step2_lbf * step(s.thrust_step2_time_s) +
                              s.thrust_step3_lbf * step(s.thrust_step3_time_s);
      break;
    case DrivingFunction::kShaken: pulse(p.pulse_interval_s); break;
    case DrivingFunction::kHarmonic:
      pde_ = std::sin(s.elevator_frequency_rad_s * t);
      refs_.elevator_trim_rad = dez + pde_ * dde;
      ptr_ = std::sin(s.thrust_frequency_rad_s * t);
      refs_.thrust_trim_lbf = trz + ptr_ * dtr;
      break;
    case DrivingFunction::kNormalSteps: pulse(s.normal_pulse_interval_s); break;
  }

  // B1: from TBREAK on the broken set is in force. (The listing reaches B1 in INPT 2
  // and 4 only at pulse instants; the thesis's accident happens at TBREAK itself, so
  // the switch is checked at every instant.) THTRIM and UTRIM keep their values.
  if (broken_ && !accident_happened_ && Reached(t, s.accident_time_s)) {
    model_ = *broken_;
    accident_happened_ = true;
  }
}

void Flight::RunInstant() {
  const double t = static_cast<double>(instant_) * settings_.communication_interval_s;
  const Evaluation e = model_.Evaluate(refs_, state_);
  RunDynamic(t);
  record_ = Record{.t_s = t,
                   .pde = pde_,
                   .ptr = ptr_,
                   .elevator_rad = e.elevator_rad,
                   .elevator_trim_rad = refs_.elevator_trim_rad,
                   .thrust_lbf = e.thrust_lbf,
                   .thrust_trim_lbf = refs_.thrust_trim_lbf,
                   .lift_lbf = e.lift_lbf,
                   .drag_lbf = e.drag_lbf,
                   .airspeed_ft_s = state_.airspeed_ft_s,
                   .flight_path_rad = state_.flight_path_rad,
                   .pitch_rad = state_.pitch_rad,
                   .pitch_rate_rad_s = state_.pitch_rate_rad_s,
                   .alpha_rad = e.alpha_rad,
                   .altitude_ft = state_.altitude_ft,
                   .range_ft = state_.range_ft};
}

Status Flight::Advance() {
  if (finished()) return Status::FailedPrecondition("the flight has reached TMX");
  const double h = settings_.communication_interval_s / substeps_;
  const State x = model_.Integrate(refs_, state_, h, substeps_);
  const double t_next = static_cast<double>(instant_ + 1) * settings_.communication_interval_s;
  if (!Healthy(x)) {
    last_instant_ = instant_;  // nothing more to fly
    return Status::Internal("the flight diverged before t=" + FormatNumber(t_next) + " s (airspeed " +
                            FormatNumber(x.airspeed_ft_s) + " ft/s)");
  }
  state_ = x;
  ++instant_;
  RunInstant();
  return Status::Ok();
}

Result<std::vector<Record>> Simulate(const Scenario& scenario) {
  AUGUR_ASSIGN_OR_RETURN(auto flight, Flight::Start(scenario));
  std::vector<Record> records;
  records.reserve(static_cast<std::size_t>(flight.last_instant()) + 1);
  records.push_back(flight.record());
  while (!flight.finished()) {
    AUGUR_RETURN_IF_ERROR(flight.Advance());
    records.push_back(flight.record());
  }
  return records;
}

}  // namespace augur::plant
