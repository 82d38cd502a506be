// `lion report`: reads a directory of runs (ground truth and calibration when present, one
// directory per method) and evaluates every method against the ground truth.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <fstream>
#include <stdexcept>
#include <string>

#include <spdlog/spdlog.h>

#include "lion/eval/report_svg.h"
#include "lion/io/point_cloud_file.h"
#include "lion/config/lion_config.h"
#include "lion/eval/association.h"
#include "lion/eval/eval_error.h"
#include "lion/eval/report.h"
#include "report_gps.h"

namespace lion {
namespace fs = std::filesystem;
namespace {

bool isFile(const fs::path& p) {
  std::error_code ec;
  return fs::is_regular_file(p, ec);
}

/// The given file, else the first of `names` in DIR; "" when none is there.
std::string findInDir(const fs::path& dir, const std::string& given, const std::vector<fs::path>& names) {
  if (!given.empty()) return given;
  for (const fs::path& name : names) {
    if (isFile(dir / name)) return (dir / name).string();
  }
  return "";
}

/// Earliest stamp of the data read (ground truth, GPS, every method's files).
double earliestStamp(const ReportData& data) {
  double t0 = std::numeric_limits<double>::infinity();
  const auto take = [&t0](double t) { t0 = std::min(t0, t); };
  if (!data.ground_truth.empty()) take(data.ground_truth.front().t);
  if (!data.gps.empty()) take(data.gps.front().t);
  for (const ReportMethod& m : data.methods) {
    if (!m.odometry.empty()) take(sortedUnique(m.odometry).front().t);
    if (!m.observability.empty()) take(m.observability.front().t);
    if (!m.health.empty()) take(m.health.front().t);
    if (!m.extrinsics.empty()) take(m.extrinsics.front().t);
  }
  return std::isfinite(t0) ? t0 : 0.0;
}

/// Method directories: immediate subdirectories with an odometry.tum; lion first, then by name.
std::vector<fs::path> findMethodDirs(const fs::path& dir) {
  std::vector<fs::path> out;
  std::error_code ec;
  for (const fs::directory_entry& e : fs::directory_iterator(dir, ec)) {
    std::error_code ec2;
    if (e.is_directory(ec2) && isFile(e.path() / "odometry.tum")) out.push_back(e.path());
  }
  if (ec) throw std::runtime_error("cannot list '" + dir.string() + "': " + ec.message());
  std::sort(out.begin(), out.end(), [](const fs::path& a, const fs::path& b) {
    const std::string na = a.filename().string(), nb = b.filename().string();
    if ((na == "lion") != (nb == "lion")) return na == "lion";
    return na < nb;
  });
  return out;
}

/// map.pcd or map.ply of a method directory, every stride-th point up to max_points.
std::vector<Vec3> loadMap(const fs::path& dir, std::size_t max_points) {
  std::vector<Vec3> out;
  for (const char* name : {"map.pcd", "map.ply"}) {
    if (!isFile(dir / name)) continue;
    const LidarScan cloud = readPointCloudFile((dir / name).string());
    for (std::size_t i : svg::decimateStride(cloud.points.size(), max_points)) {
      out.push_back(cloud.points[i].p_L.cast<double>());
    }
    break;
  }
  return out;
}

ReportMethod loadMethod(const fs::path& dir, const Trajectory& gt, const ReportOptions& options) {
  const EvalConfig& config = options.eval;
  ReportMethod m;
  m.name = dir.filename().string();
  m.dir = dir.string();
  const std::string odometry = (dir / "odometry.tum").string();
  m.odometry = sortedUnique(readTum(odometry));
  if (m.odometry.empty()) throw std::runtime_error("'" + odometry + "' has no poses");
  if (!gt.empty()) {
    try {
      m.eval = evaluate(gt, m.odometry, config);
      m.errors = computeErrorSeries(gt, m.odometry, config);
      m.evaluated = true;
    } catch (const EvalError& e) {
      throw std::runtime_error("cannot evaluate '" + odometry + "' against the ground truth: " + e.what());
    }
  }
  if (isFile(dir / "observability.csv")) m.observability = readObservabilityCsv((dir / "observability.csv").string());
  if (isFile(dir / "extrinsics.csv")) m.extrinsics = readExtrinsicsCsv((dir / "extrinsics.csv").string());
  if (isFile(dir / "switches.csv")) m.switches = readSwitchesCsv((dir / "switches.csv").string());
  if (isFile(dir / "health.csv")) m.health = readHealthCsv((dir / "health.csv").string());
  m.bag = readRunBag(dir.string());
  m.map_points = loadMap(dir, options.max_map_points);
  return m;
}

}  // namespace

ErrorSeries computeErrorSeries(const Trajectory& gt, const Trajectory& est, const EvalConfig& config) {
  const Association association = associate(gt, est, config);
  ErrorSeries s;
  const auto& pairs = association.pairs;
  if (pairs.empty()) return s;
  // As computePaperMetrics(): the estimate re-expressed so its first pose equals the ground truth's.
  const Pose T_gt0_est0 = pairs.front().T_W_gt * pairs.front().T_W_est.inverse();
  for (const AssociatedPose& p : pairs) {
    const Pose T_est = T_gt0_est0 * p.T_W_est;
    s.t.push_back(p.t);
    s.position_error.push_back((p.T_W_gt.translation() - T_est.translation()).norm());
    s.attitude_error.push_back(rotationAngleBetween(p.T_W_gt.linear(), T_est.linear()));
    s.position.push_back(T_est.translation());
    s.position_gt.push_back(p.T_W_gt.translation());
  }
  // Lateral error: across the ground truth's horizontal direction of travel, taken over
  // at least kTangentBase metres around each pose (the last direction where it stands still).
  constexpr double kTangentBase = 0.5;
  const std::size_t n = s.position_gt.size();
  Eigen::Vector2d tangent(1.0, 0.0);
  double travelled = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    if (k > 0) travelled += (s.position_gt[k] - s.position_gt[k - 1]).head<2>().norm();
    std::size_t a = k, b = k;
    while (b + 1 < n && (s.position_gt[b] - s.position_gt[k]).head<2>().norm() < kTangentBase) ++b;
    while (a > 0 && (s.position_gt[b] - s.position_gt[a]).head<2>().norm() < kTangentBase) --a;
    const Eigen::Vector2d d = (s.position_gt[b] - s.position_gt[a]).head<2>();
    if (d.norm() >= kTangentBase) tangent = d.normalized();
    const Eigen::Vector2d e = (s.position[k] - s.position_gt[k]).head<2>();
    s.lateral_error.push_back(-tangent.y() * e.x() + tangent.x() * e.y());
    s.distance.push_back(travelled);
  }
  return s;
}

