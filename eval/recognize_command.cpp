// augur-eval recognize: what the monitor decides after accidents, per true condition,
// for Augur's rules and (with --compare) the alternatives side by side.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <limits>

#include "augur/json.h"
#include "commands.h"

namespace augur::service::eval {
namespace {

// The decision that is right for `truth`: the model itself, or "unrecognised" for an
// accident the library does not hold.
std::string RightDecision(const std::string& truth, const library::LibrarySnapshot& library) {
  return library.Find(truth) ? truth : "unrecognised";
}

struct Method {
  std::string name;
  MonitorConfig config;
};

// Augur's rules as configured, the thesis's, and one variant per idea Augur's rules
// combine, so each idea's share of the result can be read off.
std::vector<Method> Methods(const MonitorConfig& augur, bool compare) {
  std::vector<Method> methods{{"augur", augur}};
  if (!compare) return methods;
  methods.push_back({"thesis (chapter 5)", augur});
  methods.back().config.detector.mode = DecisionMode::kThesis;
  methods.push_back({"augur, one consultation on complete data", augur});
  methods.back().config.scoring.early_accept_bits = std::numeric_limits<double>::lowest();  // never early
  methods.push_back({"augur, no excitation scaling", augur});
  methods.back().config.scoring.scale_excitation = false;
  methods.push_back({"augur, surprise only (no level divergence)", augur});
  methods.back().config.scoring.level_weight = 0;
  methods.push_back({"augur, operating point ignored", augur});
  methods.back().config.scoring.max_operating_shift = std::numeric_limits<double>::infinity();
  return methods;
}

struct CaseResult {
  std::string truth, right;
  RecognitionReport report;
};

void PrintJson(const std::vector<std::string>& columns, const std::vector<CaseResult>& cases,
               const std::vector<std::pair<std::string, std::vector<CaseResult>>>& others, const EvalOptions& options) {
  json::Writer w;
  w.BeginObject().Key("mode").String(DecisionModeName(options.monitor.detector.mode));
  const auto counts = [&](const RecognitionReport& r) {
    w.BeginObject();
    for (const auto& c : columns) w.Key(c).Int(r.top.count(c) ? r.top.at(c) : 0);
    w.EndObject();
  };
  const auto times = [&](const CaseResult& c) {
    const auto t = c.report.time_to_recognition_s(c.right);
    w.BeginObject();
    if (!t.empty()) {
      const Stats s = Summarise(t);
      w.Key("median").Number(s.median).Key("p95").Number(s.p95).Key("max").Number(s.max);
    }
    w.EndObject();
  };
  w.Key("confusion").BeginObject();
  for (const auto& c : cases) w.Key(c.truth), counts(c.report);
  w.EndObject().Key("accuracy").BeginObject();
  for (const auto& c : cases) w.Key(c.truth).Number(c.report.accuracy(c.right));
  w.EndObject().Key("time_to_recognition_s").BeginObject();
  for (const auto& c : cases) w.Key(c.truth), times(c);
  w.EndObject().Key("flights").BeginObject();
  for (const auto& c : cases) {
    w.Key(c.truth).BeginArray();
    for (std::size_t i = 0; i < c.report.per_seed.size(); ++i) {
      const auto& o = c.report.per_seed[i];
      w.BeginObject().Key("seed").Int(static_cast<std::int64_t>(options.first_seed + i)).Key("decision").String(o.top);
      w.Key("detection_delay_s");
      o.alarm_s ? w.Number(*o.alarm_s - c.report.accident_s) : w.Null();
      w.Key("time_to_decision_s");
      o.decided_s ? w.Number(*o.decided_s - c.report.accident_s) : w.Null();
      w.Key("scores").BeginObject();
      if (o.decision)
        for (const auto& m : o.decision->ranked)
          if (m.verdict != Verdict::kNotTried)
            w.Key(m.model)
                .BeginObject()
                .Key("score_bits")
                .Number(m.score_bits)
                .Key("surprise_bits")
                .Number(m.excess_surprise_bits)
                .Key("level_divergence_bits")
                .Number(m.level_divergence_bits)
                .Key("verdict")
                .String(VerdictName(m.verdict))
                .EndObject();
      w.EndObject().EndObject();
    }
    w.EndArray();
  }
  w.EndObject();
  if (!others.empty()) {
    w.Key("methods").BeginObject();
    for (const auto& [name, results] : others) {
      w.Key(name).BeginObject().Key("accuracy").BeginObject();
      for (const auto& c : results) w.Key(c.truth).Number(c.report.accuracy(c.right));
      w.EndObject().Key("time_to_recognition_s").BeginObject();
      for (const auto& c : results) w.Key(c.truth), times(c);
      w.EndObject().EndObject();
    }
    w.EndObject();
  }
  w.EndObject();
  std::cout << w.str() << "\n";
}

void PrintText(const std::vector<std::string>& columns, const std::vector<CaseResult>& cases,
               const std::vector<std::pair<std::string, std::vector<CaseResult>>>& others, const EvalOptions& options) {
  std::printf("%llu flights per condition, %s mode; rows: true condition, columns: the decision\n",
              static_cast<unsigned long long>(options.last_seed) - options.first_seed + 1,
              DecisionModeName(options.monitor.detector.mode));
  std::printf("%-10s", "");
  for (const auto& c : columns) std::printf(" %12s", c.c_str());
  std::printf(" %9s  %s\n", "accuracy", "time to the right decision: median / 95th percentile");
  for (const auto& c : cases) {
    std::printf("%-10s", c.truth.c_str());
    for (const auto& col : columns) std::printf(" %12d", c.report.top.count(col) ? c.report.top.at(col) : 0);
    std::printf(" %8.1f%%", 100.0 * c.report.accuracy(c.right));
    const auto t = c.report.time_to_recognition_s(c.right);
    if (!t.empty()) {
      const Stats s = Summarise(t);
      std::printf("  %.0f s (%.1f min) / %.0f s", s.median, s.median / 60, s.p95);
    }
    std::printf("\n");
  }
  if (others.empty()) return;
  std::printf("\nscoring methods side by side (accuracy, median time to the right decision):\n");
  for (const auto& [name, results] : others) {
    std::printf("  %-44s", name.c_str());
    for (const auto& c : results) {
      const auto t = c.report.time_to_recognition_s(c.right);
      std::printf("  %s %5.1f%% %5.1f min", c.truth.c_str(), 100.0 * c.report.accuracy(c.right),
                  t.empty() ? 0.0 : Summarise(t).median / 60);
    }
    std::printf("\n");
  }
}

Status WriteRecognitionReport(const std::string& directory, const std::vector<std::string>& columns,
                              const std::vector<CaseResult>& cases,
                              const std::vector<std::pair<std::string, std::vector<CaseResult>>>& others,
                              const std::vector<EvalFlight>& flights, const library::LibrarySnapshot& library,
                              const EvalOptions& options) {
  ReportData report;
  report.title =
      "augur-eval recognize, seeds " + std::to_string(options.first_seed) + "-" + std::to_string(options.last_seed);
  report.mode = DecisionModeName(options.monitor.detector.mode);
  report.columns = columns;
  for (const auto& c : cases) {
    std::vector<int> row;
    for (const auto& col : columns) row.push_back(c.report.top.count(col) ? c.report.top.at(col) : 0);
    report.confusion.emplace_back(c.truth, std::move(row));
    char line[160];
    std::snprintf(line, sizeof line, "%s: the right decision (%s) in %.1f %% of %d flights", c.truth.c_str(),
                  c.right.c_str(), 100.0 * c.report.accuracy(c.right), c.report.flights);
    report.summary.emplace_back(line);
    for (const auto& o : c.report.per_seed)
      report.detection_delay_s.push_back(o.alarm_s ? std::optional<double>(*o.alarm_s - c.report.accident_s)
                                                   : std::nullopt);
    if (c.right != "unrecognised")  // the time to recognise a library accident, as in the methods' medians
      for (double t : c.report.time_to_recognition_s(c.right)) report.time_to_recognition_s.push_back(t);
  }
  for (const auto& [name, results] : others) {
    ReportData::Method method{name, {}, {}};
    std::vector<double> all;
    for (const auto& c : results) {
      method.accuracy.push_back(c.report.accuracy(c.right));
      if (c.right != "unrecognised")  // the time to recognise a library accident
        for (double t : c.report.time_to_recognition_s(c.right)) all.push_back(t);
    }
    if (!all.empty()) method.median_time_s = Summarise(all).median;
    report.methods.push_back(std::move(method));
  }
  if (const auto* cruise = library.Find(options.monitor.initial_model))
    report.sample_interval_s = cruise->model.sampling_interval_s();
  AUGUR_RETURN_IF_ERROR(AddExampleFlight(flights.front(), library, options.first_seed, options.monitor, report));
  return WriteReport(directory, report);
}

}  // namespace

int RunRecognize(const cli::Arguments& args, const std::vector<EvalFlight>& flights,
                 const library::LibrarySnapshot& library, const EvalOptions& options) {
  std::vector<std::pair<std::string, std::vector<CaseResult>>> by_method;
  for (const auto& method : Methods(options.monitor, args.Has("compare"))) {
    EvalOptions o = options;
    o.monitor = method.config;
    std::vector<CaseResult> results;
    for (const auto& flight : flights) {
      auto report = EvaluateRecognition(flight, library, o, ProgressLine(method.name + ": recognize " + flight.truth));
      if (!report.ok()) return Fail(report.status(), cli::kExitFailure);
      results.push_back({flight.truth, RightDecision(flight.truth, library), std::move(report).value()});
    }
    by_method.emplace_back(method.name, std::move(results));
  }
  std::vector<std::string> columns;
  for (const auto& m : library.models) columns.push_back(m.stored.name());
  columns.emplace_back("unrecognised");
  for (const char* other : {"undetected", "undecided"})
    for (const auto& c : by_method.front().second)
      if (c.report.top.count(other) && std::find(columns.begin(), columns.end(), other) == columns.end())
        columns.emplace_back(other);
  const std::vector<CaseResult>& cases = by_method.front().second;
  const std::vector<std::pair<std::string, std::vector<CaseResult>>> others =
      by_method.size() > 1 ? by_method : decltype(by_method){};
  if (auto directory = args.Value("report")) {
    if (Status s = WriteRecognitionReport(*directory, columns, cases, others, flights, library, options); !s.ok())
      return Fail(s, cli::kExitFailure);
    std::cerr << "augur-eval: report written to " << *directory << "/report.md\n";
  }
  args.Has("json") ? PrintJson(columns, cases, others, options) : PrintText(columns, cases, others, options);
  return cli::kExitOk;
}

}  // namespace augur::service::eval
