// Degeneracy-aware lidar information: closed-form cases.
#include <gtest/gtest.h>

#include "lion/lidar/degeneracy.h"

namespace lion {
namespace {

Mat6 blockDiag(const Vec3& rot, const Vec3& trans) {
  Mat6 H = Mat6::Zero();
  H.diagonal() << rot, trans;
  return H;
}

TEST(Degeneracy, RemovesTheUnconstrainedTranslation) {
  // A corridor along y: translation along y barely constrained.
  const Mat6 H = blockDiag(Vec3(50, 50, 50), Vec3(1000, 5, 1000));
  const DegeneracyResult r = removeDegenerateInformation(H, 10.0, 0.0);
  ASSERT_EQ(r.degenerate_directions.size(), 1u);
  EXPECT_NEAR(std::abs(r.degenerate_directions[0].y()), 1.0, 1e-12);
  EXPECT_NEAR(r.information(4, 4), 0.0, 1e-9);
  EXPECT_NEAR(r.information(3, 3), 1000.0, 1e-9);
  EXPECT_NEAR(r.information(5, 5), 1000.0, 1e-9);
  EXPECT_NEAR(r.information(0, 0), 50.0, 1e-9);
  EXPECT_NEAR(r.eigenvalues[0], 5.0, 1e-9);
}

TEST(Degeneracy, WeightScalesInsteadOfRemoving) {
  const Mat6 H = blockDiag(Vec3(50, 50, 50), Vec3(1000, 5, 1000));
  const DegeneracyResult r = removeDegenerateInformation(H, 10.0, 0.25);
  EXPECT_NEAR(r.information(4, 4), 5.0 * 0.25, 1e-9);
}

TEST(Degeneracy, WellConstrainedIsUnchanged) {
  const Mat6 H = blockDiag(Vec3(50, 50, 50), Vec3(1000, 200, 1000));
  const DegeneracyResult r = removeDegenerateInformation(H, 10.0, 0.0);
  EXPECT_TRUE(r.degenerate_directions.empty());
  EXPECT_LT((r.information - H).norm(), 1e-9);
}

TEST(Degeneracy, AccountsForRotationCoupling) {
  // Translation along x well constrained alone, but fully coupled to a rotation about z:
  // with rotation eliminated the x translation carries no information.
  Mat6 H = blockDiag(Vec3(100, 100, 100), Vec3(100, 1000, 1000));
  H(2, 3) = H(3, 2) = 99.999;  // rotation z <-> translation x, nearly collinear
  const DegeneracyResult r = removeDegenerateInformation(H, 10.0, 0.0);
  ASSERT_EQ(r.degenerate_directions.size(), 1u);
  EXPECT_NEAR(std::abs(r.degenerate_directions[0].x()), 1.0, 1e-6);
  // Along the removed direction the remaining information is zero.
  Vec6 e = Vec6::Zero();
  e.tail<3>() = r.degenerate_directions[0];
  EXPECT_NEAR(e.dot(r.information * e), 0.0, 1e-6);
}

TEST(Degeneracy, BadInputIsLeftUnchanged) {
  Mat6 H = Mat6::Identity();
  H(0, 0) = std::nan("");
  EXPECT_TRUE(removeDegenerateInformation(H, 10.0, 0.0).degenerate_directions.empty());
  const Mat6 Z = Mat6::Zero();
  EXPECT_TRUE(removeDegenerateInformation(Z, 10.0, 0.0).degenerate_directions.empty());
}

}  // namespace
}  // namespace lion
