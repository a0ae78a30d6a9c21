// The SVG builder: each shape is one element appended to the document body, with its
// coordinates rounded to a tenth of a pixel so that figures of long flights stay small.
#include "svg.h"

#include <algorithm>
#include <charconv>
#include <cmath>

#include "augur/number_text.h"

namespace augur::service::eval {
namespace {

// A coordinate or size in pixels, to a tenth ("12.5", "40").
std::string Pixels(double value) {
  char buffer[64];
  const auto end =
      std::to_chars(buffer, buffer + sizeof buffer, std::round(value * 10) / 10, std::chars_format::fixed, 1).ptr;
  std::string text(buffer, end);
  if (text.size() > 2 && text.compare(text.size() - 2, 2, ".0") == 0) text.resize(text.size() - 2);
  return text == "-0" ? "0" : text;
}

std::string PaintAttributes(const Paint& paint) {
  std::string out = " stroke=\"" + EscapeXml(paint.stroke) + "\" fill=\"" + EscapeXml(paint.fill) + "\"";
  if (paint.stroke != "none" && paint.stroke_width != 1) out += " stroke-width=\"" + Pixels(paint.stroke_width) + "\"";
  if (!paint.dash.empty()) out += " stroke-dasharray=\"" + EscapeXml(paint.dash) + "\"";
  if (paint.opacity != 1) out += " opacity=\"" + FormatPlainNumber(std::round(paint.opacity * 100) / 100) + "\"";
  return out;
}

const char* AnchorName(Anchor anchor) {
  switch (anchor) {
    case Anchor::kStart: return "start";
    case Anchor::kMiddle: return "middle";
    case Anchor::kEnd: return "end";
  }
  return "start";
}

// Heckbert's round number near `x` > 0: 1, 2, 5 or 10 times 10^exponent, either the
// nearest (for the step between ticks) or the first at or above (for the span).
struct RoundNumber {
  int mantissa;
  int exponent;
};
RoundNumber NiceNumber(double x, bool nearest) {
  const int exponent = static_cast<int>(std::floor(std::log10(x)));
  const double fraction = x / std::pow(10.0, exponent);
  int mantissa;
  if (nearest)
    mantissa = fraction < 1.5 ? 1 : fraction < 3 ? 2 : fraction < 7 ? 5 : 10;
  else
    mantissa = fraction <= 1 ? 1 : fraction <= 2 ? 2 : fraction <= 5 ? 5 : 10;
  return {mantissa, exponent};
}

// k steps of mantissa·10^exponent, computed from integers so that 3 steps of 0.1 are the
// double nearest 0.3 and print as "0.3".
double Multiple(long long k, RoundNumber step) {
  const double units = static_cast<double>(k * step.mantissa);
  return step.exponent >= 0 ? units * std::pow(10.0, step.exponent) : units / std::pow(10.0, -step.exponent);
}

bool InsideDomain(const LinearScale& scale, double value) {
  const double low = std::min(scale.domain_min, scale.domain_max);
  const double high = std::max(scale.domain_min, scale.domain_max);
  const double slack = 1e-9 * std::max(1.0, high - low);
  return value >= low - slack && value <= high + slack;
}

}  // namespace

Svg::Svg(double width, double height) : width_(width), height_(height) {}

void Svg::Line(Point from, Point to, const Paint& paint) {
  body_ += "<line x1=\"" + Pixels(from.x) + "\" y1=\"" + Pixels(from.y) + "\" x2=\"" + Pixels(to.x) + "\" y2=\"" +
           Pixels(to.y) + "\"" + PaintAttributes(paint) + "/>\n";
}

void Svg::Polyline(const std::vector<Point>& points, const Paint& paint) {
  if (points.empty()) return;
  body_ += "<polyline points=\"";
  for (std::size_t i = 0; i < points.size(); ++i)
    body_ += (i ? " " : "") + Pixels(points[i].x) + "," + Pixels(points[i].y);
  body_ += "\"" + PaintAttributes(paint) + " stroke-linejoin=\"round\"/>\n";
}

void Svg::Rect(Point top_left, double width, double height, const Paint& paint, std::string_view tooltip) {
  body_ += "<rect x=\"" + Pixels(top_left.x) + "\" y=\"" + Pixels(top_left.y) + "\" width=\"" + Pixels(width) +
           "\" height=\"" + Pixels(height) + "\"" + PaintAttributes(paint);
  body_ += tooltip.empty() ? "/>\n" : "><title>" + EscapeXml(tooltip) + "</title></rect>\n";
}

void Svg::Circle(Point centre, double radius, const Paint& paint) {
  body_ += "<circle cx=\"" + Pixels(centre.x) + "\" cy=\"" + Pixels(centre.y) + "\" r=\"" + Pixels(radius) + "\"" +
           PaintAttributes(paint) + "/>\n";
}

void Svg::Text(Point at, std::string_view text, const Font& font) {
  body_ += "<text x=\"" + Pixels(at.x) + "\" y=\"" + Pixels(at.y) + "\" font-size=\"" + Pixels(font.size) + "\"";
  if (font.anchor != Anchor::kStart) body_ += std::string(" text-anchor=\"") + AnchorName(font.anchor) + "\"";
  body_ += " fill=\"" + EscapeXml(font.color) + "\"";
  if (font.bold) body_ += " font-weight=\"bold\"";
  if (font.halo) body_ += " stroke=\"white\" stroke-width=\"3\" stroke-linejoin=\"round\" paint-order=\"stroke\"";
  if (font.rotate_deg != 0)
    body_ += " transform=\"rotate(" + Pixels(font.rotate_deg) + " " + Pixels(at.x) + " " + Pixels(at.y) + ")\"";
  body_ += ">" + EscapeXml(text) + "</text>\n";
}

std::string Svg::Document() const {
  const std::string w = Pixels(width_);
  const std::string h = Pixels(height_);
  return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
         "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 " +
         w + " " + h + "\" width=\"" + w + "\" height=\"" + h +
         "\" font-family=\"sans-serif\">\n"
         "<rect width=\"" +
         w + "\" height=\"" + h + "\" fill=\"white\"/>\n" + body_ + "</svg>\n";
}

double LinearScale::operator()(double value) const {
  if (domain_max == domain_min) return (range_min + range_max) / 2;
  return range_min + (value - domain_min) / (domain_max - domain_min) * (range_max - range_min);
}

std::vector<double> NiceTicks(double min, double max, int count) {
  if (!std::isfinite(min) || !std::isfinite(max)) {
    min = 0;
    max = 1;
  }
  if (max < min) std::swap(min, max);
  if (max == min) {
    const double widen = min == 0 ? 1 : std::abs(min) / 2;
    min -= min == 0 ? 0 : widen;
    max += widen;
  }
  count = std::max(count, 2);
  const RoundNumber span = NiceNumber(max - min, false);
  const RoundNumber step = NiceNumber(Multiple(1, span) / (count - 1), true);
  const double step_value = Multiple(1, step);
  // The slack keeps 0.6 / 0.1 = 5.999999999999999 from adding a tick beyond the data.
  const auto first = static_cast<long long>(std::floor(min / step_value + 1e-9));
  const auto last = static_cast<long long>(std::ceil(max / step_value - 1e-9));
  std::vector<double> ticks;
  for (long long k = first; k <= last; ++k) ticks.push_back(Multiple(k, step) + 0.0);  // + 0.0: no -0
  return ticks;
}

std::string EscapeXml(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += c;
    }
  }
  return out;
}

