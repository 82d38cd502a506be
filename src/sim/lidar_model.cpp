#include "lion/sim/lidar_model.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace lion::sim {
namespace {
constexpr double kTwoPi = 2.0 * 3.14159265358979323846;
constexpr std::size_t kPacket = 16;  // columns per ray block (World::castRays packets: 16 or 8 rays)

/// Distance along the ray to the entry into the box, or a negative value when it misses.
double rayBoxEntry(const Vec3& o, const Vec3& d, const Vec3& lo, const Vec3& hi) {
  double t0 = 0.0, t1 = 1e30;
  for (int i = 0; i < 3; ++i) {
    if (std::abs(d[i]) < 1e-12) {
      if (o[i] < lo[i] || o[i] > hi[i]) return -1.0;
      continue;
    }
    double a = (lo[i] - o[i]) / d[i], b = (hi[i] - o[i]) / d[i];
    if (a > b) std::swap(a, b);
    t0 = std::max(t0, a);
    t1 = std::min(t1, b);
    if (t0 > t1) return -1.0;
  }
  return t0;
}
}  // namespace

LidarModel::LidarModel(const LidarModelConfig& config, const Pose& T_B_L, std::uint64_t seed, double t_start)
    : config_(config), spec_(lidarSpec(config.model, config.rate, config.columns)), T_B_L_(T_B_L), rng_(deriveSeed(seed, "lidar")) {
  max_range_ = config_.max_range > 0.0 ? config_.max_range : spec_.max_range;
  t_ref_ = t_start;
  phase_ = rng_.uniform(0.0, spec_.firing_period);
  r0_ = rng_.uniform();
  rev_rate_ = config_.rate * (1.0 + rng_.normal(config_.rate_error_sigma));
  if (config_.mask_body) {
    const Vec3 o = T_B_L_.translation();
    bool inside = true;
    for (int i = 0; i < 3; ++i) {
      inside = inside && o[i] > config_.body_min[static_cast<std::size_t>(i)] && o[i] < config_.body_max[static_cast<std::size_t>(i)];
    }
    if (inside) throw std::invalid_argument("lidar: the lidar origin (T_B_L) lies inside the robot body box; move body_min/body_max or set mask_body: false");
  }
}

long long LidarModel::firstColumnOf(long long sweep) const {
  const double denom = rev_rate_ * spec_.firing_period;
  long long k = static_cast<long long>(std::ceil((static_cast<double>(sweep) - r0_ - rev_rate_ * phase_) / denom));
  while (k > 0 && revolutions(k - 1) >= static_cast<double>(sweep)) --k;
  while (revolutions(k) < static_cast<double>(sweep)) ++k;
  return k;
}

double LidarModel::nextStamp() const { return firingTime(firstColumnOf(sweep_)); }
double LidarModel::nextSweepEnd() const { return firingTime(firstColumnOf(sweep_ + 1) - 1); }

