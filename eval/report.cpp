// The report writer: checks that the data fit together, draws each figure that has data
// into an SVG document, then writes the figures and report.md that embeds them.
#include "report.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string_view>
#include <system_error>

#include "augur/atomic_file.h"
#include "augur/number_text.h"
#include "svg.h"

namespace augur::service::eval {
namespace {

namespace fs = std::filesystem;

using Method = ReportData::Method;
using TraceRow = ReportData::TraceRow;

// One colour per series (output or model), distinguishable and printable.
constexpr std::array<std::string_view, 10> kPalette = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd",
                                                       "#8c564b", "#e377c2", "#17becf", "#bcbd22", "#7f7f7f"};
std::string SeriesColor(std::size_t index) { return std::string(kPalette[index % kPalette.size()]); }

constexpr std::string_view kBarColor = "#4a7fb5";
constexpr std::string_view kMarkColor = "#c0392b";  // median, accident, alarms

// About how wide `text` is in a sans-serif font of `size` pixels (good enough for layout).
double TextWidth(std::string_view text, double size) { return 0.6 * size * static_cast<double>(text.size()); }

double ToDouble(std::size_t n) { return static_cast<double>(n); }

// The lower median, as augur-eval prints it: the value at rank ceil(n/2).
double Median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  return values[(values.size() + 1) / 2 - 1];
}

std::vector<double> IntegerTicks(const std::vector<double>& ticks) {
  std::vector<double> whole;
  for (const double t : ticks)
    if (t == std::round(t)) whole.push_back(t);
  return whole;
}

// Ticks for an axis of counts or levels from `low` to `high`: every whole number when
// there are few, else round whole numbers.
std::vector<double> WholeNumberTicks(int low, int high) {
  if (high - low <= 6) {
    std::vector<double> ticks;
    for (int v = low; v <= high; ++v) ticks.push_back(v);
    return ticks;
  }
  return IntegerTicks(NiceTicks(low, high, 5));
}

std::string Percent(double fraction) { return FormatPlainNumber(std::round(fraction * 1000) / 10) + "%"; }

// A span in seconds rounded to a tenth, without trailing zeros: "16.5 s", "6000 s".
std::string TenthsOfSeconds(double value_s) { return FormatPlainNumber(std::round(value_s * 10) / 10) + " s"; }

// Text for markdown prose: '<' would start raw HTML.
std::string MarkdownText(std::string_view text) {
  std::string out;
  for (const char c : text) out += c == '<' ? std::string("&lt;") : std::string(1, c);
  return out;
}

// Text for a markdown table cell: also no column separators or line breaks.
std::string MarkdownCell(std::string_view text) {
  std::string out;
  for (const char c : text) {
    if (c == '|')
      out += "\\|";
    else if (c == '\n' || c == '\r')
      out += ' ';
    else
      out += MarkdownText(std::string_view(&c, 1));
  }
  return out;
}

std::string TableRow(const std::vector<std::string>& cells) {
  std::string row = "|";
  for (const auto& cell : cells) row += " " + cell + " |";
  return row + "\n";
}

// The separator under a header: the first column left-aligned, the numbers right-aligned.
std::string TableRule(std::size_t columns) {
  std::string rule = "|---|";
  for (std::size_t i = 1; i < columns; ++i) rule += "---:|";
  return rule + "\n";
}

Status CheckReportData(const ReportData& data) {
  for (const auto& [truth, counts] : data.confusion)
    if (counts.size() != data.columns.size())
      return Status::InvalidArgument("confusion row '" + truth + "' has " + std::to_string(counts.size()) +
                                     " counts for " + std::to_string(data.columns.size()) + " columns");
  for (const auto& method : data.methods)
    if (method.accuracy.size() != data.confusion.size())
      return Status::InvalidArgument("method '" + method.name + "' has " + std::to_string(method.accuracy.size()) +
                                     " accuracies for " + std::to_string(data.confusion.size()) + " true conditions");
  if (!data.detection_delay_s.empty() && !(data.sample_interval_s > 0 && std::isfinite(data.sample_interval_s)))
    return Status::InvalidArgument("the sampling interval must be positive, got " +
                                   FormatPlainNumber(data.sample_interval_s));
  const auto finite = [](double v) { return std::isfinite(v); };
  for (const auto& delay : data.detection_delay_s)
    if (delay && !finite(*delay))
      return Status::InvalidArgument("a detection delay is not a number: " + FormatPlainNumber(*delay));
  if (!std::all_of(data.time_to_recognition_s.begin(), data.time_to_recognition_s.end(), finite))
    return Status::InvalidArgument("a time to recognition is not a finite number");
  const std::size_t outputs = data.output_names.size();
  for (const auto& row : data.trace) {
    const bool fits = row.levels.size() == outputs &&
                      (row.surprise_bits.empty() || row.surprise_bits.size() == outputs) &&
                      (row.errors.empty() || row.errors.size() == outputs);
    if (!fits)
      return Status::InvalidArgument("the trace row at " + FormatPlainNumber(row.time_s) +
                                     " s does not have one value per output (" + std::to_string(outputs) + ")");
  }
  return Status::Ok();
}

