// augur-eval as a process: its JSON keys and its answers to bad input.
#include <gtest/gtest.h>

#include "process.h"
#include "terminal_safe.h"

namespace {

augur::testing::ToolRun Eval(const std::string& arguments, bool with_stderr = true) {
  return augur::testing::RunTool(AUGUR_EVAL_BIN, arguments, with_stderr);
}

TEST(EvalTool, DetectJsonHasTheDocumentedKeys) {
  const auto run = Eval("detect --true B747 --seeds 1-3 --json", false);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("\"detection_delay_s\": [6, 6, 6]"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("\"false_alarms_per_hour\": "), std::string::npos);
}

TEST(EvalTool, RecognizeJsonHasAConfusionRowWithAnUnrecognisedColumn) {
  const auto run = Eval("recognize --true B14 --seeds 1-2 --json", false);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  for (const char* key : {"\"confusion\": {\"B14\": {", "\"unrecognised\": ", "\"accuracy\": "})
    EXPECT_NE(run.output.find(key), std::string::npos) << key << " in " << run.output;
}

class EvalReport : public augur::testing::TempDirTest {};

TEST_F(EvalReport, RecognizeOverSeveralConditionsWritesTheConfusionAndItsReport) {
  const auto run = Eval("recognize --true B747,FLAPJAM --seeds 1-2 --json --report " + Path("report"), false);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  // FLAPJAM is outside the library: "unrecognised" is its right decision.
  for (const char* key :
       {"\"confusion\": {\"B747\": {",
        "\"FLAPJAM\": {\"B4\": 0, \"B747\": 0, \"B5\": 0, \"B13\": 0, \"B14\": 0, \"unrecognised\": 2}",
        "\"accuracy\": {\"B747\": 1, \"FLAPJAM\": 1}", "\"time_to_recognition_s\": {\"B747\": {\"median\": "})
    EXPECT_NE(run.output.find(key), std::string::npos) << key << " in " << run.output;
  const std::string markdown = augur::testing::ReadFile(Path("report/report.md"));
  EXPECT_NE(markdown.find("| FLAPJAM | 0 | 0 | 0 | 0 | 0 | 2 | 2 |"), std::string::npos) << markdown;
  for (const char* figure : {"confusion", "delays", "flight", "ranks", "recognition_times"})
    EXPECT_FALSE(augur::testing::ReadFile(Path(std::string("report/figures/") + figure + ".svg")).empty()) << figure;
}

TEST(EvalTool, BadInputExitsTwo) {
  for (const char* args :
       {"", "fly", "detect", "detect --true B999", "detect --true B747 --seeds 5-1", "recognize --true normal",
        "detect --true B747 --set-broken CLAX=1", "detect --true B747 --threads 0", "detect --true B747,B5",
        "detect --true B747 --compare", "recognize --true B747,", "recognize --true B747 --tune min_rows=2.5",
        "recognize --true B747 --tune nothing=1"}) {
    const auto run = Eval(args);
    EXPECT_EQ(run.exit_code, 2) << args << ": " << run.output;
  }
  EXPECT_EQ(Eval("--help").exit_code, 0);
}

TEST(EvalTool, ANameItRefusesIsQuotedWithItsControlsShown) {
  const auto run = Eval(R"sh(detect --true "$(printf 'B7\033]0;pwned\007')")sh");
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_TRUE(augur::testing::NothingActsOnATerminal(run.output));
  EXPECT_NE(run.output.find(R"(unknown aircraft 'B7\x1b]0;pwned\x07')"), std::string::npos) << run.output;
}

}  // namespace
