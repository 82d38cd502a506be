#include "lion/core/log_limiter.h"

#include <algorithm>
#include <cmath>

namespace lion {

LogLimiter::LogLimiter(std::size_t burst, double interval)
    : burst_(std::max<std::size_t>(1, burst)), interval_(interval > 0.0 ? interval : 1.0) {}


LogLimiter::LogLimiter(const LogLimiter& other) { *this = other; }

LogLimiter& LogLimiter::operator=(const LogLimiter& other) {
  if (this == &other) return *this;
  std::scoped_lock lock(mutex_, other.mutex_);
  burst_ = other.burst_;
  interval_ = other.interval_;
  occurrences_ = other.occurrences_;
  suppressed_total_ = other.suppressed_total_;
  suppressed_since_log_ = other.suppressed_since_log_;
  note_count_ = other.note_count_;
  last_logged_t_ = other.last_logged_t_;
  logged_any_ = other.logged_any_;
  return *this;
}

bool LogLimiter::allow(double t) {
  std::lock_guard<std::mutex> lock(mutex_);
  ++occurrences_;
  const bool in_burst = occurrences_ <= burst_;
  const bool interval_passed = logged_any_ && std::isfinite(t) && std::abs(t - last_logged_t_) >= interval_;
  if (!in_burst && !interval_passed) {
    ++suppressed_since_log_;
    ++suppressed_total_;
    return false;
  }
  note_count_ = suppressed_since_log_;
  suppressed_since_log_ = 0;
  if (std::isfinite(t)) last_logged_t_ = t;
  logged_any_ = true;
  return true;
}

bool LogLimiter::allowCounted() {
  double n = 0.0;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    n = static_cast<double>(occurrences_ + 1);
  }
  return allow(n);
}

std::string LogLimiter::suppressedNote() const {
  std::lock_guard<std::mutex> lock(mutex_);
  if (note_count_ == 0) return "";
  return " (" + std::to_string(note_count_) + (note_count_ == 1 ? " similar message" : " similar messages") +
         " suppressed)";
}

std::size_t LogLimiter::occurrences() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return occurrences_;
}

std::size_t LogLimiter::suppressed() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return suppressed_total_;
}

}  // namespace lion
