// The real Augur processes for the integration and end-to-end tests: a library
// bootstrapped afresh per test, the loopback-only Cyclone configuration, a DDS domain
// id of the test's own, and augur-service, augur-plant publish and augur-console as
// separate processes (ChildProcess), their output in the test's folder.
//
// The binaries' paths come from the compile definitions that tests/CMakeLists.txt's
// augur_test_uses_processes() sets.
//
// Thread safety: one test thread.
#pragma once

#include <dds/dds.h>
#include <unistd.h>

#include <chrono>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "child_process.h"
#include "process.h"
#include "test_domain.h"

namespace augur::testing {

// The flights the system tests fly: not the library's training seed (555), so what
// they see is what a new flight gets (the demo's seed, deploy/demo.sh).
inline constexpr int kFlightSeed = 559;

class AugurSystemTest : public TempDirTest {
 protected:
  void SetUp() override {
    TempDirTest::SetUp();
    setenv("CYCLONEDDS_URI", "file://" AUGUR_LOOPBACK_CONFIG, 1);
    const ToolRun bootstrap = RunTool(AUGUR_LIBRARY_BIN, "bootstrap --db " + Library() + BootstrapOptions());
    ASSERT_EQ(bootstrap.exit_code, 0) << bootstrap.output;
  }

  // What the library is bootstrapped with, after --db (none: the thesis's library).
  virtual std::string BootstrapOptions() const { return ""; }

  dds_domainid_t DomainId() const { return TestDomain(); }
  std::string Domain() const { return std::to_string(DomainId()); }
  std::string Library() const { return Path("library.db"); }

  // The service, reporting every half second so the tests need not wait long.
  ChildProcess Service(std::vector<std::string> settings = {}, const std::string& log = "service.log") {
    std::vector<std::string> arguments = {"--library",         Library(), "--domain",          Domain(),
                                          "--status-period-s", "0.5",     "--health-period-s", "0.5",
                                          "--library-poll-s",  "0.5"};
    arguments.insert(arguments.end(), settings.begin(), settings.end());
    return ChildProcess(AUGUR_SERVICE_BIN, arguments, {}, Path(log));
  }

  // One B4 flight of the plant as augur-eval flies it (INPT 4, CINT 1 s, seed
  // kFlightSeed), published.
  ChildProcess Publisher(int aircraft, std::vector<std::string> flight, const std::string& log = "publisher.log") {
    std::vector<std::string> arguments = {
        "publish", "--domain", Domain(), "--aircraft-id", std::to_string(aircraft),    "--inpt",
        "4",       "--cint",   "1",      "--seed",        std::to_string(kFlightSeed), "--wait-for-service",
        "20"};
    arguments.insert(arguments.end(), flight.begin(), flight.end());
    return ChildProcess(AUGUR_PLANT_BIN, arguments, {}, Path(log));
  }

  ChildProcess Console(std::vector<std::string> arguments, const std::string& log = "console.txt") {
    arguments.insert(arguments.end(), {"--domain", Domain()});
    return ChildProcess(AUGUR_CONSOLE_BIN, arguments, {}, Path(log));
  }
};

// Waits until `process`'s output holds `text` (looked at every 50 ms: the output is a
// file the child writes).
inline bool AwaitOutput(const ChildProcess& process, const std::string& text, std::chrono::seconds patience) {
  const auto deadline = std::chrono::steady_clock::now() + patience;
  for (;;) {
    if (process.Output().find(text) != std::string::npos) return true;
    if (std::chrono::steady_clock::now() >= deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
}

// One `augur-console --follow` line: "<time> <topic> key=value ...", values bare or
// "quoted" with \" and \\ escaped.
struct FollowLine {
  std::string topic;
  std::map<std::string, std::string> fields;
  std::string Field(const std::string& key) const {
    const auto it = fields.find(key);
    return it == fields.end() ? "" : it->second;
  }
};

inline std::vector<FollowLine> ParseFollow(const std::string& output) {
  std::vector<FollowLine> lines;
  std::istringstream in(output);
  for (std::string text; std::getline(in, text);) {
    std::size_t at = text.find(' ');
    if (at == std::string::npos) continue;
    const std::size_t topic_end = text.find(' ', at + 1);
    FollowLine line{text.substr(at + 1, topic_end - at - 1), {}};
    for (at = topic_end; at != std::string::npos && at < text.size();) {
      while (at < text.size() && text[at] == ' ') ++at;
      const std::size_t eq = text.find('=', at), blank = text.find(' ', at);
      if (eq == std::string::npos || (blank != std::string::npos && blank < eq)) {  // an event word
        at = blank;
        continue;
      }
      std::string key = text.substr(at, eq - at), value;
      at = eq + 1;
      if (at < text.size() && text[at] == '"') {
        for (++at; at < text.size() && text[at] != '"'; ++at) value += text[at] == '\\' ? text[++at] : text[at];
        ++at;
      } else {
        const std::size_t end = text.find(' ', at);
        value = text.substr(at, end - at);
        at = end;
      }
      line.fields[key] = value;
    }
    lines.push_back(std::move(line));
  }
  return lines;
}

}  // namespace augur::testing
