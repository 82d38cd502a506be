#include "lion/config/sensor_config.h"

#include <cmath>

namespace lion {

std::string PoseConfig::validate() const {
  const double n = std::sqrt(rotation_xyzw[0] * rotation_xyzw[0] + rotation_xyzw[1] * rotation_xyzw[1] +
                             rotation_xyzw[2] * rotation_xyzw[2] + rotation_xyzw[3] * rotation_xyzw[3]);
  if (std::abs(n - 1.0) > 1e-3) return "rotation_xyzw must be a unit quaternion (norm " + std::to_string(n) + ")";
  return "";
}

Pose PoseConfig::toPose() const {
  const Quat q(rotation_xyzw[3], rotation_xyzw[0], rotation_xyzw[1], rotation_xyzw[2]);
  return makePose(q, Vec3(translation[0], translation[1], translation[2]));
}

PoseConfig PoseConfig::fromPose(const Pose& T) {
  PoseConfig c;
  const Quat q(T.linear());
  const Vec3& t = T.translation();
  c.translation = {t.x(), t.y(), t.z()};
  c.rotation_xyzw = {q.x(), q.y(), q.z(), q.w()};
  return c;
}

}  // namespace lion
