// augur-replay as an integrator runs it: the real binary as a separate process, its
// Telemetry read in this process with the service's QoS (telemetry_reader.h). A
// recording of `augur-plant simulate` arrives complete and equal, row for row; a CSV of
// another format feeds the fields --map names and zero elsewhere; a bad file publishes
// nothing and exits 2 naming its line and column.
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "augur.h"
#include "augur/recording.h"
#include "augur/wire_columns.h"
#include "child_process.h"
#include "process.h"
#include "telemetry_reader.h"
#include "terminal_safe.h"
#include "test_domain.h"

namespace augur::testing {
namespace {

constexpr auto kPatience = std::chrono::seconds(10);

class ReplayTest : public TempDirTest {
 protected:
  void SetUp() override {
    TempDirTest::SetUp();
    setenv("CYCLONEDDS_URI", "file://" AUGUR_LOOPBACK_CONFIG, 1);
  }

  ChildProcess Replay(const std::string& recording, std::vector<std::string> arguments) {
    arguments.insert(arguments.begin(), {recording, "--domain", std::to_string(TestDomain())});
    return ChildProcess(AUGUR_REPLAY_BIN, arguments, {}, Path("replay.log"));
  }
  std::string Write(const std::string& name, const std::string& text) {
    std::ofstream(Path(name), std::ios::binary) << text;
    return Path(name);
  }
};

TEST_F(ReplayTest, ASimulatedRecordingArrivesCompleteWithEveryChannelEqual) {
  // A shaken B4 (INPT 2: the perturbation levels change), 601 rows at full speed: nine
  // times the writer's history, so the shared feed's flow control is needed.
  const std::string csv = Path("shaken.csv");
  const ToolRun simulate = RunTool(AUGUR_PLANT_BIN, "simulate --inpt 2 --tmx 600 --cint 1 --seed 7 --output " + csv);
  ASSERT_EQ(simulate.exit_code, 0) << simulate.output;
  const auto expected = ReadCsvFile(csv);
  ASSERT_TRUE(expected.ok()) << expected.status().message();
  ASSERT_EQ(expected->rows(), 601u);

  TelemetryReader reader(TestDomain());
  ChildProcess replay = Replay(csv, {"--aircraft-id", "7"});
  const auto received = reader.TakeUntil(expected->rows(), kPatience);
  ASSERT_EQ(replay.Wait(kPatience), 0) << replay.Output();
  ASSERT_EQ(received.size(), expected->rows()) << replay.Output();
  for (std::size_t row = 0; row < expected->rows(); ++row) {
    EXPECT_EQ(received[row].aircraft_id, 7);
    for (const auto& channel : wire::kRecordingColumns)
      ASSERT_EQ(received[row].*channel.member, (*expected->Column(channel.name))[row])
          << channel.name << " at row " << row;
  }
  EXPECT_NE(replay.Output().find("augur-replay: aircraft 7, 601 samples, 0..600 s, domain " +
                                 std::to_string(TestDomain()) + "\n"),
            std::string::npos)
      << replay.Output();
}

TEST_F(ReplayTest, ACsvOfAnotherFormatFeedsTheMappedFieldsAndZeroElsewhere) {
  // A flight log of someone else's: its own names, its time in "clock", half-second rows.
  const std::string csv = Write("log.csv",
                                "clock,L,V,GA,unused\n"
                                "100,52000,800,0.001,9\n"
                                "100.5,52010,801,0.002,9\n"
                                "101,52020,802.5,-0.001,9\n");
  TelemetryReader reader(TestDomain());
  ChildProcess replay = Replay(csv, {"--aircraft-id", "42", "--time-column", "clock", "--map", "lift_lbf=L", "--map",
                                     "airspeed_ft_s=V", "--map", "flight_path_rad=GA"});
  const auto received = reader.TakeUntil(3, kPatience);
  ASSERT_EQ(replay.Wait(kPatience), 0) << replay.Output();
  ASSERT_EQ(received.size(), 3u) << replay.Output();
  const double times[] = {100, 100.5, 101}, lifts[] = {52000, 52010, 52020}, speeds[] = {800, 801, 802.5},
               paths[] = {0.001, 0.002, -0.001};
  for (std::size_t row = 0; row < 3; ++row) {
    const augur_wire_Telemetry& got = received[row];
    EXPECT_EQ(got.aircraft_id, 42);
    EXPECT_EQ(got.time_s, times[row]);
    EXPECT_EQ(got.lift_lbf, lifts[row]);
    EXPECT_EQ(got.airspeed_ft_s, speeds[row]);
    EXPECT_EQ(got.flight_path_rad, paths[row]);
    for (double augur_wire_Telemetry::*unmapped :
         {&augur_wire_Telemetry::pde, &augur_wire_Telemetry::elevator_rad, &augur_wire_Telemetry::thrust_lbf,
          &augur_wire_Telemetry::drag_lbf, &augur_wire_Telemetry::alpha_rad, &augur_wire_Telemetry::range_ft})
      EXPECT_EQ(got.*unmapped, 0.0) << "unmapped fields are 0";
  }
}

TEST_F(ReplayTest, ABadFileIsRefusedWholeWithExit2NamingItsLineAndColumn) {
  // A reader is there: had anything been published before the refusal, it would see it.
  TelemetryReader reader(TestDomain());
  const std::string plant_header =
      "t_s,pde,ptr,elevator_rad,elevator_trim_rad,thrust_lbf,thrust_trim_lbf,lift_lbf,drag_lbf,airspeed_ft_s,"
      "flight_path_rad,pitch_rad,pitch_rate_rad_s,alpha_rad,altitude_ft,range_ft\n";
  const std::string row = ",0,0,0,0,0,0,0,0,800,0,0,0,0,0,0\n";
  struct Case {
    std::string what, file, flags, message;
  };
  const std::vector<Case> cases = {
      {"missing file", Path("none.csv"), "", "cannot read recording '" + Path("none.csv") + "'"},
      {"empty file", Write("empty.csv", ""), "", "empty.csv: empty, no header row"},
      {"a column named twice", Write("twice.csv", "t,L,L\n0,1,2\n"), "--time-column t --map lift_lbf=L",
       "twice.csv:1: column 'L' appears twice"},
      {"a non-number", Write("word.csv", "t,L\n0,1\n1,lots\n"), "--time-column t --map lift_lbf=L",
       "word.csv:3: column 'L': 'lots' is not a number"},
      {"a short row", Write("short.csv", "t,L\n0,1\n1\n"), "--time-column t --map lift_lbf=L",
       "short.csv:3: 1 fields, the header has 2"},
      // The blank line counts: the message has the file's line, not the row's number.
      {"times that repeat", Write("repeat.csv", plant_header + "0" + row + "\n1" + row + "1" + row), "",
       "repeat.csv:5: column 't_s': 1 is not after the previous row's 1; the times must increase"},
      {"times that go back", Write("back.csv", "t,L\n0,1\n2,1\n1,1\n"), "--time-column t --map lift_lbf=L",
       "back.csv:4: column 't': 1 is not after the previous row's 2"},
      // Times augur-service would refuse (wire_qos.h): beyond ±1e10 s, or a jump.
      {"a time out of range", Write("far.csv", "t,L\n0,1\n1,1\n1e300,1\n"), "--time-column t --map lift_lbf=L",
       "far.csv:4: column 't': t = 1e+300 s is beyond ±1e+10 s, the sample times augur-service takes"},
      {"a first time out of range", Write("first.csv", "t,L\n-2.4e11,1\n0,1\n"), "--time-column t --map lift_lbf=L",
       "first.csv:2: column 't': t = -2.4e+11 s is beyond ±1e+10 s"},
      {"a time jump", Write("jump.csv", "t,L\n0,1\n1,1\n3602,1\n"), "--time-column t --map lift_lbf=L",
       "jump.csv:4: column 't': t = 3602 s is 3601 s after the previous sample, more than --max-time-jump-s 3600"},
      {"a time jump beyond a raised limit", Write("jump2.csv", "t,L\n0,1\n7201,1\n"),
       "--time-column t --map lift_lbf=L --max-time-jump-s 7200",
       "jump2.csv:3: column 't': t = 7201 s is 7201 s after"},
      {"not the plant's format", Write("other.csv", "t,L\n0,1\n"), "--time-column t",
       "other.csv (not the plant's format? give --map): the recording has no column 'pde'"},
      {"no time column", Write("notime.csv", "L\n1\n"), "--map lift_lbf=L",
       "notime.csv: the time column: the recording has no column 't_s' (it has L)"},
      {"a mapped column that is not there", Write("nomap.csv", "t,L\n0,1\n"), "--time-column t --map lift_lbf=X",
       "--map lift_lbf=X: the recording has no column 'X' (it has t, L)"},
      {"a field that is not Telemetry's", Write("field.csv", "t,L\n0,1\n"), "--time-column t --map lift=L",
       "--map lift=L: no Telemetry field 'lift' (one of pde, ptr,"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.what);
    const ToolRun run = RunTool(AUGUR_REPLAY_BIN, c.file + " --aircraft-id 1 --wait-for-service 0 --domain " +
                                                      std::to_string(TestDomain()) + " " + c.flags);
    EXPECT_EQ(run.exit_code, 2) << run.output;
    EXPECT_NE(run.output.find("augur-replay: "), std::string::npos) << run.output;
    EXPECT_NE(run.output.find(c.message), std::string::npos) << run.output;
  }
  EXPECT_TRUE(reader.TakeUntil(1, std::chrono::seconds(0)).empty()) << "nothing was published";
  const ToolRun no_id = RunTool(AUGUR_REPLAY_BIN, Write("ok.csv", "t\n0\n") + " --time-column t --map pde=t");
  EXPECT_EQ(no_id.exit_code, 2);
  EXPECT_NE(no_id.output.find("--aircraft-id is required"), std::string::npos) << no_id.output;
  const ToolRun help = RunTool(AUGUR_REPLAY_BIN, "--help");
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.output.find("Augur does not\nconvert units"), std::string::npos) << help.output;
}

// A recording's header and fields are quoted in the refusal: what they hold for a
// terminal (an OSC that sets the title, a CSI and a C1 CSI that clear the screen,
// U+202E) is shown, not done.
TEST_F(ReplayTest, TheControlCharactersOfARecordingAreShownInItsRefusalNotActedOn) {
  const std::string hostile_name = "L\x1b]0;pwned\x07";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {Write("field.csv", "t_s," + hostile_name +
                              "\n0,\x1b[2J\xc2\x9b"
                              "2J\xe2\x80\xae\n"),
       R"(field.csv:2: column 'L\x1b]0;pwned\x07': '\x1b[2J\u009b2J\u202e' is not a number)"},
      {Write("header.csv", "t_s," + hostile_name + "\n0,1\n"),
       R"(the recording has no column 'pde' (it has t_s, L\x1b]0;pwned\x07))"},
  };
  for (const auto& [file, message] : cases) {
    const ToolRun run = RunTool(AUGUR_REPLAY_BIN, file + " --aircraft-id 1 --wait-for-service 0");
    EXPECT_EQ(run.exit_code, 2) << run.output;
    EXPECT_TRUE(NothingActsOnATerminal(run.output));
    EXPECT_NE(run.output.find(message), std::string::npos) << Printable(run.output);
  }
}

}  // namespace
}  // namespace augur::testing
