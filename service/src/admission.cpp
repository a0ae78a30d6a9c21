#include "augur/service/admission.h"

namespace augur::service {

bool RateLimit::Admit(MonotonicTime now) {
  const double capacity = std::max(1.0, rate_hz_);
  if (last_) tokens_ = std::min(capacity, tokens_ + std::chrono::duration<double>(now - *last_).count() * rate_hz_);
  last_ = now;
  if (tokens_ < 1.0) return false;
  tokens_ -= 1.0;
  return true;
}

bool NewAircraftAdmission::Admit(AircraftId aircraft, MonotonicTime now) {
  if (refused_.contains(aircraft)) {
    if (!again_.Admit(now)) return false;
    refused_.erase(aircraft);
    return true;
  }
  if (first_.Admit(now)) return true;
  Remember(aircraft);
  return false;
}

void NewAircraftAdmission::Remember(AircraftId aircraft) {
  const std::uint64_t refusal = next_refusal_++;
  refused_.insert_or_assign(aircraft, refusal);
  refusals_.emplace_back(aircraft, refusal);
  while (refused_.size() > kRemembered || refusals_.size() > 2 * kRemembered) {
    const auto [oldest, number] = refusals_.front();
    refusals_.pop_front();
    if (const auto it = refused_.find(oldest); it != refused_.end() && it->second == number) refused_.erase(it);
  }
}

}  // namespace augur::service
