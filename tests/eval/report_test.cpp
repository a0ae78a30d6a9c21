// The report of augur-eval --report: report.md with its tables and embedded figures,
// well-formed SVG with the expected labels, figures left out without data, round axis
// ticks, escaped text, and errors that name the path.
#include "report.h"

#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "augur/number_text.h"
#include "process.h"
#include "svg.h"

namespace augur::service::eval {
namespace {

using augur::testing::ReadFile;
using augur::testing::TempDirTest;

const std::vector<std::string> kFigures = {"confusion.svg", "delays.svg", "recognition_times.svg", "flight.svg",
                                           "ranks.svg"};

// Ten B747 and ten B13 flights, six watched for detection, and an example flight that
// breaks at 6000 s (first row after it 6006 s) and alarms from 6012 s.
ReportData SmallEvaluation() {
  ReportData data;
  data.title = "augur-eval recognize --true B747,B13 --seeds 1-10";
  data.mode = "augur";
  data.summary = {"detection delay: median 12 s (2 samples of 6 s)", "accuracy: B747 70 %, B13 80 %"};
  data.columns = {"B4", "B747", "B13", "unrecognised"};
  data.confusion = {{"B747", {0, 7, 2, 1}}, {"B13", {1, 0, 8, 1}}};
  data.detection_delay_s = {12, 12, 18, std::nullopt, 6, 12};
  data.sample_interval_s = 6;
  data.time_to_recognition_s = {610, 640, 700, 820};
  data.methods = {{"surprise", {0.7, 0.8}, 640}, {"thesis verdicts", {0.5, 0.4}, std::nullopt}};
  data.output_names = {"lift_lbf", "airspeed_ft_s"};
  for (double t = 5940; t <= 6120; t += 6) {
    const bool broken = t > 6000;
    const bool alarm = t >= 6012;
    data.trace.push_back({t,
                          {broken ? 4 : 2, broken ? 1 : 2},
                          {broken ? 6.5 : 0.4, broken ? 3.0 : 0.2},
                          {broken ? 2 : 0, broken ? -1 : 0},
                          broken ? (t - 6000) / 2 : 0.0,
                          alarm});
  }
  data.accident_s = 6000;
  data.ranks = {{6700, {"B747", "B13", "B5"}}, {6800, {"B13", "B747", "B5"}}, {6900, {"B13", "B747"}}};
  data.events = {"    6012 s  ALARM        evidence 8.1 bits", "    6612 s  collecting"};
  return data;
}

// The first fault in `xml` as a well-formed document, or "" when there is none: every
// tag closed in order, attribute values quoted, no raw '<' in text and every '&' an
// entity.
std::string XmlFault(const std::string& xml) {
  std::vector<std::string> open;
  const auto entity_at = [&](std::size_t i) {
    for (const char* e : {"&amp;", "&lt;", "&gt;", "&quot;", "&apos;"})
      if (xml.compare(i, std::char_traits<char>::length(e), e) == 0) return true;
    return false;
  };
  bool seen_root = false;
  for (std::size_t i = 0; i < xml.size();) {
    if (xml[i] == '&') {
      if (!entity_at(i)) return "a bare '&' at " + std::to_string(i);
      ++i;
      continue;
    }
    if (xml[i] != '<') {
      if (open.empty() && !std::isspace(static_cast<unsigned char>(xml[i])))
        return "text outside the root at " + std::to_string(i);
      ++i;
      continue;
    }
    if (xml.compare(i, 2, "<?") == 0) {
      const std::size_t end = xml.find("?>", i);
      if (end == std::string::npos || seen_root) return "a bad declaration";
      i = end + 2;
      continue;
    }
    const bool closing = xml.compare(i, 2, "</") == 0;
    std::size_t j = i + (closing ? 2 : 1);
    const std::size_t name_start = j;
    while (j < xml.size() && (std::isalnum(static_cast<unsigned char>(xml[j])) || xml[j] == '-' || xml[j] == ':')) ++j;
    const std::string name = xml.substr(name_start, j - name_start);
    if (name.empty()) return "a tag without a name at " + std::to_string(i);
    // Attributes: name="value" pairs, the values without '<' and with entities only.
    for (;;) {
      while (j < xml.size() && std::isspace(static_cast<unsigned char>(xml[j]))) ++j;
      if (j >= xml.size()) return "an unterminated tag <" + name;
      if (xml[j] == '>' || xml.compare(j, 2, "/>") == 0) break;
      if (closing) return "attributes on a closing tag </" + name;
      const std::size_t equals = xml.find('=', j);
      if (equals == std::string::npos || xml[equals + 1] != '"') return "an unquoted attribute in <" + name;
      const std::size_t value_end = xml.find('"', equals + 2);
      if (value_end == std::string::npos) return "an unterminated attribute in <" + name;
      for (std::size_t k = equals + 2; k < value_end; ++k) {
        if (xml[k] == '<') return "a '<' in an attribute of <" + name;
        if (xml[k] == '&' && !entity_at(k)) return "a bare '&' in an attribute of <" + name;
      }
      j = value_end + 1;
    }
    const bool self_closing = xml[j] == '/';
    i = j + (self_closing ? 2 : 1);
    if (closing) {
      if (open.empty() || open.back() != name)
        return "</" + name + "> closes " + (open.empty() ? "nothing" : "<" + open.back() + ">");
      open.pop_back();
    } else {
      if (open.empty() && seen_root) return "a second root <" + name + ">";
      seen_root = true;
      if (!self_closing) open.push_back(name);
    }
  }
  if (!open.empty()) return "<" + open.back() + "> is never closed";
  return seen_root ? "" : "no root element";
}

TEST(XmlFault, FindsWhatAnXmlParserWouldRefuse) {
  EXPECT_EQ(XmlFault("<?xml version=\"1.0\"?>\n<svg a=\"1\"><text>a &amp; b</text><line/></svg>\n"), "");
  EXPECT_NE(XmlFault("<svg><text>a</svg></text>"), "");
  EXPECT_NE(XmlFault("<svg><text>a & b</text></svg>"), "");
  EXPECT_NE(XmlFault("<svg><text>a < b</text></svg>"), "");
  EXPECT_NE(XmlFault("<svg a=\"x<y\"/>"), "");
  EXPECT_NE(XmlFault("<svg a=1/>"), "");
  EXPECT_NE(XmlFault("<svg>"), "");
  EXPECT_NE(XmlFault("<svg/><svg/>"), "");
}

class Report : public TempDirTest {
 protected:
  std::string Figure(const std::string& name) const { return Path("figures/" + name); }
};

TEST_F(Report, WritesTheMarkdownWithBothTablesAndEveryFigure) {
  ASSERT_TRUE(WriteReport(Path("out"), SmallEvaluation()).ok());
  for (const auto& figure : kFigures) EXPECT_TRUE(std::filesystem::exists(Path("out/figures/" + figure))) << figure;
  const std::string md = ReadFile(Path("out/report.md"));
  EXPECT_NE(md.find("# augur-eval recognize --true B747,B13 --seeds 1-10\n"), std::string::npos);
  EXPECT_NE(md.find("- detection delay: median 12 s (2 samples of 6 s)\n"), std::string::npos);
  // The confusion counts, with the flights per row.
  EXPECT_NE(md.find("| true condition | B4 | B747 | B13 | unrecognised | flights |\n|---|---:|---:|---:|---:|---:|\n"),
            std::string::npos);
  EXPECT_NE(md.find("| B747 | 0 | 7 | 2 | 1 | 10 |\n"), std::string::npos);
  EXPECT_NE(md.find("| B13 | 1 | 0 | 8 | 1 | 10 |\n"), std::string::npos);
  // The methods side by side: accuracy per true condition and the median time.
  EXPECT_NE(md.find("| method | accuracy B747 | accuracy B13 | median time to recognition |\n"), std::string::npos);
  EXPECT_NE(md.find("| surprise | 70% | 80% | 640 s |\n"), std::string::npos);
  EXPECT_NE(md.find("| thesis verdicts | 50% | 40% | none |\n"), std::string::npos);
  for (const auto& figure : kFigures) EXPECT_NE(md.find("](figures/" + figure + ")\n"), std::string::npos) << figure;
  EXPECT_NE(md.find("1 of 6 flights were not detected"), std::string::npos);
  EXPECT_NE(md.find("    6612 s  collecting\n"), std::string::npos);
}

TEST_F(Report, EveryFigureIsWellFormedSvgWithItsLabels) {
  ASSERT_TRUE(WriteReport(dir_.string(), SmallEvaluation()).ok());
  for (const auto& figure : kFigures) {
    const std::string svg = ReadFile(Figure(figure));
    EXPECT_EQ(XmlFault(svg), "") << figure;
    EXPECT_NE(svg.find("<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 "), std::string::npos) << figure;
  }
  const std::string confusion = ReadFile(Figure("confusion.svg"));
  for (const char* label :
       {">B747<", ">B13<", ">unrecognised<", ">top hypothesis<", ">true condition<", ">7<", ">8<", ">10<"})
    EXPECT_NE(confusion.find(label), std::string::npos) << label;
  const std::string delays = ReadFile(Figure("delays.svg"));
  // 12, 12, 18, 6, 12 s are 2, 2, 3, 1, 2 samples of 6 s: bars of 1, 3 and 1 flights.
  EXPECT_NE(delays.find(">median 2 samples = 12 s<"), std::string::npos);
  EXPECT_NE(delays.find(">not detected: 1 of 6 flights<"), std::string::npos);
  EXPECT_NE(delays.find(">3<"), std::string::npos);
  EXPECT_NE(ReadFile(Figure("recognition_times.svg")).find(">median 640 s<"), std::string::npos);
  const std::string flight = ReadFile(Figure("flight.svg"));
  for (const char* label : {"recoded level of lift_lbf", "recoded level of airspeed_ft_s", ">surprise (bits)<",
                            ">evidence: CUSUM of surprise (bits)<", ">accident 6000 s<", ">time (s)<", ">6000<"})
    EXPECT_NE(flight.find(label), std::string::npos) << label;
  const std::string ranks = ReadFile(Figure("ranks.svg"));
  for (const char* label : {">B747<", ">B13<", ">B5<", ">rank (1 = top)<", ">6800<"})
    EXPECT_NE(ranks.find(label), std::string::npos) << label;
}

TEST_F(Report, ThesisModeFlightShowsTheForecastErrorsAndTheAlarmFilter) {
  ReportData data = SmallEvaluation();
  data.mode = "thesis";
  for (auto& row : data.trace) row.surprise_bits.clear();
  ASSERT_TRUE(WriteReport(dir_.string(), data).ok());
  const std::string flight = ReadFile(Figure("flight.svg"));
  EXPECT_EQ(XmlFault(flight), "");
  EXPECT_NE(flight.find(">forecast |error| (levels)<"), std::string::npos);
  EXPECT_NE(flight.find(">alarm filter<"), std::string::npos);
  EXPECT_EQ(flight.find("surprise (bits)"), std::string::npos);
}

TEST_F(Report, EmptyDataLeaveOutTheirFiguresAndSections) {
  ASSERT_TRUE(WriteReport(dir_.string(), SmallEvaluation()).ok());
  ReportData only_confusion;
  only_confusion.title = "augur-eval recognize --true B13";
  only_confusion.columns = {"B13", "unrecognised"};
  only_confusion.confusion = {{"B13", {3, 1}}};
  ASSERT_TRUE(WriteReport(dir_.string(), only_confusion).ok());
  EXPECT_TRUE(std::filesystem::exists(Figure("confusion.svg")));
  // The figures of the first report are gone with their data.
  for (const char* figure : {"delays.svg", "recognition_times.svg", "flight.svg", "ranks.svg"})
    EXPECT_FALSE(std::filesystem::exists(Figure(figure))) << figure;
  const std::string md = ReadFile(Path("report.md"));
  EXPECT_NE(md.find("| B13 | 3 | 1 | 4 |"), std::string::npos);
  for (const char* absent :
       {"delays.svg", "flight.svg", "ranks.svg", "## Scoring methods", "## Detection delay", "## Example flight"})
    EXPECT_EQ(md.find(absent), std::string::npos) << absent;

  ReportData nothing;
  nothing.title = "empty";
  ASSERT_TRUE(WriteReport(Path("empty"), nothing).ok());
  EXPECT_EQ(ReadFile(Path("empty/report.md")), "# empty\n");
  EXPECT_TRUE(std::filesystem::is_empty(Path("empty/figures")));
}

TEST_F(Report, NoDetectedFlightIsSaidInsteadOfDrawn) {
  ReportData data;
  data.title = "missed";
  data.detection_delay_s = {std::nullopt, std::nullopt};
  ASSERT_TRUE(WriteReport(dir_.string(), data).ok());
  EXPECT_FALSE(std::filesystem::exists(Figure("delays.svg")));
  EXPECT_NE(ReadFile(Path("report.md")).find("None of the 2 flights was detected."), std::string::npos);
}

TEST(NiceTicks, AreOneTwoOrFiveTimesAPowerOfTenApartAndCoverTheData) {
  EXPECT_EQ(NiceTicks(0, 97, 5), (std::vector<double>{0, 20, 40, 60, 80, 100}));
  EXPECT_EQ(NiceTicks(-7, 7, 5), (std::vector<double>{-10, -5, 0, 5, 10}));
  EXPECT_EQ(NiceTicks(0.3, 0.7, 5), (std::vector<double>{0.3, 0.4, 0.5, 0.6, 0.7}));  // no 0.30000000000000004
  EXPECT_EQ(NiceTicks(6000, 6120, 8), (std::vector<double>{6000, 6020, 6040, 6060, 6080, 6100, 6120}));
  EXPECT_EQ(NiceTicks(0, 1, 2), (std::vector<double>{0, 1}));
  // A single value is widened around it; nonsense still gives an axis.
  const std::vector<double> single = NiceTicks(5, 5, 5);
  ASSERT_GE(single.size(), 2u);
  EXPECT_LT(single.front(), 5);
  EXPECT_GT(single.back(), 5);
  EXPECT_EQ(NiceTicks(std::nan(""), 1, 5), (std::vector<double>{0, 0.2, 0.4, 0.6, 0.8, 1}));
  EXPECT_EQ(FormatPlainNumber(NiceTicks(0.3, 0.7, 5)[0]), "0.3");
  EXPECT_EQ(FormatPlainNumber(-0.0), "0");
  EXPECT_EQ(FormatPlainNumber(100000), "100000");
  EXPECT_EQ(FormatPlainNumber(-1.5), "-1.5");
}

TEST_F(Report, TextWithMarkupCharactersIsEscaped) {
  EXPECT_EQ(EscapeXml("a<b & \"c\" 'd'>"), "a&lt;b &amp; &quot;c&quot; &apos;d&apos;&gt;");
  ReportData data = SmallEvaluation();
  data.title = "B<747> & friends";
  data.columns[0] = "B<4>&co";
  data.confusion[0].first = "B747 & <x>";
  data.ranks[0].second[2] = "R&D<1>";
  data.output_names[0] = "lift<lbf>&";
  ASSERT_TRUE(WriteReport(dir_.string(), data).ok());
  for (const auto& figure : kFigures) EXPECT_EQ(XmlFault(ReadFile(Figure(figure))), "") << figure;
  const std::string confusion = ReadFile(Figure("confusion.svg"));
  EXPECT_NE(confusion.find(">B&lt;4&gt;&amp;co<"), std::string::npos);
  EXPECT_NE(confusion.find(">B747 &amp; &lt;x&gt;<"), std::string::npos);
  EXPECT_NE(ReadFile(Figure("ranks.svg")).find(">R&amp;D&lt;1&gt;<"), std::string::npos);
  EXPECT_NE(ReadFile(Figure("flight.svg")).find("lift&lt;lbf&gt;&amp;"), std::string::npos);
  // In markdown '<' would start HTML.
  EXPECT_NE(ReadFile(Path("report.md")).find("# B&lt;747> & friends\n"), std::string::npos);
}

TEST_F(Report, AFolderThatCannotBeMadeIsAnErrorNamingIt) {
  std::ofstream(Path("occupied")) << "a file, not a folder";
  const Status status = WriteReport(Path("occupied/report"), SmallEvaluation());
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.message().find(Path("occupied/report")), std::string::npos) << status.message();

