#include "lion/eval/ate.h"

#include "lion/eval/alignment.h"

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
  return r;
}

}  // namespace lion
