// The engine's speed (issue 3). Targets on this 2-core machine:
//  (a) the thesis problem — 2501 rows, 5 variables, 3 outputs, complexity ≤ 5, 2379
//      masks — in at most 4 ms on one core;
//  (b) a large problem — 10 variables (7 inputs, 3 outputs), depth 3, complexity ≤ 6,
//      10,000 rows, about 1.5 million masks — in at most 8 s with 2 workers;
//  (c) one `ennustus` step with three masks on a 1000-row past in at most 1 µs.
// The Rows and Complexity families show how the cost grows.
#include <benchmark/benchmark.h>

#include <cstdint>
#include <vector>

#include "augur/plant/flight.h"
#include "augur/reasoning/forecaster.h"
#include "augur/reasoning/mask_search.h"
#include "augur/reasoning/recoding.h"

namespace {

using namespace augur::reasoning;

// The thesis's shaken flight {pde ptr l d γ}, rekoded (thesis 4.3).
struct ThesisProblem {
  SourceModel model;
  QualitativeSeries series;
};

ThesisProblem ShakenFlight() {
  augur::plant::Scenario s;
  s.settings.driving_function = 2;
  s.settings.duration_s = 15000;
  s.settings.communication_interval_s = 6;
  const auto records = *augur::plant::Simulate(s);
  auto column = [&](double augur::plant::Record::*m) {
    std::vector<double> v;
    for (const auto& r : records) v.push_back(r.*m);
    return v;
  };
  std::vector<std::vector<Level>> columns{*LevelsFromNumbers(column(&augur::plant::Record::pde), 3),
                                          *LevelsFromNumbers(column(&augur::plant::Record::ptr), 3)};
  for (auto m :
       {&augur::plant::Record::lift_lbf, &augur::plant::Record::drag_lbf, &augur::plant::Record::flight_path_rad}) {
    const auto values = column(m);
    columns.push_back(*Rekode(values, 3)->Recode(values));
  }
  return {*SourceModel::Create({{"pde", Role::kInput, 3},
                                {"ptr", Role::kInput, 3},
                                {"l", Role::kOutput, 3},
                                {"d", Role::kOutput, 3},
                                {"gamma", Role::kOutput, 3}}),
          *QualitativeSeries::FromColumns({3, 3, 3, 3, 3}, std::move(columns))};
}

// Random 3-level inputs and outputs that depend on past inputs and outputs with noise,
// so the behaviour tables fill like real data rather than collapsing to a few states.
ThesisProblem LargeProblem(int rows) {
  std::vector<Variable> variables;
  for (int i = 0; i < 7; ++i) variables.push_back({"u" + std::to_string(i), Role::kInput, 3});
  for (int i = 0; i < 3; ++i) variables.push_back({"y" + std::to_string(i), Role::kOutput, 3});
  std::uint64_t state = 12345;
  auto next = [&] {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<int>((state >> 33) % 3);
  };
  std::vector<std::vector<Level>> columns(10);
  for (int t = 0; t < rows; ++t) {
    for (int i = 0; i < 7; ++i) columns[i].push_back(static_cast<Level>(next() + 1));
    for (int k = 0; k < 3; ++k) {
      const int past = t == 0 ? 1 : columns[7 + k].back() - 1;
      const int drive = (columns[k].back() + columns[k + 3].back() + past) % 3;
      columns[7 + k].push_back(static_cast<Level>((next() == 0 ? next() : drive) + 1));
    }
  }
  return {*SourceModel::Create(variables),
          *QualitativeSeries::FromColumns(std::vector<int>(10, 3), std::move(columns))};
}

void ReportSearch(benchmark::State& state, const std::vector<MaskSearchResult>& results) {
  std::int64_t masks = 0, visits = 0;
  for (const auto& r : results) {
    masks += r.masks_evaluated;
    visits += r.row_visits;
  }
  state.counters["masks"] = static_cast<double>(masks);
  state.counters["masks_per_s"] =
      benchmark::Counter(static_cast<double>(masks), benchmark::Counter::kIsIterationInvariantRate);
  state.counters["row_visits_per_s"] =
      benchmark::Counter(static_cast<double>(visits), benchmark::Counter::kIsIterationInvariantRate);
}

// (a) Target ≤ 4 ms.
void BM_ThesisProblemOneCore(benchmark::State& state) {
  const auto problem = ShakenFlight();
  const auto candidates = *OmhisCandidates(problem.model, 2);
  std::vector<MaskSearchResult> results;
  for (auto _ : state) {
    auto r = SearchOptimalMasks(problem.model, problem.series, candidates, {.max_complexity = 5});
    benchmark::DoNotOptimize(r);
    results = std::move(*r);
  }
  ReportSearch(state, results);
}
BENCHMARK(BM_ThesisProblemOneCore)->Unit(benchmark::kMillisecond);

// (b) Target ≤ 8 s with 2 workers (wall time).
void BM_LargeProblemTwoWorkers(benchmark::State& state) {
  const auto problem = LargeProblem(static_cast<int>(state.range(0)));
  const auto candidates = *OmhisCandidates(problem.model, 3);
  const int complexity = static_cast<int>(state.range(1));
  const int workers = static_cast<int>(state.range(2));
  std::vector<MaskSearchResult> results;
  for (auto _ : state) {
    auto r = SearchOptimalMasks(problem.model, problem.series, candidates,
                                {.max_complexity = complexity, .workers = workers});
    benchmark::DoNotOptimize(r);
    results = std::move(*r);
  }
  ReportSearch(state, results);
}
BENCHMARK(BM_LargeProblemTwoWorkers)
    ->ArgNames({"rows", "complexity", "workers"})
    ->Args({10000, 6, 2})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(1);

// How the cost grows: rows (thesis problem shape) and complexity (large problem shape),
// one core.
void BM_ThesisShapeByRows(benchmark::State& state) {
  const auto problem = LargeProblem(static_cast<int>(state.range(0)));
  // The thesis's shape on synthetic data: 2 inputs and 3 outputs of the 10 variables.
  auto model = *SourceModel::Create({{"u0", Role::kInput, 3},
                                     {"u1", Role::kInput, 3},
                                     {"y0", Role::kOutput, 3},
                                     {"y1", Role::kOutput, 3},
                                     {"y2", Role::kOutput, 3}});
  std::vector<std::vector<Level>> columns;
  for (int c : {0, 1, 7, 8, 9}) columns.emplace_back(problem.series.column(c).begin(), problem.series.column(c).end());
  auto series = *QualitativeSeries::FromColumns({3, 3, 3, 3, 3}, std::move(columns));
  const auto candidates = *OmhisCandidates(model, 2);
  std::vector<MaskSearchResult> results;
  for (auto _ : state) {
    auto r = SearchOptimalMasks(model, series, candidates, {.max_complexity = 5});
    benchmark::DoNotOptimize(r);
    results = std::move(*r);
  }
  ReportSearch(state, results);
}
BENCHMARK(BM_ThesisShapeByRows)
    ->ArgName("rows")
    ->Arg(1000)
    ->Arg(2500)
    ->Arg(10000)
    ->Arg(40000)
    ->Unit(benchmark::kMillisecond);

void BM_LargeShapeByComplexity(benchmark::State& state) {
  const auto problem = LargeProblem(10000);
  const auto candidates = *OmhisCandidates(problem.model, 3);
  std::vector<MaskSearchResult> results;
  for (auto _ : state) {
    auto r = SearchOptimalMasks(problem.model, problem.series, candidates,
                                {.max_complexity = static_cast<int>(state.range(0))});
    benchmark::DoNotOptimize(r);
    results = std::move(*r);
  }
  ReportSearch(state, results);
}
BENCHMARK(BM_LargeShapeByComplexity)->ArgName("complexity")->DenseRange(2, 5)->Unit(benchmark::kMillisecond);

// (c) Target ≤ 1 µs per step: forecast three outputs, compare, append the measured row.
void BM_EnnustusStepThreeMasks(benchmark::State& state) {
  const auto problem = ShakenFlight();
  const SourceModel& model = problem.model;
  // Thesis 4.4 optima m_l, m_d, m_γ.
  auto masks = [&] {
    return std::vector<Mask>{*Mask::FromCells(model, 3, {{0, 0}, {0, 4}, {1, 0}, {1, 1}}, {2, 2}),
                             *Mask::FromCells(model, 3, {{0, 0}, {1, 0}, {1, 1}, {1, 3}}, {2, 3}),
                             *Mask::FromCells(model, 3, {{1, 0}, {1, 4}}, {2, 4})};
  };
  const auto past = *problem.series.Slice(0, 1000);
  std::vector<std::vector<int>> rows;
  for (int r = 1000; r < problem.series.rows(); ++r) {
    std::vector<int> row;
    for (int c = 0; c < 5; ++c) row.push_back(problem.series.at(r, c));
    rows.push_back(row);
  }
  auto forecaster = *Forecaster::Create(model, masks(), past, 555);
  std::size_t next = 0;
  for (auto _ : state) {
    if (next == rows.size()) {
      // Start again from the 1000-row past so every step sees a past of 1000..2500 rows.
      state.PauseTiming();
      forecaster = *Forecaster::Create(model, masks(), past, 555);
      next = 0;
      state.ResumeTiming();
    }
    auto step = forecaster.Ennustus(rows[next++]);
    benchmark::DoNotOptimize(step);
  }
}
BENCHMARK(BM_EnnustusStepThreeMasks)->Unit(benchmark::kNanosecond);

}  // namespace

BENCHMARK_MAIN();