  // report.md in the way as a folder: the figures are written, report.md is not.
  std::filesystem::create_directories(Path("blocked/report.md"));
  const Status blocked = WriteReport(Path("blocked"), SmallEvaluation());
  ASSERT_FALSE(blocked.ok());
  EXPECT_NE(blocked.message().find(Path("blocked/report.md")), std::string::npos) << blocked.message();
}

TEST_F(Report, DataThatDoNotFitTogetherAreRefusedBeforeAnythingIsWritten) {
  ReportData short_row = SmallEvaluation();
  short_row.confusion[1].second.pop_back();
  const Status row = WriteReport(Path("a"), short_row);
  EXPECT_EQ(row.code(), ErrorCode::kInvalidArgument);
  EXPECT_NE(row.message().find("'B13' has 3 counts for 4 columns"), std::string::npos) << row.message();

  ReportData short_accuracy = SmallEvaluation();
  short_accuracy.methods[0].accuracy = {0.7};
  EXPECT_EQ(WriteReport(Path("a"), short_accuracy).code(), ErrorCode::kInvalidArgument);

  ReportData short_trace = SmallEvaluation();
  short_trace.trace[3].levels = {2};
  EXPECT_EQ(WriteReport(Path("a"), short_trace).code(), ErrorCode::kInvalidArgument);

  ReportData endless = SmallEvaluation();
  endless.time_to_recognition_s.push_back(std::numeric_limits<double>::infinity());
  EXPECT_EQ(WriteReport(Path("a"), endless).code(), ErrorCode::kInvalidArgument);

  ReportData no_interval = SmallEvaluation();
  no_interval.sample_interval_s = 0;
  EXPECT_EQ(WriteReport(Path("a"), no_interval).code(), ErrorCode::kInvalidArgument);
  EXPECT_FALSE(std::filesystem::exists(Path("a")));
}

}  // namespace
}  // namespace augur::service::eval
