// The socket systemd gives a Type=notify service ($NOTIFY_SOCKET), for the tests: a
// datagram socket bound in the test's folder whose messages ("READY=1", "WATCHDOG=1",
// ...) the test reads with their arrival times, as systemd would.
//
//   NotifySocket notify(Path("notify.sock"));
//   ChildProcess service(AUGUR_SERVICE_BIN, {...}, {{"NOTIFY_SOCKET", notify.path()}});
//   auto message = notify.Next(std::chrono::seconds(15));  // nullopt: none in time
//
// Thread safety: one test thread.
#pragma once

#include <gtest/gtest.h>
#include <poll.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <optional>
#include <string>

namespace augur::testing {

class NotifySocket {
 public:
  struct Message {
    std::string text;
    std::chrono::steady_clock::time_point at;
  };

  explicit NotifySocket(std::string path) : path_(std::move(path)) {
    fd_ = ::socket(AF_UNIX, SOCK_DGRAM | SOCK_CLOEXEC, 0);
    sockaddr_un address{};
    address.sun_family = AF_UNIX;
    std::snprintf(address.sun_path, sizeof address.sun_path, "%s", path_.c_str());
    EXPECT_EQ(::bind(fd_, reinterpret_cast<sockaddr*>(&address), sizeof address), 0) << path_;
  }
  ~NotifySocket() {
    if (fd_ >= 0) ::close(fd_);
  }
  NotifySocket(const NotifySocket&) = delete;
  NotifySocket& operator=(const NotifySocket&) = delete;

  const std::string& path() const { return path_; }

  // The next message within `patience`.
  std::optional<Message> Next(std::chrono::milliseconds patience) {
    pollfd ready{fd_, POLLIN, 0};
    if (::poll(&ready, 1, static_cast<int>(patience.count())) <= 0) return std::nullopt;
    char text[4096];
    const ssize_t n = ::recv(fd_, text, sizeof text, 0);
    if (n < 0) return std::nullopt;
    return Message{std::string(text, static_cast<std::size_t>(n)), std::chrono::steady_clock::now()};
  }
  // Messages until one holds `text`, within `patience`; nullopt if none did.
  std::optional<Message> Await(const std::string& text, std::chrono::milliseconds patience) {
    const auto deadline = std::chrono::steady_clock::now() + patience;
    for (;;) {
      const auto left =
          std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
      if (left.count() <= 0) return std::nullopt;
      auto message = Next(left);
      if (!message) return std::nullopt;
      if (message->text.find(text) != std::string::npos) return message;
    }
  }

 private:
  std::string path_;
  int fd_ = -1;
};

}  // namespace augur::testing
