#include "render.h"

#include <algorithm>
#include <cstdio>
#include <map>
#include <optional>

#include "sparkline.h"
#include "text.h"

namespace augur::console {
namespace {

// The fleet view's columns, in cells.
constexpr std::size_t kIdWidth = 8, kStateWidth = 12, kFeedWidth = 10, kModelWidth = 10, kAlarmWidth = 20,
                      kHypothesisWidth = 26;
// At most this many service lines above the fleet; more services are summed up.
constexpr std::size_t kMaxServiceLines = 3;

Line AllIn(Line line, Attribute attribute) {
  for (auto& span : line.spans) span.attribute = attribute;
  return line;
}

std::string Rate(double per_s) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, per_s < 10 ? "%.1f" : "%.0f", per_s);
  return buffer;
}

Attribute AlarmAttribute(AlarmState state) {
  switch (state) {
    case AlarmState::kRaised: return Attribute::kAlarm;
    case AlarmState::kUnrecognised: return Attribute::kWarning;
    case AlarmState::kRecognised: return Attribute::kNotice;
    case AlarmState::kClear: break;
  }
  return Attribute::kNormal;
}

Attribute SeverityAttribute(Severity severity) {
  switch (severity) {
    case Severity::kAlarm: return Attribute::kAlarm;
    case Severity::kWarning: return Attribute::kWarning;
    case Severity::kNotice: return Attribute::kNotice;
    case Severity::kInfo: break;
  }
  return Attribute::kNormal;
}

std::string FeedText(const AircraftView& a, MonotonicTime now) {
  const std::optional<double> age = DataAge_s(a, now);
  switch (FreshnessOf(a)) {
    case Freshness::kLive: return "live " + Age(*age);
    case Freshness::kStale: return "STALE " + Age(*age);
    case Freshness::kLost: return "LOST " + Age(*age);
    case Freshness::kGone: return "GONE";
    case Freshness::kUnknown: return "-";
  }
  return "-";
}

std::string AlarmText(const AircraftView& a) {
  if (!a.alarm) return "-";
  switch (a.alarm->state) {
    case AlarmState::kClear: return "-";
    case AlarmState::kRaised: return "RAISED " + SampleSeconds(a.alarm->raised_s);
    case AlarmState::kRecognised: return "RECOGNISED " + a.alarm->recognised_model;
    case AlarmState::kUnrecognised: return "UNRECOGNISED";
  }
  return "-";
}

std::string HypothesisText(const AircraftView& a) {
  if (!a.hypotheses) return "-";
  const HypothesesRecord& h = *a.hypotheses;
  std::string text = "#" + std::to_string(h.consultation) + " ";
  if (h.ranked.empty()) return text + "none ranked";
  const HypothesisRecord& first = h.ranked.front();
  text += first.model + " ";
  text += h.mode == DecisionMode::kAugur ? Number(first.score_bits, 3) + " bits" : std::string(Words(first.verdict));
  return text;
}

// The title bar: what the console listens to, the fleet in a few numbers, the clock.
void PaintTitle(const FleetView& fleet, const RenderContext& context, Screen& screen, std::string_view view_name) {
  std::size_t groups[5] = {0, 0, 0, 0, 0};
  std::size_t not_live = 0;
  for (const auto& [id, a] : fleet.aircraft()) {
    ++groups[SortGroup(a)];
    if (FreshnessOf(a) != Freshness::kLive) ++not_live;
  }
  std::string counts = std::to_string(fleet.aircraft().size()) + " aircraft";
  std::string parts;
  const auto part = [&](std::size_t n, const char* what) {
    if (n > 0) parts += (parts.empty() ? "" : ", ") + std::to_string(n) + " " + what;
  };
  part(groups[0], "raised");
  part(groups[1], "unrecognised");
  part(groups[2], "recognised");
  part(not_live, "not live");
  if (!parts.empty()) counts += ": " + parts;
  std::string text = " augur-console | " + std::string(view_name) + " | " + context.where + " | " + counts;
  if (fleet.unreadable() > 0) text += " | " + std::to_string(fleet.unreadable()) + " unreadable samples";
  const std::string clock = ClockTime(context.wall) + " ";
  const int room = screen.width() - static_cast<int>(CellCount(text, screen.unicode()));
  if (room >= static_cast<int>(clock.size()) + 1)
    text += std::string(static_cast<std::size_t>(room) - clock.size(), ' ') + clock;
  Paint(screen, 0, Line(text), Attribute::kTitle);
}

