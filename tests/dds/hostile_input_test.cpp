// augur-service against a hostile or broken publisher (issue "Nothing a publisher ...
// stops the service"): sample times that once stalled the single ingest thread for
// minutes or for ever, a sample ahead in time that once got an aircraft's whole real
// feed refused, and a flood of fake aircraft ids that once filled max_aircraft. The
// service is the real process on loopback; this process is the third party.
#include <dds/dds.h>
#include <gtest/gtest.h>
#include <signal.h>

#include <algorithm>
#include <chrono>
#include <iostream>
#include <optional>
#include <string>
#include <thread>

#include "augur.h"
#include "augur_system.h"
#include "service_observer.h"
#include "third_party_writer.h"

namespace augur::testing {
namespace {

using std::chrono::milliseconds;
using std::chrono::seconds;
using Clock = std::chrono::steady_clock;

class HostileInputTest : public AugurSystemTest {
 protected:
  void SetUp() override {
    AugurSystemTest::SetUp();
    service_.emplace(Service({}));
    observer_.emplace(DomainId());
    ASSERT_TRUE(observer_->ServiceUp(service_->pid(), seconds(15))) << service_->Output();
    writer_ = ThirdPartyWriter(observer_->participant());
  }
  void Write(const augur_wire_Telemetry& sample) { ASSERT_EQ(dds_write(writer_, &sample), 0); }

  // The status of `aircraft` once it has `seen` accepted and `refused` refused samples.
  std::optional<SeenStatus> Settled(int aircraft, std::int64_t seen, std::int64_t refused) {
    return observer_->Status(
        [&](const SeenStatus& s) {
          std::int64_t rejected = 0;
          for (const auto& [cause, n] : s.rejected) rejected += n;
          return s.aircraft == aircraft && s.samples_seen == seen && rejected == refused;
        },
        seconds(10));
  }

