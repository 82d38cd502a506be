#include <gtest/gtest.h>

#include "lion/lidar/imu_guess.h"

namespace lion {
namespace {

TEST(ImuGuess, ConjugatesBodyMotionIntoTheLidarFrame) {
  const Pose T_B_L = makePose(expSO3(Vec3(0.1, -2.0, 0.3)), Vec3(0.2, -0.1, 0.35));
  const Pose T_W_Bprev = makePose(expSO3(Vec3(0.3, 0.2, -1.0)), Vec3(5, 2, 1));
  const Pose T_W_Bcurr = makePose(expSO3(Vec3(0.32, 0.25, -0.9)), Vec3(5.8, 2.1, 1.05));
  const Pose T_Bprev_Bcurr = T_W_Bprev.inverse() * T_W_Bcurr;
  // Ground truth from the lidar poses in W.
  const Pose truth = (T_W_Bprev * T_B_L).inverse() * (T_W_Bcurr * T_B_L);
  const Pose guess = lidarGuessFromImu(T_Bprev_Bcurr.linear(), T_Bprev_Bcurr.translation(), T_B_L);
  EXPECT_TRUE(guess.isApprox(truth, 1e-12));
}

TEST(ImuGuess, TranslationFromVelocityMatchesConstantAcceleration) {
  // Constant orientation and world acceleration a_W: p(t) = p0 + v t + a t^2 / 2, and the
  // pre-integrated position delta of the measured specific force (a - g) is
  // R^T (a - g) t^2 / 2.
  const Mat3 R = expSO3(Vec3(0.2, -0.1, 0.7));
  const Vec3 v(1.0, 0.5, -0.2), a(0.3, -0.4, 0.1), g(0, 0, -9.81);
  const double dt = 0.1;
  const Vec3 deltaP = R.transpose() * (a - g) * dt * dt / 2.0;
  const Vec3 truth = R.transpose() * (v * dt + a * dt * dt / 2.0);
  EXPECT_LT((bodyTranslationFromImu(R, v, g, dt, deltaP) - truth).norm(), 1e-12);
}

TEST(ImuGuess, ConstantVelocityScalesTheScrew) {
  const Pose T = expSE3((Vec6() << 0.01, 0.02, 0.1, 0.5, 0.1, 0.0).finished());
  EXPECT_TRUE(constantVelocityGuess(T, 0.1, 0.1).isApprox(T, 1e-12));
  EXPECT_TRUE(constantVelocityGuess(T, 0.1, 0.2).isApprox(T * T, 1e-12));
  EXPECT_TRUE(constantVelocityGuess(T, 0.0, 0.1).isApprox(Pose::Identity()));
}

}  // namespace
}  // namespace lion
