#include "imu_prediction.h"

#include <algorithm>

#include "lion/imu/interval_integration.h"

namespace lion {

Pose PoseTrack::at(double t) const {
  if (knots.empty()) return Pose::Identity();
  if (t <= knots.front().first) return knots.front().second;
  if (t >= knots.back().first) return knots.back().second;
  auto it = std::lower_bound(knots.begin(), knots.end(), t,
                             [](const std::pair<double, Pose>& k, double x) { return k.first < x; });
  const auto& b = *it;
  const auto& a = *(it - 1);
  const double alpha = (t - a.first) / std::max(1e-12, b.first - a.first);
  return interpolatePose(a.second, b.second, alpha);
}

Preintegration preintegrate(const ImuBuffer& imu, const ImuNoise& noise, const NavState& start, const ImuBias& bias,
                            const Vec3& g_W, double a, double b, PoseTrack& track) {
  Preintegration pre(noise, bias);
  const auto& samples = imu.samples();
  track.knots.emplace_back(a, start.T_W_B);
  double from = a;
  for (const ImuSample& s : samples) {
    if (s.t <= a) continue;
    const double to = std::min(s.t, b);
    integrateInterval(pre, samples.begin(), samples.end(), from, to);
    track.knots.emplace_back(to, pre.predict(start, bias, g_W).T_W_B);
    from = to;
    if (to >= b) break;
  }
  if (from < b) {
    integrateInterval(pre, samples.begin(), samples.end(), from, b);
    track.knots.emplace_back(b, pre.predict(start, bias, g_W).T_W_B);
  }
  return pre;
}

bool imuGapWithin(const ImuBuffer& imu, double a, double b, double gap) {
  const auto& samples = imu.samples();
  for (std::size_t i = 1; i < samples.size(); ++i) {
    if (samples[i].t <= a) continue;
    if (samples[i - 1].t >= b) break;
    if (samples[i].t - samples[i - 1].t > gap) return true;
  }
  return false;
}

LidarMotion motionFromTrack(const PoseTrack& track, double t_end, const Pose& T_B_L) {
  const Pose T_W_Lend_inv = (track.at(t_end) * T_B_L).inverse();
  return [track, T_W_Lend_inv, T_B_L](double t) { return T_W_Lend_inv * track.at(t) * T_B_L; };
}

}  // namespace lion
