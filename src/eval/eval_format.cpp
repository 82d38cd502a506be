// Text table and JSON forms of an EvalResult.
#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>

#include "lion/eval/evaluate.h"

namespace lion {
namespace {

std::string num(double x, const char* fmt = "%.4f") {
  if (!std::isfinite(x)) return "null";
  char buf[64];
  std::snprintf(buf, sizeof(buf), fmt, x);
  return buf;
}

std::string jnum(double x) { return num(x, "%.9g"); }

void statsJson(std::ostringstream& os, const ErrorStats& s) {
  os << "{\"count\": " << s.count << ", \"rmse\": " << jnum(s.rmse) << ", \"mean\": " << jnum(s.mean)
     << ", \"median\": " << jnum(s.median) << ", \"std\": " << jnum(s.std) << ", \"min\": " << jnum(s.min)
     << ", \"max\": " << jnum(s.max) << "}";
}

void row(std::ostringstream& os, const std::string& name, const std::string& value, const std::string& unit) {
  char buf[160];
  std::snprintf(buf, sizeof(buf), "  %-34s %14s  %s\n", name.c_str(), value.c_str(), unit.c_str());
  os << buf;
}

}  // namespace

std::string formatEvalTable(const EvalResult& r) {
  std::ostringstream os;
  os << "poses: ground truth " << r.gt_poses << ", estimate " << r.est_poses << ", associated " << r.pairs << " ("
     << r.interpolated << " interpolated, " << r.unmatched << " unmatched)\n";
  os << "paper metrics (estimate starts at the ground-truth pose, no alignment)\n";
  row(os, "path length", num(r.paper.path_length, "%.2f"), "m");
  row(os, "duration", num(r.paper.duration, "%.2f"), "s");
  row(os, "t (RMSE position)", num(r.paper.t_m), "m");
  row(os, "t (drift)", num(r.paper.t_percent, "%.3f"), "%");
  row(os, "R (RMSE attitude)", num(r.paper.R_rad), "rad");
  row(os, "final position error", num(r.paper.final_position_error), "m");
  os << "ATE after SE(3) Umeyama alignment (no scale)\n";
  row(os, "translation RMSE", num(r.ate.translation.rmse), "m");
  row(os, "translation mean / median / max",
      num(r.ate.translation.mean) + " / " + num(r.ate.translation.median) + " / " + num(r.ate.translation.max), "m");
  row(os, "rotation RMSE", num(r.ate.rotation.rmse), "rad");
  if (!r.ate.rotation_determined) {
    os << "  (the ground-truth path is nearly a straight line, spread ratio " << num(r.ate.path_spread_ratio, "%.4f")
       << ": the alignment's rotation about it is not determined, so this rotation RMSE means little)\n";
  }
  os << "RPE over " << num(r.rpe.delta, "%.2f") << " m of ground-truth path (" << r.rpe.translation.count
     << " pairs)\n";
  if (r.rpe.translation.count == 0) {
    os << "  (run shorter than the RPE distance)\n";
  } else {
    row(os, "translation RMSE", num(r.rpe.translation.rmse), "m");
    row(os, "translation mean / max", num(r.rpe.translation.mean) + " / " + num(r.rpe.translation.max), "m");
    row(os, "rotation RMSE", num(r.rpe.rotation.rmse), "rad");
  }
  os << "KITTI drift (segments 100..800 m)\n";
  if (!r.kitti.valid) {
    os << "  (run shorter than the shortest segment)\n";
  } else {
    row(os, "translation (" + std::to_string(r.kitti.segments) + " segments)", num(r.kitti.t_percent, "%.3f"), "%");
    row(os, "rotation", num(r.kitti.r_deg_per_m, "%.5f"), "deg/m");
  }
  return os.str();
}

std::string evalResultToJson(const EvalResult& r) {
  std::ostringstream os;
  os << "{\n  \"poses\": {\"ground_truth\": " << r.gt_poses << ", \"estimate\": " << r.est_poses
     << ", \"associated\": " << r.pairs << ", \"interpolated\": " << r.interpolated << ", \"unmatched\": " << r.unmatched
     << "},\n";
  os << "  \"paper\": {\"t_m\": " << jnum(r.paper.t_m) << ", \"t_percent\": " << jnum(r.paper.t_percent)
     << ", \"R_rad\": " << jnum(r.paper.R_rad) << ", \"final_position_error_m\": " << jnum(r.paper.final_position_error)
     << ", \"path_length_m\": " << jnum(r.paper.path_length) << ", \"duration_s\": " << jnum(r.paper.duration)
     << "},\n";
  os << "  \"ate\": {\"translation_m\": ";
  statsJson(os, r.ate.translation);
  os << ", \"rotation_rad\": ";
  statsJson(os, r.ate.rotation);
  os << ", \"rotation_determined\": " << (r.ate.rotation_determined ? "true" : "false")
     << ", \"path_spread_ratio\": " << jnum(r.ate.path_spread_ratio);
  os << "},\n  \"rpe\": {\"delta_m\": " << jnum(r.rpe.delta) << ", \"translation_m\": ";
  statsJson(os, r.rpe.translation);
  os << ", \"rotation_rad\": ";
  statsJson(os, r.rpe.rotation);
  os << "},\n  \"kitti\": {\"valid\": " << (r.kitti.valid ? "true" : "false") << ", \"segments\": " << r.kitti.segments
     << ", \"t_percent\": " << jnum(r.kitti.t_percent) << ", \"r_deg_per_m\": " << jnum(r.kitti.r_deg_per_m)
     << ", \"per_length\": [";
  for (std::size_t i = 0; i < r.kitti.per_length.size(); ++i) {
    const auto& d = r.kitti.per_length[i];
    os << (i ? ", " : "") << "{\"length_m\": " << jnum(d.length) << ", \"segments\": " << d.segments
       << ", \"t_percent\": " << jnum(d.t_percent) << ", \"r_deg_per_m\": " << jnum(d.r_deg_per_m) << "}";
  }
  os << "]}\n}\n";
  return os.str();
}

}  // namespace lion