// The confusion matrix: one cell per (true condition, top hypothesis), its count
// written in it and shaded by its share of the row; the correct cells outlined (the
// condition's own column, or "unrecognised" for one outside the library).

// White to dark blue by `fraction` (0..1).
std::string Shade(double fraction) {
  const auto channel = [&](int dark) {
    return static_cast<int>(std::lround(255 - (255 - dark) * std::clamp(fraction, 0.0, 1.0)));
  };
  char color[8];
  std::snprintf(color, sizeof color, "#%02x%02x%02x", channel(0x1c), channel(0x5a), channel(0x9c));
  return color;
}

std::optional<std::string> ConfusionFigure(const ReportData& data) {
  if (data.confusion.empty() || data.columns.empty()) return std::nullopt;
  double row_label_width = TextWidth("true condition", 10) / 2;
  for (const auto& [truth, counts] : data.confusion) row_label_width = std::max(row_label_width, TextWidth(truth, 11));
  double cell_width = 44;
  for (const auto& column : data.columns) cell_width = std::max(cell_width, TextWidth(column, 10) + 10);
  const double cell_height = 28;
  const double left = 28 + row_label_width + 8;
  const double top = 48;
  const double grid_width = cell_width * ToDouble(data.columns.size());
  const double grid_height = cell_height * ToDouble(data.confusion.size());
  Svg svg(left + grid_width + 56, top + grid_height + 52);

  svg.Text({left + grid_width / 2, 16}, "top hypothesis", {.anchor = Anchor::kMiddle, .bold = true});
  svg.Text({14, top + grid_height / 2}, "true condition", {.anchor = Anchor::kMiddle, .bold = true, .rotate_deg = -90});
  for (std::size_t c = 0; c < data.columns.size(); ++c)
    svg.Text({left + cell_width * (ToDouble(c) + 0.5), top - 8}, data.columns[c],
             {.size = 10, .anchor = Anchor::kMiddle});
  svg.Text({left + grid_width + 28, top - 8}, "flights", {.size = 10, .anchor = Anchor::kMiddle, .color = "#666"});

  for (std::size_t r = 0; r < data.confusion.size(); ++r) {
    const auto& [truth, counts] = data.confusion[r];
    int total = 0;
    for (const int n : counts) total += n;
    const double y = top + cell_height * ToDouble(r);
    svg.Text({left - 8, y + cell_height / 2 + 4}, truth, {.anchor = Anchor::kEnd});
    for (std::size_t c = 0; c < counts.size(); ++c) {
      const double fraction = total > 0 ? counts[c] / static_cast<double>(total) : 0.0;
      const double x = left + cell_width * ToDouble(c);
      svg.Rect({x, y}, cell_width, cell_height, {.stroke = "#ffffff", .fill = Shade(fraction)},
               truth + " -> " + data.columns[c] + ": " + std::to_string(counts[c]) + " of " + std::to_string(total) +
                   " flights");
      svg.Text({x + cell_width / 2, y + cell_height / 2 + 4}, std::to_string(counts[c]),
               {.anchor = Anchor::kMiddle, .color = fraction > 0.5 ? "#ffffff" : "#222", .bold = counts[c] > 0});
    }
    svg.Text({left + grid_width + 28, y + cell_height / 2 + 4}, std::to_string(total),
             {.size = 10, .anchor = Anchor::kMiddle, .color = "#666"});
    // Outlined last, so that no neighbour's edge covers it. A condition without a column
    // of its own is outside the library: "unrecognised" is its right answer.
    const bool known = std::find(data.columns.begin(), data.columns.end(), truth) != data.columns.end();
    const std::string right = known ? truth : "unrecognised";
    for (std::size_t c = 0; c < counts.size(); ++c)
      if (data.columns[c] == right)
        svg.Rect({left + cell_width * ToDouble(c) + 1, y + 1}, cell_width - 2, cell_height - 2,
                 {.stroke = "#222", .stroke_width = 2});
  }

  // The legend: the shading of 0, 25, 50, 75 and 100 % of a row.
  const double legend_y = top + grid_height + 18;
  svg.Text({left, legend_y + 11}, "share of the row:", {.size = 10, .color = "#444"});
  double x = left + TextWidth("share of the row:", 10) + 8;
  for (const double fraction : {0.0, 0.25, 0.5, 0.75, 1.0}) {
    svg.Rect({x, legend_y}, 14, 14, {.stroke = "#999", .fill = Shade(fraction)});
    svg.Text({x + 18, legend_y + 11}, Percent(fraction), {.size = 10, .color = "#444"});
    x += 58;
  }
  svg.Rect({x + 4, legend_y}, 14, 14, {.stroke = "#222", .stroke_width = 2});
  svg.Text({x + 22, legend_y + 11}, "correct", {.size = 10, .color = "#444"});
  return svg.Document();
}

