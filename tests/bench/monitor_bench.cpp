// The monitor's speed. Targets (issue 4): one monitor step per aircraft per sample in
// at most 1 µs in the nominal state; a consultation of the five-model library in at
// most 1 ms.
//
// Everything but the timed call is set up once: the thesis's library learned from the
// plant, a normal B4 flight (INPT=4, CINT=1 s) and a B747 accident, as augur-eval flies
// them. The nominal benchmarks start from a monitor that has learned the normal flight
// and time AircraftMonitor::Observe over the rest of it, sample by sample (a row of
// the B4 model every 6 samples, so a step is the mean over the grid's phases). The
// Interleaved variant feeds each sample to many monitors in turn, so each step finds
// its aircraft's state out of cache as a service watching a fleet would.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "augur/library/learning.h"
#include "augur/library/model_validation.h"
#include "augur/plant/aircraft_catalog.h"
#include "augur/plant/flight.h"
#include "augur/plant/recording.h"
#include "augur/service/aircraft_monitor.h"
#include "augur/service/consultation.h"
#include "augur/telemetry_channels.h"

namespace {

using namespace augur;
using service::AircraftMonitor;
using service::MonitorState;
using service::TelemetrySample;

// Any failure of the set-up is a broken benchmark, not a figure.
template <class T>
T Must(Result<T> result, const char* what) {
  if (!result.ok()) {
    std::fprintf(stderr, "augur-bench-monitor: %s: %s\n", what, result.status().message().c_str());
    std::exit(1);
  }
  return std::move(result).value();
}

// As augur-eval flies them: B4 in normal flight, CINT = 1 s, broken at `accident_s`.
std::vector<TelemetrySample> Fly(std::optional<std::string> broken, double accident_s, double duration_s, double seed) {
  plant::Scenario s;
  if (broken) {
    s.broken = Must(plant::LoadAircraft(*broken), "the broken aircraft");
    s.settings.accident_time_s = accident_s;
  }
  s.settings.driving_function = 4;
  s.settings.communication_interval_s = 1;
  s.settings.seed = seed;
  s.settings.duration_s = duration_s;
  const auto records = Must(plant::Simulate(s), "the flight");
  std::vector<TelemetrySample> samples;
  samples.reserve(records.size());
  for (const auto& r : records) {
    TelemetrySample sample;
    sample.time_s = r.t_s;
    CopyTelemetryChannels(r, sample);
    samples.push_back(sample);
  }
  return samples;
}

// The thesis's library (thesis 5.5), learned once per run.
std::shared_ptr<const library::LibrarySnapshot> Library() {
  static const auto snapshot = [] {
    auto s = std::make_shared<library::LibrarySnapshot>();
    for (const auto& model : Must(library::LearnThesisLibrary({}), "learning the library")) {
      s->all.push_back(model);
      s->models.push_back({model, Must(library::ToGenerativeModel(model), "a library model")});
    }
    return std::shared_ptr<const library::LibrarySnapshot>(std::move(s));
  }();
  return snapshot;
}

// A monitor that has just entered the nominal state, and the samples of the same normal
// flight that follow while it stays there.
struct NominalFlight {
  AircraftMonitor monitor;
  std::vector<TelemetrySample> rest;
};

// Four hours of normal flight; the seed raises no false alarm in it, and the timed
// samples stop at the first one that would leave the nominal state anyway.
const NominalFlight& Nominal() {
  static const NominalFlight flight = [] {
    const auto samples = Fly(std::nullopt, 0, 1200 + 4 * 3600, 7);
    auto monitor = Must(AircraftMonitor::Create(0, Library(), {}), "the monitor");
    std::size_t i = 0;
    while (i < samples.size() && monitor.state() != MonitorState::kNominal)
      Must(monitor.Observe(samples[i++]), "a sample");
    const AircraftMonitor nominal = monitor;
    std::size_t end = i;
    while (end < samples.size() && monitor.state() == MonitorState::kNominal)
      Must(monitor.Observe(samples[end++]), "a sample");
    if (monitor.state() != MonitorState::kNominal) --end;
    if (end - i < 3600) {
      std::fprintf(stderr, "augur-bench-monitor: the flight left the nominal state after %zu samples\n", end - i);
      std::exit(1);
    }
    return NominalFlight{
        nominal,
        {samples.begin() + static_cast<std::ptrdiff_t>(i), samples.begin() + static_cast<std::ptrdiff_t>(end)}};
  }();
  return flight;
}

void BM_MonitorStepNominal(benchmark::State& state) {
  const NominalFlight& flight = Nominal();
  for (auto _ : state) {
    state.PauseTiming();
    AircraftMonitor monitor = flight.monitor;
    state.ResumeTiming();
    for (const auto& sample : flight.rest) {
      auto events = monitor.Observe(sample);
      benchmark::DoNotOptimize(events);
    }
  }
  const auto samples = static_cast<double>(flight.rest.size());
  state.counters["samples"] = samples;
  state.counters["samples_per_s"] = benchmark::Counter(samples, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["time_per_sample"] =
      benchmark::Counter(samples, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_MonitorStepNominal)->Unit(benchmark::kMillisecond);

// state.range(0) aircraft, each with a monitor of its own, sample by sample in turn.
void BM_MonitorStepNominalInterleaved(benchmark::State& state) {
  const NominalFlight& flight = Nominal();
  const auto aircraft = static_cast<std::size_t>(state.range(0));
  // About the same number of steps whatever the fleet, so every size runs in seconds.
  const std::size_t samples = std::min(flight.rest.size(), std::max<std::size_t>(600, 360000 / aircraft));
  for (auto _ : state) {
    state.PauseTiming();
    std::vector<AircraftMonitor> fleet(aircraft, flight.monitor);
    state.ResumeTiming();
    for (std::size_t i = 0; i < samples; ++i)
      for (auto& monitor : fleet) {
        auto events = monitor.Observe(flight.rest[i]);
        benchmark::DoNotOptimize(events);
      }
  }
  const double steps = static_cast<double>(samples * aircraft);
  state.counters["samples_per_s"] = benchmark::Counter(steps, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["time_per_sample"] =
      benchmark::Counter(steps, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_MonitorStepNominalInterleaved)->Arg(10)->Arg(100)->Arg(1000)->Unit(benchmark::kMillisecond);

// What the monitor collects after a B747 accident (augur-eval recognize): the samples
// from the accident + 600 s on, for the span every model needs.
const std::vector<TelemetrySample>& Collected() {
  static const std::vector<TelemetrySample> collected = [] {
    const service::ConsultationConfig config;
    const double start = 6000 + 600;
    const double span = service::RequiredSpan_s(*Library(), config);
    std::vector<TelemetrySample> out;
    for (const auto& s : Fly("B747", 6000, start + span + 1, 1))
      if (s.time_s >= start) out.push_back(s);
    return out;
  }();
  return collected;
}

void BM_ConsultFiveModelsAugur(benchmark::State& state) {
  const auto library = Library();
  const auto& collected = Collected();
  for (auto _ : state) {
    auto result = service::ConsultAugur(collected, *library, {}, {}, {});
    benchmark::DoNotOptimize(result);
  }
  state.counters["models"] = static_cast<double>(library->models.size());
  state.counters["samples"] = static_cast<double>(collected.size());
  state.counters["consultations_per_s"] = benchmark::Counter(1, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_ConsultFiveModelsAugur)->Unit(benchmark::kMillisecond);

void BM_ConsultFiveModelsThesis(benchmark::State& state) {
  const auto library = Library();
  const auto& collected = Collected();
  for (auto _ : state) {
    auto result = service::ConsultThesis(collected, *library, {}, {});
    benchmark::DoNotOptimize(result);
  }
  state.counters["models"] = static_cast<double>(library->models.size());
  state.counters["samples"] = static_cast<double>(collected.size());
  state.counters["consultations_per_s"] = benchmark::Counter(1, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_ConsultFiveModelsThesis)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
