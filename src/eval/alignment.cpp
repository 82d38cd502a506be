#include "lion/eval/alignment.h"

#include <Eigen/Geometry>
#include <cmath>
#include <string>

#include "lion/eval/eval_error.h"

namespace lion {

Pose alignUmeyamaSE3(const std::vector<Vec3>& src, const std::vector<Vec3>& dst) {
  if (src.size() != dst.size()) throw EvalError("Umeyama alignment: point sets of different sizes");
  if (src.size() < 3) throw EvalError("Umeyama alignment needs at least 3 points, got " + std::to_string(src.size()));
  Eigen::Matrix3Xd S(3, src.size()), D(3, dst.size());
  for (std::size_t i = 0; i < src.size(); ++i) {
    S.col(static_cast<Eigen::Index>(i)) = src[i];
    D.col(static_cast<Eigen::Index>(i)) = dst[i];
  }
  const Eigen::Matrix4d T = Eigen::umeyama(S, D, false);
  return makePose(Mat3(T.topLeftCorner<3, 3>()), Vec3(T.topRightCorner<3, 1>()));
}

Pose alignRigid2D(const std::vector<Vec3>& src, const std::vector<Vec3>& dst) {
  if (src.size() != dst.size()) throw EvalError("2D alignment: point sets of different sizes");
  if (src.size() < 2) throw EvalError("2D alignment needs at least 2 points, got " + std::to_string(src.size()));
  Eigen::Vector2d ms = Eigen::Vector2d::Zero(), md = Eigen::Vector2d::Zero();
  for (std::size_t i = 0; i < src.size(); ++i) {
    ms += src[i].head<2>();
    md += dst[i].head<2>();
  }
  ms /= static_cast<double>(src.size());
  md /= static_cast<double>(src.size());
  // Closed form: yaw = atan2(sum cross(s, d), sum dot(s, d)) over centred points.
  double sc = 0.0, sd = 0.0;
  for (std::size_t i = 0; i < src.size(); ++i) {
    const Eigen::Vector2d s = src[i].head<2>() - ms, d = dst[i].head<2>() - md;
    sd += s.dot(d);
    sc += s.x() * d.y() - s.y() * d.x();
  }
  const double yaw = std::atan2(sc, sd);
  const Eigen::Rotation2Dd R(yaw);
  const Eigen::Vector2d t = md - R * ms;
  return makePose(Mat3(Eigen::AngleAxisd(yaw, Vec3::UnitZ())), Vec3(t.x(), t.y(), 0.0));
}

}  // namespace lion
