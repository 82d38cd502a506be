#include "lion/estimator/time_offset_estimator.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <limits>

namespace lion {
namespace {

using Vec5 = Eigen::Matrix<double, 5, 1>;
using Mat5 = Eigen::Matrix<double, 5, 5>;

/// The share of a wrong deskew offset's effect on a pair that the model may miss, taken as
/// noise (a ground robot's registrations were measured to follow 10-40 % of a 10-30 ms
/// offset error against the model; docs/experiments/2026-12-25-time-offset-rotation.md).
constexpr double kModelError = 0.5;

/// The self-check of an estimate away from the prior: once kMinFitPairs pairs were deskewed
/// with it (within max(kFitTolerance, 2 sigma)) and as many with the prior, their median
/// normalized residual must not exceed kWorseFit times the prior's (a right estimate makes
/// the registrations fit the gyroscope better).
constexpr std::size_t kMinFitPairs = 50;
constexpr double kWorseFit = 1.3;
constexpr double kFitTolerance = 0.001;  // [s]

/// The axes' agreement: the td of each lidar axis whose std is below kAxisSigmaMax must agree
/// with the others' within 3 combined sigma (a ground robot's vibrating roll and pitch and its
/// yaw were measured to disagree where the joint estimate was wrong).
constexpr double kAxisSigmaMax = 0.01;  // [s]

/// Pairs per block of the sandwich covariance (10: about 1 s at 10 Hz).
constexpr std::size_t kBlock = 10;

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

}  // namespace

TimeOffsetEstimator::TimeOffsetEstimator(const TimeOffsetEstimatorOptions& o) : opt_(o) {
  estimate_.offset = o.prior;
  estimate_.sigma = o.prior_sigma;
}

void TimeOffsetEstimator::addGyro(double t, const Vec3& omega_B) {
  if (!std::isfinite(t) || !omega_B.allFinite()) return;
  if (!gyro_t_.empty() && t <= gyro_t_.back()) return;  // out of order or repeated: the first kept
  gyro_t_.push_back(t);
  gyro_.push_back(omega_B);
  dropOldGyro();
}

void TimeOffsetEstimator::dropOldGyro() {
  // Pairs older than max_age behind the newest reading go (without registrations the
  // readings would pile up behind the last pair); then keep what the oldest pair needs at the largest shifts of td and dc (and a reading
  // before it); without pairs, the readings of the last second on top.
  while (!pairs_.empty() && pairs_.front().a.t + opt_.prior < gyro_t_.back() - opt_.max_age) pairs_.pop_front();
  const double oldest = pairs_.empty() ? gyro_t_.back() - 1.0 - opt_.prior : pairs_.front().a.t - pairs_.front().a.lag[0];
  const double keep_from = oldest + opt_.prior - 2.0 * opt_.max_shift - 0.05;
  while (gyro_t_.size() > 2 && gyro_t_[1] < keep_from) {
    gyro_t_.pop_front();
    gyro_.pop_front();
  }
}

TimeOffsetEstimator::ScanTimes TimeOffsetEstimator::scanTimes(const std::vector<float>& point_dt, double stamp,
                                                             double end, double applied) {
  ScanTimes s;
  s.t = end - applied;
  s.applied = applied;
  float lo = 0.0f, hi = 0.0f;
  bool any = false;
  for (float dt : point_dt) {
    if (!std::isfinite(dt)) continue;
    lo = any ? std::min(lo, dt) : dt;
    hi = any ? std::max(hi, dt) : dt;
    any = true;
  }
  if (!any || hi <= lo) {  // no per-point times: every point at the stamp
    s.lag[0] = end - stamp - (any ? static_cast<double>(lo) : 0.0);
    s.weight[0] = 1.0;
    s.bins = 1;
    return s;
  }
  std::array<double, kTimeBins> sum{}, count{};
  const double width = static_cast<double>(hi - lo) / static_cast<double>(kTimeBins);
  for (float dt : point_dt) {
    if (!std::isfinite(dt)) continue;
    const auto j = std::min(kTimeBins - 1, static_cast<std::size_t>(static_cast<double>(dt - lo) / width));
    sum[j] += static_cast<double>(dt);
    count[j] += 1.0;
  }
  double total = 0.0;
  for (double c : count) total += c;
  for (std::size_t j = 0; j < kTimeBins; ++j) {
    if (count[j] == 0.0) continue;
    s.lag[s.bins] = end - (stamp + sum[j] / count[j]);
    s.weight[s.bins] = count[j] / total;
    ++s.bins;
  }
  return s;
}

bool TimeOffsetEstimator::addRotation(const ScanTimes& a, const ScanTimes& b, const Mat3& R_La_Lb,
                                      const Mat3& R_B_L) {
  const bool finite = std::isfinite(a.t + a.applied + b.t + b.applied);
  if (!finite || a.bins == 0 || b.bins == 0 || !(b.t > a.t) || !R_La_Lb.allFinite()) return false;
  pairs_.push_back({a, b, R_La_Lb});
  while (pairs_.size() > opt_.max_pairs) pairs_.pop_front();
  if (++since_solve_ < std::max(opt_.solve_every, pairs_.size() / 4)) return false;
  solve(R_B_L);
  return true;
}

TimeOffsetEstimator::Attitude TimeOffsetEstimator::attitude(const Vec3& b_g) const {
  Attitude a;
  a.max_reading_gap = opt_.max_reading_gap;
  a.t.assign(gyro_t_.begin(), gyro_t_.end());
  a.w.assign(gyro_.begin(), gyro_.end());
  a.R.resize(a.t.size());
  a.gaps_before.assign(a.t.size() + 1, 0);
  if (a.t.empty()) return a;
  a.b_g = b_g;
  a.R[0].setIdentity();
  for (std::size_t i = 1; i < a.t.size(); ++i) {
    a.gaps_before[i] = a.gaps_before[i - 1] + ((a.t[i] - a.t[i - 1] > opt_.max_reading_gap) ? 1 : 0);
    a.R[i] = orthonormalize(a.R[i - 1] * expSO3((0.5 * (a.w[i - 1] + a.w[i]) - b_g) * (a.t[i] - a.t[i - 1])));
  }
  a.gaps_before[a.t.size()] = a.gaps_before[a.t.size() - 1];
  return a;
}

bool TimeOffsetEstimator::Attitude::at(double s, Mat3& R_out) const {
  if (t.empty() || s < t.front() || s > t.back()) return false;
  auto i = static_cast<std::size_t>(std::upper_bound(t.begin(), t.end(), s) - t.begin());
  i = (i == 0) ? 0 : i - 1;
  if (i + 1 >= t.size()) {
    R_out = R.back();
    return true;
  }
  const double alpha = (s - t[i]) / (t[i + 1] - t[i]);
  const Vec3 w_s = (1.0 - alpha) * w[i] + alpha * w[i + 1];
  R_out = R[i] * expSO3((0.5 * (w[i] + w_s) - b_g) * (s - t[i]));
  return true;
}

bool TimeOffsetEstimator::Attitude::between(double s1, double s2, const Mat3& R_B_L, Mat3& Q) const {
  Mat3 R1, R2;
  if (!at(s1, R1) || !at(s2, R2)) return false;
  // No IMU gap between s1 and s2: interval k = (t[k], t[k+1]) holds s when t[k] <= s < t[k+1].
  const auto interval = [this](double s) {
    const auto i = static_cast<std::size_t>(std::upper_bound(t.begin(), t.end(), s) - t.begin());
    return i == 0 ? std::size_t{0} : std::min(i - 1, t.size() - 1);
  };
  const std::size_t k1 = std::min(interval(s1), interval(s2)), k2 = std::max(interval(s1), interval(s2));
  if (gaps_before[k2 + 1] != gaps_before[k1]) return false;
  Q = R_B_L.transpose() * R1.transpose() * R2 * R_B_L;
  return true;
}

bool TimeOffsetEstimator::registeredFrame(const ScanTimes& s, double td, double dc, const Attitude& att,
                                          const Mat3& R_B_L, Mat3& D) {
  Vec3 phi = Vec3::Zero();
  Mat3 Q1, Q2;
  for (std::size_t j = 0; j < s.bins; ++j) {
    const double u = s.t - s.lag[j] - dc;
    if (!att.between(s.t + s.applied, u + td, R_B_L, Q1) || !att.between(u + s.applied, s.t + s.applied, R_B_L, Q2)) {
      return false;
    }
    phi += s.weight[j] * logSO3(Q1 * Q2);
  }
  D = expSO3(phi);
  return true;
}

bool TimeOffsetEstimator::residual(const Pair& p, double td, double dc, const Attitude& att, const Mat3& R_B_L,
                                   Vec3& r) {
  Mat3 D_a, D_b, Q;
  if (!registeredFrame(p.a, td, dc, att, R_B_L, D_a) || !registeredFrame(p.b, td, dc, att, R_B_L, D_b) ||
      !att.between(p.a.t + p.a.applied, p.b.t + p.b.applied, R_B_L, Q)) {
    return false;
  }
  r = logSO3((D_a.transpose() * Q * D_b).transpose() * p.R_La_Lb);
  return true;
}

bool TimeOffsetEstimator::linearize(const Pair& p, const Unknowns& x, const Attitude& att, const Mat3& R_B_L,
                                    Linearized& out) {
  constexpr double h = 5e-4;  // [s] central differences in td and dc
  Vec3 r_tp, r_tm, r_cp, r_cm;
  if (!residual(p, x.td, x.dc, att, R_B_L, out.r) || !residual(p, x.td + h, x.dc, att, R_B_L, r_tp) ||
      !residual(p, x.td - h, x.dc, att, R_B_L, r_tm) || !residual(p, x.td, x.dc + h, att, R_B_L, r_cp) ||
      !residual(p, x.td, x.dc - h, att, R_B_L, r_cm)) {
    return false;
  }
  out.J.col(0) = (r_tp - r_tm) / (2.0 * h);
  out.J.col(1) = (r_cp - r_cm) / (2.0 * h);
  out.J.rightCols<3>() = (p.b.t - p.a.t) * R_B_L.transpose();
  return true;
}

void TimeOffsetEstimator::checkFit(const std::vector<Linearized>& lin, const std::vector<PairOffsets>& offsets,
                                   const Vec3& sigma_r, double td, double tol) {
  estimate_.fit_ratio = 0.0;
  estimate_.worse_fit = false;
  if (std::abs(td - opt_.prior) <= tol) return;  // the estimate is the prior: nothing to compare
  std::vector<double> at_prior, near_estimate;
  for (std::size_t i = 0; i < lin.size(); ++i) {
    const PairOffsets& o = offsets[i];
    const double n = lin[i].r.cwiseQuotient(sigma_r).norm();
    if (o.a == opt_.prior && o.b == opt_.prior) at_prior.push_back(n);
    if (std::abs(o.a - td) <= tol && std::abs(o.b - td) <= tol) near_estimate.push_back(n);
  }
  if (at_prior.size() < kMinFitPairs || near_estimate.size() < kMinFitPairs) return;
  estimate_.fit_ratio = median(near_estimate) / median(at_prior);
  estimate_.worse_fit = estimate_.fit_ratio > kWorseFit;
}

void TimeOffsetEstimator::checkAxes(double td, const Vec3& axis_H, const Vec3& axis_g,
                                    const std::vector<Vec3>& axis_block_scores) {
  // Each lidar axis's own td (one Gauss-Newton step from the joint one, the other unknowns
  // held) with its std (the larger of the curvature's and the 1 s block sandwich).
  estimate_.axes_disagree = false;
  for (int k = 0; k < 3; ++k) {
    estimate_.axis_offset[k] = std::numeric_limits<double>::quiet_NaN();
    estimate_.axis_sigma[k] = std::numeric_limits<double>::infinity();
    if (!(axis_H[k] > 0.0)) continue;
    double meat = 0.0;
    for (const Vec3& b : axis_block_scores) meat += b[k] * b[k];
    estimate_.axis_offset[k] = td - axis_g[k] / axis_H[k];
    estimate_.axis_sigma[k] = std::sqrt(std::max(1.0 / axis_H[k], meat / (axis_H[k] * axis_H[k])));
  }
  for (int i = 0; i < 3; ++i) {
    for (int j = i + 1; j < 3; ++j) {
      const double si = estimate_.axis_sigma[i], sj = estimate_.axis_sigma[j];
      if (!(si < kAxisSigmaMax && sj < kAxisSigmaMax)) continue;  // an axis that observes little says nothing
      if (std::abs(estimate_.axis_offset[i] - estimate_.axis_offset[j]) > 3.0 * std::hypot(si, sj)) {
        estimate_.axes_disagree = true;
      }
    }
  }
}

void TimeOffsetEstimator::solve(const Mat3& R_B_L) {
  since_solve_ = 0;
  Unknowns x{estimate_.offset, estimate_.centroid_shift, estimate_.gyro_bias};
  const double prior_info = 1.0 / (opt_.prior_sigma * opt_.prior_sigma);
  const double centroid_info = 1.0 / (opt_.centroid_shift_sigma * opt_.centroid_shift_sigma);
  Vec3 sigma_r = Vec3::Zero();
  Mat5 H = Mat5::Zero();
  std::vector<Linearized> lin;
  std::vector<PairOffsets> offsets;  // per linearized pair: the offsets its scans were deskewed with
  const double tol = std::max(kFitTolerance, 2.0 * estimate_.sigma);
  std::vector<double> applied_error;  // per pair: the larger |offset applied - td| of its scans
  std::vector<Vec5> block_scores;     // per block of kBlock consecutive pairs: their scores' sum
  std::vector<Vec3> axis_block_scores;  // the same per lidar axis, td's part alone
  Vec3 axis_H = Vec3::Zero(), axis_g = Vec3::Zero();
  double span = 0.0;
  lin.reserve(pairs_.size());
  for (int it = 0; it < opt_.iterations; ++it) {
    lin.clear();
    offsets.clear();
    applied_error.clear();
    span = 0.0;
    const Attitude att = attitude(x.b_g);
    Linearized l;
    for (const Pair& p : pairs_) {
      if (!linearize(p, x, att, R_B_L, l)) continue;
      lin.push_back(l);
      offsets.push_back({p.a.applied, p.b.applied});
      applied_error.push_back(std::max(std::abs(p.a.applied - x.td), std::abs(p.b.applied - x.td)));
      span += p.b.t - p.a.t;
    }
    if (lin.size() < 3) return;  // not enough pairs covered by the gyroscope yet
    // The rotation noise per lidar axis from the residuals (the axes differ: a ground
    // robot's roll and pitch against its yaw).
    for (int k = 0; k < 3; ++k) {
      std::vector<double> comps;
      comps.reserve(lin.size());
      for (const Linearized& y : lin) comps.push_back(std::abs(y.r[k]));
      sigma_r[k] = std::max(opt_.min_rotation_noise, 1.4826 * median(comps));
    }
    H.setZero();
    Vec5 g = Vec5::Zero();
    block_scores.clear();
    axis_block_scores.clear();
    axis_H.setZero();
    axis_g.setZero();
    for (std::size_t i = 0; i < lin.size(); ++i) {
      const Linearized& y = lin[i];
      const double n = y.r.cwiseQuotient(sigma_r).norm() / std::sqrt(3.0);
      const double huber = (n > 3.0) ? 3.0 / n : 1.0;
      Vec3 w;
      for (int k = 0; k < 3; ++k) {
        const double model = kModelError * y.J(k, 0) * applied_error[i];
        w[k] = huber / (sigma_r[k] * sigma_r[k] + model * model);
      }
      H += y.J.transpose() * w.asDiagonal() * y.J;
      const Vec5 score = y.J.transpose() * w.asDiagonal() * y.r;
      g += score;
      if (i % kBlock == 0) {
        block_scores.emplace_back(Vec5::Zero());
        axis_block_scores.emplace_back(Vec3::Zero());
      }
      block_scores.back() += score;
      for (int k = 0; k < 3; ++k) {
        axis_H[k] += w[k] * y.J(k, 0) * y.J(k, 0);
        axis_g[k] += w[k] * y.J(k, 0) * y.r[k];
        axis_block_scores.back()[k] += w[k] * y.J(k, 0) * y.r[k];
      }
    }
    H(0, 0) += prior_info;
    g(0) += prior_info * (x.td - opt_.prior);
    H(1, 1) += centroid_info;
    g(1) += centroid_info * x.dc;
    const Vec5 dx = H.ldlt().solve(-g);
    if (!dx.allFinite()) return;
    x.td = std::clamp(x.td + dx(0), opt_.prior - opt_.max_shift, opt_.prior + opt_.max_shift);
    x.dc = std::clamp(x.dc + dx(1), -opt_.max_shift, opt_.max_shift);
    x.b_g += dx.tail<3>();
    if (std::abs(dx(0)) < 1e-6 && std::abs(dx(1)) < 1e-6) break;
  }
  const Mat5 H_inv = H.ldlt().solve(Mat5::Identity());
  Mat5 meat = Mat5::Zero();
  for (const Vec5& b : block_scores) meat += b * b.transpose();
  meat(0, 0) += prior_info;
  meat(1, 1) += centroid_info;
  const Mat5 sandwich = H_inv * meat * H_inv;
  estimate_.offset = x.td;
  estimate_.sigma = std::sqrt(std::max({0.0, H_inv(0, 0), sandwich(0, 0)}));
  estimate_.centroid_shift = x.dc;
  estimate_.gyro_bias = x.b_g;
  estimate_.rotation_noise = sigma_r;
  estimate_.pairs = lin.size();
  estimate_.span = span;
  estimate_.solved = true;
  checkFit(lin, offsets, sigma_r, x.td, tol);
  checkAxes(x.td, axis_H, axis_g, axis_block_scores);
  estimate_.usable = !estimate_.worse_fit && !estimate_.axes_disagree && estimate_.sigma <= opt_.apply_sigma && span >= opt_.min_span;
  estimate_.departs_from_prior = std::abs(x.td - opt_.prior) > 3.0 * estimate_.sigma;
}

}  // namespace lion