void PaintKeys(Screen& screen, const RenderContext& context, std::string keys) {
  if (!context.keys || screen.height() < 2) return;
  Paint(screen, screen.height() - 1, Line(" " + std::move(keys)), Attribute::kTitle);
}

std::vector<Line> ServiceLines(const FleetView& fleet, const RenderContext& context) {
  std::vector<Line> lines;
  const auto& services = fleet.services();
  if (services.empty()) {
    lines.emplace_back("no service heard on " + context.where + " yet", Attribute::kWarning);
    return lines;
  }
  const std::size_t shown = services.size() <= kMaxServiceLines ? services.size() : kMaxServiceLines - 1;
  std::size_t k = 0;
  std::map<ServiceFreshness, std::size_t> not_shown;
  for (const auto& [id, s] : services) {
    if (k++ >= shown) {
      ++not_shown[FreshnessOf(s, context.now)];
      continue;
    }
    const HealthRecord& h = s.health;
    const ServiceFreshness freshness = FreshnessOf(s, context.now);
    const std::string last_known = " | pid " + std::to_string(h.process_id) + " | was monitoring " +
                                   std::to_string(h.aircraft_monitored) + " aircraft, library v" +
                                   std::to_string(h.library_snapshot_version);
    if (freshness == ServiceFreshness::kGone) {
      lines.emplace_back("service " + std::to_string(id) + " GONE since " + ClockTime(s.received_wall) + last_known,
                         Attribute::kWarning);
      continue;
    }
    if (freshness == ServiceFreshness::kStale) {
      lines.emplace_back("service " + std::to_string(id) + " STALE: no health for " + Age(HealthAge_s(s, context.now)) +
                             " (it reports every " + Age(h.health_period_s) + ")" + last_known,
                         Attribute::kWarning);
      continue;
    }
    const double up_s = h.reported_utc_s - h.up_since_utc_s +
                        std::max(0.0, std::chrono::duration<double>(context.now - s.received).count());
    // The figures an operator watches first; the long texts last, where a narrow
    // screen cuts them.
    Line line("service " + std::to_string(id) + " up " + Age(up_s));
    if (freshness == ServiceFreshness::kStalled)
      line.Add(" | INGEST STALLED " + Age(IngestAge_s(s, context.now)), Attribute::kAlarm);
    line.Add(" | " + std::to_string(h.aircraft_monitored) + " aircraft | " + Rate(h.ingest_samples_per_s) +
             " samples/s");
    if (h.samples_rejected > 0) line.Add(" | " + std::to_string(h.samples_rejected) + " rejected", Attribute::kWarning);
    if (h.errors > 0) line.Add(" | " + std::to_string(h.errors) + " errors", Attribute::kWarning);
    if (h.new_aircraft_refused > 0) line.Add(" | " + RefusedWords(h), Attribute::kWarning);
    line.Add(" | library v" + std::to_string(h.library_snapshot_version) + " (" +
             std::to_string(h.library_models_enabled) + " models" +
             (h.library_models_skipped > 0 ? ", " + std::to_string(h.library_models_skipped) + " skipped" : "") +
             ") | " + h.software_version + " | pid " + std::to_string(h.process_id));
    if (h.errors > 0) line.Add(" | last error: " + h.last_error, Attribute::kWarning);
    lines.push_back(std::move(line));
  }
  if (shown < services.size()) {
    std::string trouble;
    for (auto [freshness, word] :
         {std::pair{ServiceFreshness::kGone, "gone"}, std::pair{ServiceFreshness::kStalled, "stalled"},
          std::pair{ServiceFreshness::kStale, "stale"}})
      if (not_shown[freshness] > 0 || freshness == ServiceFreshness::kGone)
        trouble += (trouble.empty() ? "" : ", ") + std::to_string(not_shown[freshness]) + " " + word;
    lines.emplace_back("+" + std::to_string(services.size() - shown) + " more services (" + trouble + ")",
                       not_shown[ServiceFreshness::kLive] < services.size() - shown ? Attribute::kWarning
                                                                                    : Attribute::kNormal);
  }
  return lines;
}

