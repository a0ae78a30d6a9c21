// What the operator is looking at (the view, the selection, the scroll) and how each
// key changes it. Pure: the curses loop maps its key codes to Key and redraws.
//
// Keys: Up/Down or k/j move the selection (fleet, alarms) or scroll (log, detail);
// PageUp/PageDown, Home/End jump; Enter opens the selected aircraft's detail (from the
// fleet and the alarm list); Esc/Backspace goes back (detail -> where it was opened
// from, help -> the view it covered, alarms/log -> fleet); a alarms, l log, f fleet,
// ? help, q quit.
//
// The fleet view's selection is an aircraft id, so it stays on its aircraft when the
// order changes; the alarm list's is an entry's sequence number, so a new alarm does
// not move it.
//
// Thread safety: plain values and pure functions.
#pragma once

#include <cstdint>
#include <optional>

#include "fleet_view.h"

namespace augur::console {

enum class View { kFleet, kAlarms, kLog, kDetail, kHelp };

struct UiState {
  View view = View::kFleet;
  View detail_return = View::kFleet;            // where Esc goes from the detail view
  View help_return = View::kFleet;              // where Esc goes from the help view
  std::optional<AircraftId> selected;           // the fleet view's selection; none: the first row
  std::optional<std::uint64_t> selected_alarm;  // an AlarmEntry::sequence; none: the newest
  std::size_t log_offset = 0;                   // events scrolled past, from the newest
  std::size_t detail_offset = 0;                // lines scrolled past
  AircraftId detail = 0;                        // the aircraft the detail view shows
  bool quit = false;
};

enum class Key {
  kUp,
  kDown,
  kPageUp,
  kPageDown,
  kHome,
  kEnd,
  kEnter,
  kBack,
  kAlarms,
  kLog,
  kFleet,
  kHelp,
  kQuit,
  kOther
};

// What Press needs to know of the screen: the rows a page of the current list shows,
// and how many lines the detail view has at the current width.
struct Page {
  std::size_t rows = 20;
  std::size_t detail_lines = 0;
};

UiState Press(UiState state, Key key, const FleetView& fleet, const Page& page);

// The index in fleet.Sorted() of the fleet view's selection (0 when none or gone).
std::size_t SelectedIndex(const UiState& state, const FleetView& fleet);
// The index, newest first, of the alarm list's selection (0 when none or evicted).
std::size_t SelectedAlarmIndex(const UiState& state, const FleetView& fleet);

}  // namespace augur::console
