// Screen: where the console's views are drawn, a grid of width x height cells. Two
// implementations: CursesScreen (the terminal, curses_screen.h) and MemoryScreen (rows
// of text and their attributes, for the tests and for --once's plain table).
//
// Put writes `text` from (row, col) to the right, one cell per code point, cut at the
// right edge; a row or column outside the screen writes nothing there, so a view may
// be drawn into any size and never writes outside it. Text is sanitised as Cells
// (text.h) does: what the wire sends cannot move the cursor or take two columns.
//
// Thread safety: one thread draws into a screen.
#pragma once

#include <string_view>

namespace augur::console {

// What a cell means; each screen chooses how to show it (colours, bold, reverse).
enum class Attribute {
  kNormal,
  kTitle,     // the title and the key bars
  kHeading,   // column headings and section titles
  kSelected,  // the selected row
  kAlarm,     // a raised alarm
  kWarning,   // unrecognised, stale, lost, gone, errors
  kNotice,    // recognised, hypotheses
  kGood,      // a live feed, an accepted model
  kDim,       // secondary text
};

class Screen {
 public:
  virtual ~Screen() = default;
  virtual int width() const = 0;
  virtual int height() const = 0;
  // Whether the screen draws UTF-8 beyond ASCII (the sparklines' block characters).
  virtual bool unicode() const = 0;
  virtual void Clear() = 0;
  virtual void Put(int row, int col, std::string_view text, Attribute attribute = Attribute::kNormal) = 0;
};

}  // namespace augur::console