Line FleetHeading() {
  return Line(FitRight("AIRCRAFT", kIdWidth, false) + "  " + Fit("STATE", kStateWidth, false) + " " +
                  Fit("FEED", kFeedWidth, false) + " " + Fit("MODEL", kModelWidth, false) + " " +
                  Fit("ALARM", kAlarmWidth, false) + " " + Fit("TOP HYPOTHESIS", kHypothesisWidth, false) + " SVC",
              Attribute::kHeading);
}

Line FleetRow(const AircraftView& a, const RenderContext& context, bool unicode) {
  Line line;
  line.Add(FitRight(std::to_string(a.id), kIdWidth, unicode) + "  ");
  line.Add(Fit(a.status ? Words(a.status->state) : "-", kStateWidth, unicode) + " ");
  const Freshness freshness = FreshnessOf(a);
  line.Add(Fit(FeedText(a, context.now), kFeedWidth, unicode),
           freshness == Freshness::kLive ? Attribute::kNormal : Attribute::kWarning);
  line.Add(" " + Fit(a.status ? a.status->current_model : "-", kModelWidth, unicode) + " ");
  line.Add(Fit(AlarmText(a), kAlarmWidth, unicode), a.alarm ? AlarmAttribute(a.alarm->state) : Attribute::kNormal);
  line.Add(" " + Fit(HypothesisText(a), kHypothesisWidth, unicode) + " ");
  line.Add(a.status ? std::to_string(a.status->service_id) : "-");
  return line;
}

// The rows above the list and the rows it has, for the fleet view.
struct FleetLayout {
  std::vector<Line> services;
  int heading_row;
  int first_row;
  std::size_t rows;
};
FleetLayout LayOutFleet(const FleetView& fleet, const RenderContext& context, const Screen& screen) {
  FleetLayout layout{ServiceLines(fleet, context), 0, 0, 0};
  layout.heading_row = 1 + static_cast<int>(layout.services.size());
  layout.first_row = layout.heading_row + 1;
  const int bottom = screen.height() - (context.keys ? 1 : 0);  // the key bar
  layout.rows = static_cast<std::size_t>(std::max(0, bottom - layout.first_row));
  return layout;
}

// The first index of the page holding `selected`.
std::size_t PageStart(std::size_t selected, std::size_t rows) { return rows == 0 ? 0 : selected / rows * rows; }

std::string Range(std::size_t first, std::size_t shown, std::size_t total, const char* what) {
  if (total == 0) return std::string("no ") + what;
  return std::string(what) + " " + std::to_string(first + 1) + "-" + std::to_string(first + shown) + " of " +
         std::to_string(total);
}

void RenderFleet(const FleetView& fleet, const UiState& state, const RenderContext& context, Screen& screen) {
  const bool unicode = screen.unicode();
  PaintTitle(fleet, context, screen, "fleet");
  const FleetLayout layout = LayOutFleet(fleet, context, screen);
  for (std::size_t k = 0; k < layout.services.size(); ++k) Paint(screen, 1 + static_cast<int>(k), layout.services[k]);
  Paint(screen, layout.heading_row, FleetHeading());
  const auto sorted = fleet.Sorted();
  const std::size_t selected = SelectedIndex(state, fleet);
  const std::size_t first = context.keys ? PageStart(selected, layout.rows) : 0;
  std::size_t shown = 0;
  for (std::size_t i = first; i < sorted.size() && shown < layout.rows; ++i, ++shown) {
    Line row = FleetRow(*sorted[i], context, unicode);
    const int at = layout.first_row + static_cast<int>(shown);
    if (context.keys && i == selected)
      Paint(screen, at, AllIn(std::move(row), Attribute::kSelected), Attribute::kSelected);
    else
      Paint(screen, at, row);
  }
  if (sorted.empty()) Paint(screen, layout.first_row, Line("no aircraft yet", Attribute::kDim));
  PaintKeys(screen, context,
            "j/k select | Enter detail | a alarms | l log | ? help | q quit | " +
                Range(first, shown, sorted.size(), "aircraft"));
}

