// One thread of a child process stopped while the others run, for the tests: a stuck
// thread as a test can make it (the service's ingest thread, found by its name),
// with ptrace: PTRACE_SEIZE and PTRACE_INTERRUPT stop that thread alone.
//
//   auto ingest = StoppedThread::Stop(service.pid(), "augur-ingest");  // an error: why not
//   ... the process goes on without that thread ...
//   ingest->Resume();                      // or, if the process exits meanwhile:
//   ingest->AwaitExit(seconds(5));         // the tracer must reap it before its parent can
//
// Stopping needs ptrace rights over the child (root, or yama's ptrace_scope <= 1: the
// test is the child's parent); tests skip with the reason where they are missing.
//
// Thread safety: one test thread.
#pragma once

#include <dirent.h>
#include <sys/ptrace.h>
#include <sys/types.h>
#include <sys/wait.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <fstream>
#include <memory>
#include <string>
#include <thread>
#include <variant>

namespace augur::testing {

class StoppedThread {
 public:
  // The stopped thread, or why it could not be stopped.
  static std::variant<std::unique_ptr<StoppedThread>, std::string> Stop(pid_t pid, const std::string& name) {
    const pid_t tid = ThreadNamed(pid, name);
    if (tid <= 0) return "no thread named " + name + " in process " + std::to_string(pid);
    if (::ptrace(PTRACE_SEIZE, tid, nullptr, nullptr) != 0)
      return std::string("ptrace(PTRACE_SEIZE) of thread ") + std::to_string(tid) + ": " + std::strerror(errno);
    auto stopped = std::unique_ptr<StoppedThread>(new StoppedThread(tid));
    if (::ptrace(PTRACE_INTERRUPT, tid, nullptr, nullptr) != 0)
      return std::string("ptrace(PTRACE_INTERRUPT): ") + std::strerror(errno);
    int status = 0;
    if (::waitpid(tid, &status, __WALL) != tid || !WIFSTOPPED(status)) return std::string("the thread did not stop");
    return stopped;
  }
  ~StoppedThread() {
    if (attached_) ::ptrace(PTRACE_DETACH, tid_, nullptr, nullptr);
  }
  StoppedThread(const StoppedThread&) = delete;
  StoppedThread& operator=(const StoppedThread&) = delete;

  // The thread runs on.
  void Resume() {
    if (attached_) ::ptrace(PTRACE_DETACH, tid_, nullptr, nullptr);
    attached_ = false;
  }
  // Until the stopped thread has exited with its process (reaped here, so the
  // process's parent can reap the process); false if it did not within `patience`.
  bool AwaitExit(std::chrono::milliseconds patience) {
    const auto deadline = std::chrono::steady_clock::now() + patience;
    while (attached_) {
      int status = 0;
      const pid_t got = ::waitpid(tid_, &status, __WALL | WNOHANG);
      if ((got == tid_ && (WIFEXITED(status) || WIFSIGNALED(status))) || got < 0)
        attached_ = false;  // exited, or gone already
      else if (got == tid_ && WIFSTOPPED(status))
        ::ptrace(PTRACE_CONT, tid_, nullptr, nullptr);
      else if (std::chrono::steady_clock::now() >= deadline)
        return false;
      else
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return true;
  }

 private:
  explicit StoppedThread(pid_t tid) : tid_(tid) {}

  static pid_t ThreadNamed(pid_t pid, const std::string& name) {
    const std::string tasks = "/proc/" + std::to_string(pid) + "/task";
    DIR* dir = ::opendir(tasks.c_str());
    if (!dir) return -1;
    pid_t found = -1;
    while (const dirent* entry = ::readdir(dir)) {
      std::string comm;
      std::ifstream(tasks + "/" + entry->d_name + "/comm") >> comm;
      if (comm == name) found = static_cast<pid_t>(std::stol(entry->d_name));
    }
    ::closedir(dir);
    return found;
  }

  pid_t tid_;
  bool attached_ = true;
};

}  // namespace augur::testing