// Histograms: counts of values in equal bins, drawn as bars with the median marked.

struct Histogram {
  double first_edge = 0;
  double bin_width = 1;
  std::vector<int> counts;
  double last_edge() const { return first_edge + bin_width * ToDouble(counts.size()); }
};

Histogram Bin(const std::vector<double>& values, double first_edge, double bin_width) {
  Histogram histogram{first_edge, bin_width, {}};
  const double high = *std::max_element(values.begin(), values.end());
  histogram.counts.assign(static_cast<std::size_t>(std::floor((high - first_edge) / bin_width)) + 1, 0);
  for (const double v : values) {
    const auto bin = static_cast<std::size_t>(std::max(0.0, std::floor((v - first_edge) / bin_width)));
    ++histogram.counts[std::min(bin, histogram.counts.size() - 1)];
  }
  return histogram;
}

struct HistogramLabels {
  std::string x_axis;
  std::string median;  // written beside the median line
  std::string note;    // top right, e.g. the flights without a value; may be empty
  bool whole_number_ticks = false;
};

std::string HistogramFigure(const Histogram& histogram, double median, const HistogramLabels& labels) {
  const double left = 58, right = 20, top = 34, plot_height = 200, width = 580;
  Svg svg(width, top + plot_height + 48);
  const LinearScale x{histogram.first_edge, histogram.last_edge(), left, width - right};
  const int most = *std::max_element(histogram.counts.begin(), histogram.counts.end());
  const std::vector<double> count_ticks = WholeNumberTicks(0, std::max(most, 1));
  const LinearScale y{0, count_ticks.back(), top + plot_height, top};

  DrawYAxis(svg, y, left, count_ticks, "flights", width - right - left);
  const bool label_bars = histogram.counts.size() <= 30;
  for (std::size_t i = 0; i < histogram.counts.size(); ++i) {
    const int n = histogram.counts[i];
    if (n == 0) continue;
    const double x0 = x(histogram.first_edge + histogram.bin_width * ToDouble(i));
    const double x1 = x(histogram.first_edge + histogram.bin_width * ToDouble(i + 1));
    svg.Rect({x0, y(n)}, x1 - x0, y(0) - y(n), {.stroke = "#ffffff", .fill = std::string(kBarColor)});
  }
  std::vector<double> ticks = NiceTicks(histogram.first_edge, histogram.last_edge(), 8);
  if (labels.whole_number_ticks) ticks = IntegerTicks(ticks);
  DrawXAxis(svg, x, top + plot_height, ticks, labels.x_axis);

  const Paint mark{.stroke = std::string(kMarkColor), .stroke_width = 1.5, .dash = "5 3"};
  svg.Line({x(median), top - 6}, {x(median), top + plot_height}, mark);
  // The counts over the bars come after the median line, so that it passes behind them.
  for (std::size_t i = 0; label_bars && i < histogram.counts.size(); ++i) {
    const int n = histogram.counts[i];
    if (n == 0) continue;
    const double middle = x(histogram.first_edge + histogram.bin_width * (ToDouble(i) + 0.5));
    svg.Text({middle, y(n) - 3}, std::to_string(n),
             {.size = 9, .anchor = Anchor::kMiddle, .color = "#333", .halo = true});
  }
  const bool label_left = x(median) > width / 2;
  svg.Text({x(median) + (label_left ? -4 : 4), top - 10}, labels.median,
           {.size = 10,
            .anchor = label_left ? Anchor::kEnd : Anchor::kStart,
            .color = std::string(kMarkColor),
            .halo = true});
  if (!labels.note.empty())
    svg.Text({width - right, 14}, labels.note, {.size = 10, .anchor = Anchor::kEnd, .color = "#444"});
  return svg.Document();
}