double headingChangeDeg(const Trajectory& trajectory, double step) {
  if (trajectory.empty()) return 0.0;
  Eigen::Vector2d last = trajectory.front().T.translation().head<2>();
  bool started = false;
  double heading = 0.0, lo = 0.0, hi = 0.0;
  for (const StampedPose& p : trajectory) {
    const Eigen::Vector2d d = p.T.translation().head<2>() - last;
    if (d.norm() < step) continue;
    const double h = std::atan2(d.y(), d.x());
    heading = started ? heading + std::remainder(h - heading, 2.0 * M_PI) : h;  // unwrapped
    if (!started) lo = hi = heading;
    started = true;
    lo = std::min(lo, heading);
    hi = std::max(hi, heading);
    last = p.T.translation().head<2>();
  }
  return (hi - lo) * 180.0 / M_PI;
}

bool ReportMethod::extrinsicFixed() const {
  if (extrinsics.size() < 2) return false;
  const ExtrinsicSample& a = extrinsics.front();
  for (const ExtrinsicSample& e : extrinsics) {
    if ((e.translation - a.translation).norm() > 1e-9 || e.rotation.angularDistance(a.rotation) > 1e-9) return false;
  }
  return true;
}

ReportData loadReportData(const std::string& dir_name, const ReportOptions& options) {
  const fs::path dir(dir_name);
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw std::runtime_error("'" + dir_name + "' is not a directory");
  ReportData data;
  data.dir = dir_name;
  data.gt_file = findInDir(dir, options.gt_file, {"groundtruth.tum", fs::path("sim") / "groundtruth.tum"});
  if (!data.gt_file.empty()) {
    data.ground_truth = sortedUnique(readTum(data.gt_file));
    if (data.ground_truth.empty()) throw std::runtime_error("the ground truth '" + data.gt_file + "' has no poses");
    data.gt_heading_change_deg = headingChangeDeg(data.ground_truth);
  }
  data.calibration_file =
      findInDir(dir, options.calibration_file, {"calibration.yaml", fs::path("sim") / "calibration.yaml"});
  if (!data.calibration_file.empty()) {
    LionConfig config;
    try {
      config = loadConfigFile(data.calibration_file);
    } catch (const std::exception& e) {
      throw std::runtime_error("cannot read the calibration '" + data.calibration_file + "': " + e.what());
    }
    data.T_B_L_true = config.extrinsics.T_B_L.toPose();
    data.kappa_threshold = config.observability.kappa_threshold;
  }
  if (options.kappa_threshold) data.kappa_threshold = options.kappa_threshold;

  for (const fs::path& mdir : findMethodDirs(dir)) {
    try {
      data.methods.push_back(loadMethod(mdir, data.ground_truth, options));
    } catch (const std::exception& e) {
      const std::string w = "method '" + mdir.filename().string() + "' skipped: " + e.what();
      spdlog::warn("lion report: {}", w);
      data.warnings.push_back(w);
    }
  }
  if (data.methods.empty()) {
    std::string msg = "no method could be loaded from '" + dir_name +
                      "' (a method is a subdirectory with an odometry.tum)";
    for (const std::string& w : data.warnings) msg += "; " + w;
    throw std::runtime_error(msg);
  }
  loadGpsComparison(data, options);
  data.t0 = earliestStamp(data);
  return data;
}

void writeReportFile(const std::string& path, const std::string& html) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw std::runtime_error("cannot write '" + path + "'");
  out << html;
  out.flush();
  if (!out) throw std::runtime_error("write error on '" + path + "'");
}

}  // namespace lion
