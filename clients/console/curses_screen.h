// CursesScreen: the terminal as a Screen, through ncursesw. Opening it takes over the
// terminal (raw keys without echo, no cursor, the keypad's keys decoded, Esc after
// 25 ms); closing it (the destructor) gives the terminal back as it was, whatever
// happened in between. Colours where the terminal has them, else bold / reverse / dim.
//
// Keys come from NextKey without waiting. A terminal resize arrives as a key of its
// own (curses' KEY_RESIZE, after SIGWINCH); width() and height() then say the new size.
//
// <curses.h> is included only by curses_screen.cpp: its macros (timeout, clear, ...)
// stay out of the rest of the console.
//
// Thread safety: one thread; one CursesScreen per process.
#pragma once

#include <memory>
#include <optional>

#include "augur/status.h"
#include "screen.h"
#include "ui_state.h"

namespace augur::console {

struct TerminalKey {
  Key key = Key::kOther;
  bool resized = false;  // the terminal changed size; `key` is kOther
};

class CursesScreen : public Screen {
 public:
  // `unicode`: the locale is UTF-8 (the caller called setlocale).
  static Result<std::unique_ptr<CursesScreen>> Open(bool unicode);
  ~CursesScreen() override;
  CursesScreen(const CursesScreen&) = delete;
  CursesScreen& operator=(const CursesScreen&) = delete;

  int width() const override;
  int height() const override;
  bool unicode() const override { return unicode_; }
  void Clear() override;
  void Put(int row, int col, std::string_view text, Attribute attribute = Attribute::kNormal) override;

  // Sends what changed since the last Refresh to the terminal.
  void Refresh();
  // The next key pressed, if any; never waits.
  std::optional<TerminalKey> NextKey();

 private:
  explicit CursesScreen(bool unicode) : unicode_(unicode) {}
  bool unicode_;
  bool colours_ = false;
};

}  // namespace augur::console
