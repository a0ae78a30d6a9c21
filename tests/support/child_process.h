// ChildProcess: a program the tests start and keep running beside them (an augur-plant
// publisher, the service), as opposed to process.h's RunTool, which waits for the end.
//
//   ChildProcess publisher(AUGUR_PLANT_BIN, {"publish", "--domain", "7"},
//                          {{"CYCLONEDDS_URI", "file://" AUGUR_LOOPBACK_CONFIG}});
//   ... talk to it over DDS ...
//   publisher.Signal(SIGTERM);
//   std::optional<int> code = publisher.Wait(std::chrono::seconds(5));  // nullopt: still running
//   std::string output = publisher.Output();                            // its stdout and stderr
//
// - The child runs `binary` (a path, no shell, no PATH lookup) with `arguments` (argv[1..])
//   in the parent's environment plus `environment` (which wins on equal names), with
//   stdout and stderr both going to one file: `output_path`, or a fresh temporary file
//   that is removed with the object. Its stdin is /dev/null; its signal mask and its
//   SIGINT / SIGTERM / SIGPIPE dispositions are the defaults; it inherits no other file
//   descriptor (no DDS socket of the test process).
// - Between fork and exec the child makes async-signal-safe calls only (everything is
//   prepared before the fork), so starting one from a process with threads (Cyclone's)
//   is safe. A binary that cannot be executed exits 127 with the reason in its output.
// - Wait() returns the exit status (0..255) or, for a child killed by a signal, 128 +
//   the signal number, as a shell reports it; nullopt if the child still runs after
//   `timeout`. It waits on a pidfd (no polling) where the kernel has one.
// - The destructor SIGKILLs a child that still runs and reaps it: no test leaves a
//   process behind, whatever assertion failed.
// - Errors in the parent (fork, the output file) throw std::system_error; GoogleTest
//   reports the test as failed.
//
// Thread safety: an object is used by one thread at a time. Distinct objects are
// independent, but fork() copies the whole process: start children from one thread, or
// make sure no other thread holds a lock the child would need (it needs none before exec).
#pragma once

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/syscall.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <map>
#include <optional>
#include <string>
#include <system_error>
#include <thread>
#include <utility>
#include <vector>

extern char** environ;

namespace augur::testing {

class ChildProcess {
 public:
  using Environment = std::vector<std::pair<std::string, std::string>>;