LidarScan LidarModel::nextSweep(const World& world, const std::function<Pose(double)>& T_M_B) {
  const long long k_begin = firstColumnOf(sweep_), k_end = firstColumnOf(sweep_ + 1);
  ++sweep_;
  const std::size_t n_rings = spec_.elevations.size();
  const std::size_t n_cols = static_cast<std::size_t>(k_end - k_begin);
  const bool noisy = !config_.noiseless;
  LidarScan scan;
  scan.stamp = firingTime(k_begin);
  scan.time_source = PointTimeSource::kMeasured;
  const bool compensate = config_.motion_compensated;
  Pose T_L0_M = Pose::Identity();
  if (compensate) {
    scan.time_source = PointTimeSource::kNone;
    T_L0_M = (T_M_B(scan.stamp) * T_B_L_).inverse();
    col_T_L0_L_.resize(n_cols);
  }

  // Nominal beam directions in L of every ray (the reported direction), and the rays cast
  // in M (jittered direction, from the lidar pose at the column's firing time).
  // Ray i = c * n_rings + r (column c, ring r) is cast as rays_[castIndex(c, r)]: blocks of
  // kPacket adjacent columns, ring by ring, so a packet of World::castRays holds one ring
  // over adjacent columns: nearly parallel rays, which Embree traces 2.3x faster (8-wide)
  // than the rings of one column (a fan over 30 deg) and 16-wide faster still.
  auto castIndex = [n_cols, n_rings](std::size_t c, std::size_t r) {
    const std::size_t b = c - c % kPacket, width = std::min(kPacket, n_cols - b);
    return b * n_rings + r * width + (c - b);
  };
  std::vector<Eigen::Vector3f>& dir_L = dir_L_;
  std::vector<float>& col_dt = col_dt_;
  dir_L.resize(n_cols * n_rings);
  col_dt.resize(n_cols);
  rays_.resize(n_cols * n_rings);
  const Mat3 R_B_L = T_B_L_.linear();
  const double jitter_half_width = noisy ? std::sqrt(3.0) * config_.beam_jitter : 0.0;
  std::vector<double> cos_el(n_rings), sin_el(n_rings);
  for (std::size_t r = 0; r < n_rings; ++r) {
    cos_el[r] = std::cos(spec_.elevations[r]);
    sin_el[r] = std::sin(spec_.elevations[r]);
  }
  for (std::size_t c = 0; c < n_cols; ++c) {
    const long long k = k_begin + static_cast<long long>(c);
    const double t = firingTime(k);
    col_dt[c] = static_cast<float>(t - scan.stamp);
    const double rev = revolutions(k);
    const double az = kTwoPi * (rev - std::floor(rev));  // encoder angle, clockwise from x_L
    const double ca = std::cos(az), sa = std::sin(az);
    const Pose T_M_L = T_M_B(t) * T_B_L_;
    if (compensate) col_T_L0_L_[c] = T_L0_M * T_M_L;
    const Eigen::Vector3f origin = T_M_L.translation().cast<float>();
    const Mat3 R_M_L = T_M_L.linear();
    for (std::size_t r = 0; r < n_rings; ++r) {
      const std::size_t i = c * n_rings + r;
      const double ce = cos_el[r], se = sin_el[r];
      dir_L[i] = Eigen::Vector3f(static_cast<float>(ce * ca), static_cast<float>(-ce * sa), static_cast<float>(se));
      // Jitter to first order in the (0.2 mrad) angle errors: d/daz and d/del of the
      // direction (still unit length to 1e-7). Uniform jitter with the configured std.
      double da = 0.0, de = 0.0;
      if (jitter_half_width > 0.0) {
        da = jitter_half_width * (2.0 * rng_.uniform() - 1.0);
        de = jitter_half_width * (2.0 * rng_.uniform() - 1.0);
      }
      const Vec3 d_L(ce * ca - da * ce * sa - de * se * ca, -ce * sa - da * ce * ca + de * se * sa, se + de * ce);
      Ray& ray = rays_[castIndex(c, r)];
      ray.origin_W = origin;
      ray.dir_W = (R_M_L * d_L).cast<float>();
      ray.max_range = static_cast<float>(max_range_);
    }
  }
  world.castRays(rays_, hits_);
  rays_cast_ += rays_.size();

  const Vec3 body_lo(config_.body_min[0], config_.body_min[1], config_.body_min[2]);
  const Vec3 body_hi(config_.body_max[0], config_.body_max[1], config_.body_max[2]);
  const Vec3 o_B = T_B_L_.translation();
  scan.points.reserve(rays_.size());
  for (std::size_t i = 0; i < rays_.size(); ++i) {
    const std::size_t j = castIndex(i / n_rings, i % n_rings);
    const RayHit& h = hits_[j];
    if (!h.hit) continue;
    const double u_drop = noisy ? rng_.uniform() : 0.0;
    const double n_range = noisy ? rng_.normal() : 0.0;
    const double n_int = noisy ? 2.0 * rng_.uniform() - 1.0 : 0.0;
    const double range = h.range;
    if (range < config_.min_range || range > max_range_) continue;
    if (config_.mask_body) {
      const Vec3 d_B = R_B_L * dir_L[i].cast<double>();
      // Only rays heading down from above the box (or any ray from beside it) can enter it.
      if (!(o_B.z() >= body_hi.z() && d_B.z() >= 0.0)) {
        const double entry = rayBoxEntry(o_B, d_B, body_lo, body_hi);
        if (entry >= 0.0 && entry < range) continue;
      }
    }
    const double cos_inc = std::clamp(static_cast<double>(-h.normal_W.dot(rays_[j].dir_W)), 0.0, 1.0);
    const double refl = reflectivity(h.material);
    const double detect = max_range_ * std::sqrt(std::min(1.0, refl * cos_inc / config_.detection_reflectivity));
    double p_keep = range <= 0.85 * detect ? 1.0 : range >= detect ? 0.0 : (detect - range) / (0.15 * detect);
    if (noisy) {
      p_keep *= 1.0 - config_.dropout;
      if (u_drop >= p_keep) continue;
    } else if (p_keep < 0.5) {
      continue;
    }
    const double r_meas = noisy ? range + config_.range_noise * n_range : range;
    if (r_meas <= 0.0) continue;
    LidarPoint p;
    if (compensate) {
      // Deskewed: the point in the lidar frame at the stamp, from its column's exact pose.
      p.p_L = (col_T_L0_L_[i / n_rings] * (dir_L[i].cast<double>() * r_meas)).cast<float>();
      p.dt = 0.0f;
    } else {
      p.p_L = dir_L[i] * static_cast<float>(r_meas);
      p.dt = col_dt[i / n_rings];
    }
    p.ring = static_cast<std::uint16_t>(i % n_rings);
    const double intensity = 100.0 * refl * (0.3 + 0.7 * cos_inc) + (noisy ? 2.5 * n_int : 0.0);
    p.intensity = static_cast<float>(std::clamp(intensity, 0.0, 255.0));
    scan.points.push_back(p);
  }
  return scan;
}

}  // namespace lion::sim
