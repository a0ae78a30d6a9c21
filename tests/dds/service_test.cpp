// augur-service as its users run it: a separate process on the loopback-only Cyclone
// configuration in a domain id of its own, fed by the real `augur-plant publish` (or by
// this process as a third-party publisher), watched through the output topics as a
// console would (service_observer.h). The library is bootstrapped afresh per test.
#include <dds/dds.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "augur.h"
#include "augur/wire_qos.h"
#include "augur_system.h"
#include "notify_socket.h"
#include "service_observer.h"
#include "third_party_writer.h"

namespace augur::testing {
namespace {

using std::chrono::seconds;

// B4's sampling interval: the monitor judges one row every 6 s (thesis 5.5).
constexpr double kB4Interval_s = 6.0;
// The thesis's accident: at the first sampling instant after t = 6000 s.
constexpr double kAccident_s = 6006.0;

class ServiceTest : public AugurSystemTest {
 protected:
  void AwaitUp(ServiceObserver& observer, const ChildProcess& service) {
    ASSERT_TRUE(observer.ServiceUp(service.pid(), seconds(15))) << "the service never reported: " << service.Output();
  }
};

TEST_F(ServiceTest, AccidentFlightRaisesTheAlarmAndRanksB747FirstAndLateConsolesSeeIt) {
  ChildProcess service = Service({});
  ServiceObserver console(DomainId());
  AwaitUp(console, service);
  ChildProcess publisher =
      Publisher(1, {"--broken", "B747", "--tbreak", "6000", "--tmx", "7600", "--speed", "3000", "--linger", "2"});

  const auto alarm = console.Alarm([](const SeenAlarm& a) { return a.state == augur_wire_ALARM_RAISED; }, seconds(60));
  ASSERT_TRUE(alarm) << service.Output();
  EXPECT_EQ(alarm->aircraft, 1);
  EXPECT_EQ(alarm->watching_model, "B4");
  EXPECT_GE(alarm->raised_s, kAccident_s);
  EXPECT_LE(alarm->raised_s, kAccident_s + 3 * kB4Interval_s);  // within 3 of B4's samples
  EXPECT_GT(alarm->outputs, 0u);                                // with the evidence per output

  const auto decided = console.Hypotheses([](const SeenHypotheses& h) { return h.recognised; }, seconds(60));
  ASSERT_TRUE(decided) << service.Output();
  EXPECT_EQ(decided->first, "B747");
  EXPECT_EQ(decided->recognised_model, "B747");
  EXPECT_EQ(decided->models_consulted, 5);  // the thesis's library
  const auto recognised =
      console.Alarm([](const SeenAlarm& a) { return a.state == augur_wire_ALARM_RECOGNISED; }, seconds(10));
  ASSERT_TRUE(recognised);
  EXPECT_EQ(recognised->recognised_model, "B747");
  EXPECT_EQ(publisher.Wait(std::chrono::seconds(60)), 0) << publisher.Output();

  // A console that starts now receives the current state of the aircraft: the alarm as
  // it stands, the last consultation only, the status with the adopted model.
  ServiceObserver late(DomainId());
  const auto now = late.Alarm([](const SeenAlarm& a) { return a.aircraft == 1; }, seconds(10));
  ASSERT_TRUE(now);
  EXPECT_EQ(now->state, augur_wire_ALARM_RECOGNISED);
  ASSERT_TRUE(late.Hypotheses([](const SeenHypotheses& h) { return h.recognised; }, seconds(10)));
  EXPECT_EQ(late.hypotheses.size(), 1u) << "older consultations are unregistered";
  EXPECT_EQ(late.hypotheses.front().consultation, decided->consultation);
  const auto status = late.Status([](const SeenStatus& s) { return s.aircraft == 1; }, seconds(10));
  ASSERT_TRUE(status);
  EXPECT_EQ(status->current_model, "B747");

  ASSERT_TRUE(service.Signal(SIGTERM));
  EXPECT_EQ(service.Wait(std::chrono::seconds(15)), 0);
  EXPECT_NE(service.Output().find("stopped: 1 aircraft"), std::string::npos) << service.Output();
}

TEST_F(ServiceTest, AKilledPublisherIsLostWithinTheDeadlineKeepingItsStateAndForgottenAfterForgetAfterS) {
  ChildProcess service = Service({"--forget-after-s", "12"});
  ServiceObserver console(DomainId());
  AwaitUp(console, service);
  // 300x: B4's warm-up (200 rows of 6 s) takes 4 s.
  ChildProcess publisher = Publisher(7, {"--tmx", "100000", "--speed", "300"});
  const auto live = console.Status(
      [](const SeenStatus& s) { return s.aircraft == 7 && s.state == augur_wire_MONITOR_NOMINAL; }, seconds(30));
  ASSERT_TRUE(live) << publisher.Output();
  ASSERT_TRUE(publisher.Signal(SIGKILL));
  const auto killed = std::chrono::steady_clock::now();
  // Its liveliness lease (5 s) expires before the configured 10 s deadline
  // (stale_after_s): the feed is LOST, the stale feed that has no writer at all.
  const auto lost = console.Status(
      [](const SeenStatus& s) { return s.aircraft == 7 && s.feed == augur_wire_FEED_LOST; }, seconds(20));
  ASSERT_TRUE(lost) << service.Output();
  EXPECT_LT(std::chrono::steady_clock::now() - killed, seconds(10)) << "not within the deadline";
  EXPECT_EQ(lost->state, augur_wire_MONITOR_NOMINAL)
      << "a dead feed is not a finished flight: the monitor's state stays";
  EXPECT_EQ(lost->current_model, "B4");
  EXPECT_NE(service.Output().find("aircraft 7: feed LOST"), std::string::npos) << service.Output();
  // 12 s after its last sample the aircraft is forgotten: its status instance is
  // unregistered, and the service no longer counts it.
  ASSERT_TRUE(console.StatusGone(7, seconds(20))) << service.Output();
  EXPECT_NE(service.Output().find("aircraft 7: forgotten: no sample for"), std::string::npos) << service.Output();
  EXPECT_TRUE(console.Health([](const SeenHealth& h) { return h.aircraft == 0; }, seconds(5)));
}

// This process is the publisher: a third party that sends every kind of bad input.
class BadInputTest : public ServiceTest {
 protected:
  // Models that read the simulator's levels, so that a sample whose level is none is refused.
  std::string BootstrapOptions() const override { return " --inputs pde,ptr"; }
  static dds_entity_t Writer(dds_entity_t participant) { return ThirdPartyWriter(participant); }
  static augur_wire_Telemetry Sample(int aircraft, double time_s) { return TelemetryAt(aircraft, time_s); }
};

TEST_F(BadInputTest, EachKindOfBadInputIsCountedAndTheOtherAircraftIsUnaffected) {
  // A bucket of 30 samples (max_aircraft_rate_hz 30 holds one second's) and room for 3 aircraft.
  ChildProcess service = Service({"--max-aircraft-rate-hz", "30", "--max-aircraft", "3"});
  ServiceObserver console(DomainId());
  AwaitUp(console, service);
  const dds_entity_t writer = Writer(console.participant());
  std::int64_t sent_good = 0, sent_bad = 0;
  const auto write = [&](const augur_wire_Telemetry& t) { ASSERT_EQ(dds_write(writer, &t), 0); };
  const auto settled = [&](int aircraft, std::int64_t total) {
    return console.Status(
        [&](const SeenStatus& s) {
          std::int64_t rejected = 0;
          for (const auto& [cause, n] : s.rejected) rejected += n;
          return s.aircraft == aircraft && s.samples_seen + rejected == total;
        },
        seconds(10));
  };

  // 20 good samples each, 1 s apart: within both buckets.
  for (int k = 0; k < 20; ++k) {
    write(Sample(1, k));
    write(Sample(2, k));
  }
  sent_good = 20;
  ASSERT_TRUE(settled(2, 20));
  // Aircraft 2: a NaN, a time that goes back, one that repeats, a perturbation level
  // that is no level, a 40 s gap.
  augur_wire_Telemetry nan = Sample(2, 20);
  nan.lift_lbf = std::numeric_limits<double>::quiet_NaN();
  write(nan);
  write(Sample(2, 10));  // backwards
  write(Sample(2, 21));
  write(Sample(2, 21));  // repeats
  augur_wire_Telemetry level = Sample(2, 22);
  level.pde = 2.5;
  write(level);
  write(Sample(2, 61));  // 40 s after the last: a gap longer than 6 s
  sent_bad = 6;
  ASSERT_TRUE(settled(2, 26));
  sleep(1);  // the bucket refills: 30 tokens
  // A burst of 60 samples at once: the 30 tokens pass, and those the bucket regains
  // while the burst arrives (30 a second, at most the time until it has settled).
  const auto burst_start = std::chrono::steady_clock::now();
  for (int k = 0; k < 60; ++k) write(Sample(2, 62 + k));
  const auto after = settled(2, 86);
  ASSERT_TRUE(after) << service.Output();
  const double burst_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - burst_start).count();
  const auto regained = static_cast<std::int64_t>(std::ceil(30 * burst_s));
  EXPECT_EQ(after->rejected.at(augur_wire_REJECT_NON_FINITE), 1);
  EXPECT_EQ(after->rejected.at(augur_wire_REJECT_NOT_INCREASING), 2);
  EXPECT_EQ(after->rejected.at(augur_wire_REJECT_NOT_A_LEVEL), 1);
  EXPECT_GE(after->rejected.at(augur_wire_REJECT_RATE), 30 - regained);
  EXPECT_LE(after->rejected.at(augur_wire_REJECT_RATE), 30);
  EXPECT_EQ(after->gaps, 1);
  (void)sent_bad;

