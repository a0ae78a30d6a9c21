// The health thread's judgement of the ingest thread (service/node/ingest_watch.h) on a
// manual monotonic clock: the age of the last turn, the stall beyond its bound, the
// watchdog's pings only while ingest turns, and one log line per change.
#include "ingest_watch.h"

#include <gtest/gtest.h>

namespace augur::service::node {
namespace {

using std::chrono::milliseconds;
using std::chrono::seconds;

const MonotonicTime kStart = MonotonicTime(seconds(1000));

TEST(IngestWatch, ATurnEndedRecentlyIsFreshAndItsAgeIsTheTimeSince) {
  IngestWatch watch(seconds(5), std::nullopt);
  const auto j = watch.Judge(kStart, kStart + milliseconds(80));
  EXPECT_EQ(j.age, milliseconds(80));
  EXPECT_FALSE(j.stalled);
  EXPECT_FALSE(j.ping) << "no watchdog, no ping";
  EXPECT_FALSE(j.change);
  EXPECT_EQ(watch.Judge(kStart + seconds(1), kStart).age, seconds(0)) << "a turn that ended after now is 0 s old";
}

TEST(IngestWatch, ATurnOlderThanTheBoundIsAStallLoggedOnceAndTheTurnAfterItsLengthLogged) {
  IngestWatch watch(seconds(5), std::nullopt);
  EXPECT_FALSE(watch.Judge(kStart, kStart + seconds(5)).stalled) << "5 s is the bound itself";
  const auto stalled = watch.Judge(kStart, kStart + seconds(5) + milliseconds(1));
  EXPECT_TRUE(stalled.stalled);
  ASSERT_TRUE(stalled.change);
  EXPECT_EQ(*stalled.change,
            "ingest stalled: no turn completed for 5.0 s; no aircraft is monitored until it turns again");
  const auto still = watch.Judge(kStart, kStart + seconds(65));
  EXPECT_TRUE(still.stalled);
  EXPECT_EQ(still.age, seconds(65));
  EXPECT_FALSE(still.change) << "once per stall";
  // The turn that was stuck ends at 66 s.
  const auto again = watch.Judge(kStart + seconds(66), kStart + seconds(66) + milliseconds(10));
  EXPECT_FALSE(again.stalled);
  ASSERT_TRUE(again.change);
  EXPECT_EQ(*again.change, "ingest turning again: its turn took 66.0 s");
  EXPECT_FALSE(watch.Judge(kStart + seconds(66), kStart + seconds(67)).change);
}

TEST(IngestWatch, TheWatchdogIsPingedOncePerPeriodWhileIngestTurnsAndNeverWhileStalled) {
  IngestWatch watch(seconds(5), seconds(7));  // WatchdogSec=15s: a ping every 7.5 s
  EXPECT_EQ(watch.next_ping(), MonotonicTime{}) << "the first is due at once";
  EXPECT_TRUE(watch.Judge(kStart, kStart).ping);
  EXPECT_EQ(watch.next_ping(), kStart + seconds(7));
  EXPECT_FALSE(watch.Judge(kStart + seconds(6), kStart + seconds(6)).ping) << "not yet due";
  EXPECT_TRUE(watch.Judge(kStart + seconds(7), kStart + seconds(7)).ping);
  // Ingest's last turn ends at 7 s; at 12.5 s it is stalled: no ping from then on.
  const auto stalled = watch.Judge(kStart + seconds(7), kStart + milliseconds(14500));
  EXPECT_TRUE(stalled.stalled);
  EXPECT_FALSE(stalled.ping);
  EXPECT_NE(stalled.change->find("systemd's watchdog is no longer told the service is alive"), std::string::npos);
  EXPECT_FALSE(watch.Judge(kStart + seconds(7), kStart + seconds(30)).ping);
  EXPECT_EQ(watch.next_ping(), std::nullopt) << "none is due: the health thread need not wake for one";
  // Turning again, it pings at once: the last ping is long past its period.
  EXPECT_TRUE(watch.Judge(kStart + seconds(31), kStart + seconds(31)).ping);
}

}  // namespace
}  // namespace augur::service::node