void RenderAlarms(const FleetView& fleet, const UiState& state, const RenderContext& context, Screen& screen) {
  PaintTitle(fleet, context, screen, "alarms");
  Paint(screen, 1,
        Line(Fit("TIME", 9, false) + "  " + FitRight("AIRCRAFT", kIdWidth, false) + "  ALARM", Attribute::kHeading));
  const auto& alarms = fleet.alarms();
  const std::size_t rows = static_cast<std::size_t>(std::max(0, screen.height() - 3));
  const std::size_t selected = SelectedAlarmIndex(state, fleet);
  const std::size_t first = PageStart(selected, rows);
  std::size_t shown = 0;
  for (std::size_t i = first; i < alarms.size() && shown < rows; ++i, ++shown) {
    const AlarmEntry& entry = alarms.Newest(i);
    Line row(ClockTime(entry.at) + "  " + FitRight(std::to_string(entry.alarm.aircraft), kIdWidth, false) + "  ");
    row.Add(AlarmWords(entry.alarm), AlarmAttribute(entry.alarm.state));
    if (i == selected)
      Paint(screen, 2 + static_cast<int>(shown), AllIn(std::move(row), Attribute::kSelected), Attribute::kSelected);
    else
      Paint(screen, 2 + static_cast<int>(shown), row);
  }
  if (alarms.empty()) Paint(screen, 2, Line("no alarm since the console started", Attribute::kDim));
  PaintKeys(screen, context,
            "j/k select | Enter detail | Esc back | f fleet | l log | ? help | q quit | " +
                Range(first, shown, alarms.size(), "alarms"));
}

void RenderLog(const FleetView& fleet, const UiState& state, const RenderContext& context, Screen& screen) {
  PaintTitle(fleet, context, screen, "log");
  Paint(screen, 1, Line(Fit("TIME", 9, false) + "  " + Fit("SUBJECT", 12, false) + "  WHAT", Attribute::kHeading));
  const auto& log = fleet.log();
  const std::size_t rows = static_cast<std::size_t>(std::max(0, screen.height() - 3));
  const std::size_t first = std::min(state.log_offset, log.empty() ? 0 : log.size() - 1);
  std::size_t shown = 0;
  for (std::size_t i = first; i < log.size() && shown < rows; ++i, ++shown) {
    const Event& event = log.Newest(i);
    const std::string subject =
        (event.topic == EventTopic::kService ? "service " : "aircraft ") + std::to_string(event.subject);
    Line row(ClockTime(event.at) + "  " + Fit(subject, 12, false) + "  ");
    row.Add(event.summary, SeverityAttribute(event.severity));
    Paint(screen, 2 + static_cast<int>(shown), row);
  }
  if (log.empty()) Paint(screen, 2, Line("nothing happened yet", Attribute::kDim));
  PaintKeys(
      screen, context,
      "j/k scroll | Esc back | f fleet | a alarms | ? help | q quit | " + Range(first, shown, log.size(), "events"));
}

void RenderDetail(const FleetView& fleet, const UiState& state, const RenderContext& context, Screen& screen) {
  PaintTitle(fleet, context, screen, "aircraft " + std::to_string(state.detail));
  const std::vector<Line> lines = DetailLines(fleet, state.detail, context, screen.width(), screen.unicode());
  const std::size_t rows = static_cast<std::size_t>(std::max(0, screen.height() - 2));
  const std::size_t last_start = lines.size() > rows ? lines.size() - rows : 0;
  const std::size_t first = std::min(state.detail_offset, last_start);
  for (std::size_t k = 0; k < rows && first + k < lines.size(); ++k)
    Paint(screen, 1 + static_cast<int>(k), lines[first + k]);
  PaintKeys(screen, context,
            "j/k scroll | Esc back | f fleet | a alarms | l log | ? help | q quit | " +
                Range(first, std::min(rows, lines.size() - first), lines.size(), "lines"));
}

