#include "service_log.h"

#include <chrono>
#include <cstdio>
#include <ctime>

#include "augur/printable.h"

namespace augur::service::node {

void LogLine(std::string_view line) {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y-%m-%dT%H:%M:%SZ", &utc);
  const std::string shown = Printable(line);
  std::fprintf(stderr, "%s augur-service: %s\n", stamp, shown.c_str());
}

double WallSeconds() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

void ServiceErrors::Count(const Status& error) {
  ++count_;
  last_ = error.message();
  last_utc_s_ = WallSeconds();
  LogLine("error: " + error.message());
}

}  // namespace augur::service::node
