#pragma once
/// Rate limiting of a repeated log message. Each message that can repeat (a gap, a dropped
/// input, a rejected scan, a solver warning) owns a LogLimiter: the first `burst`
/// occurrences are logged, after that at most one per `interval` seconds of data time,
/// and the logged one says how many were suppressed since the one before
/// (suppressedNote()). Data time, not wall time: a replayed bag logs the same lines at
/// any speed. Thread-safe (a function-local static limiter may be shared).
#include <cstddef>
#include <mutex>
#include <string>

namespace lion {

class LogLimiter {
 public:
  /// burst >= 1; interval > 0 [s].
  explicit LogLimiter(std::size_t burst = 3, double interval = 10.0);
  LogLimiter(const LogLimiter& other);             ///< copies the counts (not the mutex)
  LogLimiter& operator=(const LogLimiter& other);

  /// Counts one occurrence at data time t [s]; true when it is to be logged. A t that is
  /// not finite counts but never opens a new interval (only the burst logs it).
  bool allow(double t);
  /// For a message without a data time: the occurrence number stands for the time, so
  /// after the burst one in `interval` occurrences is logged.
  bool allowCounted();
  /// For the message just allowed: "" when nothing was suppressed before it, else
  /// " (N similar messages suppressed)".
  std::string suppressedNote() const;
  std::size_t occurrences() const;   ///< counted so far
  std::size_t suppressed() const;    ///< not logged so far

 private:
  mutable std::mutex mutex_;
  std::size_t burst_;
  double interval_;
  std::size_t occurrences_ = 0;
  std::size_t suppressed_total_ = 0;
  std::size_t suppressed_since_log_ = 0;  ///< since the last logged occurrence
  std::size_t note_count_ = 0;            ///< suppressed before the last logged one
  double last_logged_t_ = 0.0;
  bool logged_any_ = false;
};

}  // namespace lion