void RenderHelp(const FleetView& fleet, const RenderContext& context, Screen& screen) {
  PaintTitle(fleet, context, screen, "help");
  const std::vector<Line> lines = {
      Line("KEYS", Attribute::kHeading),
      Line("  Up/Down, k/j        move the selection (fleet, alarms), scroll (log, detail)"),
      Line("  PgUp/PgDn, Home/End a page up or down, the first, the last"),
      Line("  Enter               the selected aircraft's detail"),
      Line("  Esc, Backspace      back"),
      Line("  f  fleet            one line per aircraft: raised alarms first, then unrecognised,"),
      Line("                      recognised, not live, the rest"),
      Line("  a  alarms           every alarm change, newest first"),
      Line("  l  log              every change of state, feed, model, alarm, consultation or service"),
      Line("  ?  help             this page"),
      Line("  q  quit             also Ctrl-C"),
      Line(""),
      Line("FLEET COLUMNS", Attribute::kHeading),
      Line("  STATE   the monitor's pipeline: warming up, nominal, alarm, stabilising, collecting, consulting,"),
      Line("          recognised, unrecognised"),
      Line("  FEED    live and the age of the last sample; STALE: no sample within the service's deadline;"),
      Line("          LOST: the publisher is gone; GONE: the service that monitored it is gone or forgot it"),
      Line("  MODEL   the library model watching the aircraft"),
      Line("  ALARM   RAISED at the sample time of the row that raised it; RECOGNISED as a library model;"),
      Line("          UNRECOGNISED: no library model explains it"),
      Line("  TOP HYPOTHESIS  the latest consultation's number, its first model and score (bits per row,"),
      Line("          lower explains better; the thesis's rules give the verdict)"),
      Line("  SVC     the service instance that monitors the aircraft"),
  };
  const int rows = screen.height() - 2;
  for (int k = 0; k < rows && k < static_cast<int>(lines.size()); ++k)
    Paint(screen, 1 + k, lines[static_cast<std::size_t>(k)]);
  PaintKeys(screen, context, "Esc back | f fleet | a alarms | l log | q quit");
}

std::string SaturationWords(int saturation) { return saturation < 0 ? "below" : saturation > 0 ? "above" : "within"; }

// What the aircraft's picture is worth when its service is stuck or silent; nothing
// otherwise.
std::optional<Line> ServiceWarning(const FleetView& fleet, ServiceId id, const RenderContext& context) {
  const auto it = fleet.services().find(id);
  if (it == fleet.services().end()) return std::nullopt;
  const std::string service = "service " + std::to_string(id);
  switch (FreshnessOf(it->second, context.now)) {
    case ServiceFreshness::kStalled:
      return Line(service + " INGEST STALLED " + Age(IngestAge_s(it->second, context.now)) +
                      ": this aircraft's status is not current and its samples wait",
                  Attribute::kAlarm);
    case ServiceFreshness::kStale:
      return Line(service + " STALE: no health for " + Age(HealthAge_s(it->second, context.now)) +
                      ": this aircraft's status may not be current",
                  Attribute::kWarning);
    case ServiceFreshness::kLive:
    case ServiceFreshness::kGone: break;  // gone: the feed says GONE
  }
  return std::nullopt;
}

std::vector<Line> StatusLines(const FleetView& fleet, const AircraftView& a, const RenderContext& context) {
  std::vector<Line> lines;
  if (!a.status) {
    lines.emplace_back("aircraft " + std::to_string(a.id) + " | no status yet", Attribute::kHeading);
    return lines;
  }
  const StatusRecord& s = *a.status;
  Line head("aircraft " + std::to_string(a.id), Attribute::kHeading);
  head.Add(" | service " + std::to_string(s.service_id) + " | " + std::string(Words(s.state)) + " since " +
           SampleSeconds(s.state_since_s) + " | feed ");
  const Freshness freshness = FreshnessOf(a);
  head.Add(freshness == Freshness::kGone ? "GONE (service " + std::to_string(s.service_id) + " no longer publishes)"
                                         : FeedText(a, context.now),
           freshness == Freshness::kLive ? Attribute::kNormal : Attribute::kWarning);
  head.Add(" | model " + s.current_model + " | " + std::string(Name(s.mode)) + " mode");
  lines.push_back(std::move(head));
  if (auto warning = ServiceWarning(fleet, s.service_id, context)) lines.push_back(std::move(*warning));
  std::string rejected;
  for (const auto& [cause, n] : s.rejected)
    rejected += (rejected.empty() ? "" : ", ") + std::string(Name(cause)) + " " + std::to_string(n);
  lines.emplace_back("samples " + std::to_string(s.samples_seen) + " | last sample at " +
                     SampleSeconds(s.last_sample_time_s) + " | gaps " + std::to_string(s.gaps) +
                     " | rejected: " + (rejected.empty() ? "none" : rejected));
  return lines;
}