std::vector<double> DelaysInSamples(const ReportData& data) {
  std::vector<double> samples;
  for (const auto& delay : data.detection_delay_s)
    if (delay) samples.push_back(*delay / data.sample_interval_s);
  return samples;
}

int MissedDetections(const ReportData& data) {
  return static_cast<int>(std::count(data.detection_delay_s.begin(), data.detection_delay_s.end(), std::nullopt));
}

// Delays in samples, one bin per sample centred on the whole number (the alarm comes on
// a row); a spread wider than 60 samples gets round bins of several samples.
std::optional<std::string> DelayFigure(const ReportData& data) {
  const std::vector<double> samples = DelaysInSamples(data);
  if (samples.empty()) return std::nullopt;
  const auto [low, high] = std::minmax_element(samples.begin(), samples.end());
  double bin_samples = 1;
  if (*high - *low > 60) {
    const std::vector<double> ticks = NiceTicks(*low, *high, 40);
    bin_samples = std::max(1.0, std::round(ticks[1] - ticks[0]));
  }
  const double first_edge = std::floor(std::round(*low) / bin_samples) * bin_samples - 0.5;
  const double median = Median(samples);
  const std::string interval = FormatPlainNumber(data.sample_interval_s);
  HistogramLabels labels{
      .x_axis = "detection delay (samples of " + interval + " s after the accident)",
      .median = "median " + FormatPlainNumber(std::round(median * 10) / 10) +
                " samples = " + TenthsOfSeconds(median * data.sample_interval_s),
      .note = "not detected: " + std::to_string(MissedDetections(data)) + " of " +
              std::to_string(data.detection_delay_s.size()) + " flights",
      .whole_number_ticks = true,
  };
  return HistogramFigure(Bin(samples, first_edge, bin_samples), median, labels);
}

std::optional<std::string> RecognitionTimeFigure(const ReportData& data) {
  const std::vector<double>& times = data.time_to_recognition_s;
  if (times.empty()) return std::nullopt;
  const auto [low, high] = std::minmax_element(times.begin(), times.end());
  const std::vector<double> edges = NiceTicks(*low, *high, 10);
  const double median = Median(times);
  HistogramLabels labels{
      .x_axis = "time to recognition (s)",
      .median = "median " + TenthsOfSeconds(median),
      .note = std::to_string(times.size()) + " recognised flights",
  };
  return HistogramFigure(Bin(times, edges.front(), edges[1] - edges[0]), median, labels);
}

// The example flight: panels stacked on one time axis.

struct Series {
  std::string name;  // for the legend; empty: none
  std::string color;
  std::vector<Point> values;  // (time_s, value)
  bool steps = false;         // held until the next row, as recoded levels are
};

struct Panel {
  std::string title;
  double height = 60;
  LinearScale y = {};  // domain only; the range is set when the panel is placed
  std::vector<double> y_ticks = {};
  std::vector<Series> series = {};
  bool mark_alarms = false;
};

// The points of a step line: each value held until the next time.
std::vector<Point> Steps(const std::vector<Point>& values) {
  std::vector<Point> points;
  for (std::size_t i = 0; i < values.size(); ++i) {
    points.push_back(values[i]);
    if (i + 1 < values.size() && values[i + 1].y != values[i].y) points.push_back({values[i + 1].x, values[i].y});
  }
  return points;
}

// Keeps, of more than three points falling into one pixel column, only the lowest and
// the highest (in their order): the same picture, with a flight of thousands of rows
// drawn in at most two points per pixel.
std::vector<Point> ThinToPixelColumns(const std::vector<Point>& points) {
  std::vector<Point> kept;
  for (std::size_t begin = 0; begin < points.size();) {
    const double column = std::floor(points[begin].x);
    std::size_t end = begin, lowest = begin, highest = begin;
    for (; end < points.size() && std::floor(points[end].x) == column; ++end) {
      if (points[end].y < points[lowest].y) lowest = end;
      if (points[end].y > points[highest].y) highest = end;
    }
    if (end - begin <= 3) {
      kept.insert(kept.end(), points.begin() + static_cast<std::ptrdiff_t>(begin),
                  points.begin() + static_cast<std::ptrdiff_t>(end));
    } else {
      kept.push_back(points[std::min(lowest, highest)]);
      if (lowest != highest) kept.push_back(points[std::max(lowest, highest)]);
    }
    begin = end;
  }
  return kept;
}

