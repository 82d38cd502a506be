#include "lion/hero/source_monitor.h"

#include <cstdio>
#include <stdexcept>
#include <utility>

namespace lion::hero {

const char* toString(SourceInput input) {
  switch (input) {
    case SourceInput::kImu: return "IMU";
    case SourceInput::kLidar: return "lidar";
    case SourceInput::kWheel: return "wheel";
  }
  return "?";
}

SourceTests sourceTestsFromConfig(HeroSource source, const HeroConfig& config) {
  SourceTests t;
  t.output_timeout = config.output_timeout;
  t.input_timeout[static_cast<int>(SourceInput::kImu)] = config.imu_timeout;
  switch (source) {
    case HeroSource::kLion:
      t.input_timeout[static_cast<int>(SourceInput::kLidar)] = config.lidar_timeout;
      t.uses_kappa = true;
      t.kappa_high = config.kappa_high;
      t.kappa_low = config.kappa_low;
      break;
    case HeroSource::kWio:
      t.input_timeout[static_cast<int>(SourceInput::kWheel)] = config.wheel_timeout;
      break;
  }
  return t;
}

SourceMonitor::SourceMonitor(std::string name, SourceTests tests) : name_(std::move(name)), tests_(tests) {}

void SourceMonitor::output(double t, HealthState health, const std::string& health_reason) {
  last_output_ = t;
  health_ = health;
  health_reason_ = health_reason;
}

void SourceMonitor::input(SourceInput kind, double t) {
  const int i = static_cast<int>(kind);
  last_input_[i] = t;
  input_failure_[i].clear();
}

void SourceMonitor::inputFailure(SourceInput kind, double t, const std::string& what) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), " at t=%.3f", t);
  input_failure_[static_cast<int>(kind)] = what + buf;
}

void SourceMonitor::kappa(double /*t*/, double value, bool aided) {
  if (!tests_.uses_kappa) return;
  last_kappa_ = value;
  // A non-finite kappa (a scan without usable normals) counts as degenerate.
  if (aided) {
    degenerate_ = false;
  } else if (!(value == value) || value > tests_.kappa_high) {
    degenerate_ = true;
  } else if (value < tests_.kappa_low) {
    degenerate_ = false;
  }
}

SourceVerdict SourceMonitor::evaluate(double t) const {
  char buf[160];
  SourceVerdict v;
  if (!last_output_) {
    v.reason = name_ + ": no output yet";
    return v;
  }
  if (t - *last_output_ > tests_.output_timeout) {
    std::snprintf(buf, sizeof(buf), "%s: no output for %.2f s", name_.c_str(), t - *last_output_);
    v.reason = buf;
    return v;
  }
  if (health_ == HealthState::kError || health_ == HealthState::kInitializing) {
    v.reason = name_ + ": health " + lion::toString(health_) + (health_reason_.empty() ? "" : " (" + health_reason_ + ")");
    return v;
  }
  for (int i = 0; i < 3; ++i) {
    const auto kind = static_cast<SourceInput>(i);
    if (!input_failure_[i].empty()) {
      v.reason = name_ + ": " + toString(kind) + " input failure: " + input_failure_[i];
      return v;
    }
    const double timeout = tests_.input_timeout[i];
    if (timeout <= 0.0) continue;
    if (!last_input_[i]) {
      v.reason = name_ + ": no " + toString(kind) + " data yet";
      return v;
    }
    if (t - *last_input_[i] > timeout) {
      std::snprintf(buf, sizeof(buf), "%s: no %s data for %.2f s", name_.c_str(), toString(kind), t - *last_input_[i]);
      v.reason = buf;
      return v;
    }
  }
  if (degenerate_) {
    std::snprintf(buf, sizeof(buf), "%s: degenerate, kappa %.1f (above %.1f, recovers below %.1f)", name_.c_str(),
                  last_kappa_, tests_.kappa_high, tests_.kappa_low);
    v.reason = buf;
    return v;
  }
  v.ok = true;
  return v;
}

SourceVerdict SourceMonitor::update(double t) {
  SourceVerdict v = evaluate(t);
  if (!v.ok) {
    healthy_since_.reset();
  } else if (!healthy_since_) {
    healthy_since_ = t;
  }
  return v;
}

}  // namespace lion::hero
