// deploy/augur-service.service as systemd would run it: `systemd-analyze security
// --offline=yes` rates what the service could do if it were taken over (0 is the most
// confined, 10 the least; issue 13 asks for 2.5 at most), and the unit keeps the
// watchdog and the limits the service relies on. Where systemd-analyze is missing the
// score test is skipped, saying so.
#include <gtest/gtest.h>

#include <cstdlib>
#include <regex>
#include <string>

#include "process.h"

namespace augur::testing {
namespace {

TEST(ServiceUnit, SystemdAnalyzeRatesItsExposureAtMostTwoAndAHalf) {
  if (std::system("command -v systemd-analyze > /dev/null 2>&1") != 0)
    GTEST_SKIP() << "systemd-analyze is not installed (deploy/install-deps.sh installs systemd)";
  const ToolRun run = RunTool("systemd-analyze", "security --offline=yes " AUGUR_SERVICE_UNIT);
  std::smatch score;
  const std::regex overall("Overall exposure level for augur-service\\.service: ([0-9.]+)");
  ASSERT_TRUE(std::regex_search(run.output, score, overall)) << run.output;
  EXPECT_LE(std::stod(score[1]), 2.5) << run.output;
}

TEST(ServiceUnit, RunsUnderTheWatchdogAsItsOwnUserWithinAMemoryLimit) {
  const std::string unit = ReadFile(AUGUR_SERVICE_UNIT);
  for (const char* line : {"\nType=notify\n", "\nWatchdogSec=15s\n", "\nRestart=on-failure\n",
                           "\nMemoryMax=", "\nUser=augur\n", "\nStateDirectory=augur\n", "\nNoNewPrivileges=yes\n",
                           "\nCapabilityBoundingSet=\n", "\nProtectSystem=strict\n"})
    EXPECT_NE(unit.find(line), std::string::npos) << line;
}

}  // namespace
}  // namespace augur::testing
