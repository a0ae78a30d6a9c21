#include "commands.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>

#include "augur/printable.h"

namespace augur::service::eval {

// An error may quote a library's variable names or a flag's value: shown Printable.
int Fail(const Status& status, int code) {
  std::cerr << "augur-eval: " << Printable(status.message()) << "\n";
  return code;
}

Progress ProgressLine(const std::string& what) {
  const bool terminal = ::isatty(2);
  return [what, terminal](int done, int total) {
    if (terminal) {
      std::cerr << "\raugur-eval: " << what << " " << done << "/" << total << " flights" << (done == total ? "\n" : "")
                << std::flush;
    } else if (done == total || done % std::max(1, total / 10) == 0) {
      std::cerr << "augur-eval: " << what << " " << done << "/" << total << " flights\n";
    }
  };
}

Stats Summarise(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  const auto at = [&](double q) {
    return values[static_cast<std::size_t>(std::ceil(q * static_cast<double>(values.size()))) - 1];
  };
  return {at(0.5), at(0.95), values.back()};
}

Status AddExampleFlight(const EvalFlight& flight, const library::LibrarySnapshot& library, std::uint64_t seed,
                        const MonitorConfig& config, ReportData& report) {
  AUGUR_ASSIGN_OR_RETURN(auto example, FlyExample(flight, library, seed, config));
  // The panels show the hour around the accident and the decision after it.
  double end = flight.broken ? flight.accident_s + 1800 : example.rows.empty() ? 0 : example.rows.back().time_s;
  for (const auto& e : example.events)
    if (e.kind == MonitorEvent::Kind::kHypotheses && e.hypotheses->recognised) end = std::max(end, e.time_s + 600);
  const double begin = flight.broken ? flight.accident_s - 1200 : end - 3600;
  report.output_names = example.outputs;
  const library::LoadedModel* cruise = library.Find(config.initial_model);
  if (!cruise) return Status::NotFound("the library has no enabled model '" + config.initial_model + "'");
  const auto outputs = cruise->model.source_model().output_columns();
  for (auto& row : example.rows) {
    if (row.time_s < begin || row.time_s > end) continue;
    ReportData::TraceRow r{row.time_s, {}, row.surprise_bits, row.errors, row.evidence, row.alarm};
    for (int column : outputs) r.levels.push_back(row.levels[static_cast<std::size_t>(column)]);
    report.trace.push_back(std::move(r));
  }
  if (flight.broken) report.accident_s = flight.accident_s;
  for (const auto& e : example.events) {
    if (e.time_s < begin || e.time_s > end) continue;
    if (e.kind == MonitorEvent::Kind::kHypotheses) {
      std::vector<std::string> ranking;
      for (const auto& m : e.hypotheses->ranked) ranking.push_back(m.model);
      report.ranks.emplace_back(e.time_s, std::move(ranking));
    }
    if (e.kind == MonitorEvent::Kind::kStateChanged || e.kind == MonitorEvent::Kind::kAlarm ||
        (e.kind == MonitorEvent::Kind::kHypotheses && (e.hypotheses->recognised || e.hypotheses->complete))) {
      char line[256];
      std::snprintf(line, sizeof line, "%.0f s  %s: %s", e.time_s,
                    e.kind == MonitorEvent::Kind::kAlarm ? "ALARM" : MonitorStateName(e.state), e.detail.c_str());
      report.events.emplace_back(line);
    }
  }
  return Status::Ok();
}

}  // namespace augur::service::eval