  ChildProcess(const std::string& binary, const std::vector<std::string>& arguments,
               const Environment& environment = {}, std::string output_path = {})
      : output_path_(std::move(output_path)) {
    // Everything the child needs, built before the fork.
    std::vector<std::string> argv_strings{binary};
    argv_strings.insert(argv_strings.end(), arguments.begin(), arguments.end());
    std::map<std::string, std::string> variables;
    for (char** entry = environ; *entry != nullptr; ++entry) {
      const std::string text(*entry);
      const auto eq = text.find('=');
      if (eq != std::string::npos) variables[text.substr(0, eq)] = text.substr(eq + 1);
    }
    for (const auto& [name, value] : environment) variables[name] = value;
    std::vector<std::string> env_strings;
    for (const auto& [name, value] : variables) env_strings.push_back(name + "=" + value);
    std::vector<char*> argv = Pointers(argv_strings);
    std::vector<char*> envp = Pointers(env_strings);

    int output_fd = -1;
    if (output_path_.empty()) {
      std::string pattern = TemporaryDirectory() + "/augur_child_XXXXXX";
      output_fd = ::mkostemp(pattern.data(), O_CLOEXEC);
      if (output_fd < 0) throw std::system_error(errno, std::generic_category(), "mkostemp " + pattern);
      output_path_ = pattern;
      remove_output_ = true;
    } else {
      output_fd = ::open(output_path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
      if (output_fd < 0) throw std::system_error(errno, std::generic_category(), "open " + output_path_);
    }
    const int null_fd = ::open("/dev/null", O_RDONLY | O_CLOEXEC);
    const std::string cannot_exec = "ChildProcess: cannot execute " + binary + ": errno ";

    pid_ = ::fork();
    if (pid_ < 0) {
      const int error = errno;
      ::close(output_fd);
      if (null_fd >= 0) ::close(null_fd);
      throw std::system_error(error, std::generic_category(), "fork");
    }
    if (pid_ == 0) {
      // The child: async-signal-safe calls only.
      if (null_fd >= 0) ::dup2(null_fd, STDIN_FILENO);
      ::dup2(output_fd, STDOUT_FILENO);
      ::dup2(output_fd, STDERR_FILENO);
#ifdef SYS_close_range
      ::syscall(SYS_close_range, 3u, ~0u, 0u);  // the test's sockets stay with the test
#endif
      struct sigaction default_action {};
      default_action.sa_handler = SIG_DFL;
      for (int signal : {SIGINT, SIGTERM, SIGPIPE}) ::sigaction(signal, &default_action, nullptr);
      sigset_t none;
      ::sigemptyset(&none);
      ::sigprocmask(SIG_SETMASK, &none, nullptr);
      ::execve(argv[0], argv.data(), envp.data());
      char digits[16];  // errno in decimal: strerror is not async-signal-safe
      int at = static_cast<int>(sizeof digits) - 1;
      digits[at] = '\0';
      for (int error = errno; (error > 0 || at == static_cast<int>(sizeof digits) - 1) && at > 0; error /= 10)
        digits[--at] = static_cast<char>('0' + error % 10);
      WriteAll(STDERR_FILENO, cannot_exec.c_str());
      WriteAll(STDERR_FILENO, digits + at);
      WriteAll(STDERR_FILENO, "\n");
      ::_exit(127);
    }
    ::close(output_fd);
    if (null_fd >= 0) ::close(null_fd);
#ifdef SYS_pidfd_open
    pidfd_ = static_cast<int>(::syscall(SYS_pidfd_open, pid_, 0));  // -1: Wait() falls back to polling
#endif
  }

  ChildProcess(ChildProcess&& other) noexcept
      : pid_(std::exchange(other.pid_, -1)),
        pidfd_(std::exchange(other.pidfd_, -1)),
        exit_code_(other.exit_code_),
        output_path_(std::move(other.output_path_)),
        remove_output_(std::exchange(other.remove_output_, false)) {}
  ChildProcess& operator=(ChildProcess&&) = delete;
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  ~ChildProcess() {
    if (pid_ > 0 && !exit_code_) {
      ::kill(pid_, SIGKILL);
      int status = 0;
      while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
      }
    }
    if (pidfd_ >= 0) ::close(pidfd_);
    if (remove_output_) ::unlink(output_path_.c_str());
  }

  pid_t pid() const { return pid_; }
  const std::string& output_path() const { return output_path_; }

  // Sends `signal`; false once the child has been reaped (or kill fails).
  bool Signal(int signal) const { return pid_ > 0 && !exit_code_ && ::kill(pid_, signal) == 0; }

  // The exit code once the child ended within `timeout` (0: just look), reaping it.
  std::optional<int> Wait(std::chrono::milliseconds timeout) {
    if (exit_code_ || pid_ <= 0) return exit_code_;
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    for (;;) {
      int status = 0;
      const pid_t reaped = ::waitpid(pid_, &status, WNOHANG);
      if (reaped == pid_) {
        exit_code_ = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
        return exit_code_;
      }
      if (reaped < 0 && errno != EINTR) throw std::system_error(errno, std::generic_category(), "waitpid");
      const auto left =
          std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
      if (left.count() <= 0) return std::nullopt;
      if (pidfd_ >= 0) {
        pollfd readable{pidfd_, POLLIN, 0};
        ::poll(&readable, 1, static_cast<int>(left.count()) + 1);  // readable once the child exits
      } else {
        std::this_thread::sleep_for(std::min(left, std::chrono::milliseconds(10)));
      }
    }
  }
  bool Running() { return !Wait(std::chrono::milliseconds(0)).has_value(); }

  // Everything the child wrote to stdout and stderr so far.
  std::string Output() const {
    std::ifstream in(output_path_, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  }

 private:
  static std::vector<char*> Pointers(std::vector<std::string>& strings) {
    std::vector<char*> pointers;
    for (auto& s : strings) pointers.push_back(s.data());
    pointers.push_back(nullptr);
    return pointers;
  }
  static std::string TemporaryDirectory() {
    const char* dir = std::getenv("TMPDIR");
    return dir != nullptr && *dir != '\0' ? dir : "/tmp";
  }
  static void WriteAll(int fd, const char* text) {
    for (std::size_t left = std::strlen(text); left > 0;) {
      const ssize_t n = ::write(fd, text, left);
      if (n <= 0) return;
      text += n;
      left -= static_cast<std::size_t>(n);
    }
  }

  pid_t pid_ = -1;
  int pidfd_ = -1;
  std::optional<int> exit_code_;
  std::string output_path_;
  bool remove_output_ = false;
};

}  // namespace augur::testing