std::vector<Line> AlarmLines(const AircraftView& a, bool unicode) {
  std::vector<Line> lines;
  if (!a.alarm || a.alarm->state == AlarmState::kClear) {
    lines.emplace_back("alarm: clear");
    return lines;
  }
  const AlarmRecord& alarm = *a.alarm;
  const std::string evidence =
      alarm.mode == DecisionMode::kAugur
          ? "surprise " + Number(alarm.surprise_cusum_bits, 3) + " bits"
          : (alarm.saturation_alarm ? std::string("saturation")
                                    : "filter " + Number(alarm.filter_average_levels, 3) + " levels");
  const std::string raised = "raised at " + SampleSeconds(alarm.raised_s) + " under " + alarm.watching_model;
  std::string head;
  switch (alarm.state) {
    case AlarmState::kRaised:
      head = "ALARM RAISED at " + SampleSeconds(alarm.raised_s) + " under " + alarm.watching_model;
      break;
    case AlarmState::kRecognised:
      head = "ALARM RECOGNISED as " + alarm.recognised_model + " (confidence " +
             Number(alarm.recognition_confidence, 2) + ") since " + SampleSeconds(alarm.since_s) + " | " + raised;
      break;
    case AlarmState::kUnrecognised:
      head = "ALARM UNRECOGNISED since " + SampleSeconds(alarm.since_s) + " | " + raised;
      break;
    case AlarmState::kClear: break;
  }
  lines.emplace_back(head + " | " + evidence, AlarmAttribute(alarm.state));
  if (alarm.outputs.empty()) return lines;
  const bool augur = alarm.mode == DecisionMode::kAugur;
  lines.emplace_back("  " + Fit("OUTPUT", 16, false) + " " + FitRight("LEVEL", 5, false) + "  " +
                         Fit("SATURATION", 10, false) +
                         (augur ? FitRight("SURPRISE", 12, false) : FitRight("ERROR", 6, false) + "  GUESSED"),
                     Attribute::kHeading);
  for (const AlarmOutputRecord& o : alarm.outputs) {
    std::string row = "  " + Fit(o.output, 16, unicode) + " " + FitRight(std::to_string(o.measured_level), 5, false) +
                      "  " + Fit(SaturationWords(o.saturation), 10, false);
    row += augur ? FitRight(Number(o.surprise_bits, 3) + " bits", 12, false)
                 : FitRight(std::to_string(o.forecast_error_levels), 6, false) + "  " +
                       (o.guessed_forecast ? "yes" : "no");
    lines.emplace_back(row, o.saturation != 0 ? Attribute::kWarning : Attribute::kNormal);
  }
  return lines;
}

// One row of the ranking's table: the cells are given as text, so the heading and the
// rows line up by construction.
std::string RankingRow(bool augur, const std::string& rank, const std::string& model, const std::string& verdict,
                       const std::vector<std::string>& figures, bool unicode) {
  std::string row = "  " + FitRight(rank, 2, false) + "  " + Fit(model, 10, unicode) + "  " + Fit(verdict, 10, false);
  const std::vector<std::size_t> widths =
      augur ? std::vector<std::size_t>{6, 6, 6, 5, 4} : std::vector<std::size_t>{6, 6, 4};
  for (std::size_t k = 0; k < widths.size() && k < figures.size(); ++k)
    row += (k == 0 ? "" : "  ") + FitRight(figures[k], widths[k], false);
  return row;
}

