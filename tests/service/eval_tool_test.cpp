// augur-eval as a process: its JSON keys and its answers to bad input.
#include <gtest/gtest.h>

#include "process.h"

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

TEST(EvalTool, BadInputExitsTwo) {
  for (const char* args : {"", "fly", "detect", "detect --true B999", "detect --true B747 --seeds 5-1",
                           "recognize --true normal",
                           "detect --true B747 --set-broken CLAX=1", "detect --true B747 --threads 0"}) {
    const auto run = Eval(args);
    EXPECT_EQ(run.exit_code, 2) << args << ": " << run.output;
  }
  EXPECT_EQ(Eval("--help").exit_code, 0);
}

}  // namespace
