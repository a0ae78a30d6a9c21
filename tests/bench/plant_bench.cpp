// The plant's speed. Target (issue 2): the thesis's detection flight — 16,100 s at
// CINT = 1 s, h_max = 0.1 s, every column recorded — in at most 20 ms.
#include <benchmark/benchmark.h>

#include "augur/plant/aircraft_catalog.h"
#include "augur/plant/flight.h"
#include "augur/plant/recording.h"

namespace {

using namespace augur::plant;

// Thesis 5.6: B4 in normal flight (INPT=4) that becomes B747 at 6000 s.
Scenario DetectionFlight() {
  Scenario s;
  s.broken = *LoadAircraft("B747");
  s.settings.driving_function = 4;
  s.settings.duration_s = 16100.0;
  s.settings.communication_interval_s = 1.0;
  s.settings.accident_time_s = 6000.0;
  return s;
}

void BM_DetectionFlightRecords(benchmark::State& state) {
  const Scenario s = DetectionFlight();
  for (auto _ : state) {
    auto records = Simulate(s);
    benchmark::DoNotOptimize(records);
  }
  state.counters["sim_s_per_s"] =
      benchmark::Counter(s.settings.duration_s, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["rk4_steps_per_s"] =
      benchmark::Counter(s.settings.duration_s / 0.1, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_DetectionFlightRecords)->Unit(benchmark::kMillisecond);

void BM_DetectionFlightCsv(benchmark::State& state) {
  const Scenario s = DetectionFlight();
  for (auto _ : state) {
    auto csv = FormatCsv(*Simulate(s));
    benchmark::DoNotOptimize(csv);
  }
}
BENCHMARK(BM_DetectionFlightCsv)->Unit(benchmark::kMillisecond);

void BM_FormatCsvOnly(benchmark::State& state) {
  const auto records = *Simulate(DetectionFlight());
  for (auto _ : state) {
    auto csv = FormatCsv(records);
    benchmark::DoNotOptimize(csv);
  }
  state.counters["rows_per_s"] =
      benchmark::Counter(static_cast<double>(records.size()), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_FormatCsvOnly)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