struct ValueRange {
  double low = 0;
  double high = 0;
};
ValueRange FiniteRange(const std::vector<Series>& series) {
  ValueRange range;
  bool first = true;
  for (const auto& s : series)
    for (const auto& p : s.values) {
      if (!std::isfinite(p.y)) continue;
      range.low = first ? p.y : std::min(range.low, p.y);
      range.high = first ? p.y : std::max(range.high, p.y);
      first = false;
    }
  return range;
}

// The y axis of a panel of real values: from zero, or below it, to a round number.
void FitRoundAxis(Panel& panel) {
  const ValueRange range = FiniteRange(panel.series);
  panel.y_ticks = NiceTicks(std::min(0.0, range.low), std::max(range.high, range.low > 0 ? range.high : 1.0), 4);
  panel.y = {panel.y_ticks.front(), panel.y_ticks.back(), 0, 0};
}

// The y axis of a panel of whole numbers (levels, errors): every value half a step inside.
void FitWholeNumberAxis(Panel& panel, double low, double high) {
  panel.y_ticks = WholeNumberTicks(static_cast<int>(low), static_cast<int>(high));
  panel.y = {low - 0.5, high + 0.5, 0, 0};
}

std::vector<Panel> LevelPanels(const ReportData& data) {
  std::vector<Panel> panels;
  for (std::size_t o = 0; o < data.output_names.size(); ++o) {
    Series levels{"", SeriesColor(o), {}, true};
    for (const auto& row : data.trace) levels.values.push_back({row.time_s, static_cast<double>(row.levels[o])});
    const ValueRange range = FiniteRange({levels});
    Panel panel{.title = "recoded level of " + data.output_names[o], .height = 54, .series = {levels}};
    FitWholeNumberAxis(panel, range.low, range.high);
    panels.push_back(std::move(panel));
  }
  return panels;
}

// Surprise per output in Augur mode; the size of the forecast errors where there is no
// surprise (thesis mode); nothing when the rows carry neither.
std::optional<Panel> MismatchPanel(const ReportData& data) {
  const bool surprise =
      std::any_of(data.trace.begin(), data.trace.end(), [](const TraceRow& r) { return !r.surprise_bits.empty(); });
  const bool errors =
      std::any_of(data.trace.begin(), data.trace.end(), [](const TraceRow& r) { return !r.errors.empty(); });
  if (!surprise && !errors) return std::nullopt;
  Panel panel{.title = surprise ? "surprise (bits)" : "forecast |error| (levels)", .height = 90};
  for (std::size_t o = 0; o < data.output_names.size(); ++o) {
    Series series{data.output_names[o], SeriesColor(o), {}, !surprise};
    for (const auto& row : data.trace) {
      if (surprise && !row.surprise_bits.empty()) series.values.push_back({row.time_s, row.surprise_bits[o]});
      if (!surprise && !row.errors.empty())
        series.values.push_back({row.time_s, std::abs(static_cast<double>(row.errors[o]))});
    }
    panel.series.push_back(std::move(series));
  }
  if (surprise) {
    FitRoundAxis(panel);
  } else {
    FitWholeNumberAxis(panel, 0, std::max(1.0, FiniteRange(panel.series).high));
  }
  return panel;
}

Panel EvidencePanel(const ReportData& data) {
  Series evidence{"", "#333333", {}, false};
  for (const auto& row : data.trace) evidence.values.push_back({row.time_s, row.evidence});
  Panel panel{.title = data.mode == "thesis" ? "alarm filter" : "evidence: CUSUM of surprise (bits)",
              .height = 90,
              .series = {evidence},
              .mark_alarms = true};
  FitRoundAxis(panel);
  return panel;
}

// The alarm rows as time spans: a run of consecutive alarm rows is one span.
std::vector<std::pair<double, double>> AlarmSpans(const std::vector<TraceRow>& trace) {
  std::vector<std::pair<double, double>> spans;
  for (std::size_t i = 0; i < trace.size(); ++i) {
    if (!trace[i].alarm) continue;
    if (i > 0 && trace[i - 1].alarm)
      spans.back().second = trace[i].time_s;
    else
      spans.emplace_back(trace[i].time_s, trace[i].time_s);
  }
  return spans;
}

void DrawSeries(Svg& svg, const Series& series, const LinearScale& x, const LinearScale& y) {
  const double low = std::min(y.range_min, y.range_max), high = std::max(y.range_min, y.range_max);
  std::vector<Point> pixels;
  for (const auto& p : series.steps ? Steps(series.values) : series.values) {
    if (std::isnan(p.y)) continue;
    pixels.push_back({x(p.x), std::clamp(y(p.y), low, high)});  // an infinite surprise sits on the edge
  }
  svg.Polyline(ThinToPixelColumns(pixels), {.stroke = series.color, .stroke_width = 1.2});
}

