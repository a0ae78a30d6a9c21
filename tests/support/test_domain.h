// A DDS domain id of this test process's own, so that the test processes ctest runs at
// once never hear each other's services, whatever their process ids.
//
// The process claims the first free id from a pid-derived start with an exclusive flock
// on /tmp/augur-test-domain-<id>.lock (always /tmp: every test process must look in the
// same place). The lock goes with the process, even a killed one, so nothing is left to
// clean up; the descriptor is not inherited, so a child that outlives its test holds no
// claim. The services, publishers and consoles a test starts are told the id.
#pragma once

#include <dds/dds.h>
#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <stdexcept>
#include <string>

namespace augur::testing {

// 1..230: the ids whose ports stay well below 65536.
inline dds_domainid_t TestDomain() {
  static const dds_domainid_t claimed = [] {
    constexpr int kIds = 230;
    for (int k = 0; k < kIds; ++k) {
      const int id = 1 + (static_cast<int>(getpid()) + k) % kIds;
      const std::string path = "/tmp/augur-test-domain-" + std::to_string(id) + ".lock";
      // Read-only is enough for flock, and opens a file another user created.
      const int fd = ::open(path.c_str(), O_RDONLY | O_CREAT | O_CLOEXEC, 0666);
      if (fd < 0) continue;
      if (::flock(fd, LOCK_EX | LOCK_NB) == 0) return static_cast<dds_domainid_t>(id);  // kept open: the claim
      ::close(fd);
    }
    throw std::runtime_error("no free DDS domain id in 1..230 for this test (/tmp/augur-test-domain-*.lock)");
  }();
  return claimed;
}

}  // namespace augur::testing
