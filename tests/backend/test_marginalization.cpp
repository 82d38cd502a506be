// Marginalization by Schur complement against the full problem: the reduced problem must
// give the same Gauss-Newton step and the same covariance on the kept blocks.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <random>

#include "jacobian_check.h"
#include "lion/backend/lidar_factor.h"
#include "lion/backend/linear_prior.h"
#include "lion/backend/marginalization.h"

namespace lion {
namespace {

constexpr BlockShape kPose{BlockType::kPose, 7};
constexpr BlockShape kVec{BlockType::kVector, 3};

struct System {
  Eigen::MatrixXd H;
  Eigen::VectorXd g;
};

/// H = sum J^T J, g = sum J^T r over the given block order (tangent space).
System assemble(const std::vector<FactorRef>& factors, const std::vector<double*>& order,
                const std::vector<BlockShape>& shapes) {
  std::vector<int> off(order.size() + 1, 0);
  for (std::size_t b = 0; b < order.size(); ++b) off[b + 1] = off[b] + shapes[b].tangentSize();
  System s{Eigen::MatrixXd::Zero(off.back(), off.back()), Eigen::VectorXd::Zero(off.back())};
  for (const FactorRef& f : factors) {
    Eigen::VectorXd r;
    std::vector<Eigen::MatrixXd> J;
    EXPECT_TRUE(evaluateTangent(f, r, J));
    for (std::size_t a = 0; a < f.blocks.size(); ++a) {
      const int ia = off[std::find(order.begin(), order.end(), f.blocks[a]) - order.begin()];
      s.g.segment(ia, J[a].cols()) += J[a].transpose() * r;
      for (std::size_t c = 0; c < f.blocks.size(); ++c) {
        const int ic = off[std::find(order.begin(), order.end(), f.blocks[c]) - order.begin()];
        s.H.block(ia, ic, J[a].cols(), J[c].cols()) += J[a].transpose() * J[c];
      }
    }
  }
  return s;
}

std::unique_ptr<LinearPriorFactor> randomLinear(std::mt19937& rng, const std::vector<BlockShape>& shapes,
                                                const std::vector<double*>& blocks, int rows) {
  std::normal_distribution<double> n(0.0, 1.0);
  int cols = 0;
  std::vector<Eigen::VectorXd> x0;
  for (std::size_t k = 0; k < shapes.size(); ++k) {
    cols += shapes[k].tangentSize();
    Eigen::VectorXd v = Eigen::Map<const Eigen::VectorXd>(blocks[k], shapes[k].size);
    if (shapes[k].type == BlockType::kVector) {
      for (int i = 0; i < v.size(); ++i) v[i] += 0.3 * n(rng);
    }
    x0.push_back(v);
  }
  Eigen::MatrixXd J(rows, cols);
  Eigen::VectorXd r0(rows);
  for (int i = 0; i < J.size(); ++i) J.data()[i] = n(rng);
  for (int i = 0; i < rows; ++i) r0[i] = n(rng);
  return std::make_unique<LinearPriorFactor>(shapes, std::move(x0), std::move(J), std::move(r0));
}

TEST(Marginalization, ReducedProblemMatchesFullProblem) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  // Blocks: pose A (removed), vector a (removed), pose B, vector b, pose C (kept).
  double A[7], B[7], C[7], a[3], b[3];
  poseToParams(makePose(expSO3(Vec3(0.1, 0.2, 0.3)), Vec3(1, 0, 0)), A);
  poseToParams(makePose(expSO3(Vec3(0.2, 0.1, 0.5)), Vec3(1.2, 0.1, 0)), B);
  poseToParams(makePose(expSO3(Vec3(0.4, 0.0, 0.6)), Vec3(1.5, 0.3, 0.1)), C);
  for (int k = 0; k < 3; ++k) {
    a[k] = u(rng);
    b[k] = u(rng);
  }
  auto lidarAB = makeLidarFactor(makePose(expSO3(Vec3(0.05, 0.0, 0.1)), Vec3(0.2, 0.0, 0.0)), 100.0 * Mat6::Identity());
  auto prior_Aa = randomLinear(rng, {kPose, kVec}, {A, a}, 9);
  auto link_aB = randomLinear(rng, {kVec, kPose, kVec}, {a, B, b}, 6);
  auto link_BC = randomLinear(rng, {kPose, kPose}, {B, C}, 6);
  auto prior_bC = randomLinear(rng, {kVec, kPose}, {b, C}, 9);
  // The lidar factor needs an extrinsic block: use C as a stand-in 7-dof pose block.
  const std::vector<FactorRef> touching{{lidarAB.get(), {A, B, C}, {kPose, kPose, kPose}},
                                        {prior_Aa.get(), {A, a}, {kPose, kVec}},
                                        {link_aB.get(), {a, B, b}, {kVec, kPose, kVec}}};
  const std::vector<FactorRef> others{{link_BC.get(), {B, C}, {kPose, kPose}},
                                      {prior_bC.get(), {b, C}, {kVec, kPose}}};

