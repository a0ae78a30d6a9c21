// The plain-C third-party publisher (clients/c-publisher) against the real service: both
// run as separate processes on the loopback configuration in a domain id of their own,
// and this process watches the service's MonitorStatus as a console would
// (tests/dds/service_observer.h). The service monitors the C program's aircraft with
// exactly the samples the program says it published, none refused.
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <optional>
#include <regex>
#include <string>
#include <vector>

#include "augur_system.h"
#include "service_observer.h"

namespace augur::testing {
namespace {

using std::chrono::seconds;

// "published N samples" from the C program's last line.
std::optional<long> Published(const std::string& output) {
  static const std::regex line(R"(augur-c-publisher: published (\d+) samples of aircraft)");
  std::smatch match;
  if (!std::regex_search(output, match, line)) return std::nullopt;
  return std::stol(match[1].str());
}

class CPublisherTest : public AugurSystemTest {
 protected:
  void AwaitUp(ServiceObserver& observer, const ChildProcess& service) {
    ASSERT_TRUE(observer.ServiceUp(service.pid(), seconds(15))) << "the service never reported: " << service.Output();
  }
  // The service's view of `aircraft` once it has seen `samples`.
  std::optional<SeenStatus> Seen(ServiceObserver& observer, int aircraft, long samples) {
    return observer.Status([&](const SeenStatus& s) { return s.aircraft == aircraft && s.samples_seen == samples; },
                           seconds(10));
  }
};

TEST_F(CPublisherTest, TheServiceMonitorsTheAircraftWithEverySampleItPublishedAndNoneRefused) {
  ChildProcess service = Service();
  ServiceObserver console(DomainId());
  AwaitUp(console, service);
  // 300 samples of a steady B4 cruise at 100 Hz: 3 s.
  ChildProcess publisher(AUGUR_C_PUBLISHER_BIN, {"-d", Domain(), "-a", "21", "-n", "300", "-r", "100"}, {},
                         Path("c_publisher.log"));
  ASSERT_EQ(publisher.Wait(seconds(30)), 0) << publisher.Output();
  const std::optional<long> published = Published(publisher.Output());
  ASSERT_EQ(published, 300) << publisher.Output();

  const auto status = Seen(console, 21, *published);
  ASSERT_TRUE(status) << service.Output();
  EXPECT_TRUE(status->rejected.empty()) << "no sample refused";
  EXPECT_EQ(status->gaps, 0);
  EXPECT_EQ(status->current_model, "B4");
  EXPECT_NE(service.Output().find("aircraft 21: "), std::string::npos) << service.Output();
}

TEST_F(CPublisherTest, SigintEndsThePublisherCleanlyWithEverySampleItCountedDelivered) {
  ChildProcess service = Service();
  ServiceObserver console(DomainId());
  AwaitUp(console, service);
  // The domain from the environment this time; a cruise far longer than the test.
  ChildProcess publisher(AUGUR_C_PUBLISHER_BIN, {"-a", "22", "-n", "1000000", "-r", "50"}, {{"AUGUR_DOMAIN", Domain()}},
                         Path("c_publisher.log"));
  ASSERT_TRUE(console.Status([](const SeenStatus& s) { return s.aircraft == 22 && s.samples_seen >= 20; }, seconds(20)))
      << publisher.Output();
  ASSERT_TRUE(publisher.Signal(SIGINT));
  ASSERT_EQ(publisher.Wait(seconds(10)), 0) << publisher.Output();
  EXPECT_NE(publisher.Output().find("stopped by a signal"), std::string::npos) << publisher.Output();
  const std::optional<long> published = Published(publisher.Output());
  ASSERT_TRUE(published) << publisher.Output();
  const auto status = Seen(console, 22, *published);
  ASSERT_TRUE(status) << "every sample the program counted reached the service: " << publisher.Output();
  EXPECT_TRUE(status->rejected.empty());
}

}  // namespace
}  // namespace augur::testing
