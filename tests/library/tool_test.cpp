// augur-library as the people who curate the library meet it: real processes on a
// real SQLite file.
#include <gtest/gtest.h>

#include <fstream>

#include "process.h"
#include "terminal_safe.h"

namespace {

using augur::testing::ToolRun;

class LibraryTool : public augur::testing::TempDirTest {
 protected:
  ToolRun Library(const std::string& arguments, bool with_stderr = true) {
    return augur::testing::RunTool(AUGUR_LIBRARY_BIN, arguments + " --db " + Path("lib.db"), with_stderr);
  }
  std::string Export() { return Library("export --format text", false).output; }
  void Bootstrap() { ASSERT_EQ(Library("bootstrap").exit_code, 0); }
  // `model` exported as text with its first `from` replaced by `to`, as a person edits it: the file's path.
  std::string EditedExport(const std::string& model, const std::string& from, const std::string& to) {
    std::string path = Path(model + ".txtpb");
    EXPECT_EQ(Library("export " + model + " --output " + path).exit_code, 0);
    std::string text = augur::testing::ReadFile(path);
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) text.replace(at, from.size(), to);
    std::ofstream(path) << text;
    return path;
  }
  // One SQL statement on the library with the sqlite3 command line, behind the tool's back.
  void BehindTheBack(const std::string& statement) {
    ASSERT_EQ(std::system(("sqlite3 " + Path("lib.db") + " \"" + statement + "\"").c_str()), 0) << statement;
  }
};

TEST_F(LibraryTool, BootstrapListsTheThesisLibraryWithItsIntervals) {
  Bootstrap();
  const ToolRun list = Library("list", false);
  ASSERT_EQ(list.exit_code, 0);
  for (const char* line :
       {"B4               enabled         0        6 s", "B747             enabled         0       11 s",
        "B5               enabled         0       19 s", "B13              enabled         0       16 s",
        "B14              enabled         0       12 s"})
    EXPECT_NE(list.output.find(line), std::string::npos) << line << "\n" << list.output;
  const ToolRun show = Library("show B4", false);
  EXPECT_NE(show.output.find("       -1  0  0  0 -2\n       -3 -4  0  0  0\n        0  0  1  0  0\n"),
            std::string::npos)
      << show.output;  // mb4_l, thesis 5.3
  const ToolRun json = Library("show B747 --json", false);
  EXPECT_NE(json.output.find("\"sampling_interval_s\": 11"), std::string::npos) << json.output;
  EXPECT_EQ(Library("verify").exit_code, 0);
}

TEST_F(LibraryTool, MalformedImportsNameTheItemAndLeaveTheLibraryAsItWas) {
  Bootstrap();
  const std::string before = Export();
  std::ofstream(Path("typo.txtpb")) << "format_version: 1\nmodels {\n  name: \"X\"\n  nmae: \"y\"\n}\n";
  ToolRun run = Library("import " + Path("typo.txtpb"));
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.output.find("typo.txtpb:4:"), std::string::npos) << run.output;

  // A model whose mask has a row too few, exported and edited by hand.
  run = Library("import --replace " + EditedExport("B5", "rows: 3", "rows: 2"));
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.output.find("model 'B5': masks[0] 'l'.mask: cells must hold rows x columns = 10 values"),
            std::string::npos)
      << run.output;

  run = Library("import " + Path("missing.binpb"));
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_TRUE(Export() == before) << "the library changed";
}

TEST_F(LibraryTool, RulesExplainThePriorityList) {
  Bootstrap();
  ASSERT_EQ(Library("rules add slow --when 'mean_airspeed_ft_s<350' --target model:B747 --effect first "
                    "--reason 'only B747 flies this slowly'")
                .exit_code,
            0);
  EXPECT_EQ(Library("rules add ghost --target model:B99 --effect first").exit_code, 2);
  const ToolRun typo = Library("rules add typo --when 'mean_airsped_ft_s<350' --target model:B747 --effect first");
  EXPECT_EQ(typo.exit_code, 2);
  EXPECT_NE(typo.output.find("rule 'typo': conditions[0]: unknown feature 'mean_airsped_ft_s' (known: mean_pde, "
                             "change_pde, mean_ptr,"),
            std::string::npos)
      << typo.output;
  const ToolRun explain = Library("rules explain --context mean_airspeed_ft_s=245", false);
  ASSERT_EQ(explain.exit_code, 0);
  EXPECT_EQ(explain.output.substr(0, explain.output.find('\n')), "1. B747  priority 0, tried first");
  EXPECT_NE(explain.output.find("rule 'slow' (mean_airspeed_ft_s 245 < 350): only B747 flies this "
                                "slowly tries it first"),
            std::string::npos)
      << explain.output;
  EXPECT_EQ(Library("remove B747").exit_code, 2);  // the rule names it
  EXPECT_NE(Library("rules list", false).output.find("slow (order 0): when mean_airspeed_ft_s < 350"),
            std::string::npos);
}