std::vector<Line> HypothesesLines(const AircraftView& a, int width, bool unicode) {
  std::vector<Line> lines;
  if (!a.hypotheses) {
    lines.emplace_back("hypotheses: no consultation yet");
    return lines;
  }
  const HypothesesRecord& h = *a.hypotheses;
  const bool augur = h.mode == DecisionMode::kAugur;
  lines.emplace_back("HYPOTHESES #" + std::to_string(h.consultation) + " at " + SampleSeconds(h.time_s) + " | " +
                         (h.complete ? "final" : "provisional") + " | " +
                         (h.recognised
                              ? "recognised " + h.recognised_model + " (confidence " + Number(h.confidence, 2) + ")"
                              : std::string("none recognised")) +
                         " | " + std::to_string(h.models_consulted) + " models consulted",
                     Attribute::kNotice);
  lines.emplace_back(RankingRow(augur, "#", "MODEL", "VERDICT",
                                augur ? std::vector<std::string>{"SCORE", "EXCESS", "DIVERG", "EXCIT", "ROWS"}
                                      : std::vector<std::string>{"ALARMS", "ERRORS", "ROWS"},
                                false),
                     Attribute::kHeading);
  const std::size_t reason_width = static_cast<std::size_t>(std::max(10, width - 8));
  for (std::size_t k = 0; k < h.ranked.size(); ++k) {
    const HypothesisRecord& m = h.ranked[k];
    const std::vector<std::string> figures =
        augur ? std::vector<std::string>{Number(m.score_bits, 3), Number(m.excess_surprise_bits, 3),
                                         Number(m.level_divergence_bits, 3), Number(m.excitation_factor, 3),
                                         std::to_string(m.rows)}
              : std::vector<std::string>{std::to_string(m.alarms), std::to_string(m.error_sum_levels),
                                         std::to_string(m.rows)};
    Line row(RankingRow(augur, std::to_string(k + 1), m.model, std::string(Words(m.verdict)), figures, unicode),
             m.verdict == Verdict::kAccepted ? Attribute::kGood : Attribute::kNormal);
    if (m.ruled_out) row.Add("  RULED OUT", Attribute::kWarning);
    lines.push_back(std::move(row));
    for (const std::string& reason : m.reasons) {
      const std::vector<std::string> wrapped = Wrap(reason, reason_width, unicode);
      for (std::size_t w = 0; w < wrapped.size(); ++w)
        lines.emplace_back((w == 0 ? "      - " : "        ") + wrapped[w], Attribute::kDim);
    }
  }
  if (h.models_consulted > static_cast<int>(h.ranked.size()))
    lines.emplace_back("  +" + std::to_string(h.models_consulted - static_cast<int>(h.ranked.size())) +
                       " more models consulted, not listed");
  // The recommended strategy: the recognised model's, else what the first would mean.
  const HypothesisRecord* advice = nullptr;
  std::string head;
  for (const auto& m : h.ranked)
    if (h.recognised && m.model == h.recognised_model) advice = &m;
  if (advice) {
    head = "RECOMMENDED (" + advice->model + "): ";
  } else if (!h.ranked.empty()) {
    advice = &h.ranked.front();
    head = "IF " + advice->model + " (ranked first, not recognised): ";
  }
  if (advice && !advice->strategy.empty()) {
    const std::size_t strategy_width = static_cast<std::size_t>(std::max(10, width - 2));
    const std::vector<std::string> wrapped = Wrap(head + advice->strategy, strategy_width, unicode);
    for (std::size_t w = 0; w < wrapped.size(); ++w)
      lines.emplace_back((w == 0 ? "" : "  ") + wrapped[w], Attribute::kNotice);
  } else if (advice) {
    lines.emplace_back(head + "no strategy in the library", Attribute::kDim);
  }
  return lines;
}

