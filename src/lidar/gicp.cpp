#include "lion/lidar/gicp.h"

#include <spdlog/spdlog.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <Eigen/Cholesky>
#include <cmath>
#include <vector>

#include "lion/config/field.h"

namespace lion {
namespace {

constexpr std::size_t kChunk = 256;  // source points per partial sum (fixed: determinism)
constexpr std::size_t kMinInliers = 6;

struct Partial {
  Mat6 H = Mat6::Zero();
  Vec6 b = Vec6::Zero();
  double error = 0.0;
  std::size_t inliers = 0;
};

/// Robust cost rho(e) and weight rho'(e) of a squared Mahalanobis residual e.
inline void robust(RobustKernel kernel, double width, double e, double* cost, double* weight) {
  if (kernel == RobustKernel::kHuber) {  // on sqrt(e)
    const double s = std::sqrt(e);
    if (s <= width) {
      *cost = e;
      *weight = 1.0;
    } else {
      *cost = 2.0 * width * s - width * width;
      *weight = width / s;
    }
  } else if (kernel == RobustKernel::kCauchy) {
    const double c2 = width * width;
    *cost = c2 * std::log1p(e / c2);
    *weight = 1.0 / (1.0 + e / c2);
  } else {
    *cost = e;
    *weight = 1.0;
  }
}

/// Inverse of a symmetric positive-definite 3x3 matrix (adjugate); false if singular.
inline bool inverseSym3(const Mat3& C, Mat3* M) {
  const double a = C(0, 0), b = C(0, 1), c = C(0, 2), d = C(1, 1), e = C(1, 2), f = C(2, 2);
  const double A = d * f - e * e, B = c * e - b * f, Cc = b * e - c * d;
  const double det = a * A + b * B + c * Cc;
  if (!(det > 0.0)) return false;
  const double inv = 1.0 / det;
  (*M)(0, 0) = A * inv;
  (*M)(0, 1) = (*M)(1, 0) = B * inv;
  (*M)(0, 2) = (*M)(2, 0) = Cc * inv;
  (*M)(1, 1) = (a * f - c * c) * inv;
  (*M)(1, 2) = (*M)(2, 1) = (b * c - a * e) * inv;
  (*M)(2, 2) = (a * d - b * b) * inv;
  return true;
}

/// A preprocessed cloud as a GICP target (the interface LocalMap has).
struct CloudTarget {
  const PreprocessedCloud& cloud;
  std::size_t size() const { return cloud.size(); }
  bool nearest(const Vec3& q, double max_sq_dist, std::size_t* j, double* d2) const {
    return cloud.tree().nearest(q, max_sq_dist, j, d2);
  }
  const Vec3& point(std::size_t j) const { return cloud.points()[j]; }
  const Mat3& covariance(std::size_t j) const { return cloud.covariances()[j]; }
};

}  // namespace

struct Gicp::Arena {
  explicit Arena(int n) : arena(n) {}
  tbb::task_arena arena;
};

Gicp::Gicp(const GicpConfig& config) : config_(config) {
  validateConfig(config_);
  if (config_.num_threads > 1) arena_ = std::make_unique<Arena>(config_.num_threads);
}

Gicp::~Gicp() = default;

void Gicp::setMaxCorrespondenceDistance(double d) {
  if (d > 0.0 && std::isfinite(d)) config_.max_correspondence_distance = d;
}

template <class Target>
GicpLinearization Gicp::linearizeAgainst(const Target& target, const PreprocessedCloud& source, const Pose& T) const {
  const std::size_t n = source.size();
  const std::size_t num_chunks = (n + kChunk - 1) / kChunk;
  std::vector<Partial> partial(num_chunks);
  const Mat3 R = T.linear();
  const Vec3 t = T.translation();
  const double max_d2 = config_.max_correspondence_distance * config_.max_correspondence_distance;
  const auto& sp = source.points();
  const auto& sc = source.covariances();
  const RobustKernel kernel = config_.robust_kernel;
  const double width = config_.robust_kernel_width;

  auto run_chunk = [&](std::size_t c) {
    Partial acc;
    const std::size_t end = std::min(n, (c + 1) * kChunk);
    for (std::size_t i = c * kChunk; i < end; ++i) {
      const Vec3& p = sp[i];
      const Vec3 q = R * p + t;
      std::size_t j = 0;
      double d2 = 0.0;
      if (!target.nearest(q, max_d2, &j, &d2)) continue;
      const Mat3 C = target.covariance(j) + R * sc[i] * R.transpose();
      Mat3 M;
      if (!inverseSym3(C, &M)) continue;
      const Vec3 r = q - target.point(j);
      const Vec3 Mr = M * r;
      const double e = r.dot(Mr);
      double cost = 0.0, w = 1.0;
      robust(kernel, width, e, &cost, &w);
      // J = R [-hat(p), I]; with N = R^T M R and g = R^T M r:
      //   J^T M J = [-hat(p) N hat(p), hat(p) N; -N hat(p), N],  J^T M r = [hat(p) g; g].
      const Mat3 N = R.transpose() * M * R;
      const Vec3 g = R.transpose() * Mr;
      const Mat3 Ph = hat(p);
      const Mat3 NPh = N * Ph;                      // N hat(p)
      acc.H.topLeftCorner<3, 3>().noalias() -= w * (Ph * NPh);   // hat(p)^T N hat(p) = -hat(p) N hat(p)
      acc.H.topRightCorner<3, 3>().noalias() += w * (Ph * N);    // -hat(p)^T N = hat(p) N
      acc.H.bottomRightCorner<3, 3>().noalias() += w * N;
      acc.b.head<3>().noalias() += w * (Ph * g);    // -hat(p)^T g = hat(p) g
      acc.b.tail<3>().noalias() += w * g;
      acc.error += 0.5 * cost;
      ++acc.inliers;
    }
    acc.H.bottomLeftCorner<3, 3>() = acc.H.topRightCorner<3, 3>().transpose();
    partial[c] = acc;
  };

  if (arena_ && num_chunks > 1) {
    arena_->arena.execute([&] {
      tbb::parallel_for(tbb::blocked_range<std::size_t>(0, num_chunks, 1), [&](const tbb::blocked_range<std::size_t>& r) {
        for (std::size_t c = r.begin(); c != r.end(); ++c) run_chunk(c);
      });
    });
  } else {
    for (std::size_t c = 0; c < num_chunks; ++c) run_chunk(c);
  }

  GicpLinearization out;
  for (const Partial& p : partial) {  // ordered combination
    out.H += p.H;
    out.b += p.b;
    out.error += p.error;
    out.num_inliers += p.inliers;
  }
  return out;
}

template <class Target>
GicpResult Gicp::alignTo(const Target& target, const PreprocessedCloud& source, const Pose& T_target_source_guess) const {
  GicpResult res;
  res.T_target_source = T_target_source_guess;
  if (target.size() < kMinInliers || source.size() < kMinInliers) {
    spdlog::debug("gicp: too few points (target {}, source {})", target.size(), source.size());
    return res;
  }
  Pose T = T_target_source_guess;
  for (int it = 0; it < config_.max_iterations; ++it) {
    const GicpLinearization lin = linearizeAgainst(target, source, T);
    res.H = lin.H;
    res.b = lin.b;
    res.error = lin.error;
    res.num_inliers = lin.num_inliers;
    if (lin.num_inliers < kMinInliers) {
      spdlog::debug("gicp: only {} correspondences at iteration {}", lin.num_inliers, it);
      res.converged = false;
      break;
    }
    const Eigen::LDLT<Mat6> ldlt(lin.H);
    if (ldlt.info() != Eigen::Success || !ldlt.isPositive()) {
      res.converged = false;
      break;
    }
    const Vec6 dx = -ldlt.solve(lin.b);
    if (!dx.allFinite()) {
      res.converged = false;
      break;
    }
    T = T * expSE3(dx);
    res.iterations = it + 1;
    if (dx.head<3>().norm() < config_.rotation_epsilon && dx.tail<3>().norm() < config_.translation_epsilon) {
      res.converged = true;
      break;
    }
  }
  res.T_target_source = T;
  return res;
}

GicpLinearization Gicp::linearize(const PreprocessedCloud& target, const PreprocessedCloud& source,
                                  const Pose& T_target_source) const {
  return linearizeAgainst(CloudTarget{target}, source, T_target_source);
}

GicpLinearization Gicp::linearize(const LocalMap& target, const PreprocessedCloud& source, const Pose& T_W_source) const {
  return linearizeAgainst(target, source, T_W_source);
}

GicpResult Gicp::align(const PreprocessedCloud& target, const PreprocessedCloud& source,
                       const Pose& T_target_source_guess) const {
  return alignTo(CloudTarget{target}, source, T_target_source_guess);
}

GicpResult Gicp::align(const LocalMap& target, const PreprocessedCloud& source, const Pose& T_W_source_guess) const {
  return alignTo(target, source, T_W_source_guess);
}

std::vector<GicpCorrespondence> Gicp::correspondences(const LocalMap& target, const PreprocessedCloud& source,
                                                      const Pose& T_W_source) const {
  std::vector<GicpCorrespondence> out;
  const double max_d2 = config_.max_correspondence_distance * config_.max_correspondence_distance;
  const auto& sp = source.points();
  for (std::size_t i = 0; i < sp.size(); ++i) {
    std::size_t j = 0;
    double d2 = 0.0;
    if (target.nearest(T_W_source * sp[i], max_d2, &j, &d2)) out.push_back({i, j});
  }
  return out;
}

}  // namespace lion
