// augur-plant as its users meet it: a real process, its output and its exit code.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "process.h"
#include "terminal_safe.h"

namespace {

namespace fs = std::filesystem;
using augur::testing::ReadFile;
using augur::testing::ToolRun;

ToolRun Plant(const std::string& arguments, bool with_stderr = true) {
  return augur::testing::RunTool(AUGUR_PLANT_BIN, arguments, with_stderr);
}

class PlantTool : public augur::testing::TempDirTest {};

TEST_F(PlantTool, SimulateWritesTheRecordingColumnsInOrder) {
  const ToolRun run = Plant("simulate --tmx 12 --cint 6", /*with_stderr=*/false);
  ASSERT_EQ(run.exit_code, 0);
  std::istringstream lines(run.output);
  std::string header;
  std::getline(lines, header);
  EXPECT_EQ(header,
            "t_s,pde,ptr,elevator_rad,elevator_trim_rad,thrust_lbf,thrust_trim_lbf,lift_lbf,"
            "drag_lbf,airspeed_ft_s,flight_path_rad,pitch_rad,pitch_rate_rad_s,alpha_rad,"
            "altitude_ft,range_ft");
  int rows = 0;
  for (std::string row; std::getline(lines, row);) ++rows;
  EXPECT_EQ(rows, 3);  // t = 0, 6, 12
}

TEST_F(PlantTool, SameSeedGivesByteIdenticalFiles) {
  const std::string args = "simulate --inpt 2 --tmx 3000 --seed 42 --output ";
  ASSERT_EQ(Plant(args + Path("a.csv")).exit_code, 0);
  ASSERT_EQ(Plant(args + Path("b.csv")).exit_code, 0);
  EXPECT_TRUE(ReadFile(Path("a.csv")) == ReadFile(Path("b.csv")));
  EXPECT_GT(ReadFile(Path("a.csv")).size(), 10000u);
}

TEST_F(PlantTool, BadInputIsOneLineNamingTheOffenderExitTwoAndNothingWritten) {
  const std::string out = Path("never.csv");
  struct Case {
    std::string arguments;
    std::string named;
  };
  const Case cases[] = {
      {"--set CLAX=4.5", "CLAX"},
      {"--set CLAL=abc", "'abc' is not a number"},
      {"--set CLAL=nan", "'nan' is not a finite number"},
      {"--cint 0", "CINT must be positive"},
      {"--tmx -1", "TMX must not be negative"},
      {"--inpt 7", "INPT"},
      {"--broken B999", "unknown aircraft 'B999'"},
      {"--tbreak 100", "no broken model"},
      {"--set-broken CLAL=4", "no broken model"},
      {"--frobnicate", "unknown option '--frobnicate'"},
      {"--step CLAL=4", "aircraft parameter"},
      {"--h-max 0", "h_max"},
      {"--h-max 1e-12", "RK4 steps per interval"},
      {"--tmx 1e13", "instants"},
      {"--aircraft /tmp", "not a regular file"},
      {"--sensors noisy", "--sensors: unknown sensor profile 'noisy'"},
      {"--sensors /tmp", "--sensors: '/tmp' is not a regular file"},
  };
  for (const Case& c : cases) {
    const ToolRun run = Plant("simulate " + c.arguments + " --output " + out);
    EXPECT_EQ(run.exit_code, 2) << c.arguments;
    EXPECT_NE(run.output.find(c.named), std::string::npos) << c.arguments << ": " << run.output;
    EXPECT_EQ(std::count(run.output.begin(), run.output.end(), '\n'), 1) << run.output;
    EXPECT_FALSE(fs::exists(out)) << c.arguments;
  }
}

// Checked before any DDS entity exists: no domain is joined, nothing is published.
TEST_F(PlantTool, PublishBadFlagIsOneLineNamingTheFlagExitTwo) {
  struct Case {
    std::string arguments;
    std::string named;
  };
  const Case cases[] = {
      {"--domain 233", "--domain must be an integer in 0..232"},
      {"--domain -1", "--domain must be an integer in 0..232"},
      {"--domain 1.5", "--domain"},
      {"--aircraft-id 2147483648", "--aircraft-id must be an integer"},
      {"--aircraft-id seven", "--aircraft-id: 'seven' is not a number"},
      {"--speed 0", "--speed must be a number > 0 or 'max'"},
      {"--speed -100", "--speed"},
      {"--speed fast", "--speed"},
      {"--wait-for-service -1", "--wait-for-service must be a number of seconds"},
      {"--linger soon", "--linger: 'soon' is not a number"},
      {"--progress=yes", "--progress takes no value"},
      {"--tmx -1", "TMX must not be negative"},
      // Times augur-service would refuse (wire_qos.h).
      {"--tmx 2e10 --cint 1e6 --h-max 1e6", "aircraft 1: TMX: t = 2e+10 s is beyond ±1e+10 s"},
      {"--cint 7200 --tmx 72000",
       "aircraft 1: CINT: t = 7200 s is 7200 s after the previous sample, more than "
       "--max-time-jump-s 3600"},
      {"--max-time-jump-s 0", "--max-time-jump-s must be more than 0 seconds"},
  };
  for (const Case& c : cases) {
    const ToolRun run = Plant("publish " + c.arguments);
    EXPECT_EQ(run.exit_code, 2) << c.arguments;
    EXPECT_NE(run.output.find(c.named), std::string::npos) << c.arguments << ": " << run.output;
    EXPECT_EQ(std::count(run.output.begin(), run.output.end(), '\n'), 1) << run.output;
  }
}

TEST_F(PlantTool, PublishHelpListsItsOptions) {
  const ToolRun run = Plant("publish --help", false);
  ASSERT_EQ(run.exit_code, 0);
  for (const char* option : {"--aircraft-id N", "--domain N", "--partition NAME", "--speed X|max",
                             "--wait-for-service SECONDS", "--linger SECONDS", "--progress", "--tmx SECONDS"})
    EXPECT_NE(run.output.find(option), std::string::npos) << option << " in " << run.output;
}

TEST_F(PlantTool, MalformedParameterFileIsNamedWithItsLine) {
  const std::string file = Path("broken.params");
  std::ofstream(file) << "# my model\nCLAL = 4.0\nKTH 0.2\n";
  const ToolRun run = Plant("simulate --broken " + file + " --tbreak 60 --tmx 120");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.output.find(file + ":3"), std::string::npos) << run.output;
}