TEST_F(LibraryTool, VerifyReportsAModelDamagedByHand) {
  Bootstrap();
  BehindTheBack(
      "UPDATE mask SET cells = '0 0 0 0 0; 0 -1 0 0 -2; 0 0 1 0 1' WHERE rank = 0 AND output = 'l' AND "
      "model_id = (SELECT id FROM model WHERE name = 'B13')");
  const ToolRun verify = Library("verify", false);
  EXPECT_EQ(verify.exit_code, 1);
  EXPECT_NE(verify.output.find("problem: model 'B13': masks[0] 'l'"), std::string::npos) << verify.output;
  EXPECT_NE(verify.output.find("5 model(s), 0 rule(s) checked: 1 problem(s)"), std::string::npos);
}

TEST_F(LibraryTool, ANameWrittenBehindTheToolsBackIsListedAndVerifiedWithItsControlsShown) {
  Bootstrap();
  const std::string sql =
      "sqlite3 " + Path("lib.db") + " \"UPDATE model SET name = 'B13' || char(27) || '[2J' WHERE name = 'B13'\"";
  ASSERT_EQ(std::system(sql.c_str()), 0);
  for (const char* command : {"list", "verify", "rules explain"}) {
    const ToolRun run = Library(command);
    EXPECT_TRUE(augur::testing::NothingActsOnATerminal(run.output)) << command;
    EXPECT_NE(run.output.find(R"(B13\x1b[2J)"), std::string::npos) << command << ": " << run.output;
  }
}

TEST_F(LibraryTool, AModelTheServiceCannotRunIsRefusedByImportAndReportedByVerify) {
  Bootstrap();
  // sintb5 = 19 s (thesis 5.5), edited.
  const ToolRun import =
      Library("import --replace " + EditedExport("B5", "sampling_interval_s: 19", "sampling_interval_s: 1e-300"));
  EXPECT_EQ(import.exit_code, 2);
  EXPECT_NE(import.output.find("model 'B5': sampling_interval_s must be 0.1..60 s, the intervals the monitor runs; "
                               "got 1e-300"),
            std::string::npos)
      << import.output;

  BehindTheBack(
      "UPDATE variable SET telemetry_field = 'lift_newtons' WHERE name = 'l' AND "
      "model_id = (SELECT id FROM model WHERE name = 'B13')");
  const ToolRun verify = Library("verify", false);
  EXPECT_EQ(verify.exit_code, 1);
  EXPECT_NE(verify.output.find("problem: model 'B13': variables[2] 'l': telemetry_field 'lift_newtons' is not a "
                               "Telemetry channel"),
            std::string::npos)
      << verify.output;
}

TEST_F(LibraryTool, AnalyzeFindsTheThesisMaskOfLiftInAShakenFlight) {
  const std::string csv = Path("shaken.csv");
  ASSERT_EQ(
      augur::testing::RunTool(AUGUR_PLANT_BIN, "simulate --inpt 2 --tmx 15000 --cint 6 --output " + csv).exit_code, 0);
  const ToolRun run = Library("analyze " + csv +
                                  " --inputs pde,ptr --outputs lift_lbf,airspeed_ft_s,flight_path_rad "
                                  "--deviation --json",
                              false);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("\"lift_lbf\": {\"optimal\": [[-1, 0, 0, 0, -2], [-3, -4, 0, 0, 0], [0, 0, 1, 0, 0]]"),
            std::string::npos)
      << run.output;  // mb4_l, thesis 5.3
  for (const char* key : {"\"landmarks\": {", "\"runner_up\": ", "\"history\": [{\"complexity\": 2"})
    EXPECT_NE(run.output.find(key), std::string::npos) << key;
}

