// What Linux says about a running process, for augur-bench-ingest: the CPU time it has
// used, in total and per thread name (/proc/<pid>/stat and /proc/<pid>/task/*/stat:
// utime + stime), and its resident memory (VmRSS in /proc/<pid>/status).
//
// The per-thread figures are grouped by the thread's name (comm): Cyclone names its
// threads ("recvUC" receives unicast datagrams and delivers them to the readers, "tev"
// sends heartbeats and acknowledgements, "dq.builtins" handles discovery, "gc" frees
// what nobody references any more); a thread the program starts without naming it
// carries the program's name. A thread that ended between two readings drops out of
// the per-thread figures but not out of the total.
//
// Thread safety: reentrant.
#pragma once

#include <dirent.h>
#include <sys/types.h>
#include <unistd.h>

#include <cstdint>
#include <fstream>
#include <iterator>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace augur::bench {

struct CpuTimes {
  double total_s = 0;                       // utime + stime of the whole process
  std::map<std::string, double> by_name_s;  // summed over the live threads of each name
};

namespace detail {

inline std::string ReadText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// The name and utime + stime (s) of a /proc .../stat line; nullopt if unreadable.
inline std::optional<std::pair<std::string, double>> ParseStat(const std::string& text) {
  const auto open = text.find('(');
  const auto close = text.rfind(')');
  if (open == std::string::npos || close == std::string::npos || close < open) return std::nullopt;
  std::istringstream fields(text.substr(close + 2));
  std::vector<std::string> tokens{std::istream_iterator<std::string>(fields), {}};
  // After the name, field 3 (state) is tokens[0]: utime is field 14, stime field 15.
  if (tokens.size() < 13) return std::nullopt;
  static const double ticks = static_cast<double>(::sysconf(_SC_CLK_TCK));
  const double cpu_s = (std::stod(tokens[11]) + std::stod(tokens[12])) / ticks;
  return std::pair{text.substr(open + 1, close - open - 1), cpu_s};
}

}  // namespace detail

inline CpuTimes ReadCpu(pid_t pid) {
  CpuTimes times;
  const std::string base = "/proc/" + std::to_string(pid);
  if (auto whole = detail::ParseStat(detail::ReadText(base + "/stat"))) times.total_s = whole->second;
  if (DIR* tasks = ::opendir((base + "/task").c_str())) {
    while (const dirent* entry = ::readdir(tasks)) {
      if (entry->d_name[0] == '.') continue;
      if (auto thread = detail::ParseStat(detail::ReadText(base + "/task/" + entry->d_name + "/stat")))
        times.by_name_s[thread->first] += thread->second;
    }
    ::closedir(tasks);
  }
  return times;
}

// VmRSS in KiB; 0 when the process is gone.
inline std::int64_t ReadRssKiB(pid_t pid) {
  std::istringstream status(detail::ReadText("/proc/" + std::to_string(pid) + "/status"));
  for (std::string line; std::getline(status, line);)
    if (line.rfind("VmRSS:", 0) == 0) return std::stoll(line.substr(6));
  return 0;
}

}  // namespace augur::bench
