// augur-console as operators run it: a separate process beside the real augur-service
// and the real `augur-plant publish`, on the loopback-only Cyclone configuration in a
// domain id of its own. A console started before the flight follows it line by line;
// one started after the publisher finished (a late joiner) still gets the aircraft's
// current state; the service's end is seen as its writers going, a hung service as
// its health going stale, a stuck ingest thread as the health saying so.
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <string>
#include <thread>
#include <variant>
#include <vector>

#include "augur.h"
#include "augur/wire_qos.h"
#include "augur_system.h"
#include "stopped_thread.h"
#include "terminal_safe.h"

namespace augur::testing {
namespace {

using std::chrono::seconds;

class ConsoleDdsTest : public AugurSystemTest {
 protected:
  void SetUp() override {
    AugurSystemTest::SetUp();
    unsetenv("AUGUR_DOMAIN");
  }
  // A short B4 flight in normal flight: nominal after B4's 200 rows of warm-up at 6 s,
  // about 1200 s of flight.
  ChildProcess ShortFlight(int aircraft) { return Publisher(aircraft, {"--tmx", "1500", "--linger", "5"}); }
};

TEST_F(ConsoleDdsTest, AFollowingConsoleSeesTheFlightAndALateConsoleItsCurrentState) {
  ChildProcess service = Service();
  ChildProcess follow = Console({"--follow"}, "follow.txt");
  ASSERT_TRUE(AwaitOutput(follow, " service id=1 up pid=" + std::to_string(service.pid()), seconds(10)))
      << follow.Output() << service.Output();

  ChildProcess publisher = ShortFlight(5);
  ASSERT_EQ(publisher.Wait(seconds(15)), 0) << publisher.Output();
  // Warming up from the first sample, nominal once B4 has its 200 rows: one line each,
  // however often the service republishes the status.
  ASSERT_TRUE(AwaitOutput(follow, " status aircraft=5 service=1 state=nominal ", seconds(5))) << follow.Output();
  const std::string followed = follow.Output();
  EXPECT_NE(followed.find(" status aircraft=5 service=1 state=warming_up since_s=0 feed=live model=B4 samples=1"),
            std::string::npos)
      << followed;
  std::size_t nominal_lines = 0;
  for (std::size_t at = 0; (at = followed.find("state=nominal", at)) != std::string::npos; ++at) ++nominal_lines;
  EXPECT_LE(nominal_lines, 2u) << "live, then lost when the publisher ended: " << followed;

  // A console that starts after the publisher finished: the late-joiner history.
  const ToolRun late = RunTool(AUGUR_CONSOLE_BIN, "--once --json --wait 3 --domain " + Domain(), /*with_stderr=*/false);
  ASSERT_EQ(late.exit_code, 0) << late.output;
  EXPECT_EQ(late.output.rfind("{\"aircraft\": [{\"id\": 5, \"service_id\": 1, \"gone\": false, ", 0), 0u)
      << late.output;
  EXPECT_NE(late.output.find("\"state\": \"nominal\""), std::string::npos) << late.output;
  EXPECT_NE(late.output.find("\"current_model\": \"B4\", \"samples_seen\": 1501"), std::string::npos) << late.output;
  EXPECT_NE(late.output.find("\"feed\": \"lost\""), std::string::npos) << "the publisher is gone: " << late.output;
  EXPECT_NE(late.output.find("\"alarm\": {\"state\": \"clear\""), std::string::npos) << late.output;
  EXPECT_NE(late.output.find("\"services\": [{\"service_id\": 1, \"gone\": false, \"process_id\": " +
                             std::to_string(service.pid())),
            std::string::npos)
      << late.output;

  // The service stops: its writers go, and the following console says so.
  ASSERT_TRUE(service.Signal(SIGTERM));
  EXPECT_EQ(service.Wait(seconds(10)), 0) << service.Output();
  EXPECT_TRUE(AwaitOutput(follow, " status aircraft=5 gone service=1 state=nominal model=B4", seconds(5)))
      << follow.Output();
  EXPECT_TRUE(AwaitOutput(follow, " service id=1 gone pid=" + std::to_string(service.pid()), seconds(5)))
      << follow.Output();
  ASSERT_TRUE(follow.Signal(SIGTERM));
  EXPECT_EQ(follow.Wait(seconds(5)), 0) << "SIGTERM ends --follow cleanly";
}

// Text from the wire in every batch mode: a MonitorStatus written straight on the wire
// (as anyone in the domain can, or a service whose library was tampered with) whose
// model holds an OSC that sets the title, a CSI and a C1 CSI that clear the screen, and
// U+202E.
TEST_F(ConsoleDdsTest, TextFromTheWireIsShownWithItsControlsVisibleAndActsOnNoTerminal) {
  const dds_entity_t participant = dds_create_participant(DomainId(), nullptr, nullptr);
  ASSERT_GT(participant, 0) << dds_strretcode(participant);
  dds_qos_t* qos = augur_wire_monitor_status_qos();
  const dds_entity_t topic =
      dds_create_topic(participant, &augur_wire_MonitorStatus_desc, AUGUR_WIRE_MONITOR_STATUS_TOPIC, qos, nullptr);
  const dds_entity_t writer = dds_create_writer(participant, topic, qos, nullptr);
  dds_delete_qos(qos);
  ASSERT_GT(writer, 0) << dds_strretcode(writer);
  augur_wire_MonitorStatus status{};
  status.aircraft_id = 9;
  status.service_id = 1;
  status.state = augur_wire_MONITOR_NOMINAL;
  status.mode = augur_wire_MODE_AUGUR;
  status.feed = augur_wire_FEED_LIVE;
  std::strcpy(status.current_model,
              "B4\x1b]0;pwned\x07\x1b[2J\xc2\x9b"
              "2J\xe2\x80\xae");
  ASSERT_EQ(dds_write(writer, &status), 0);

  // The writer stays while the consoles run: they get the sample as late joiners.
  ChildProcess follow = Console({"--follow", "--wait", "1.5"}, "follow.txt");
  ChildProcess once = Console({"--once", "--wait", "1.5"}, "once.txt");
  ChildProcess json = Console({"--once", "--json", "--wait", "1.5"}, "once.json");
  for (ChildProcess* console : {&follow, &once, &json}) {
    EXPECT_EQ(console->Wait(seconds(10)), 0) << console->Output();
    EXPECT_TRUE(NothingActsOnATerminal(console->Output()));
  }
  EXPECT_NE(follow.Output().find(R"( model="B4\x1b]0;pwned\x07\x1b[2J\u009b2J\u202e" )"), std::string::npos)
      << follow.Output();
  EXPECT_NE(once.Output().find(R"( B4\x1b]0;~ )"), std::string::npos) << "cut at the model column: " << once.Output();
  EXPECT_NE(json.Output().find(R"("current_model": "B4\u001b]0;pwned\u0007\u001b[2J\u009b2J\u202e")"),
            std::string::npos)
      << json.Output();
  dds_delete(participant);
}

TEST_F(ConsoleDdsTest, AServiceThatHangsIsStaleAndOneWhoseIngestIsStuckIsStalledEachUntilItGoesOn) {
  ChildProcess service = Service();  // health every 0.5 s: stale after 2 s
  ChildProcess follow = Console({"--follow"}, "follow.txt");
  ASSERT_TRUE(AwaitOutput(follow, " service id=1 up pid=", seconds(10))) << follow.Output() << service.Output();

  // The whole process stopped: its DDS lease (10 s) holds, its health stops.
  ASSERT_TRUE(service.Signal(SIGSTOP));
  EXPECT_TRUE(AwaitOutput(follow, " service id=1 stale health_age_s=", seconds(5))) << follow.Output();
  ASSERT_TRUE(service.Signal(SIGCONT));
  EXPECT_TRUE(AwaitOutput(follow, " service id=1 fresh silent_s=", seconds(5))) << follow.Output();

  // Its ingest thread alone stopped: the health goes on and says so.
  auto stopped = StoppedThread::Stop(service.pid(), "augur-ingest");
  if (auto* why = std::get_if<std::string>(&stopped)) GTEST_SKIP() << "cannot stop a thread of the service: " << *why;
  EXPECT_TRUE(AwaitOutput(follow, " service id=1 stalled ingest_age_s=", seconds(10))) << follow.Output();
  const ToolRun once = RunTool(AUGUR_CONSOLE_BIN, "--once --wait 1 --domain " + Domain(), /*with_stderr=*/false);
  EXPECT_NE(once.output.find("service 1 up "), std::string::npos) << once.output;
  EXPECT_NE(once.output.find(" | INGEST STALLED "), std::string::npos) << once.output;
  std::get<std::unique_ptr<StoppedThread>>(stopped)->Resume();
  EXPECT_TRUE(AwaitOutput(follow, " service id=1 resumed ingest_age_s=", seconds(5))) << follow.Output();
}

TEST_F(ConsoleDdsTest, BadFlagsAndAMissingTerminalExitTwoSayingWhatToDo) {
  const ToolRun no_terminal = RunTool(AUGUR_CONSOLE_BIN, "--domain " + Domain() + " < /dev/null");
  EXPECT_EQ(no_terminal.exit_code, 2);
  EXPECT_NE(no_terminal.output.find("use --follow"), std::string::npos) << no_terminal.output;
  for (const char* bad : {"--domain 233", "--domain x", "--json", "--once --follow", "--wait -1 --once",
                          "--aircraft 1.5 --once", "--frobnicate", "--wait 2", "extra"}) {
    const ToolRun run = RunTool(AUGUR_CONSOLE_BIN, bad);
    EXPECT_EQ(run.exit_code, 2) << bad << ": " << run.output;
    EXPECT_EQ(run.output.rfind("augur-console: ", 0), 0u) << bad << ": " << run.output;
  }
  const ToolRun help = RunTool(AUGUR_CONSOLE_BIN, "--help");
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.output.find("status aircraft=A service=S state="), std::string::npos) << "--help documents --follow";
  EXPECT_EQ(RunTool(AUGUR_CONSOLE_BIN, "--version").output, "augur-console 0.1.0\n");
  const ToolRun empty = RunTool(AUGUR_CONSOLE_BIN, "--once --json --wait 0.2 --domain " + Domain(), false);
  EXPECT_EQ(empty.exit_code, 0);
  EXPECT_EQ(empty.output, "{\"aircraft\": [], \"services\": [], \"unreadable_samples\": 0}\n");
}

}  // namespace
}  // namespace augur::testing