void DrawXAxis(Svg& svg, const LinearScale& x, double y, const std::vector<double>& ticks, std::string_view label) {
  const Paint axis{.stroke = "#444"};
  svg.Line({x.range_min, y}, {x.range_max, y}, axis);
  for (const double tick : ticks) {
    if (!InsideDomain(x, tick)) continue;
    svg.Line({x(tick), y}, {x(tick), y + 4}, axis);
    svg.Text({x(tick), y + 15}, FormatPlainNumber(tick), {.size = 10, .anchor = Anchor::kMiddle, .color = "#444"});
  }
  if (!label.empty()) svg.Text({(x.range_min + x.range_max) / 2, y + 30}, label, {.anchor = Anchor::kMiddle});
}

void DrawYAxis(Svg& svg, const LinearScale& y, double x, const std::vector<double>& ticks, std::string_view label,
               double grid_width) {
  const Paint axis{.stroke = "#444"};
  std::size_t widest = 0;
  for (const double tick : ticks) {
    if (!InsideDomain(y, tick)) continue;
    if (grid_width > 0) svg.Line({x, y(tick)}, {x + grid_width, y(tick)}, {.stroke = "#e6e6e6"});
    svg.Line({x - 4, y(tick)}, {x, y(tick)}, axis);
    const std::string number = FormatPlainNumber(tick);
    widest = std::max(widest, number.size());
    svg.Text({x - 6, y(tick) + 3.5}, number, {.size = 10, .anchor = Anchor::kEnd, .color = "#444"});
  }
  svg.Line({x, y.range_min}, {x, y.range_max}, axis);
  if (!label.empty()) {
    const double label_x = x - 12 - 6.0 * static_cast<double>(widest);
    svg.Text({label_x, (y.range_min + y.range_max) / 2}, label, {.anchor = Anchor::kMiddle, .rotate_deg = -90});
  }
}

}  // namespace augur::service::eval
