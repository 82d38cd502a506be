#include "lion/core/log_time.h"
#include "lion/hero/supervisor.h"

#include <spdlog/spdlog.h>

#include <cmath>
#include <cstdio>

#include "lion/core/se3.h"

namespace lion::hero {

namespace {
/// Outputs kept per source for the pose lookup at a switch [s].
constexpr double kHistorySeconds = 2.0;

std::vector<std::pair<std::string, SourceTests>> testsFromConfig(const HeroConfig& config) {
  std::vector<std::pair<std::string, SourceTests>> out;
  for (const HeroSource s : config.sources) out.emplace_back(cfg::enumName(s), sourceTestsFromConfig(s, config));
  return out;
}

double yawOf(const Mat3& R) { return std::atan2(R(1, 0), R(0, 0)); }
}  // namespace

Supervisor::Supervisor(const HeroConfig& config) : Supervisor(config, testsFromConfig(config)) {}

Supervisor::Supervisor(const HeroConfig& config, std::vector<std::pair<std::string, SourceTests>> sources)
    : config_(config) {
  validateConfig(config_);
  if (sources.empty()) throw std::invalid_argument("the supervisor needs at least one odometry source");
  for (auto& [name, tests] : sources) monitors_.emplace_back(name, tests);
  history_.resize(monitors_.size());
  active_time_.assign(monitors_.size(), 0.0);
}

int Supervisor::sourceIndex(const std::string& name) const {
  for (std::size_t i = 0; i < monitors_.size(); ++i)
    if (monitors_[i].name() == name) return static_cast<int>(i);
  return -1;
}

const std::string& Supervisor::activeName() const {
  static const std::string none;
  return active_ < 0 ? none : monitors_[static_cast<std::size_t>(active_)].name();
}

std::optional<SupervisedOutput> Supervisor::addOutput(int source, const OdometryOutput& output) {
  const auto i = static_cast<std::size_t>(source);
  if (i >= monitors_.size()) throw std::out_of_range("unknown odometry source index " + std::to_string(source));
  auto& hist = history_[i];
  if (!hist.empty() && output.t <= hist.back().t) return std::nullopt;  // not newer: ignored
  hist.push_back(output);
  while (hist.size() > 2 && hist.front().t < output.t - kHistorySeconds) hist.pop_front();
  monitors_[i].output(output.t, output.health);
  if (!first_output_t_) first_output_t_ = output.t;

  decide(output.t);
  if (source != active_) return std::nullopt;
  if (last_emitted_ && output.t <= last_emitted_->t) return std::nullopt;

  SupervisedOutput s;
  s.source = source;
  s.odometry = output;
  s.odometry.T_W_B = C_ * output.T_W_B;
  s.odometry.T_W_B.linear() = orthonormalize(s.odometry.T_W_B.linear());
  s.odometry.v_W = C_.linear() * output.v_W;
  // The covariance is in the body-side (right) tangent space: a left offset leaves it as is.
  if (all_failing_) s.odometry.health = HealthState::kError;
  if (last_emitted_) active_time_[i] += output.t - last_emitted_->t;
  last_emitted_ = s.odometry;
  return s;
}

void Supervisor::decide(double t) {
  std::vector<SourceVerdict> verdicts;
  verdicts.reserve(monitors_.size());
  for (auto& m : monitors_) verdicts.push_back(m.update(t));

  if (active_ < 0) {
    // Start on the preferred source, or on the best passing one after startup_wait.
    const bool waited = first_output_t_ && t - *first_output_t_ >= config_.startup_wait;
    for (std::size_t j = 0; j < monitors_.size(); ++j) {
      if (!verdicts[j].ok) continue;
      if (j == 0 || waited) {
        switchTo(static_cast<int>(j), t, j == 0 ? "start" : "start (preferred source not ready: " + verdicts[0].reason + ")");
      }
      break;
    }
    return;
  }

  const auto a = static_cast<std::size_t>(active_);
  if (!verdicts[a].ok) {
    for (std::size_t j = 0; j < monitors_.size(); ++j) {
      if (j != a && verdicts[j].ok) {
        all_failing_ = false;
        switchTo(static_cast<int>(j), t, verdicts[a].reason);
        return;
      }
    }
    if (!all_failing_) spdlog::error("supervisor at {}: no source passes its tests ({}); staying on {}", sinceStartAndStamp(t),
                                     verdicts[a].reason, monitors_[a].name());
    all_failing_ = true;
    return;
  }
  all_failing_ = false;
  if (t - active_since_ < config_.min_hold) return;
  for (std::size_t j = 0; j < a; ++j) {
    const auto since = monitors_[j].healthySince();
    if (since && t - *since >= config_.recover_hold) {
      char buf[160];
      std::snprintf(buf, sizeof(buf), "%s passed every test for %.2f s", monitors_[j].name().c_str(), t - *since);
      switchTo(static_cast<int>(j), t, buf);
      return;
    }
  }
}

Pose Supervisor::offsetFor(const Pose& T_out, const Pose& T_src) const {
  if (config_.continuity == HeroContinuity::kFull) return T_out * T_src.inverse();
  const double dyaw = yawOf(T_out.linear()) - yawOf(T_src.linear());
  Pose C = Pose::Identity();
  C.linear() = Eigen::AngleAxisd(dyaw, Vec3::UnitZ()).toRotationMatrix();
  C.translation() = T_out.translation() - C.linear() * T_src.translation();
  return C;
}

std::optional<Pose> Supervisor::poseAt(int source, double t) const {
  const auto& hist = history_[static_cast<std::size_t>(source)];
  if (hist.empty()) return std::nullopt;
  if (t <= hist.front().t) return hist.front().T_W_B;
  if (t >= hist.back().t) return hist.back().T_W_B;
  for (std::size_t k = 1; k < hist.size(); ++k) {
    if (hist[k].t >= t) {
      const auto& a = hist[k - 1];
      const auto& b = hist[k];
      const double alpha = (t - a.t) / (b.t - a.t);
      return interpolatePose(a.T_W_B, b.T_W_B, alpha);
    }
  }
  return hist.back().T_W_B;
}

void Supervisor::switchTo(int source, double t, const std::string& reason) {
  SwitchRecord rec;
  rec.t = t;
  rec.from = activeName();
  rec.to = monitors_[static_cast<std::size_t>(source)].name();
  rec.reason = reason;
  if (last_emitted_) {
    // Continue from the last emitted pose: the new source's pose at that same time maps onto it.
    const auto T_src = poseAt(source, last_emitted_->t);
    C_ = T_src ? offsetFor(last_emitted_->T_W_B, *T_src) : Pose::Identity();
  } else {
    C_ = Pose::Identity();
  }
  active_ = source;
  active_since_ = t;
  if (rec.from.empty()) {
    spdlog::info("supervisor at {}: output starts on {} ({})", sinceStartAndStamp(t), rec.to, reason);
  } else {
    spdlog::warn("supervisor at {}: switch {} -> {}: {}", sinceStartAndStamp(t), rec.from, rec.to, reason);
  }
  switches_.push_back(rec);
  if (on_switch) on_switch(rec);
}

}  // namespace lion::hero