// An exchange file made with export and edited by someone who means harm: the text of
// the description, the strategy and a rule's reason sets the window title (OSC), clears
// the screen (CSI, and the C1 CSI 0xC2 0x9B), shows the rest reversed (U+202E), goes
// back over the line (CR) and would pass for a line of `show` (a newline).
TEST_F(LibraryTool, TextFromAnImportedFileIsShownWithItsControlsVisibleAndActsOnNoTerminal) {
  Bootstrap();
  ASSERT_EQ(Library("export B5 --output " + Path("b5.txtpb")).exit_code, 0);
  std::string file = augur::testing::ReadFile(Path("b5.txtpb"));
  const std::string hostile =
      R"(T\033]0;pwned\007 \033[2J\302\2332J \342\200\256desrever\rover\n  enabled, priority 99)";
  const std::string shown = R"(T\x1b]0;pwned\x07 \x1b[2J\u009b2J \u202edesrever\rover)";
  const auto description = file.find("  description: ");
  ASSERT_NE(description, std::string::npos) << file;
  file.replace(description, file.find('\n', description) - description,
               "  description: \"" + hostile + "\"\n  strategy { text: \"" + hostile + "\" }");
  file.replace(file.find("name: \"B5\""), 10, "name: \"Hostile\"");
  file +=
      "rules { name: \"r\" reason: \"" + hostile + "\" target { model: \"Hostile\" } effect { try_first: true } }\n";
  std::ofstream(Path("hostile.txtpb")) << file;
  ASSERT_EQ(Library("import " + Path("hostile.txtpb")).exit_code, 0);

  const ToolRun show = Library("show Hostile");
  EXPECT_TRUE(augur::testing::NothingActsOnATerminal(show.output));
  EXPECT_NE(show.output.find("model Hostile: " + shown + "\n" + std::string(15, ' ') +
                             "  enabled, priority 99\n  enabled, priority 0,"),
            std::string::npos)
      << "a later line of the description is indented under its first: " << show.output;
  EXPECT_NE(show.output.find("  strategy: " + shown + "\n" + std::string(12, ' ') + "  enabled, priority 99\n"),
            std::string::npos)
      << show.output;
  const ToolRun json = Library("show Hostile --json");
  EXPECT_TRUE(augur::testing::NothingActsOnATerminal(json.output));
  EXPECT_NE(json.output.find(R"("description": "T\u001b]0;pwned\u0007 \u001b[2J\u009b2J \u202edesrever\rover\n  )"),
            std::string::npos)
      << json.output;
  for (const char* command : {"rules list", "rules explain"}) {
    const ToolRun run = Library(command);
    EXPECT_TRUE(augur::testing::NothingActsOnATerminal(run.output)) << command;
    EXPECT_NE(run.output.find(shown + "\\n  enabled, priority 99"), std::string::npos) << command << ": " << run.output;
  }

  // An error quotes the name it refuses, visibly.
  file.replace(file.find("name: \"Hostile\""), 15, "name: \"Hostile\\033[2J\"");
  std::ofstream(Path("hostile.txtpb")) << file;
  const ToolRun refused = Library("import " + Path("hostile.txtpb"));
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_TRUE(augur::testing::NothingActsOnATerminal(refused.output));
  EXPECT_NE(refused.output.find("model 'Hostile\\x1b[2J': name must be"), std::string::npos) << refused.output;
}

TEST_F(LibraryTool, BadInputExitsTwoWithOneLine) {
  for (const char* args :
       {"frobnicate", "show", "show B4", "priority B4 high", "list --bogus", "analyze /nonexistent.csv",
        "learn X --broken B999", "learn X --sampling-interval -3", "learn 'bad name'",
        "learn X --shaken a.csv --normal b.csv --seed 3 --sampling-interval 6", "import /tmp"}) {
    const ToolRun run = Library(args);
    EXPECT_EQ(run.exit_code, 2) << args << ": " << run.output;
    EXPECT_EQ(std::count(run.output.begin(), run.output.end(), '\n'), 1) << args << ": " << run.output;
  }
}

TEST_F(LibraryTool, EveryCommandHasHelp) {
  for (const char* command : {"init", "list", "show", "remove", "enable", "disable", "priority", "rules", "export",
                              "import", "verify", "analyze", "learn", "bootstrap"}) {
    const ToolRun run = Library(std::string(command) + " --help");
    EXPECT_EQ(run.exit_code, 0) << command;
    EXPECT_NE(run.output.find("usage: augur-library"), std::string::npos) << command;
  }
}

}  // namespace
