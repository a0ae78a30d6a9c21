// The report of `augur-eval --report DIR`: what an evaluation found, as one markdown
// file for people (report.md) with SVG figures beside it (figures/*.svg).
//
// The caller fills a ReportData with plain numbers (this file knows nothing of the
// monitor or the plant) and WriteReport lays them out: the summary, a table of the
// confusion counts and one of the scoring methods side by side, and per figure one
// sentence on how to read it. A figure whose data are empty is left out with its
// section. Every file is written whole or not at all (augur::WriteFileAtomically), the
// figures first and report.md last, and the same data always give the same bytes.
//
// Thread safety: reentrant; two calls must not write the same directory at once.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "augur/status.h"

namespace augur::service::eval {

struct ReportData {
  std::string title;                 // e.g. "augur-eval recognize --true B747 --seeds 1-100"
  std::string mode;                  // "augur" or "thesis"
  std::vector<std::string> summary;  // lines of text for the top of the report (figures)
  // Confusion of the top hypothesis: row = true condition, column = top hypothesis
  // (model names then "unrecognised"); counts of flights. May be empty.
  std::vector<std::string> columns;
  std::vector<std::pair<std::string, std::vector<int>>> confusion;
  // Detection delay per flight in seconds (missing = not detected), and the sampling
  // interval of the watched model.
  std::vector<std::optional<double>> detection_delay_s;
  double sample_interval_s = 6;
  std::vector<double> time_to_recognition_s;  // per flight where recognised (may be empty)
  // Side-by-side scoring methods: method name -> accuracy (a fraction, 0..1) per true
  // condition (same order as confusion rows) and median time to recognition (nullopt if none).
  struct Method {
    std::string name;
    std::vector<double> accuracy;
    std::optional<double> median_time_s;
  };
  std::vector<Method> methods;
  // An example flight: per judged row of the watched model.
  struct TraceRow {
    double time_s;
    std::vector<int> levels;            // recoded level per output
    std::vector<double> surprise_bits;  // per output; empty in thesis mode
    std::vector<int> errors;            // forecast error per output (levels); may be empty
    double evidence;                    // the CUSUM (bits) or the alarm filter's value
    bool alarm;
  };
  std::vector<std::string> output_names;  // names of the outputs in levels/surprise/errors order
  std::vector<TraceRow> trace;            // in time order
  std::optional<double> accident_s;
  // Hypothesis ranks over time: at each consultation time, the model names best first.
  std::vector<std::pair<double, std::vector<std::string>>> ranks;
  std::vector<std::string> events;  // "t s  text" lines of the example flight (state changes)
};

// Writes `directory`/report.md and `directory`/figures/{confusion, delays,
// recognition_times, flight, ranks}.svg, creating the folders when missing. A figure
// without data is not written (and one a previous report left there is removed, so the
// folder always matches report.md). Errors: InvalidArgument when the data do not fit
// together (a confusion row or accuracy list of the wrong length, a trace row whose
// lists do not match output_names, a sampling interval that is not positive, a delay
// or time that is not a finite number), an
// error naming the path when a folder or file cannot be written.
Status WriteReport(const std::string& directory, const ReportData& data);

}  // namespace augur::service::eval
