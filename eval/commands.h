// What the augur-eval commands share: progress, summaries and the report of an
// example flight. main.cpp parses the command line; each command prints its figures.
#pragma once

#include <string>
#include <vector>

#include "augur/cli.h"
#include "evaluation.h"
#include "report.h"

namespace augur::service::eval {

int Fail(const Status& status, int code);

// On a terminal one line that counts up; elsewhere (a log, CI) a line per tenth.
Progress ProgressLine(const std::string& what);

struct Stats {
  double median, p95, max;
};
Stats Summarise(std::vector<double> values);  // values must not be empty

// The example flight's panels, events and hypothesis ranks, from `seed`.
Status AddExampleFlight(const EvalFlight& flight, const library::LibrarySnapshot& library, std::uint64_t seed,
                        const MonitorConfig& config, ReportData& report);

// recognize: a confusion row per true condition, the time to the right decision, the
// scoring methods side by side with --compare, the report with --report DIR.
int RunRecognize(const cli::Arguments& args, const std::vector<EvalFlight>& flights,
                 const library::LibrarySnapshot& library, const EvalOptions& options);

// campaign: whole flights per condition (campaign.h); `command_line` for the report.
struct CampaignSettings;
int RunCampaignCommand(const cli::Arguments& args, const CampaignSettings& settings,
                       const library::LibrarySnapshot& library, const std::string& command_line);

}  // namespace augur::service::eval
