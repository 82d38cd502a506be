// The ~cloud output of lion_node (see keyframe_cloud.h).
#include "keyframe_cloud.h"

#include <algorithm>
#include <cmath>

#include "lion/lidar/deskew.h"
#include "lion/lidar/voxel_grid.h"

namespace lion::node {

KeyframeCloud::KeyframeCloud(KeyframeCloudOptions options) : options_(options) {}

void KeyframeCloud::addScan(const LidarScan& scan) {
  scans_.emplace_back(scanEndTime(scan), scan);
  while (scans_.size() > options_.max_pending) scans_.pop_front();
}

std::optional<std::vector<Eigen::Vector3f>> KeyframeCloud::onKeyframe(const KeyframeOutput& kf) {
  const Pose T_W_Lend = kf.T_W_B * kf.T_B_L;
  const bool have_prev = have_prev_;
  const double t_prev = prev_t_;
  const Pose T_W_Lprev = prev_T_W_L_;
  have_prev_ = true;
  prev_t_ = kf.t;
  prev_T_W_L_ = T_W_Lend;

  while (!scans_.empty() && scans_.front().first < kf.t - 1e-9) scans_.pop_front();
  if (scans_.empty() || std::abs(scans_.front().first - kf.t) > 1e-9) return std::nullopt;
  const LidarScan scan = std::move(scans_.front().second);
  scans_.pop_front();

  std::vector<Vec3> points;
  std::vector<double> times;
  points.reserve(scan.points.size());
  times.reserve(scan.points.size());
  for (const LidarPoint& p : scan.points) {
    const Vec3 q = p.p_L.cast<double>();
    const double r = q.norm();
    if (!q.allFinite() || !std::isfinite(p.dt) || r < options_.min_range || r > options_.max_range) continue;
    points.push_back(q);
    times.push_back(scan.stamp + static_cast<double>(p.dt));
  }
  if (have_prev && kf.t > t_prev) {
    const Pose T_Lend_W = T_W_Lend.inverse();
    const LidarMotion motion = [&](double t) {
      const double alpha = std::clamp((t - t_prev) / (kf.t - t_prev), 0.0, 1.0);
      return T_Lend_W * interpolatePose(T_W_Lprev, T_W_Lend, alpha);
    };
    deskewPoints(points, times, motion, options_.deskew_time_step);
  }
  const VoxelGridResult grid = voxelGridDownsample(points, options_.voxel_size);
  std::vector<Eigen::Vector3f> out;
  out.reserve(grid.points.size());
  for (const Vec3& p : grid.points) out.push_back((T_W_Lend * p).cast<float>());
  return out;
}

}  // namespace lion::node
