#include "lion/core/se3.h"

namespace lion {

Pose makePose(const Mat3& R, const Vec3& t) {
  Pose T = Pose::Identity();
  T.linear() = R;
  T.translation() = t;
  return T;
}

Pose makePose(const Quat& q, const Vec3& t) { return makePose(q.normalized().toRotationMatrix(), t); }

Pose expSE3(const Vec6& xi) {
  const Vec3 phi = xi.head<3>();
  const Vec3 rho = xi.tail<3>();
  return makePose(expSO3(phi), leftJacobianSO3(phi) * rho);
}

Vec6 logSE3(const Pose& T) {
  Vec6 xi;
  const Vec3 phi = logSO3(T.linear());
  xi.head<3>() = phi;
  xi.tail<3>() = leftJacobianInvSO3(phi) * T.translation();
  return xi;
}

Mat6 adjointSE3(const Pose& T) {
  Mat6 Ad = Mat6::Zero();
  const Mat3 R = T.linear();
  Ad.topLeftCorner<3, 3>() = R;
  Ad.bottomRightCorner<3, 3>() = R;
  Ad.bottomLeftCorner<3, 3>() = hat(T.translation()) * R;
  return Ad;
}

Pose interpolatePose(const Pose& T0, const Pose& T1, double alpha) {
  return makePose(interpolateSO3(T0.linear(), T1.linear(), alpha),
                  (1.0 - alpha) * T0.translation() + alpha * T1.translation());
}

Pose boxPlus(const Pose& T, const Vec6& xi) { return T * expSE3(xi); }

Vec6 boxMinus(const Pose& Ta, const Pose& Tb) { return logSE3(Ta.inverse() * Tb); }

}  // namespace lion
