// Being a user without privileges, for the tests of permissions: root may write any
// file whatever its mode, so as root a test runs the tool, or a forked child, as
// nobody (uid and gid 65534); as any other user, as itself, whose own modes bind it.
//
// Thread safety: DropPrivileges() changes the whole process (call it in a forked child).
#pragma once

#include <grp.h>
#include <unistd.h>

#include <cstdlib>
#include <string>

namespace augur::testing {

inline constexpr uid_t kNobody = 65534;

// The shell prefix that runs a command as that user: setpriv under root (empty when
// setpriv is missing: UnprivilegedShellAvailable() says so), nothing otherwise.
inline std::string AsUnprivileged() {
  if (::geteuid() != 0) return "";
  return "setpriv --reuid=" + std::to_string(kNobody) + " --regid=" + std::to_string(kNobody) + " --clear-groups ";
}
inline bool UnprivilegedShellAvailable() {
  return ::geteuid() != 0 || std::system("command -v setpriv > /dev/null 2>&1") == 0;
}

// In a forked child: becomes nobody when root. False when that failed.
inline bool DropPrivileges() {
  if (::geteuid() != 0) return true;
  return ::setgroups(0, nullptr) == 0 && ::setgid(kNobody) == 0 && ::setuid(kNobody) == 0;
}

}  // namespace augur::testing
