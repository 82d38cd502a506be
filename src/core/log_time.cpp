#include "lion/core/log_time.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <mutex>

namespace lion {
namespace {

std::mutex& originMutex() {
  static std::mutex m;
  return m;
}

std::optional<double>& origin() {
  static std::optional<double> t0;
  return t0;
}

std::string stampText(double t, int decimals = 3) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.*f", std::clamp(decimals, 0, 9), t);
  return buf;
}

}  // namespace

void setLogTimeOrigin(double t0) {
  std::lock_guard<std::mutex> lock(originMutex());
  if (std::isfinite(t0)) origin() = t0;
}

void clearLogTimeOrigin() {
  std::lock_guard<std::mutex> lock(originMutex());
  origin().reset();
}

std::optional<double> logTimeOrigin() {
  std::lock_guard<std::mutex> lock(originMutex());
  return origin();
}

std::string sinceStart(double t) {
  const std::optional<double> t0 = logTimeOrigin();
  if (!t0) return "t=" + stampText(t);
  char buf[48];
  std::snprintf(buf, sizeof(buf), "%.2f s", t - *t0);
  return buf;
}

std::string sinceStartAndStamp(double t, int stamp_decimals) {
  if (!logTimeOrigin()) return "t=" + stampText(t, stamp_decimals);
  return sinceStart(t) + " (bag " + stampText(t, stamp_decimals) + ")";
}

}  // namespace lion