  // Aircraft 1 saw none of it.
  const auto one =
      console.Status([&](const SeenStatus& s) { return s.aircraft == 1 && s.samples_seen == sent_good; }, seconds(5));
  ASSERT_TRUE(one);
  EXPECT_TRUE(one->rejected.empty());
  EXPECT_EQ(one->gaps, 0);

  // A new aircraft gets the initial model; a fourth is beyond max_aircraft: refused, counted.
  write(Sample(3, 0));
  const auto three = console.Status([](const SeenStatus& s) { return s.aircraft == 3; }, seconds(5));
  ASSERT_TRUE(three);
  EXPECT_EQ(three->current_model, "B4");
  EXPECT_EQ(three->state, augur_wire_MONITOR_WARMING_UP);
  write(Sample(4, 0));
  const std::int64_t expected_rejected = 1 + 2 + 1 + after->rejected.at(augur_wire_REJECT_RATE) + 1;
  const auto health = console.Health(
      [&](const SeenHealth& h) { return h.process_id == service.pid() && h.samples_rejected == expected_rejected; },
      seconds(5));
  ASSERT_TRUE(health) << service.Output();
  EXPECT_EQ(health->aircraft, 3);
  EXPECT_EQ(health->errors, 0);
  for (const auto& s : console.statuses) EXPECT_NE(s.aircraft, 4);
  EXPECT_NE(service.Output().find("aircraft 4: refused: already monitoring max_aircraft = 3"), std::string::npos);
}

TEST_F(BadInputTest, AFeedThatFallsSilentWithItsPublisherAliveIsStaleAfterTheDeadlineAndLiveAgainOnItsNextSample) {
  ChildProcess service = Service({});  // stale_after_s 10, the Telemetry deadline
  ServiceObserver console(DomainId());
  AwaitUp(console, service);
  const dds_entity_t writer = Writer(console.participant());
  for (int k = 0; k < 5; ++k) {
    const auto t = Sample(9, k);
    ASSERT_EQ(dds_write(writer, &t), 0);
  }
  ASSERT_TRUE(console.Status([](const SeenStatus& s) { return s.aircraft == 9 && s.samples_seen == 5; }, seconds(5)));
  const auto silent_since = std::chrono::steady_clock::now();
  const auto stale = console.Status(
      [](const SeenStatus& s) { return s.aircraft == 9 && s.feed == augur_wire_FEED_STALE; }, seconds(20));
  ASSERT_TRUE(stale) << service.Output();
  EXPECT_GE(std::chrono::steady_clock::now() - silent_since, std::chrono::seconds(9))
      << "stale only once the 10 s deadline passed";
  EXPECT_EQ(stale->samples_seen, 5);
  const auto t = Sample(9, 5);
  ASSERT_EQ(dds_write(writer, &t), 0);
  ASSERT_TRUE(console.Status(
      [](const SeenStatus& s) { return s.aircraft == 9 && s.feed == augur_wire_FEED_LIVE && s.samples_seen == 6; },
      seconds(5)));
}

TEST_F(ServiceTest, ARestartedServiceResumesMonitoringTheFlight) {
  ServiceObserver console(DomainId());
  std::optional<ChildProcess> first(Service({}, "first.log"));
  AwaitUp(console, *first);
  ChildProcess publisher = Publisher(3, {"--tmx", "100000", "--speed", "300"});
  ASSERT_TRUE(console.Status(
      [](const SeenStatus& s) { return s.aircraft == 3 && s.state == augur_wire_MONITOR_NOMINAL; }, seconds(30)))
      << first->Output();
  ASSERT_TRUE(first->Signal(SIGTERM));
  ASSERT_EQ(first->Wait(std::chrono::seconds(15)), 0) << first->Output();

  ChildProcess second = Service({}, "second.log");
  AwaitUp(console, second);
  // The new instance starts the aircraft afresh (its count restarts), warms up on the
  // live feed and forecasts again.
  ASSERT_TRUE(console.Status(
      [](const SeenStatus& s) { return s.aircraft == 3 && s.state == augur_wire_MONITOR_WARMING_UP; }, seconds(20)))
      << second.Output();
  const auto resumed = console.Status(
      [](const SeenStatus& s) { return s.aircraft == 3 && s.state == augur_wire_MONITOR_NOMINAL; }, seconds(30));
  ASSERT_TRUE(resumed) << second.Output();
  EXPECT_EQ(resumed->feed, augur_wire_FEED_LIVE);
  EXPECT_TRUE(publisher.Running()) << "the publisher never noticed";
}

TEST_F(BadInputTest, TwoInstancesOnTwoPartitionsSplitTheFleetWithoutOverlap) {
  ChildProcess a = Service({"--partitions", "fleet-a", "--service-id", "1"}, "a.log");
  ChildProcess b = Service({"--partitions", "fleet-b", "--service-id", "2"}, "b.log");
  ServiceObserver console(DomainId());
  AwaitUp(console, a);
  AwaitUp(console, b);
  // Publishers in each partition: aircraft 1, 2 in fleet-a, 3, 4 in fleet-b.
  const auto writer_in = [&](const char* partition) {
    dds_qos_t* qos = dds_create_qos();
    dds_qset_partition1(qos, partition);
    const dds_entity_t publisher = dds_create_publisher(console.participant(), qos, nullptr);
    dds_delete_qos(qos);
    dds_qos_t* telemetry = augur_wire_telemetry_qos();
    dds_qset_history(telemetry, DDS_HISTORY_KEEP_ALL, 0);
    const dds_entity_t topic = dds_create_topic(console.participant(), &augur_wire_Telemetry_desc,
                                                AUGUR_WIRE_TELEMETRY_TOPIC, telemetry, nullptr);
    const dds_entity_t writer = dds_create_writer(publisher, topic, telemetry, nullptr);
    dds_delete_qos(telemetry);
    return writer;
  };
  const dds_entity_t fleet_a = writer_in("fleet-a"), fleet_b = writer_in("fleet-b");
  for (int k = 0; k < 20; ++k)
    for (int aircraft = 1; aircraft <= 4; ++aircraft) {
      const auto t = Sample(aircraft, k);
      ASSERT_EQ(dds_write(aircraft <= 2 ? fleet_a : fleet_b, &t), 0);
    }
  for (int aircraft = 1; aircraft <= 4; ++aircraft)
    ASSERT_TRUE(console.Status([&](const SeenStatus& s) { return s.aircraft == aircraft && s.samples_seen == 20; },
                               seconds(10)))
        << "aircraft " << aircraft;
  for (const auto& s : console.statuses) EXPECT_EQ(s.service_id, s.aircraft <= 2 ? 1 : 2) << "aircraft " << s.aircraft;
  for (int id : {1, 2})
    EXPECT_TRUE(console.Health([&](const SeenHealth& h) { return h.service_id == id && h.aircraft == 2; }, seconds(5)))
        << "service " << id;
}

// A curator's change under a running service: the aircraft being watched meanwhile goes
// on with its model.
TEST_F(ServiceTest, AChangedLibraryIsReloadedWhileAnAircraftIsWatched) {
  ChildProcess service = Service({});
  ServiceObserver console(DomainId());
  AwaitUp(console, service);
  ChildProcess publisher = Publisher(5, {"--tmx", "100000", "--speed", "300"});
  const auto before = console.Status(
      [](const SeenStatus& s) { return s.aircraft == 5 && s.state == augur_wire_MONITOR_NOMINAL; }, seconds(30));
  ASSERT_TRUE(before) << publisher.Output();

  const ToolRun disable = RunTool(AUGUR_LIBRARY_BIN, "disable B13 --db " + Library());
  ASSERT_EQ(disable.exit_code, 0) << disable.output;
  const auto changed = console.Health([](const SeenHealth& h) { return h.library_version == 2; }, seconds(10));
  ASSERT_TRUE(changed) << service.Output();
  EXPECT_EQ(changed->models_enabled, 4);  // the thesis's five, B13 disabled
  EXPECT_EQ(changed->errors, 0) << service.Output();
  EXPECT_NE(service.Output().find("library reloaded: version 2, 4 models enabled"), std::string::npos);
  const auto after = console.Status(
      [&](const SeenStatus& s) { return s.aircraft == 5 && s.samples_seen > before->samples_seen + 100; }, seconds(10));
  ASSERT_TRUE(after) << service.Output();
  EXPECT_EQ(after->state, augur_wire_MONITOR_NOMINAL);
  EXPECT_EQ(after->current_model, "B4");
  EXPECT_EQ(after->feed, augur_wire_FEED_LIVE);
}

TEST_F(ServiceTest, UnderSystemdItReportsReadyOnTheNotifySocket) {
  NotifySocket notify(Path("notify.sock"));
  ChildProcess service(AUGUR_SERVICE_BIN, {"--library", Library(), "--domain", Domain()},
                       {{"NOTIFY_SOCKET", notify.path()}});
  const auto message = notify.Next(std::chrono::seconds(15));
  ASSERT_TRUE(message) << service.Output();
  EXPECT_NE(message->text.find("READY=1"), std::string::npos) << message->text;
}

TEST_F(ServiceTest, StartUpErrorsSayWhatAndExitWithTheDocumentedCodes) {
  EXPECT_EQ(RunTool(AUGUR_SERVICE_BIN, "--help").exit_code, 0);
  const ToolRun unknown = RunTool(AUGUR_SERVICE_BIN, "--library x --frobnicate");
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_NE(unknown.output.find("--frobnicate"), std::string::npos) << unknown.output;
  const ToolRun missing = RunTool(AUGUR_SERVICE_BIN, "--library " + Path("none.db") + " --domain " + Domain());
  EXPECT_EQ(missing.exit_code, 3);
  EXPECT_NE(missing.output.find("none.db"), std::string::npos) << missing.output;
  const ToolRun no_model =
      RunTool(AUGUR_SERVICE_BIN, "--library " + Library() + " --initial-model B9 --domain " + Domain());
  EXPECT_EQ(no_model.exit_code, 3);
  EXPECT_NE(no_model.output.find("initial_model B9 is not an enabled model"), std::string::npos) << no_model.output;
  {
    std::ofstream file(Path("augur.conf"));
    file << "library: \"" << Library() << "\"\nservice_id: 7\nstale_after_s: 30\n";
  }
  const ToolRun check = RunTool("AUGUR_SERVICE_ID=8 " + std::string(AUGUR_SERVICE_BIN),
                                "--config " + Path("augur.conf") + " --check-config");
  EXPECT_EQ(check.exit_code, 0) << check.output;
  EXPECT_NE(check.output.find("service_id: 8"), std::string::npos) << "the environment overrides the file";
  EXPECT_NE(check.output.find("stale_after_s: 30"), std::string::npos) << check.output;
  {
    std::ofstream file(Path("bad.conf"));
    file << "library: \"x\"\nstale_after: 30\n";
  }
  const ToolRun bad = RunTool(AUGUR_SERVICE_BIN, "--config " + Path("bad.conf") + " --check-config");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.output.find("bad.conf:2:"), std::string::npos) << bad.output;
}

}  // namespace
}  // namespace augur::testing
