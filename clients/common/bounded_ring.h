// BoundedRing<T>: the last `capacity` values pushed, oldest first; pushing onto a full
// ring drops the oldest. Everything the console keeps over time (sparkline samples, the
// alarm list, the event log) is one, so a long session uses bounded memory.
//
// Thread safety: a value owned by one thread.
#pragma once

#include <cstddef>
#include <vector>

namespace augur::console {

template <typename T>
class BoundedRing {
 public:
  explicit BoundedRing(std::size_t capacity) : capacity_(capacity == 0 ? 1 : capacity) {}

  void Push(T value) {
    if (values_.size() < capacity_) {
      values_.push_back(std::move(value));
      return;
    }
    values_[head_] = std::move(value);
    head_ = (head_ + 1) % capacity_;
  }
  void Clear() {
    values_.clear();
    head_ = 0;
  }

  std::size_t size() const { return values_.size(); }
  std::size_t capacity() const { return capacity_; }
  bool empty() const { return values_.empty(); }
  // 0 = the oldest kept, size() - 1 = the newest.
  const T& operator[](std::size_t i) const { return values_[(head_ + i) % values_.size()]; }
  // 0 = the newest.
  const T& Newest(std::size_t i = 0) const { return (*this)[values_.size() - 1 - i]; }

  // Oldest first.
  std::vector<T> Values() const {
    std::vector<T> out;
    out.reserve(values_.size());
    for (std::size_t i = 0; i < values_.size(); ++i) out.push_back((*this)[i]);
    return out;
  }

 private:
  std::size_t capacity_;
  std::size_t head_ = 0;  // the oldest, once full
  std::vector<T> values_;
};

}  // namespace augur::console
