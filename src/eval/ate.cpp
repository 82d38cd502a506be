#include "lion/eval/ate.h"

#include "lion/eval/alignment.h"

#include <Eigen/Eigenvalues>
#include <cmath>

namespace lion {

AteResult computeAte(const Association& association) {
  std::vector<Vec3> src, dst;
  src.reserve(association.pairs.size());
  dst.reserve(association.pairs.size());
  for (const AssociatedPose& p : association.pairs) {
    src.push_back(p.T_W_est.translation());
    dst.push_back(p.T_W_gt.translation());
  }
  AteResult r;
  r.T_gt_est = alignUmeyamaSE3(src, dst);
  std::vector<double> et, er;
  et.reserve(src.size());
  er.reserve(src.size());
  for (const AssociatedPose& p : association.pairs) {
    const Pose T = r.T_gt_est * p.T_W_est;
    et.push_back((p.T_W_gt.translation() - T.translation()).norm());
    er.push_back(rotationAngleBetween(p.T_W_gt.linear(), T.linear()));
  }
  r.translation = computeErrorStats(et);
  r.rotation = computeErrorStats(er);
  Vec3 mean = Vec3::Zero();
  for (const Vec3& p : dst) mean += p;
  mean /= static_cast<double>(dst.size());
  Mat3 scatter = Mat3::Zero();
  for (const Vec3& p : dst) scatter += (p - mean) * (p - mean).transpose();
  const Vec3 ev = Eigen::SelfAdjointEigenSolver<Mat3>(scatter).eigenvalues().cwiseMax(0.0);  // ascending
  r.path_spread_ratio = ev(2) > 0.0 ? std::sqrt(ev(1) / ev(2)) : 0.0;
  r.rotation_determined = r.path_spread_ratio >= kAteMinSpreadRatio;
  return r;
}

}  // namespace lion
