#include "lion/io/tum.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace lion {

std::string formatTumLine(double t, const Pose& T) {
  const Quat q(T.linear());
  const Vec3& p = T.translation();
  char buf[256];
  std::snprintf(buf, sizeof(buf), "%.9f %.9g %.9g %.9g %.9g %.9g %.9g %.9g", t, p.x(), p.y(), p.z(), q.x(), q.y(),
                q.z(), q.w());
  return buf;
}

Trajectory readTum(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open trajectory file '" + path + "'");
  Trajectory out;
  std::string line;
  int lineno = 0;
  while (std::getline(in, line)) {
    ++lineno;
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    std::istringstream ss(line);
    double v[8];
    for (double& x : v) {
      if (!(ss >> x) || !std::isfinite(x)) {
        throw std::runtime_error(path + ":" + std::to_string(lineno) + ": expected 8 finite numbers (t tx ty tz qx qy qz qw)");
      }
    }
    const Quat q(v[7], v[4], v[5], v[6]);
    if (std::abs(q.norm() - 1.0) > 1e-3) {
      throw std::runtime_error(path + ":" + std::to_string(lineno) + ": quaternion is not unit");
    }
    out.push_back({v[0], makePose(q, Vec3(v[1], v[2], v[3]))});
  }
  return out;
}

void writeTum(const std::string& path, const Trajectory& trajectory) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write trajectory file '" + path + "'");
  for (const auto& p : trajectory) out << formatTumLine(p.t, p.T) << '\n';
  if (!out) throw std::runtime_error("error while writing '" + path + "'");
}

}  // namespace lion
