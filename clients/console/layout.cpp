#include "layout.h"

#include "text.h"

namespace augur::console {

void Paint(Screen& screen, int row, const Line& line, std::optional<Attribute> fill) {
  if (row < 0 || row >= screen.height()) return;
  int col = 0;
  for (const Span& span : line.spans) {
    if (col >= screen.width()) return;
    const Attribute attribute = fill && span.attribute == Attribute::kNormal ? *fill : span.attribute;
    screen.Put(row, col, span.text, attribute);
    col += static_cast<int>(CellCount(span.text, screen.unicode()));
  }
  if (fill && col < screen.width())
    screen.Put(row, col, std::string(static_cast<std::size_t>(screen.width() - col), ' '), *fill);
}

}  // namespace augur::console