std::vector<Line> TelemetryLines(const FleetView& fleet, const AircraftView& a, const RenderContext& context, int width,
                                 bool unicode) {
  std::vector<Line> lines;
  const Trace* trace = fleet.TraceOf(a.id);
  if (!trace || trace->times_s.empty()) {
    lines.emplace_back(context.telemetry ? "telemetry: no sample received yet for this aircraft"
                                         : "telemetry: not read (the interactive console reads it)",
                       Attribute::kDim);
    return lines;
  }
  lines.emplace_back("TELEMETRY " + std::to_string(trace->times_s.size()) + " points, one per " +
                         SampleSeconds(fleet.settings().trace_spacing_s) + " at most, " +
                         SampleSeconds(trace->times_s[0]) + " to " + SampleSeconds(trace->times_s.Newest()),
                     Attribute::kHeading);
  constexpr std::size_t kName = 16, kLabel = 9;  // 3 significant digits fit 9 cells: -1.23e+05, -0.000123
  // "  name min glyphs max now value"; on a narrow screen without "now value".
  const int fixed = 2 + static_cast<int>(kName) + 1 + static_cast<int>(kLabel) + 1 + 1 + static_cast<int>(kLabel);
  const int now_part = 5 + static_cast<int>(kLabel);
  const bool with_now = width - fixed - now_part >= 8;
  const std::size_t glyphs =
      std::min(static_cast<std::size_t>(std::max(8, width - fixed - (with_now ? now_part : 0))), trace->times_s.size());
  for (Channel channel : MonitoredChannels(a)) {
    const auto values = trace->channels[static_cast<std::size_t>(channel)].Values();
    const Sparkline spark = MakeSparkline(values, glyphs, unicode);
    const std::string name(kChannelNames[static_cast<std::size_t>(channel)]);
    if (!spark.min) {
      lines.emplace_back("  " + Fit(name, kName, unicode) + " no finite value");
      continue;
    }
    Line row("  " + Fit(name, kName, unicode) + " " + FitRight(Number(*spark.min, 3), kLabel, false) + " ");
    row.Add(spark.glyphs, Attribute::kGood);
    row.Add(" " + (with_now ? Fit(Number(*spark.max, 3), kLabel, false) + " now " + Number(values.back(), 3)
                            : Number(*spark.max, 3)));
    lines.push_back(std::move(row));
  }
  return lines;
}

}  // namespace

std::vector<Channel> MonitoredChannels(const AircraftView& a) {
  std::vector<Channel> channels;
  if (a.alarm)
    for (const auto& o : a.alarm->outputs)
      if (const auto c = ChannelNamed(o.output); c && std::find(channels.begin(), channels.end(), *c) == channels.end())
        channels.push_back(*c);
  if (channels.empty()) channels = {Channel::lift_lbf, Channel::airspeed_ft_s, Channel::flight_path_rad};
  return channels;
}

std::vector<Line> DetailLines(const FleetView& fleet, AircraftId aircraft, const RenderContext& context, int width,
                              bool unicode) {
  std::vector<Line> lines;
  const AircraftView* a = fleet.Find(aircraft);
  if (!a) {
    lines.emplace_back("aircraft " + std::to_string(aircraft) + ": the console knows nothing of it",
                       Attribute::kWarning);
    return lines;
  }
  for (std::vector<Line> section :
       {StatusLines(fleet, *a, context), AlarmLines(*a, unicode), HypothesesLines(*a, width, unicode),
        TelemetryLines(fleet, *a, context, width, unicode)}) {
    if (!lines.empty()) lines.emplace_back("");
    lines.insert(lines.end(), std::make_move_iterator(section.begin()), std::make_move_iterator(section.end()));
  }
  return lines;
}

void Render(const FleetView& fleet, const UiState& state, const RenderContext& context, Screen& screen) {
  screen.Clear();
  if (screen.width() <= 0 || screen.height() <= 0) return;
  switch (state.view) {
    case View::kFleet: return RenderFleet(fleet, state, context, screen);
    case View::kAlarms: return RenderAlarms(fleet, state, context, screen);
    case View::kLog: return RenderLog(fleet, state, context, screen);
    case View::kDetail: return RenderDetail(fleet, state, context, screen);
    case View::kHelp: return RenderHelp(fleet, context, screen);
  }
}

Page PageOf(const FleetView& fleet, const UiState& state, const RenderContext& context, const Screen& screen) {
  Page page;
  switch (state.view) {
    case View::kFleet: page.rows = LayOutFleet(fleet, context, screen).rows; break;
    case View::kAlarms:
    case View::kLog: page.rows = static_cast<std::size_t>(std::max(0, screen.height() - 3)); break;
    case View::kDetail:
      page.rows = static_cast<std::size_t>(std::max(0, screen.height() - 2));
      page.detail_lines = DetailLines(fleet, state.detail, context, screen.width(), screen.unicode()).size();
      break;
    case View::kHelp: page.rows = static_cast<std::size_t>(std::max(0, screen.height() - 2)); break;
  }
  return page;
}

}  // namespace augur::console