TEST_F(PlantTool, TheControlCharactersOfAParameterFileAreShownInItsRefusalNotActedOn) {
  const std::string file = Path("hostile.params");
  for (const auto& [line, message] : std::vector<std::pair<std::string, std::string>>{
           {"CLAL\x1b[2J = 4.5\n", R"(hostile.params:1: unknown listing constant 'CLAL\x1b[2J')"},
           {"CLAL = \x1b]0;pwned\x07\xc2\x9b\n",
            R"(hostile.params:1: CLAL: '\x1b]0;pwned\x07\u009b' is not a number)"}}) {
    std::ofstream(file) << line;
    const ToolRun run = Plant("simulate --aircraft " + file + " --tmx 10");
    EXPECT_EQ(run.exit_code, 2);
    EXPECT_TRUE(augur::testing::NothingActsOnATerminal(run.output));
    EXPECT_NE(run.output.find(message), std::string::npos) << augur::Printable(run.output);
  }
}

TEST_F(PlantTool, UserParameterFilesRoundTripThroughParams) {
  const std::string file = Path("mine.params");
  const ToolRun printed = Plant("params --aircraft B5 --set KTH=0.15", false);
  ASSERT_EQ(printed.exit_code, 0);
  std::ofstream(file) << printed.output;
  const ToolRun run = Plant("params --aircraft " + file, false);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("KTH  = 0.15"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("S    = 5000"), std::string::npos) << run.output;
}

TEST_F(PlantTool, LinearizeJsonHasTheDocumentedKeys) {
  const ToolRun run = Plant("linearize --after-accident B747 --json", false);
  ASSERT_EQ(run.exit_code, 0);
  for (const char* key : {"\"a_matrix\"", "\"eigenvalues\"", "\"time_constants_s\"", "\"sampling_interval_s\": 11"})
    EXPECT_NE(run.output.find(key), std::string::npos) << key << " in " << run.output;
}