// The title of a panel and, after it, a short line and the name of every named series.
void DrawPanelTitle(Svg& svg, const Panel& panel, Point at) {
  svg.Text(at, panel.title, {.size = 10, .color = "#222", .bold = true, .halo = true});
  double x = at.x + TextWidth(panel.title, 10) + 16;
  for (const auto& series : panel.series) {
    if (series.name.empty()) continue;
    svg.Line({x, at.y - 3.5}, {x + 14, at.y - 3.5}, {.stroke = series.color, .stroke_width = 2});
    svg.Text({x + 18, at.y}, series.name, {.size = 10, .color = "#444", .halo = true});
    x += 18 + TextWidth(series.name, 10) + 12;
  }
  if (panel.mark_alarms) {
    svg.Rect({x, at.y - 9}, 14, 10, {.fill = std::string(kMarkColor), .opacity = 0.25});
    svg.Text({x + 18, at.y}, "alarm rows", {.size = 10, .color = "#444", .halo = true});
  }
}

std::optional<std::string> FlightFigure(const ReportData& data) {
  if (data.trace.empty()) return std::nullopt;
  std::vector<Panel> panels = LevelPanels(data);
  if (auto mismatch = MismatchPanel(data)) panels.push_back(std::move(*mismatch));
  panels.push_back(EvidencePanel(data));

  const double left = 58, right = 20, width = 760, title_height = 18, gap = 10, top = 24;
  double height = top;
  for (const auto& panel : panels) height += title_height + panel.height + gap;
  Svg svg(width, height + 40);
  const double t_first = data.trace.front().time_s, t_last = data.trace.back().time_s;
  const LinearScale x{t_first, t_last, left, width - right};
  const std::vector<double> time_ticks = NiceTicks(t_first, t_last, 8);

  std::vector<double> title_y;  // the titles come last, so that the accident line passes behind them
  double y_top = top;
  for (const auto& panel : panels) {
    title_y.push_back(y_top + 12);
    const double plot_top = y_top + title_height, plot_bottom = plot_top + panel.height;
    const LinearScale y{panel.y.domain_min, panel.y.domain_max, plot_bottom, plot_top};
    for (const double t : time_ticks)
      if (t >= t_first && t <= t_last) svg.Line({x(t), plot_top}, {x(t), plot_bottom}, {.stroke = "#f0f0f0"});
    if (panel.mark_alarms)
      for (const auto& [from_s, to_s] : AlarmSpans(data.trace))
        svg.Rect({x(from_s) - 0.75, plot_top}, std::max(1.5, x(to_s) - x(from_s) + 1.5), panel.height,
                 {.fill = std::string(kMarkColor), .opacity = 0.25});
    DrawYAxis(svg, y, left, panel.y_ticks, "", width - right - left);
    svg.Line({left, plot_bottom}, {width - right, plot_bottom}, {.stroke = "#bbbbbb"});
    for (const auto& series : panel.series) DrawSeries(svg, series, x, y);
    y_top = plot_bottom + gap;
  }
  const double axis_y = y_top - gap;
  DrawXAxis(svg, x, axis_y, time_ticks, "time (s)");
  if (data.accident_s && *data.accident_s >= t_first && *data.accident_s <= t_last) {
    const double at = x(*data.accident_s);
    svg.Line({at, top - 4}, {at, axis_y}, {.stroke = std::string(kMarkColor), .stroke_width = 1.5, .dash = "5 3"});
    svg.Text({at + 4, top - 8}, "accident " + TenthsOfSeconds(*data.accident_s),
             {.size = 10, .color = std::string(kMarkColor), .halo = true});
  }
  for (std::size_t p = 0; p < panels.size(); ++p) DrawPanelTitle(svg, panels[p], {left, title_y[p]});
  return svg.Document();
}

// Hypothesis ranks: one line per model through its rank at each consultation.

// The models in the order of their rank at the last consultation, then the others in
// the order they first appear.
std::vector<std::string> RankedModels(const std::vector<std::pair<double, std::vector<std::string>>>& ranks) {
  std::vector<std::string> models = ranks.back().second;
  for (const auto& [time_s, names] : ranks)
    for (const auto& name : names)
      if (std::find(models.begin(), models.end(), name) == models.end()) models.push_back(name);
  return models;
}

