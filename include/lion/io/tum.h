#pragma once
/// TUM trajectory files: one pose a line, `t tx ty tz qx qy qz qw`.
#include <string>
#include <vector>

#include "lion/core/se3.h"

namespace lion {

struct StampedPose {
  double t = 0.0;
  Pose T = Pose::Identity();
};
using Trajectory = std::vector<StampedPose>;

/// Reads a TUM file; skips '#' comments and blank lines; throws std::runtime_error naming
/// the file and line for a malformed line or a non-unit quaternion.
Trajectory readTum(const std::string& path);
void writeTum(const std::string& path, const Trajectory& trajectory);
/// One TUM line (no newline), full double precision.
std::string formatTumLine(double t, const Pose& T);

}  // namespace lion
