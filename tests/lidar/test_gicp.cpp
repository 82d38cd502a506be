#include <gtest/gtest.h>

#include <cstring>
#include <random>

#include "lidar/synthetic_scene.h"
#include "lion/lidar/gicp.h"
#include "lion/lidar/voxel_grid.h"

namespace lion {
namespace {

using test::rotationErrorDeg;
using test::translationError;

PreprocessedCloud makeCloud(const std::vector<Vec3>& pts, double voxel = 0.2) {
  return PreprocessedCloud(voxelGridDownsample(pts, voxel).points, 10, 1e-3);
}

Pose randomPose(std::mt19937& rng, double max_angle_deg, double max_translation) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Vec3 axis(u(rng), u(rng), u(rng));
  axis.normalize();
  Vec3 t(u(rng), u(rng), u(rng));
  t = t.normalized() * max_translation * std::abs(u(rng));
  const double angle = max_angle_deg * M_PI / 180.0 * (0.5 + 0.5 * std::abs(u(rng)));
  return makePose(expSO3(angle * axis), t);
}

TEST(Gicp, RecoversKnownTransformsOnAStructuredRoom) {
  const auto room = test::structuredRoom();
  const PreprocessedCloud target = makeCloud(test::samplePoints(room, 60000, 1, 0.002));
  std::mt19937 rng(42);
  GicpConfig cfg;
  const Gicp gicp(cfg);
  for (int trial = 0; trial < 5; ++trial) {
    const Pose T_true = randomPose(rng, 10.0, 1.0);
    // Independent samples of the same room, seen from the source frame.
    const auto p_W = test::samplePoints(room, 60000, 100 + trial, 0.002);
    const PreprocessedCloud source = makeCloud(test::transformPoints(T_true.inverse(), p_W));
    const GicpResult r = gicp.align(target, source, Pose::Identity());
    EXPECT_TRUE(r.converged) << "trial " << trial;
    EXPECT_LT(translationError(r.T_target_source, T_true), 0.01) << "trial " << trial;
    EXPECT_LT(rotationErrorDeg(r.T_target_source, T_true), 0.1) << "trial " << trial;
    EXPECT_GT(r.num_inliers, source.size() * 9 / 10);
    EXPECT_LE(r.iterations, cfg.max_iterations);
  }
}

// Oracle: the GICP cost with correspondences (brute-force nearest) and Mahalanobis
// matrices frozen at T0, F(T) = 1/2 sum (T p_i - q_j)^T M_i (T p_i - q_j).
struct FrozenCost {
  std::vector<std::size_t> src, tgt;
  std::vector<Mat3> M;
  double operator()(const PreprocessedCloud& target, const PreprocessedCloud& source, const Pose& T) const {
    double F = 0.0;
    for (std::size_t k = 0; k < src.size(); ++k) {
      const Vec3 r = T * source.points()[src[k]] - target.points()[tgt[k]];
      F += 0.5 * r.dot(M[k] * r);
    }
    return F;
  }
};

FrozenCost freeze(const PreprocessedCloud& target, const PreprocessedCloud& source, const Pose& T0, double max_d) {
  FrozenCost c;
  const Mat3 R = T0.linear();
  for (std::size_t i = 0; i < source.size(); ++i) {
    const Vec3 q = T0 * source.points()[i];
    std::size_t best = 0;
    double bd = 1e300;
    for (std::size_t j = 0; j < target.size(); ++j) {
      const double d = (target.points()[j] - q).squaredNorm();
      if (d < bd) bd = d, best = j;
    }
    if (bd > max_d * max_d) continue;
    c.src.push_back(i);
    c.tgt.push_back(best);
    c.M.push_back((target.covariances()[best] + R * source.covariances()[i] * R.transpose()).inverse());
  }
  return c;
}

TEST(Gicp, GradientAndHessianMatchNumericalDerivatives) {
  const auto room = test::structuredRoom();
  const auto p_W = test::samplePoints(room, 4000, 3);
  const PreprocessedCloud target(p_W, 10, 1e-3);
  const Pose T_true = makePose(expSO3(Vec3(0.05, -0.03, 0.1)), Vec3(0.3, -0.2, 0.1));
  // The same points seen from the source frame: zero residuals at T_true.
  const PreprocessedCloud source(test::transformPoints(T_true.inverse(), p_W), 10, 1e-3);
  GicpConfig cfg;
  cfg.robust_kernel = RobustKernel::kNone;
  const Gicp gicp(cfg);

  auto numeric = [&](const FrozenCost& F, const Pose& T, Vec6* grad, Mat6* hess) {
    const double h = 1e-4;
    auto f = [&](const Vec6& xi) { return F(target, source, T * expSE3(xi)); };
    for (int a = 0; a < 6; ++a) {
      Vec6 ea = Vec6::Zero();
      ea[a] = h;
      (*grad)[a] = (f(ea) - f(-ea)) / (2 * h);
      for (int b = 0; b < 6; ++b) {
        Vec6 eb = Vec6::Zero();
        eb[b] = h;
        (*hess)(a, b) = (f(ea + eb) - f(ea - eb) - f(-ea + eb) + f(-ea - eb)) / (4 * h * h);
      }
    }
  };

  // At the optimum (zero residuals) the Gauss-Newton Hessian is the exact Hessian.
  {
    const FrozenCost F = freeze(target, source, T_true, cfg.max_correspondence_distance);
    const GicpLinearization lin = gicp.linearize(target, source, T_true);
    ASSERT_EQ(lin.num_inliers, F.src.size());
    Vec6 g;
    Mat6 Hn;
    numeric(F, T_true, &g, &Hn);
    EXPECT_LT((lin.H - Hn).norm() / Hn.norm(), 1e-5) << "H\n" << lin.H << "\nnumeric\n" << Hn;
    EXPECT_LT(lin.b.norm(), 1e-6 * lin.H.norm());
    EXPECT_NEAR(lin.error, 0.0, 1e-12);
  }
  // Away from it: the gradient b is exact for the frozen cost, and F matches.
  {
    const Pose T0 = T_true * expSE3((Vec6() << 0.01, -0.02, 0.015, 0.05, 0.03, -0.04).finished());
    const FrozenCost F = freeze(target, source, T0, cfg.max_correspondence_distance);
    const GicpLinearization lin = gicp.linearize(target, source, T0);
    ASSERT_EQ(lin.num_inliers, F.src.size());
    Vec6 g;
    Mat6 Hn;
    numeric(F, T0, &g, &Hn);
    EXPECT_LT((lin.b - g).norm() / g.norm(), 1e-6) << lin.b.transpose() << "\n" << g.transpose();
    EXPECT_NEAR(lin.error, F(target, source, T0), 1e-9 * lin.error);
    // The Gauss-Newton H differs from the exact Hessian only by residual-curvature terms.
    EXPECT_LT((lin.H - Hn).norm() / Hn.norm(), 0.05);
  }
}

TEST(Gicp, BitIdenticalForOneAndTwoThreads) {
  const auto room = test::structuredRoom();
  const PreprocessedCloud target = makeCloud(test::samplePoints(room, 30000, 1, 0.002));
  const Pose T_true = makePose(expSO3(Vec3(0.02, 0.03, 0.12)), Vec3(0.5, -0.3, 0.05));
  const PreprocessedCloud source =
      makeCloud(test::transformPoints(T_true.inverse(), test::samplePoints(room, 30000, 2, 0.002)));
  GicpConfig c1, c2;
  c1.num_threads = 1;
  c2.num_threads = 2;
  const GicpResult a = Gicp(c1).align(target, source);
  const GicpResult b = Gicp(c2).align(target, source);
  EXPECT_EQ(std::memcmp(a.T_target_source.matrix().data(), b.T_target_source.matrix().data(), sizeof(double) * 16), 0);
  EXPECT_EQ(std::memcmp(a.H.data(), b.H.data(), sizeof(double) * 36), 0);
  EXPECT_EQ(std::memcmp(a.b.data(), b.b.data(), sizeof(double) * 6), 0);
  EXPECT_EQ(std::memcmp(&a.error, &b.error, sizeof(double)), 0);
  EXPECT_EQ(a.iterations, b.iterations);
  EXPECT_EQ(a.num_inliers, b.num_inliers);
  EXPECT_GT(source.size(), 1024u);  // several chunks, so threads really split the work
}

TEST(Gicp, RobustKernelsConvergeWithOutliers) {
  const auto room = test::structuredRoom();
  auto tgt_pts = test::samplePoints(room, 30000, 1, 0.002);
  auto src_w = test::samplePoints(room, 30000, 9, 0.002);
  // 10 % clutter in the source only (moving objects, noise).
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-4.0, 4.0);
  for (int i = 0; i < 3000; ++i) src_w.emplace_back(u(rng), 0.7 * u(rng), 0.2 * u(rng));
  const Pose T_true = makePose(expSO3(Vec3(0.0, 0.05, -0.1)), Vec3(-0.4, 0.2, 0.1));
  const PreprocessedCloud target = makeCloud(tgt_pts);
  const PreprocessedCloud source = makeCloud(test::transformPoints(T_true.inverse(), src_w));
  for (const RobustKernel k : {RobustKernel::kHuber, RobustKernel::kCauchy}) {
    GicpConfig cfg;
    cfg.robust_kernel = k;
    const GicpResult r = Gicp(cfg).align(target, source);
    EXPECT_TRUE(r.converged) << cfg::enumName(k);
    EXPECT_LT(translationError(r.T_target_source, T_true), 0.02) << cfg::enumName(k);
    EXPECT_LT(rotationErrorDeg(r.T_target_source, T_true), 0.2) << cfg::enumName(k);
  }
}

TEST(Gicp, DegenerateInputsReturnNotConverged) {
  const PreprocessedCloud empty(std::vector<Vec3>{}, 10, 1e-3);
  const auto room = test::structuredRoom();
  const PreprocessedCloud cloud = makeCloud(test::samplePoints(room, 5000, 1));
  const Gicp gicp{GicpConfig{}};
  const Pose guess = makePose(Mat3::Identity(), Vec3(0.1, 0, 0));
  GicpResult r = gicp.align(empty, cloud, guess);
  EXPECT_FALSE(r.converged);
  EXPECT_TRUE(r.T_target_source.isApprox(guess));
  r = gicp.align(cloud, empty, guess);
  EXPECT_FALSE(r.converged);
  // Far apart: no correspondence within the maximum distance.
  r = gicp.align(cloud, cloud, makePose(Mat3::Identity(), Vec3(100, 0, 0)));
  EXPECT_FALSE(r.converged);
  EXPECT_EQ(r.num_inliers, 0u);
  GicpConfig bad;
  bad.max_correspondence_distance = -1.0;
  EXPECT_THROW(Gicp{bad}, ConfigError);
}

}  // namespace
}  // namespace lion
