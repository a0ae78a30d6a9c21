// augur-eval campaign: per condition the outcomes of whole flights, the detection
// delays, the times to the right decision, the false alarms per hour and the blind time;
// as a table, as JSON (--json) or as DIR/report.md (--report DIR).
#include <cstdio>
#include <iostream>
#include <sstream>

#include "augur/atomic_file.h"
#include "augur/json.h"
#include "augur/number_text.h"
#include "augur/printable.h"
#include "campaign.h"
#include "commands.h"

namespace augur::service::eval {
namespace {

struct Figures {
  std::vector<double> delays_s, decisions_s, blind_s;
  int false_alarms = 0;
  double healthy_h = 0;
};

Figures FiguresOf(const ConditionReport& report) {
  Figures f;
  for (const auto& flight : report.flights) {
    if (flight.detection_delay_s && flight.false_alarms == 0) f.delays_s.push_back(*flight.detection_delay_s);
    if (flight.outcome == FlightOutcome::kRightInTime || flight.outcome == FlightOutcome::kRightLate)
      f.decisions_s.push_back(*flight.decision_delay_s);
    f.blind_s.push_back(flight.blind_s);
    f.false_alarms += flight.false_alarms;
    f.healthy_h += flight.healthy_s / 3600.0;
  }
  return f;
}

std::string Text(const std::vector<double>& values, const char* what) {
  if (values.empty()) return std::string(what) + " -";
  const Stats s = Summarise(values);
  return std::string(what) + " " + FormatFixed(s.median, 0) + " / " + FormatFixed(s.p95, 0) + " / " +
         FormatFixed(s.max, 0) + " s";
}

void PrintTable(const std::vector<ConditionReport>& reports, std::ostream& out) {
  for (const auto& report : reports) {
    const Figures f = FiguresOf(report);
    out << Printable(report.condition.name) << " (" << report.flights.size() << " flights"
        << (report.right.empty() ? "" : ", right: " + Printable(report.right)) << ")\n  ";
    for (const FlightOutcome outcome : kFlightOutcomes)
      if (const int n = report.count(outcome)) out << FlightOutcomeName(outcome) << " " << n << "  ";
    out << "\n  " << Text(f.delays_s, "detection delay median/p95/max") << ";  "
        << Text(f.decisions_s, "to the right decision") << "\n  false alarms "
        << FormatFixed(f.healthy_h > 0 ? f.false_alarms / f.healthy_h : 0, 3) << " per hour of "
        << FormatFixed(f.healthy_h, 0) << " h;  " << Text(f.blind_s, "blind time") << "\n";
  }
}

void StatsJson(json::Writer& w, const std::vector<double>& values, bool with_max) {
  if (values.empty()) {
    w.Null();
    return;
  }
  const Stats s = Summarise(values);
  w.BeginObject().Key("median").Number(s.median).Key("p95").Number(s.p95);
  if (with_max) w.Key("max").Number(s.max);
  w.EndObject();
}

std::string Json(const std::vector<ConditionReport>& reports, const CampaignSettings& settings) {
  json::Writer w;
  w.BeginObject().Key("sensors").String(settings.sensors.name).Key("pilot_levels").Bool(settings.pilot_levels);
  w.Key("first_seed").Int(static_cast<std::int64_t>(settings.first_seed)).Key("duration_s").Number(settings.duration_s);
  w.Key("conditions").BeginObject();
  for (const auto& report : reports) {
    const Figures f = FiguresOf(report);
    w.Key(report.condition.name).BeginObject().Key("flights").Int(static_cast<std::int64_t>(report.flights.size()));
    w.Key("right").String(report.right).Key("outcomes").BeginObject();
    for (const FlightOutcome outcome : kFlightOutcomes) w.Key(FlightOutcomeName(outcome)).Int(report.count(outcome));
    w.EndObject().Key("detection_delay_s");
    StatsJson(w, f.delays_s, true);
    w.Key("time_to_decision_s");
    StatsJson(w, f.decisions_s, false);
    w.Key("false_alarms_per_hour").Number(f.healthy_h > 0 ? f.false_alarms / f.healthy_h : 0);
    w.Key("blind_time_s");
    if (f.blind_s.empty()) {
      w.Null();
    } else {
      const Stats s = Summarise(f.blind_s);
      w.BeginObject().Key("median").Number(s.median).Key("max").Number(s.max).EndObject();
    }
    w.Key("per_flight").BeginArray();
    for (const auto& flight : report.flights) {
      w.BeginObject().Key("seed").Int(static_cast<std::int64_t>(flight.seed));
      w.Key("outcome").String(FlightOutcomeName(flight.outcome));
      if (flight.accident_s) w.Key("accident_s").Number(*flight.accident_s);
      if (flight.detection_delay_s) w.Key("detection_delay_s").Number(*flight.detection_delay_s);
      if (flight.decision_delay_s)
        w.Key("decision_delay_s").Number(*flight.decision_delay_s).Key("decision").String(flight.decision);
      w.Key("false_alarms").Int(flight.false_alarms).Key("false_alarms_at_s").BeginArray();
      for (const double t : flight.false_alarms_at_s) w.Number(t);
      w.EndArray().Key("amplitude_changes").BeginArray();
      for (const auto& change : flight.amplitude_changes)
        w.BeginObject().Key("at_s").Number(change.time_s).Key("factor").Number(change.factor).EndObject();
      w.EndArray().Key("blind_s").Number(flight.blind_s);
      if (!flight.misjudgements.empty()) {
        w.Key("misjudgements").BeginArray();
        for (const auto& m : flight.misjudgements) w.String(m);
        w.EndArray();
      }
      w.EndObject();
    }
    w.EndArray().EndObject();
  }
  w.EndObject().EndObject();
  return w.str();
}

}  // namespace

int RunCampaignCommand(const cli::Arguments& args, const CampaignSettings& settings,
                       const library::LibrarySnapshot& library, const std::string& command_line) {
  auto reports = RunCampaign(settings, library, ProgressLine("campaign"));
  if (!reports.ok()) return Fail(reports.status(), cli::kExitFailure);
  if (args.Has("json"))
    std::cout << Json(*reports, settings) << "\n";
  else
    PrintTable(*reports, std::cout);
  if (auto directory = args.Value("report")) {
    std::ostringstream md;
    md << "# augur-eval campaign\n\n```\n"
       << command_line << "\n```\n\nSensors " << settings.sensors.name
       << (settings.pilot_levels ? ", pilot levels sent" : ", no pilot levels") << "; flights of "
       << FormatFixed(settings.duration_s / 3600, 1) << " h, seeds " << settings.first_seed << "-"
       << settings.first_seed + static_cast<std::uint64_t>(settings.flights) - 1
       << ". Delays and times: median / p95 / max.\n\n```\n";
    PrintTable(*reports, md);
    md << "```\n";
    if (Status s = WriteFileAtomically(*directory + "/report.md", md.str()); !s.ok()) return Fail(s, cli::kExitFailure);
    std::cerr << "augur-eval: wrote " << *directory << "/report.md\n";
  }
  return cli::kExitOk;
}

}  // namespace augur::service::eval