  std::vector<FactorRef> all = touching;
  all.insert(all.end(), others.begin(), others.end());
  const std::vector<double*> order{A, a, B, b, C};
  const std::vector<BlockShape> shapes{kPose, kVec, kPose, kVec, kPose};
  const int m = 9;
  const System full = assemble(all, order, shapes);
  const Eigen::VectorXd step_full = -full.H.ldlt().solve(full.g);
  const Eigen::MatrixXd cov_full = full.H.inverse();

  const MarginalizationResult res = marginalize(touching, {A, a}, {});
  ASSERT_TRUE(res.prior);
  EXPECT_EQ(res.rank, 21 - m);  // 21 residual rows touch the removed blocks, 9 dims removed
  ASSERT_EQ(res.kept_blocks.size(), 3u);
  std::vector<FactorRef> reduced = others;
  reduced.push_back({res.prior.get(), res.kept_blocks, res.kept_shapes});
  const System red = assemble(reduced, {B, b, C}, {kPose, kVec, kPose});
  // Kept blocks in order of first appearance; the reduced system above is assembled in the
  // full system's order (B, b, C), so the two compare directly.
  EXPECT_EQ(res.kept_blocks, (std::vector<double*>{B, C, b}));
  const Eigen::VectorXd step_red = -red.H.ldlt().solve(red.g);
  EXPECT_LT((step_red - step_full.tail(full.g.size() - m)).cwiseAbs().maxCoeff(), 1e-8);
  EXPECT_LT((red.H.inverse() - cov_full.bottomRightCorner(15, 15)).cwiseAbs().maxCoeff(),
            1e-8 * cov_full.cwiseAbs().maxCoeff());

  // The prior's own Jacobians are right too.
  EXPECT_LT(test::maxJacobianError({res.prior.get(), res.kept_blocks, res.kept_shapes}), 1e-6);
}

TEST(Marginalization, ConstantBlocksGetNoColumnsAndUnconnectedGivesNoPrior) {
  std::mt19937 rng(2);
  double A[7], B[7], a[3] = {0.1, 0.2, 0.3};
  poseToParams(Pose::Identity(), A);
  poseToParams(makePose(expSO3(Vec3(0.1, 0, 0)), Vec3(1, 0, 0)), B);
  auto f = randomLinear(rng, {kPose, kPose}, {A, B}, 12);
  MarginalizationResult res = marginalize({{f.get(), {A, B}, {kPose, kPose}}}, {A}, {B});
  EXPECT_FALSE(res.prior);  // B constant: nothing stays
  auto g = randomLinear(rng, {kVec}, {a}, 3);
  res = marginalize({{g.get(), {a}, {kVec}}}, {a}, {});
  EXPECT_FALSE(res.prior);
}

}  // namespace
}  // namespace lion
