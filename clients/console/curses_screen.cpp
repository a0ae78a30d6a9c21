#include "curses_screen.h"

#include <curses.h>

#include <cstdio>

#include "text.h"

namespace augur::console {
namespace {

// Colour pairs.
constexpr short kNoPair = 0, kTitlePair = 1, kAlarmPair = 2, kWarningPair = 3, kNoticePair = 4, kGoodPair = 5;

SCREEN* terminal = nullptr;

struct CellStyle {
  attr_t attributes;
  short pair;
};

// How an attribute looks with colours, and without.
CellStyle Style(Attribute attribute, bool colours) {
  switch (attribute) {
    case Attribute::kNormal: return {A_NORMAL, 0};
    case Attribute::kTitle: return colours ? CellStyle{A_BOLD, kTitlePair} : CellStyle{A_REVERSE, 0};
    case Attribute::kHeading: return {A_BOLD, 0};
    case Attribute::kSelected: return {A_REVERSE | A_BOLD, 0};
    case Attribute::kAlarm: return {A_BOLD, colours ? kAlarmPair : kNoPair};
    case Attribute::kWarning: return colours ? CellStyle{A_NORMAL, kWarningPair} : CellStyle{A_BOLD, 0};
    case Attribute::kNotice: return {A_NORMAL, colours ? kNoticePair : kNoPair};
    case Attribute::kGood: return {A_NORMAL, colours ? kGoodPair : kNoPair};
    case Attribute::kDim: return {A_DIM, 0};
  }
  return {A_NORMAL, 0};
}

}  // namespace

Result<std::unique_ptr<CursesScreen>> CursesScreen::Open(bool unicode) {
  if (terminal != nullptr) return Status::FailedPrecondition("the terminal is open already");
  // newterm, unlike initscr, returns an error instead of exiting on an unknown TERM.
  terminal = newterm(nullptr, stdout, stdin);
  if (terminal == nullptr) return Status::FailedPrecondition("cannot use the terminal (is TERM right?)");
  auto screen = std::unique_ptr<CursesScreen>(new CursesScreen(unicode));
  cbreak();
  noecho();
  nonl();
  keypad(stdscr, TRUE);
  nodelay(stdscr, TRUE);
  scrollok(stdscr, FALSE);
  curs_set(0);
  set_escdelay(25);
  if (has_colors()) {
    start_color();
    use_default_colors();
    init_pair(kTitlePair, COLOR_WHITE, COLOR_BLUE);
    init_pair(kAlarmPair, COLOR_RED, -1);
    init_pair(kWarningPair, COLOR_YELLOW, -1);
    init_pair(kNoticePair, COLOR_CYAN, -1);
    init_pair(kGoodPair, COLOR_GREEN, -1);
    screen->colours_ = true;
  }
  return screen;
}

CursesScreen::~CursesScreen() {
  endwin();
  delscreen(terminal);
  terminal = nullptr;
}

int CursesScreen::width() const { return getmaxx(stdscr); }
int CursesScreen::height() const { return getmaxy(stdscr); }
void CursesScreen::Clear() { werase(stdscr); }

void CursesScreen::Put(int row, int col, std::string_view text, Attribute attribute) {
  const int w = width();
  if (row < 0 || row >= height() || col >= w) return;
  std::string clipped;
  int at = col;
  for (const auto& cell : Cells(text, unicode_)) {
    if (at >= w) break;
    if (at >= 0) clipped += cell;
    ++at;
  }
  if (clipped.empty()) return;
  const auto [attributes, pair] = Style(attribute, colours_);
  wattr_set(stdscr, attributes, pair, nullptr);
  // The last cell of the last row cannot take the cursor past it: waddstr reports an
  // error there after drawing the cell, which is what is wanted.
  mvwaddstr(stdscr, row, std::max(col, 0), clipped.c_str());
  wattr_set(stdscr, A_NORMAL, 0, nullptr);
}

void CursesScreen::Refresh() {
  wnoutrefresh(stdscr);
  doupdate();
}

std::optional<TerminalKey> CursesScreen::NextKey() {
  const int ch = wgetch(stdscr);
  if (ch == ERR) return std::nullopt;
  switch (ch) {
    case KEY_RESIZE: return TerminalKey{Key::kOther, true};
    case KEY_UP:
    case 'k': return TerminalKey{Key::kUp};
    case KEY_DOWN:
    case 'j': return TerminalKey{Key::kDown};
    case KEY_PPAGE: return TerminalKey{Key::kPageUp};
    case KEY_NPAGE:
    case ' ': return TerminalKey{Key::kPageDown};
    case KEY_HOME:
    case 'g': return TerminalKey{Key::kHome};
    case KEY_END:
    case 'G': return TerminalKey{Key::kEnd};
    case KEY_ENTER:
    case KEY_RIGHT:
    case '\n':
    case '\r': return TerminalKey{Key::kEnter};
    case 27:  // Esc
    case KEY_BACKSPACE:
    case KEY_LEFT:
    case 127:
    case 8: return TerminalKey{Key::kBack};
    case 'a': return TerminalKey{Key::kAlarms};
    case 'l': return TerminalKey{Key::kLog};
    case 'f': return TerminalKey{Key::kFleet};
    case '?': return TerminalKey{Key::kHelp};
    case 'q':
    case 'Q': return TerminalKey{Key::kQuit};
    default: return TerminalKey{Key::kOther};
  }
}

}  // namespace augur::console