  std::optional<ChildProcess> service_;
  std::optional<ServiceObserver> observer_;
  dds_entity_t writer_ = 0;
};

TEST_F(HostileInputTest, TimesFarAheadOrOutOfRangeAreRefusedWithoutDelayingAnyoneAndSigtermStillStops) {
  // Aircraft 2 flies on at 50 Hz; aircraft 1 sends 1e300 s and 2.4e11 s among its
  // samples (the grid resampler once walked every instant up to them: 65 s and for
  // ever), aircraft 3 starts at -1e300 s, then 0. After each hostile sample a probe (a
  // new aircraft id, whose MonitorStatus the service writes as it takes the sample)
  // times the ingest thread: from this process's write of the probe to the service's
  // write of its status (the source timestamps, one host's clock).
  int probe = 100;
  double worst_probe_ms = 0;
  const auto timed_probe = [&] {
    const dds_time_t written = dds_time();
    Write(TelemetryAt(probe, 0));
    const int id = probe++;
    const auto status = observer_->Status([&](const SeenStatus& s) { return s.aircraft == id; }, seconds(10));
    ASSERT_TRUE(status) << "the probe after a hostile sample was never taken: " << service_->Output();
    worst_probe_ms = std::max(worst_probe_ms, static_cast<double>(status->written - written) / 1e6);
  };
  const double hostile[] = {1e300, 2.4e11};
  int sent_two = 0;
  for (int k = 0; k < 100; ++k) {
    Write(TelemetryAt(2, k * 0.02));
    ++sent_two;
    Write(TelemetryAt(1, k));
    if (k == 30 || k == 60) {
      Write(TelemetryAt(1, hostile[k / 30 - 1]));
      timed_probe();
    }
    if (k == 80) {
      Write(TelemetryAt(3, -1e300));
      timed_probe();
      Write(TelemetryAt(3, 0));
    }
  }
  EXPECT_LT(worst_probe_ms, 100) << "a hostile sample held up the ingest thread";
  std::cout << "[   INFO   ] the slowest probe after a hostile sample: " << worst_probe_ms << " ms\n";

  const auto two = Settled(2, sent_two, 0);
  ASSERT_TRUE(two) << service_->Output();
  const auto one = Settled(1, 100, 2);
  ASSERT_TRUE(one) << service_->Output();
  EXPECT_EQ(one->rejected.at(augur_wire_REJECT_TIME_RANGE), 2);
  const auto three = Settled(3, 1, 1);
  ASSERT_TRUE(three) << service_->Output();
  EXPECT_EQ(three->rejected.at(augur_wire_REJECT_TIME_RANGE), 1);
  EXPECT_NE(service_->Output().find("aircraft 1: refused a sample (time out of range, 1st): t = 1e+300 s is beyond"),
            std::string::npos)
      << service_->Output();

  const auto signalled = Clock::now();
  ASSERT_TRUE(service_->Signal(SIGTERM));
  EXPECT_EQ(service_->Wait(seconds(2)), 0) << "SIGTERM did not stop the service within 2 s";
  EXPECT_LT(Clock::now() - signalled, seconds(2));
}

TEST_F(HostileInputTest, OneSampleAheadInTimeDoesNotGetTheRealFeedRefused) {
  // Aircraft 5: one sample an hour and a second ahead, refused as a jump; the real
  // feed goes on untouched. Aircraft 6: one 30 minutes ahead (within max_time_jump_s,
  // taken as a gap): the real feed's next two samples are refused, the third restarts
  // the time base and the feed is taken again.
  for (int t = 0; t < 20; ++t) {
    Write(TelemetryAt(5, t));
    Write(TelemetryAt(6, t));
  }
  Write(TelemetryAt(5, 19 + 3601));
  Write(TelemetryAt(6, 19 + 1800));
  for (int t = 20; t < 40; ++t) {
    Write(TelemetryAt(5, t));
    Write(TelemetryAt(6, t));
  }
  const auto five = Settled(5, 40, 1);
  ASSERT_TRUE(five) << service_->Output();
  EXPECT_EQ(five->rejected.at(augur_wire_REJECT_TIME_JUMP), 1);
  EXPECT_EQ(five->gaps, 0);
  const auto six = Settled(6, 20 + 1 + 18, 2);
  ASSERT_TRUE(six) << service_->Output();
  EXPECT_EQ(six->rejected.at(augur_wire_REJECT_NOT_INCREASING), 2);
  EXPECT_EQ(six->gaps, 2);  // the sample ahead, and the restart
  EXPECT_NE(service_->Output().find("aircraft 6: 3 samples in a row agree on t = 22 s, after 1819 s: the feed's time "
                                    "base restarted"),
            std::string::npos)
      << service_->Output();
}

TEST_F(HostileInputTest, AFloodOfFakeAircraftIdsDoesNotKeepARealNewAircraftOut) {
  // 20,000 one-shot ids as fast as this process writes them (0.46 s when measured):
  // admitted at max_new_aircraft_rate_hz (100 a second after a first second's 100),
  // the rest refused and counted in ServiceHealth.
  for (int id = 100000; id < 120000; ++id) Write(TelemetryAt(id, 0));
  ASSERT_EQ(dds_wait_for_acks(writer_, DDS_SECS(20)), 0) << "the service did not take the flood";
  // A real aircraft after it, at 10 Hz: monitored from its first sample, or at worst its
  // second (README: within 1 / max_new_aircraft_rate_hz of the flood's end, else on
  // the second chance).
  const auto first_sent = Clock::now();
  for (int k = 0; k < 10; ++k) {
    Write(TelemetryAt(7, k * 0.1));
    std::this_thread::sleep_for(milliseconds(100));
  }
  const auto seven =
      observer_->Status([](const SeenStatus& s) { return s.aircraft == 7 && s.samples_seen >= 9; }, seconds(10));
  ASSERT_TRUE(seven) << service_->Output();
  EXPECT_LT(Clock::now() - first_sent, seconds(3));
  const auto health = observer_->Health(
      [&](const SeenHealth& h) { return h.process_id == service_->pid() && h.new_aircraft_refused > 0; }, seconds(5));
  ASSERT_TRUE(health) << service_->Output();
  EXPECT_GE(health->new_aircraft_refused, 20000 - 100 - 200);  // however long the flood took, < 2 s
  EXPECT_LT(health->aircraft, 400);
  // A fake, or aircraft 7's first sample when the service was still taking the flood.
  const int last = health->last_refused_aircraft;
  EXPECT_TRUE(last == 7 || (last >= 100000 && last < 120000)) << last;
  EXPECT_NE(service_->Output().find("refused for now: new aircraft come faster than max_new_aircraft_rate_hz = 100 Hz"),
            std::string::npos);
}

}  // namespace
}  // namespace augur::testing
