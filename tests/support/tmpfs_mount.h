// A small tmpfs mounted on a fresh folder for one test and unmounted when the object goes,
// whatever assertion failed: a disk that can be filled (Fill) and a mount that can be
// made read-only (RemountReadOnly), for the tests of what a full disk or a read-only
// file system does. Mounting needs CAP_SYS_ADMIN (root); where it is not permitted,
// mounted() is false and error() says why, for GTEST_SKIP.
//
// Thread safety: one test thread.
#pragma once

#include <fcntl.h>
#include <sys/mount.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

namespace augur::testing {

class TmpfsMount {
 public:
  TmpfsMount(std::string folder, std::size_t bytes) : folder_(std::move(folder)) {
    std::filesystem::create_directories(folder_);
    const std::string options = "size=" + std::to_string(bytes) + ",mode=0777";
    if (::mount("tmpfs", folder_.c_str(), "tmpfs", MS_NOSUID | MS_NODEV, options.c_str()) != 0)
      error_ = "cannot mount a tmpfs on " + folder_ + ": " + std::strerror(errno) + " (mounting needs root)";
  }
  TmpfsMount(const TmpfsMount&) = delete;
  TmpfsMount& operator=(const TmpfsMount&) = delete;
  ~TmpfsMount() {
    if (mounted()) ::umount2(folder_.c_str(), MNT_DETACH);
  }

  bool mounted() const { return error_.empty(); }
  const std::string& error() const { return error_; }
  std::string Path(const std::string& name) const { return folder_ + "/" + name; }

  // Writes a filler file until the file system has no byte left. True when it is full.
  bool Fill() {
    const int fd = ::open(Path("filler").c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
    if (fd < 0) return false;
    const std::vector<char> block(4096, 'x');
    int error = 0;
    for (;;) {
      if (::write(fd, block.data(), block.size()) > 0) continue;
      error = errno;
      // The last page may take a part of a block.
      if (error == ENOSPC && ::write(fd, block.data(), 1) > 0) continue;
      break;
    }
    ::close(fd);
    return error == ENOSPC;
  }
  // Frees what Fill took.
  void Empty() { ::unlink(Path("filler").c_str()); }

  bool RemountReadOnly() {
    return ::mount(nullptr, folder_.c_str(), nullptr, MS_REMOUNT | MS_RDONLY | MS_NOSUID | MS_NODEV, nullptr) == 0;
  }

 private:
  std::string folder_;
  std::string error_;
};

}  // namespace augur::testing
