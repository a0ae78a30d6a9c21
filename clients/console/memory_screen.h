// MemoryScreen: a Screen in memory, rows of cells with an attribute each, for the
// renderer's tests and for printing a view as plain text (--once without --json).
//
// Thread safety: a value owned by one thread.
#pragma once

#include <string>
#include <vector>

#include "screen.h"

namespace augur::console {

class MemoryScreen : public Screen {
 public:
  MemoryScreen(int width, int height, bool unicode = true);

  int width() const override { return width_; }
  int height() const override { return height_; }
  bool unicode() const override { return unicode_; }
  void Clear() override;
  void Put(int row, int col, std::string_view text, Attribute attribute = Attribute::kNormal) override;

  // A row's text without its trailing blanks.
  std::string Line(int row) const;
  // Every row, as Line.
  std::vector<std::string> Lines() const;
  // The rows joined with newlines, trailing empty rows left out.
  std::string Text() const;
  Attribute AttributeAt(int row, int col) const;
  // The number of cells of a row that hold text (trailing blanks left out): never more
  // than width().
  int UsedWidth(int row) const;

 private:
  struct Cell {
    std::string text = " ";
    Attribute attribute = Attribute::kNormal;
  };
  int width_, height_;
  bool unicode_;
  std::vector<std::vector<Cell>> rows_;
};

}  // namespace augur::console
