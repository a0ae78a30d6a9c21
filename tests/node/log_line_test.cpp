// The service's log (service_log.h LogLine): one line per event, whatever the event
// quotes from a library or the wire.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "service_log.h"
#include "terminal_safe.h"

namespace augur::service::node {
namespace {

TEST(ServiceLog, ALineQuotingALibraryShowsItsControlsAndStaysOneLine) {
  ::testing::internal::CaptureStderr();
  LogLine("library: skipped model 'X': variables[0] 'l\x1b]0;pwned\x07\n2026-01-01T00:00:00Z augur-service: forged'");
  const std::string log = ::testing::internal::GetCapturedStderr();
  EXPECT_TRUE(testing::NothingActsOnATerminal(log));
  EXPECT_EQ(std::count(log.begin(), log.end(), '\n'), 1) << log;
  EXPECT_NE(log.find(R"( augur-service: library: skipped model 'X': variables[0] 'l\x1b]0;pwned\x07\n2026-)"),
            std::string::npos)
      << log;
}

}  // namespace
}  // namespace augur::service::node
