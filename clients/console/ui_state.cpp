#include "ui_state.h"

#include <algorithm>

namespace augur::console {
namespace {

// `index` moved by `key` in a list of `size` entries, a page being `rows`.
std::size_t Moved(std::size_t index, std::size_t size, Key key, std::size_t rows) {
  if (size == 0) return 0;
  const std::size_t last = size - 1;
  rows = std::max<std::size_t>(rows, 1);
  switch (key) {
    case Key::kUp: return index > 0 ? index - 1 : 0;
    case Key::kDown: return std::min(index + 1, last);
    case Key::kPageUp: return index > rows ? index - rows : 0;
    case Key::kPageDown: return std::min(index + rows, last);
    case Key::kHome: return 0;
    case Key::kEnd: return last;
    default: return std::min(index, last);
  }
}

bool Moves(Key key) {
  return key == Key::kUp || key == Key::kDown || key == Key::kPageUp || key == Key::kPageDown || key == Key::kHome ||
         key == Key::kEnd;
}

UiState OpenDetail(UiState state, AircraftId aircraft, const FleetView& fleet) {
  if (!fleet.Find(aircraft)) return state;
  state.detail_return = state.view;
  state.view = View::kDetail;
  state.detail = aircraft;
  state.detail_offset = 0;
  return state;
}

}  // namespace

std::size_t SelectedIndex(const UiState& state, const FleetView& fleet) {
  if (!state.selected) return 0;
  const auto sorted = fleet.Sorted();
  const auto it =
      std::find_if(sorted.begin(), sorted.end(), [&](const AircraftView* a) { return a->id == *state.selected; });
  return it == sorted.end() ? 0 : static_cast<std::size_t>(it - sorted.begin());
}

std::size_t SelectedAlarmIndex(const UiState& state, const FleetView& fleet) {
  const auto& alarms = fleet.alarms();
  if (!state.selected_alarm) return 0;
  for (std::size_t i = 0; i < alarms.size(); ++i)
    if (alarms.Newest(i).sequence == state.selected_alarm) return i;
  return 0;
}

UiState Press(UiState state, Key key, const FleetView& fleet, const Page& page) {
  switch (key) {
    case Key::kQuit: state.quit = true; return state;
    case Key::kFleet: state.view = View::kFleet; return state;
    case Key::kAlarms: state.view = View::kAlarms; return state;
    case Key::kLog: state.view = View::kLog; return state;
    case Key::kHelp:
      if (state.view != View::kHelp) state.help_return = state.view;
      state.view = View::kHelp;
      return state;
    case Key::kBack:
      switch (state.view) {
        case View::kHelp: state.view = state.help_return; break;
        case View::kDetail:
          state.view = state.detail_return == View::kDetail ? View::kFleet : state.detail_return;
          break;
        case View::kAlarms:
        case View::kLog: state.view = View::kFleet; break;
        case View::kFleet: break;
      }
      return state;
    default: break;
  }
  switch (state.view) {
    case View::kFleet: {
      const auto sorted = fleet.Sorted();
      if (sorted.empty()) return state;
      if (Moves(key)) {
        state.selected = sorted[Moved(SelectedIndex(state, fleet), sorted.size(), key, page.rows)]->id;
      } else if (key == Key::kEnter) {
        state = OpenDetail(state, sorted[SelectedIndex(state, fleet)]->id, fleet);
      }
      return state;
    }
    case View::kAlarms: {
      const auto& alarms = fleet.alarms();
      if (alarms.empty()) return state;
      if (Moves(key)) {
        state.selected_alarm =
            alarms.Newest(Moved(SelectedAlarmIndex(state, fleet), alarms.size(), key, page.rows)).sequence;
      } else if (key == Key::kEnter) {
        state = OpenDetail(state, alarms.Newest(SelectedAlarmIndex(state, fleet)).alarm.aircraft, fleet);
      }
      return state;
    }
    case View::kLog:
      if (Moves(key)) state.log_offset = Moved(state.log_offset, fleet.log().size(), key, page.rows);
      return state;
    case View::kDetail: {
      // The offset stops where the last page starts.
      const std::size_t last_start = page.detail_lines > page.rows ? page.detail_lines - page.rows : 0;
      if (Moves(key)) state.detail_offset = Moved(state.detail_offset, last_start + 1, key, page.rows);
      return state;
    }
    case View::kHelp: return state;
  }
  return state;
}

}  // namespace augur::console