std::optional<std::string> RankFigure(const ReportData& data) {
  std::size_t deepest = 0;
  for (const auto& [time_s, names] : data.ranks) deepest = std::max(deepest, names.size());
  if (deepest == 0) return std::nullopt;
  const std::vector<std::string> models = RankedModels(data.ranks);
  double legend_width = 0;
  for (const auto& model : models) legend_width = std::max(legend_width, TextWidth(model, 10));

  const double left = 58, top = 24, right = 40 + legend_width, width = 600 + legend_width;
  const double plot_height = std::max(80.0, 28.0 * ToDouble(deepest - 1));
  Svg svg(width, top + plot_height + 52);
  const auto [earliest, latest] = std::minmax_element(data.ranks.begin(), data.ranks.end());
  const double t_first = earliest->first, t_last = latest->first;
  const double pad_s = t_last > t_first ? (t_last - t_first) * 0.03 : std::max(1.0, std::abs(t_first) * 0.05);
  const LinearScale x{t_first - pad_s, t_last + pad_s, left, width - right};
  const LinearScale y{1, static_cast<double>(deepest), top, top + plot_height};

  DrawYAxis(svg, y, left, WholeNumberTicks(1, static_cast<int>(deepest)), "rank (1 = top)", width - right - left);
  DrawXAxis(svg, x, top + plot_height + 8, NiceTicks(x.domain_min, x.domain_max, 7), "consultation time (s)");
  const bool markers = data.ranks.size() <= 60;
  for (std::size_t m = 0; m < models.size(); ++m) {
    const Paint line{.stroke = SeriesColor(m), .stroke_width = 2};
    std::vector<Point> run;  // a line breaks where the model was not ranked
    for (const auto& [time_s, names] : data.ranks) {
      const auto it = std::find(names.begin(), names.end(), models[m]);
      if (it == names.end()) {
        svg.Polyline(run, line);
        run.clear();
        continue;
      }
      const Point p{x(time_s), y(static_cast<double>(it - names.begin() + 1))};
      run.push_back(p);
      if (markers) svg.Circle(p, 3, {.stroke = "#ffffff", .fill = SeriesColor(m)});
    }
    svg.Polyline(run, line);
    const double legend_y = top + 4 + 16 * ToDouble(m);
    svg.Line({width - right + 12, legend_y - 3.5}, {width - right + 26, legend_y - 3.5}, line);
    svg.Text({width - right + 30, legend_y}, models[m], {.size = 10, .color = "#333"});
  }
  return svg.Document();
}

// The figures as they are embedded, in report order; a figure without data has no document.
struct Figure {
  std::string file;     // under figures/
  std::string caption;  // the image's alternative text
  std::optional<std::string> svg;
};

struct Figures {
  Figure confusion, delays, recognition_times, flight, ranks;
  std::array<const Figure*, 5> all() const { return {&confusion, &delays, &recognition_times, &flight, &ranks}; }
};

Figures DrawFigures(const ReportData& data) {
  return {
      {"confusion.svg", "Confusion of the top hypothesis", ConfusionFigure(data)},
      {"delays.svg", "Detection delay", DelayFigure(data)},
      {"recognition_times.svg", "Time to recognition", RecognitionTimeFigure(data)},
      {"flight.svg", "Example flight", FlightFigure(data)},
      {"ranks.svg", "Hypothesis ranks over time", RankFigure(data)},
  };
}

// "![caption](figures/file)" and the sentence on how to read it; nothing without the figure.
std::string Embed(const Figure& figure, std::string_view how_to_read) {
  if (!figure.svg) return "";
  return "![" + figure.caption + "](figures/" + figure.file + ")\n\n" + std::string(how_to_read) + "\n\n";
}

std::string ConfusionSection(const ReportData& data, const Figures& figures) {
  if (!figures.confusion.svg) return "";
  std::vector<std::string> header = {"true condition"};
  for (const auto& column : data.columns) header.push_back(MarkdownCell(column));
  header.emplace_back("flights");
  std::string md = "## Top hypothesis\n\n" + TableRow(header) + TableRule(header.size());
  for (const auto& [truth, counts] : data.confusion) {
    std::vector<std::string> cells = {MarkdownCell(truth)};
    int total = 0;
    for (const int n : counts) {
      cells.push_back(std::to_string(n));
      total += n;
    }
    cells.push_back(std::to_string(total));
    md += TableRow(cells);
  }
  return md + "\n" +
         Embed(figures.confusion,
               "Each row is a true condition and each column the top hypothesis its flights ended with: the number "
               "counts the flights, the shading is their share of the row, and the outlined cells are the right "
               "answers.");
}

