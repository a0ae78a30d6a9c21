#include "memory_screen.h"

#include <algorithm>

#include "text.h"

namespace augur::console {

MemoryScreen::MemoryScreen(int width, int height, bool unicode)
    : width_(std::max(0, width)), height_(std::max(0, height)), unicode_(unicode) {
  Clear();
}

void MemoryScreen::Clear() {
  rows_.assign(static_cast<std::size_t>(height_), std::vector<Cell>(static_cast<std::size_t>(width_)));
}

void MemoryScreen::Put(int row, int col, std::string_view text, Attribute attribute) {
  if (row < 0 || row >= height_) return;
  int at = col;
  for (auto& cell : Cells(text, unicode_)) {
    if (at >= width_) break;
    if (at >= 0) rows_[static_cast<std::size_t>(row)][static_cast<std::size_t>(at)] = {std::move(cell), attribute};
    ++at;
  }
}

std::string MemoryScreen::Line(int row) const {
  std::string line;
  const int used = UsedWidth(row);
  for (int c = 0; c < used; ++c) line += rows_[static_cast<std::size_t>(row)][static_cast<std::size_t>(c)].text;
  return line;
}

std::vector<std::string> MemoryScreen::Lines() const {
  std::vector<std::string> lines;
  for (int r = 0; r < height_; ++r) lines.push_back(Line(r));
  return lines;
}

std::string MemoryScreen::Text() const {
  std::vector<std::string> lines = Lines();
  while (!lines.empty() && lines.back().empty()) lines.pop_back();
  std::string text;
  for (const auto& line : lines) text += line + "\n";
  return text;
}

Attribute MemoryScreen::AttributeAt(int row, int col) const {
  if (row < 0 || row >= height_ || col < 0 || col >= width_) return Attribute::kNormal;
  return rows_[static_cast<std::size_t>(row)][static_cast<std::size_t>(col)].attribute;
}

int MemoryScreen::UsedWidth(int row) const {
  if (row < 0 || row >= height_) return 0;
  const auto& cells = rows_[static_cast<std::size_t>(row)];
  int used = width_;
  while (used > 0 && cells[static_cast<std::size_t>(used - 1)].text == " ") --used;
  return used;
}

}  // namespace augur::console
