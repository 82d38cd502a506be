#include "lion/lidar/degeneracy.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

namespace lion {

DegeneracyResult removeDegenerateInformation(const Mat6& H_in, double ratio, double weight) {
  DegeneracyResult res;
  const Mat6 H = 0.5 * (H_in + H_in.transpose());
  res.information = H;
  if (!H.allFinite()) return res;
  const Mat3 H_rr = H.topLeftCorner<3, 3>();
  const Eigen::Matrix3d H_rt = H.topRightCorner<3, 3>();
  const Eigen::LDLT<Mat3> ldlt(H_rr);
  if (ldlt.info() != Eigen::Success || !ldlt.isPositive() || H_rr.trace() <= 0.0) return res;
  const Mat3 S = H.bottomRightCorner<3, 3>() - H_rt.transpose() * ldlt.solve(H_rt);
  const Eigen::SelfAdjointEigenSolver<Mat3> es(0.5 * (S + S.transpose()));
  if (es.info() != Eigen::Success) return res;
  res.eigenvalues = es.eigenvalues();
  res.eigenvectors = es.eigenvectors();
  const double lmax = res.eigenvalues[2];
  if (!(lmax > 0.0)) return res;
  Mat3 P_tt = Mat3::Identity();
  const double keep = std::sqrt(std::clamp(weight, 0.0, 1.0));
  for (int i = 0; i < 2; ++i) {  // the largest eigenvalue is never degenerate
    const double l = std::max(res.eigenvalues[i], 0.0);
    if (l * ratio < lmax) {
      const Vec3 d = res.eigenvectors.col(i);
      P_tt -= (1.0 - keep) * d * d.transpose();
      res.degenerate_directions.push_back(d);
    }
  }
  if (res.degenerate_directions.empty()) return res;
  Mat6 P = Mat6::Identity();
  P.bottomRightCorner<3, 3>() = P_tt;
  res.information = P.transpose() * H * P;
  res.information = 0.5 * (res.information + res.information.transpose());
  return res;
}

}  // namespace lion
