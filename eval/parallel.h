// The evaluation's flights flown on worker threads.
//
// Thread safety: ForEachIndex calls `task` from `threads` threads at once, each index
// once; the task must only write what its index owns.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <exception>
#include <functional>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "augur/status.h"

namespace augur::service::eval {

using Progress = std::function<void(int done, int total)>;

// Runs `task(i)` for i in 0..count-1 on `threads` workers; the first error (or exception,
// which must not escape a worker thread), named by `what(i)`, wins and stops the others.
template <class Task, class Name>
Status ForEachIndex(std::int64_t count, int threads, const Progress& progress, Task task, Name what) {
  std::atomic<std::int64_t> next{0};
  std::atomic<bool> failed{false};
  std::int64_t done = 0;
  std::mutex mutex;
  Status first_error = Status::Ok();
  const auto worker = [&] {
    for (std::int64_t i; !failed && (i = next++) < count;) {
      Status status = Status::Ok();
      try {
        status = task(i);
      } catch (const std::exception& e) {
        status = Status::Internal(e.what());
      }
      std::lock_guard lock(mutex);
      if (!status.ok() && first_error.ok()) first_error = status.WithContext(what(i));
      if (!status.ok()) failed = true;
      ++done;
      if (progress) progress(static_cast<int>(done), static_cast<int>(count));
    }
  };
  std::vector<std::thread> workers;
  for (int t = 0; t < std::max(1, threads); ++t) workers.emplace_back(worker);
  for (auto& w : workers) w.join();
  return first_error;
}

}  // namespace augur::service::eval