std::string MethodsSection(const ReportData& data) {
  if (data.methods.empty()) return "";
  std::vector<std::string> header = {"method"};
  for (const auto& [truth, counts] : data.confusion) header.push_back("accuracy " + MarkdownCell(truth));
  header.emplace_back("median time to recognition");
  std::string md = "## Scoring methods side by side\n\n" + TableRow(header) + TableRule(header.size());
  for (const Method& method : data.methods) {
    std::vector<std::string> cells = {MarkdownCell(method.name)};
    for (const double a : method.accuracy) cells.push_back(Percent(a));
    cells.push_back(method.median_time_s ? TenthsOfSeconds(*method.median_time_s) : "none");
    md += TableRow(cells);
  }
  return md + "\nThe accuracy is the share of a true condition's flights whose top hypothesis is that condition.\n\n";
}

std::string DelaySection(const ReportData& data, const Figures& figures) {
  if (data.detection_delay_s.empty()) return "";
  const int missed = MissedDetections(data);
  const std::string flights = std::to_string(data.detection_delay_s.size());
  if (!figures.delays.svg) return "## Detection delay\n\nNone of the " + flights + " flights was detected.\n\n";
  return "## Detection delay\n\n" +
         Embed(figures.delays, "Each bar counts the flights whose first alarm came that many samples of " +
                                   FormatPlainNumber(data.sample_interval_s) +
                                   " s after the accident; the dashed line marks the median. " +
                                   std::to_string(missed) + " of " + flights + " flights were not detected.");
}

std::string RecognitionTimeSection(const Figures& figures) {
  if (!figures.recognition_times.svg) return "";
  return "## Time to recognition\n\n" +
         Embed(figures.recognition_times,
               "Each bar counts the recognised flights whose time to recognition falls in its span of seconds; the "
               "dashed line marks the median.");
}

std::string FlightSection(const ReportData& data, const Figures& figures) {
  if (!figures.flight.svg && data.events.empty()) return "";
  std::string md = "## Example flight\n\n";
  md += Embed(figures.flight,
              "From the top, on one time axis: the recoded level of each output, how badly the model expected the "
              "measurements (surprise, or the forecast error in thesis mode), and the evidence with the alarm rows "
              "shaded red; the dashed line is the accident.");
  if (!data.events.empty()) {
    md += "What the monitor did:\n\n```\n";
    for (const auto& event : data.events) md += event + "\n";
    md += "```\n\n";
  }
  return md;
}

std::string RankSection(const Figures& figures) {
  if (!figures.ranks.svg) return "";
  return "## Hypothesis ranks\n\n" +
         Embed(figures.ranks,
               "Each line follows one model's place in the ranked hypotheses (1 = the top hypothesis) at every "
               "consultation of the example flight.");
}

std::string Markdown(const ReportData& data, const Figures& figures) {
  std::string md = "# " + MarkdownText(data.title) + "\n\n";
  if (!data.mode.empty()) md += "Mode: " + MarkdownText(data.mode) + ".\n\n";
  for (const auto& line : data.summary) md += "- " + MarkdownText(line) + "\n";
  if (!data.summary.empty()) md += "\n";
  md += ConfusionSection(data, figures);
  md += MethodsSection(data);
  md += DelaySection(data, figures);
  md += RecognitionTimeSection(figures);
  md += FlightSection(data, figures);
  md += RankSection(figures);
  while (md.size() > 1 && md.ends_with("\n\n")) md.pop_back();
  return md;
}

}  // namespace

Status WriteReport(const std::string& directory, const ReportData& data) {
  AUGUR_RETURN_IF_ERROR(CheckReportData(data));
  const fs::path folder = fs::path(directory) / "figures";
  std::error_code error;
  fs::create_directories(folder, error);
  if (error)
    return Status::InvalidArgument("cannot create the report folder '" + folder.string() + "': " + error.message());
  const Figures figures = DrawFigures(data);
  for (const Figure* figure : figures.all()) {
    const fs::path path = folder / figure->file;
    if (figure->svg) {
      AUGUR_RETURN_IF_ERROR(WriteFileAtomically(path.string(), *figure->svg));
    } else if (fs::remove(path, error); error) {
      return Status::InvalidArgument("cannot remove the stale figure '" + path.string() + "': " + error.message());
    }
  }
  return WriteFileAtomically((fs::path(directory) / "report.md").string(), Markdown(data, figures));
}

}  // namespace augur::service::eval
