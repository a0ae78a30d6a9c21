// The evaluation harness behind augur-eval: seeded flights of the plant, flown
// in-process, watched by the monitor, and what its decisions were worth.
//
// Detection runs the nominal watch of the library's cruise model over a normal flight
// (INPT=4, CINT=1 s) that breaks at `accident_s`: the delay from the accident to the
// first alarm after it; over a flight without an accident, the alarm episodes (runs of
// consecutive alarm rows) per hour of watched flight. Recognition collects the data of
// the broken aircraft after the stabilisation time and consults the library as the
// monitor would: the top hypothesis per flight, or "unrecognised".
//
// Thread safety: the functions are reentrant; `threads` workers fly the seeds.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "augur/library/library_reader.h"
#include "augur/plant/flight.h"
#include "augur/plant/parameters.h"
#include "augur/plant/sensors.h"
#include "augur/service/aircraft_monitor.h"
#include "augur/service/likelihood_watch.h"
#include "augur/status.h"
#include "parallel.h"

namespace augur::service::eval {

struct EvalFlight {
  plant::AircraftParameters aircraft;               // B4
  std::optional<plant::AircraftParameters> broken;  // the true condition; none: normal flight
  std::string truth;                                // its name ("normal" without accident)
  double accident_s = 6000;
  double duration_s = 0;         // 0: long enough for the evaluation
  plant::SensorProfile sensors;  // between the aircraft and the monitor (exact by default)
  bool pilot_levels = true;      // false: the monitor gets pde = ptr = 0, unknown
};

// The evaluation's normal flight (thesis 5.6: INPT=4, CINT=1 s) of `aircraft`, broken
// into `broken` if given (the caller sets the accident's time), from `seed`.
plant::Scenario NormalFlight(const plant::AircraftParameters& aircraft,
                             const std::optional<plant::AircraftParameters>& broken, std::uint64_t seed,
                             double duration_s);

struct EvalOptions {
  std::uint64_t first_seed = 1;
  std::uint64_t last_seed = 20;
  int threads = 2;
  MonitorConfig monitor;  // monitor.detector.mode: the decision rules measured
};

struct DetectionReport {
  std::vector<std::optional<double>> delay_s;  // per seed; none: not detected
  int alarm_episodes = 0;                      // before the accident (or in the whole flight)
  double watched_hours = 0;
  double false_alarms_per_hour() const { return watched_hours > 0 ? alarm_episodes / watched_hours : 0; }
};

// What the monitor made of one accident flight.
struct RecognitionOutcome {
  std::optional<double> alarm_s;    // the first alarm after the accident
  std::string top;                  // the recognised model, "unrecognised" or "undetected"
  std::optional<double> decided_s;  // when the monitor decided
  std::optional<ConsultationResult> decision;
  // Every consultation after the alarm: its time and the models best first.
  std::vector<std::pair<double, std::vector<std::string>>> rankings;
};

struct RecognitionReport {
  std::map<std::string, int> top;  // top hypothesis ("unrecognised") -> flights
  std::vector<RecognitionOutcome> per_seed;
  int flights = 0;
  double accident_s = 0;
  double accuracy(const std::string& truth) const {
    const auto it = top.find(truth);
    return flights ? (it == top.end() ? 0.0 : it->second / static_cast<double>(flights)) : 0.0;
  }
  // From the accident to the decision, for the flights whose decision was `truth`.
  std::vector<double> time_to_recognition_s(const std::string& truth) const;
};

// One flight watched by the full monitor (state machine), every event in order: the
// example flight of a report, and the demo.
Result<std::vector<MonitorEvent>> TraceFlight(const EvalFlight& flight, const library::LibrarySnapshot& library,
                                              std::uint64_t seed, const MonitorConfig& config);

// The example flight of a report: every row the initial model judged (what it saw,
// its outputs' names) and every event of the monitor, in time order.
struct ExampleFlight {
  std::vector<std::string> outputs;
  std::vector<Judgement> rows;
  std::vector<MonitorEvent> events;
};
Result<ExampleFlight> FlyExample(const EvalFlight& flight, const library::LibrarySnapshot& library, std::uint64_t seed,
                                 const MonitorConfig& config);

Result<DetectionReport> EvaluateDetection(const EvalFlight& flight, const library::LibrarySnapshot& library,
                                          const EvalOptions& options, const Progress& progress = {});
Result<RecognitionReport> EvaluateRecognition(const EvalFlight& flight, const library::LibrarySnapshot& library,
                                              const EvalOptions& options, const Progress& progress = {});

}  // namespace augur::service::eval
