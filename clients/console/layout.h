// A line of a view as spans of text, each with its attribute, and how it is drawn into
// a Screen row. The views build lines; Paint cuts them at the screen's width.
//
// Thread safety: plain values and pure functions.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "screen.h"

namespace augur::console {

struct Span {
  std::string text;
  Attribute attribute = Attribute::kNormal;
};

struct Line {
  std::vector<Span> spans;

  Line() = default;
  Line(std::string text, Attribute attribute = Attribute::kNormal) {
    spans.push_back({std::move(text), attribute});
  }  // NOLINT: a line of one span
  Line& Add(std::string text, Attribute attribute = Attribute::kNormal) {
    spans.push_back({std::move(text), attribute});
    return *this;
  }
};

// Draws `line` at `row` from column 0; with `fill`, the rest of the row is blanks in
// `fill`'s attribute (a bar), and every span without an attribute of its own takes it.
void Paint(Screen& screen, int row, const Line& line, std::optional<Attribute> fill = std::nullopt);

}  // namespace augur::console
