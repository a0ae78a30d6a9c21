// A tiny SVG builder for the figures of augur-eval's report: shapes and text appended to
// one document in viewBox pixels, linear scales, axes with round ticks.
//
// Just enough for bar charts, heat maps and line plots; every text is XML-escaped and
// every number is written in a short, locale-independent form, so the same figure is
// always the same bytes.
//
// Thread safety: plain values; distinct objects may be used from distinct threads.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace augur::service::eval {

// A position in viewBox pixels (x to the right, y down).
struct Point {
  double x = 0;
  double y = 0;
};

// How a shape is stroked and filled; colours are SVG colours ("#1f77b4", "none").
struct Paint {
  std::string stroke = "none";
  double stroke_width = 1;
  std::string fill = "none";
  std::string dash = "";  // stroke-dasharray, e.g. "4 3"; empty: a solid line
  double opacity = 1;     // of the whole shape
};

enum class Anchor { kStart, kMiddle, kEnd };

struct Font {
  double size = 11;
  Anchor anchor = Anchor::kStart;
  std::string color = "#222";
  bool bold = false;
  double rotate_deg = 0;  // about the anchor point; -90 reads bottom to top
  bool halo = false;      // a white outline behind the letters, readable over lines
};

class Svg {
 public:
  Svg(double width, double height);

  void Line(Point from, Point to, const Paint& paint);
  void Polyline(const std::vector<Point>& points, const Paint& paint);
  // `tooltip`, when given, is shown by viewers on hovering over the rectangle.
  void Rect(Point top_left, double width, double height, const Paint& paint, std::string_view tooltip = {});
  void Circle(Point centre, double radius, const Paint& paint);
  // `at` is the baseline point at the anchor.
  void Text(Point at, std::string_view text, const Font& font = {});

  double width() const { return width_; }
  double height() const { return height_; }
  // The whole document: XML declaration, <svg> with its viewBox, the shapes in order.
  std::string Document() const;

 private:
  double width_;
  double height_;
  std::string body_;
};

// Maps [domain_min, domain_max] linearly onto [range_min, range_max] (pixels); for a
// y axis give the bottom pixel as range_min. A degenerate domain maps to the middle.
struct LinearScale {
  double domain_min = 0;
  double domain_max = 1;
  double range_min = 0;
  double range_max = 1;
  double operator()(double value) const;
};

// About `count` round tick values (1, 2 or 5 times a power of ten apart) from at or below
// `min` to at or above `max`: NiceTicks(0, 97, 5) is 0 20 40 60 80 100 (Heckbert,
// "Nice numbers for graph labels", Graphics Gems 1990). An empty or non-finite interval
// is widened so that there are always at least two ticks.
std::vector<double> NiceTicks(double min, double max, int count);

// `text` with &, <, >, " and ' replaced by their XML entities.
std::string EscapeXml(std::string_view text);

// A horizontal axis at height `y` below a plot: the baseline across the scale's range,
// a tick and its number for every tick inside the domain, `label` centred underneath.
void DrawXAxis(Svg& svg, const LinearScale& x, double y, const std::vector<double>& ticks, std::string_view label);
// A vertical axis at `x` left of a plot, numbers to its left; `label` (may be empty)
// reads bottom to top beside them. With `grid_width` > 0 a faint line crosses the plot
// at every tick.
void DrawYAxis(Svg& svg, const LinearScale& y, double x, const std::vector<double>& ticks, std::string_view label,
               double grid_width = 0);

}  // namespace augur::service::eval
