// augur-service loading a library that holds a model it cannot run, written into the
// file behind augur-library's back: as the initial model the service refuses to start,
// naming the model and the field; as any other model it starts without it.
#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>

#include "augur_system.h"
#include "behind_the_back.h"

namespace augur::testing {
namespace {

using std::chrono::seconds;

class ServiceLoad : public AugurSystemTest {
 protected:
  void BreakInterval(const std::string& model) {
    library::testing::Sql(Library(), "UPDATE model SET sampling_interval_s = 1e-300 WHERE name = '" + model + "'");
  }
};

TEST_F(ServiceLoad, ABadInitialModelStopsTheStartNamingTheModelAndTheField) {
  BreakInterval("B4");
  ChildProcess service = Service();
  const auto code = service.Wait(seconds(20));
  ASSERT_TRUE(code.has_value()) << "the service started: " << service.Output();
  EXPECT_EQ(*code, 3) << service.Output();  // cannot start
  EXPECT_NE(service.Output().find("initial_model B4 is refused by the library " + Library() +
                                  ": model 'B4': sampling_interval_s must be 0.1..60 s, the intervals the monitor "
                                  "runs; got 1e-300"),
            std::string::npos)
      << service.Output();
}

TEST_F(ServiceLoad, AnotherBadModelIsSkippedAndLoggedAndTheServiceRuns) {
  BreakInterval("B747");
  ChildProcess service = Service();
  EXPECT_TRUE(AwaitOutput(service, "library: skipped model 'B747': sampling_interval_s must be", seconds(20)))
      << service.Output();
  EXPECT_TRUE(AwaitOutput(service, "listening on domain", seconds(20))) << service.Output();
  service.Signal(SIGTERM);
  EXPECT_EQ(service.Wait(seconds(10)), 0) << service.Output();
}

}  // namespace
}  // namespace augur::testing
