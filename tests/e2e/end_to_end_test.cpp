// The whole system as an operator meets it: a publisher (augur-plant publish, or
// augur-replay of a recorded flight) -> augur-service -> augur-console --follow, each a
// real process over real Cyclone DDS on loopback. For each of the thesis's accidents the
// console shows the alarm within three of B4's samples of the accident and the accident
// ranked first and recognised; in the control flight it shows no alarm.
#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "augur_system.h"
#include "service_observer.h"

namespace augur::testing {
namespace {

using std::chrono::seconds;

constexpr double kAccident_s = 6006.0;  // the first instant after TBREAK = 6000 s
constexpr double kB4Interval_s = 6.0;   // one row of the B4 watch
// The flight: the decision for seed 559 comes by 7498 s (B14, the slowest; augur-eval trace).
const std::vector<std::string> kFlight = {"--tmx", "8000", "--linger", "2"};
// The console's line of the decision.
constexpr const char* kRecognisedLine = "alarm aircraft=1 state=recognised";

class EndToEndTest : public AugurSystemTest, public ::testing::WithParamInterface<std::string> {
 protected:
  // Runs the flight fed by `publish` through the service with a following console; the
  // console's lines once the service has taken every sample and the console has shown
  // `last`.
  std::vector<FollowLine> Fly(const std::function<ChildProcess()>& publish, const std::string& last) {
    // A flight replayed at full speed is tens of thousands of samples a second: not a
    // flood here, so the per-aircraft limit (default 5000) is raised.
    ChildProcess service = Service({"--max-aircraft-rate-hz", "1e6"});
    ServiceObserver observer(DomainId());
    EXPECT_TRUE(observer.ServiceUp(service.pid(), seconds(15))) << service.Output();
    ChildProcess console = Console({"--follow"});
    ChildProcess publisher = publish();
    EXPECT_EQ(publisher.Wait(std::chrono::seconds(120)), 0) << publisher.Output();
    EXPECT_TRUE(
        observer.Status([](const SeenStatus& s) { return s.aircraft == 1 && s.samples_seen == 8001; }, seconds(20)))
        << "last status: " << (observer.statuses.empty() ? -1 : observer.statuses.back().samples_seen) << "\n"
        << service.Output();
    EXPECT_TRUE(AwaitOutput(console, last, seconds(10))) << console.Output();
    console.Signal(SIGTERM);
    EXPECT_EQ(console.Wait(std::chrono::seconds(10)), 0);
    return ParseFollow(console.Output());
  }

  static std::optional<FollowLine> First(const std::vector<FollowLine>& lines, const std::string& topic,
                                         const std::string& key, const std::string& value) {
    for (const auto& line : lines)
      if (line.topic == topic && line.Field("aircraft") == "1" && line.Field(key) == value) return line;
    return std::nullopt;
  }

  // The console saw the alarm in time, and the accident recognised and ranked first.
  static void ExpectRecognised(const std::vector<FollowLine>& lines, const std::string& accident) {
    const auto alarm = First(lines, "alarm", "state", "raised");
    ASSERT_TRUE(alarm) << "no alarm line";
    const double raised_s = std::stod(alarm->Field("raised_s"));
    EXPECT_GE(raised_s, kAccident_s);
    EXPECT_LE(raised_s, kAccident_s + 3 * kB4Interval_s);
    EXPECT_EQ(alarm->Field("model"), "B4");
    const auto decided = First(lines, "hypotheses", "recognised", accident);
    ASSERT_TRUE(decided) << "no hypotheses line recognising " << accident;
    EXPECT_EQ(decided->Field("first"), accident);
    const auto recognised = First(lines, "alarm", "state", "recognised");
    ASSERT_TRUE(recognised);
    EXPECT_EQ(recognised->Field("recognised"), accident);
  }
};

TEST_P(EndToEndTest, TheConsoleShowsTheAlarmAndTheAccidentRankedFirst) {
  std::vector<std::string> flight = kFlight;
  flight.insert(flight.end(), {"--broken", GetParam(), "--tbreak", "6000"});
  ExpectRecognised(Fly([&] { return Publisher(1, flight); }, kRecognisedLine), GetParam());
}

INSTANTIATE_TEST_SUITE_P(ThesisAccidents, EndToEndTest, ::testing::Values("B747", "B5", "B13", "B14"));

TEST_F(EndToEndTest, TheControlFlightRaisesNoAlarm) {
  const auto lines = Fly([&] { return Publisher(1, kFlight); }, "state=nominal");
  EXPECT_FALSE(First(lines, "alarm", "state", "raised"));
  EXPECT_TRUE(First(lines, "status", "state", "nominal")) << "the console saw the aircraft forecast";
}

TEST_F(EndToEndTest, AReplayedRecordingOfTheB747AccidentIsRecognisedToo) {
  const ToolRun recorded =
      RunTool(AUGUR_PLANT_BIN, "simulate --inpt 4 --cint 1 --seed " + std::to_string(kFlightSeed) +
                                   " --broken B747 --tbreak 6000 --tmx 8000 --output " + Path("b747.csv"));
  ASSERT_EQ(recorded.exit_code, 0) << recorded.output;
  ExpectRecognised(Fly(
                       [&] {
                         return ChildProcess(AUGUR_REPLAY_BIN,
                                             {Path("b747.csv"), "--aircraft-id", "1", "--domain", Domain(),
                                              "--wait-for-service", "20", "--linger", "2"},
                                             {}, Path("replay.log"));
                       },
                       kRecognisedLine),
                   "B747");
}

}  // namespace
}  // namespace augur::testing