TEST_F(PlantTool, TrimPrintsTheAcceptedPass) {
  const ToolRun run = Plant("trim", false);
  ASSERT_EQ(run.exit_code, 0);
  EXPECT_NE(run.output.find("pass 1:"), std::string::npos);
  EXPECT_NE(run.output.find("<= ERMX 0.1"), std::string::npos);
  EXPECT_EQ(run.output.find("pass 2:"), std::string::npos);
}

// The columns of a recording's text, by name.
std::map<std::string, std::vector<double>> Columns(const std::string& csv) {
  std::istringstream lines(csv);
  std::string header;
  std::getline(lines, header);
  std::vector<std::string> names;
  std::istringstream cells(header);
  for (std::string name; std::getline(cells, name, ',');) names.push_back(name);
  std::map<std::string, std::vector<double>> columns;
  for (std::string row; std::getline(lines, row);) {
    std::istringstream values(row);
    std::size_t i = 0;
    for (std::string value; std::getline(values, value, ',') && i < names.size(); ++i)
      columns[names[i]].push_back(std::stod(value));
  }
  return columns;
}

TEST_F(PlantTool, SensorsAddTheirNoiseToTheMeasuredChannelsOnlyAndNoPilotLevelsSendsZeros) {
  const std::string flight = "simulate --inpt 4 --tmx 600 --cint 1 --seed 7";
  const ToolRun exact = Plant(flight, /*with_stderr=*/false);
  const ToolRun typical = Plant(flight + " --sensors typical", /*with_stderr=*/false);
  const ToolRun blind = Plant(flight + " --sensors typical --no-pilot-levels", /*with_stderr=*/false);
  ASSERT_EQ(exact.exit_code, 0);
  ASSERT_EQ(typical.exit_code, 0);
  ASSERT_EQ(blind.exit_code, 0);
  auto truth = Columns(exact.output), noisy = Columns(typical.output), levelless = Columns(blind.output);
  ASSERT_EQ(truth["t_s"].size(), 601u);
  ASSERT_EQ(noisy["t_s"].size(), 601u);
  EXPECT_EQ(noisy["t_s"], truth["t_s"]);
  EXPECT_EQ(noisy["elevator_trim_rad"], truth["elevator_trim_rad"]);  // the same pilot, the trims exact
  EXPECT_EQ(noisy["pde"], truth["pde"]);
  double squares = 0;
  for (std::size_t i = 0; i < truth["lift_lbf"].size(); ++i)
    squares += std::pow(noisy["lift_lbf"][i] - truth["lift_lbf"][i], 2);
  EXPECT_NEAR(std::sqrt(squares / 601), 1000, 100);     // typical's lift sigma, within 3.5 of its 2.9 % spread
  EXPECT_EQ(levelless["lift_lbf"], noisy["lift_lbf"]);  // the levels' absence draws nothing
  for (double level : levelless["pde"]) EXPECT_EQ(level, 0);
  for (double level : levelless["ptr"]) EXPECT_EQ(level, 0);
}

TEST_F(PlantTool, SensorsListsTheShippedProfilesAndTheChannelsAProfileMayName) {
  const ToolRun run = Plant("sensors");
  ASSERT_EQ(run.exit_code, 0);
  for (const char* line : {"exact     exact: the plant's own values", "poor      poor: worn or cheap sensors: twice",
                           "typical   typical: representative air-data", " lift_lbf ", " thrust_trim_lbf ", "jitter_s"})
    EXPECT_NE(run.output.find(line), std::string::npos) << line << " in\n" << run.output;
  EXPECT_EQ(run.output.find(" pde "), std::string::npos);  // levels are not measured
}

TEST_F(PlantTool, EveryCommandHasHelp) {
  for (const char* command : {"simulate", "publish", "linearize", "trim", "params", "aircraft", "sensors"}) {
    const ToolRun run = Plant(std::string(command) + " --help");
    EXPECT_EQ(run.exit_code, 0) << command;
    EXPECT_NE(run.output.find("usage: augur-plant"), std::string::npos) << command;
  }
  EXPECT_EQ(Plant("--help").exit_code, 0);
  EXPECT_EQ(Plant("fly").exit_code, 2);
}

}  // namespace
