// The console's views drawn from a FleetView into a Screen (screen.h):
//
// - fleet: a title bar, a line per service (health, or GONE), the column headings, one
//   line per aircraft in FleetView::Sorted() order (id, pipeline state, feed with the
//   data age or STALE / LOST / GONE, current model, alarm, top hypothesis with its
//   score, service), a key bar;
// - alarms: the alarm list, newest first (time, aircraft, the alarm in words);
// - log: the event log, newest first (time, aircraft or service, what changed);
// - detail: one aircraft: its status, the alarm's evidence per output, the ranked
//   hypotheses with their scores and parts, verdicts and reasons, the recommended
//   strategy, sparklines of the monitored outputs with their min and max;
// - help: the keys and what the columns mean.
//
// Everything is cut at the screen's width and nothing is drawn below its height; a
// list longer than the screen is shown a page at a time around its selection.
//
// Thread safety: pure functions of their arguments (they draw into `screen`).
#pragma once

#include <string>
#include <vector>

#include "fleet_view.h"
#include "layout.h"
#include "screen.h"
#include "ui_state.h"

namespace augur::console {

struct RenderContext {
  MonotonicTime now{};    // for data ages
  WallTime wall{};        // the clock in the title
  std::string where;      // what the console listens to, e.g. "domain 0"
  bool keys = true;       // draw the key bar (false: a plain table for --once)
  bool telemetry = true;  // the console reads Telemetry (the detail view's sparklines)
};

void Render(const FleetView& fleet, const UiState& state, const RenderContext& context, Screen& screen);

// What Press needs: the rows of a page of the current list, the detail's line count.
Page PageOf(const FleetView& fleet, const UiState& state, const RenderContext& context, const Screen& screen);

// The detail view's lines for `aircraft` at `width` (its body, without the bars).
std::vector<Line> DetailLines(const FleetView& fleet, AircraftId aircraft, const RenderContext& context, int width,
                              bool unicode);

// The sparklines' channels for an aircraft: the outputs of its alarm's evidence, or
// the bootstrapped library's outputs (lift, airspeed, flight path) when it has no alarm.
std::vector<Channel> MonitoredChannels(const AircraftView& aircraft);

}  // namespace augur::console
