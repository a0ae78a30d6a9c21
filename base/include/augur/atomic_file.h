// Writing a file whole or not at all: the bytes go to a fresh temporary file beside
// `path` (mkstemp), which is flushed to disk and renamed over `path` only when every
// byte is written; on any failure the temporary file is removed and `path` is as it
// was. Also: checking that what a tool printed really reached its output.
//
// Thread safety: reentrant.
#pragma once

#include <fcntl.h>
#include <stdlib.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <string>
#include <string_view>

#include "augur/status.h"

namespace augur {

inline Status WriteFileAtomically(const std::string& path, std::string_view bytes) {
  std::string temporary = path + ".XXXXXX";
  const int fd = ::mkstemp(temporary.data());
  if (fd < 0) return Status::InvalidArgument("cannot write '" + path + "': " + std::strerror(errno));
  const auto fail = [&](const char* what) {
    const std::string why = std::strerror(errno);
    ::close(fd);
    ::unlink(temporary.c_str());
    return Status::Internal(std::string(what) + " '" + path + "': " + why);
  };
  for (std::size_t written = 0; written < bytes.size();) {
    const ::ssize_t n = ::write(fd, bytes.data() + written, bytes.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return fail("writing");
    written += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0) return fail("flushing");
  ::fchmod(fd, 0644);  // mkstemp makes it 0600; a recording or export is for others too
  if (::close(fd) != 0) {
    ::unlink(temporary.c_str());
    return Status::Internal("closing '" + path + "' failed");
  }
  if (std::rename(temporary.c_str(), path.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    ::unlink(temporary.c_str());
    return Status::Internal("cannot write '" + path + "': " + why);
  }
  return Status::Ok();
}

// Flushes standard output; an error when it could not be written (a full disk, a
// closed pipe), so a tool does not report success for output nobody received.
inline Status FlushStandardOutput() {
  std::cout.flush();
  if (!std::cout) return Status::Internal("writing to standard output failed");
  return Status::Ok();
}

}  // namespace augur
