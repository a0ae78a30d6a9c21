#include "augur/plant/linearization.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "augur/number_text.h"

namespace augur::plant {
namespace {

// The linearized states, in the order of the thesis's A matrix.
constexpr std::array<double State::*, 4> kStates = {&State::flight_path_rad, &State::pitch_rate_rad_s,
                                                    &State::pitch_rad, &State::airspeed_ft_s};

Eigen::Vector4d RatesOf(const AircraftModel& model, const ControlReferences& refs, const State& x) {
  const State r = model.Rates(refs, x);
  Eigen::Vector4d v;
  for (int i = 0; i < 4; ++i) v[i] = r.*kStates[i];
  return v;
}

Eigen::Matrix4d Jacobian(const AircraftModel& model, const ControlReferences& refs, const State& x) {
  Eigen::Matrix4d a;
  for (int j = 0; j < 4; ++j) {
    const double delta = 1e-6 * std::max(1.0, std::abs(x.*kStates[j]));
    State up = x, down = x;
    up.*kStates[j] += delta;
    down.*kStates[j] -= delta;
    a.col(j) = (RatesOf(model, refs, up) - RatesOf(model, refs, down)) / (2.0 * delta);
  }
  return a;
}

// Settling: long enough for the slowest library model (τ ≈ 38 s) many times over.
constexpr double kSettleDuration_s = 3000.0;
constexpr int kNewtonIterations = 20;
constexpr double kEquilibriumTolerance = 1e-12;

}  // namespace

Linearization Linearize(const AircraftModel& model, const ControlReferences& refs, const State& x) {
  Linearization lin;
  lin.a = Jacobian(model, refs, x);
  const Eigen::EigenSolver<Eigen::Matrix4d> solver(lin.a, /*computeEigenvectors=*/false);
  for (int i = 0; i < 4; ++i) lin.eigenvalues.push_back(solver.eigenvalues()[i]);
  std::sort(lin.eigenvalues.begin(), lin.eigenvalues.end(),
            [](auto l, auto r) { return l.real() != r.real() ? l.real() > r.real() : l.imag() > r.imag(); });
  for (const auto& lambda : lin.eigenvalues)
    if (lambda.imag() >= 0.0) lin.time_constants_s.push_back(-1.0 / lambda.real());
  const bool stable =
      std::all_of(lin.eigenvalues.begin(), lin.eigenvalues.end(), [](auto l) { return l.real() < 0.0; });
  if (stable) lin.sampling_interval_s = std::round(lin.time_constants_s.front() / 2.0);
  return lin;
}

Result<OperatingPoint> SettleAfterAccident(const Scenario& scenario) {
  if (!scenario.broken) return Status::InvalidArgument("settling after an accident needs a broken model");
  Scenario settle = scenario;
  settle.settings.driving_function = static_cast<double>(DrivingFunction::kUndriven);
  settle.settings.accident_time_s = 0.0;
  settle.settings.communication_interval_s = 1.0;
  settle.settings.duration_s = kSettleDuration_s;
  AUGUR_ASSIGN_OR_RETURN(auto flight, Flight::Start(settle));
  while (!flight.finished()) AUGUR_RETURN_IF_ERROR(flight.Advance());

  OperatingPoint point{flight.model(), flight.references(), flight.state()};
  for (int i = 0; i < kNewtonIterations; ++i) {
    const Eigen::Vector4d f = RatesOf(point.model, point.references, point.state);
    if (f.cwiseAbs().maxCoeff() < kEquilibriumTolerance) return point;
    const Eigen::Vector4d dx = Jacobian(point.model, point.references, point.state).partialPivLu().solve(f);
    for (int j = 0; j < 4; ++j) point.state.*kStates[j] -= dx[j];
  }
  const double residual = RatesOf(point.model, point.references, point.state).cwiseAbs().maxCoeff();
  if (residual < 1e-9) return point;
  return Status::Internal("the broken model does not settle to an equilibrium (largest rate " + FormatNumber(residual) +
                          " after " + FormatNumber(kSettleDuration_s) + " s)");
}

}  // namespace augur::plant
