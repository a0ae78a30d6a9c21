// The thesis's flights as scenarios, one helper each, for the plant's tests.
#pragma once

#include <gtest/gtest.h>

#include <string_view>
#include <vector>

#include "augur/plant/aircraft_catalog.h"
#include "augur/plant/flight.h"

namespace augur::plant::testing {

inline AircraftParameters Shipped(std::string_view name) {
  auto set = LoadAircraft(name);
  EXPECT_TRUE(set.ok()) << set.status().message();
  return set.ok() ? *set : AircraftParameters{};
}

inline std::vector<Record> Fly(const Scenario& scenario) {
  auto records = Simulate(scenario);
  EXPECT_TRUE(records.ok()) << records.status().message();
  return records.ok() ? *records : std::vector<Record>{};
}

// Thesis 4.3: the shaken flight the optimal masks are learned from.
inline Scenario ShakenFlight(double seed) {
  Scenario s;
  s.settings.driving_function = 2;
  s.settings.duration_s = 15000.0;
  s.settings.communication_interval_s = 6.0;
  s.settings.seed = seed;
  return s;
}

// Figures 2.3 / 4.1: INPT=1 step responses at CINT=0.1, one step at t = 10 s.
inline Scenario ElevatorStep() {
  Scenario s;
  s.settings.driving_function = 1;
  s.settings.duration_s = 200.0;
  s.settings.communication_interval_s = 0.1;
  s.settings.thrust_step1_lbf = 0.0;  // DTR1=0: the elevator step DDE1=-0.001 alone
  return s;
}
inline Scenario ThrustStep() {
  Scenario s = ElevatorStep();
  s.settings.elevator_step1_rad = 0.0;   // DDE1=0
  s.settings.thrust_step1_lbf = 3000.0;  // DTR1 at TTR1=10
  s.settings.thrust_step1_time_s = 10.0;
  return s;
}

// An undriven B4 cruise that becomes `broken` at `tbreak_s`.
inline Scenario Accident(std::string_view broken, double tbreak_s, double tmx_s, double cint_s) {
  Scenario s;
  s.broken = Shipped(broken);
  s.settings.accident_time_s = tbreak_s;
  s.settings.duration_s = tmx_s;
  s.settings.communication_interval_s = cint_s;
  return s;
}

}  // namespace augur::plant::testing
