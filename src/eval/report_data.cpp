// `lion report`: reads a directory of runs (ground truth, calibration, one directory per
// method) and evaluates every method against the ground truth.
#include <algorithm>
#include <filesystem>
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

namespace lion {
namespace fs = std::filesystem;
namespace {

bool isFile(const fs::path& p) {
  std::error_code ec;
  return fs::is_regular_file(p, ec);
}

std::string findGroundTruth(const fs::path& dir, const std::string& given) {
  if (!given.empty()) return given;
  for (const fs::path& p : {dir / "groundtruth.tum", dir / "sim" / "groundtruth.tum"}) {
    if (isFile(p)) return p.string();
  }
  throw std::runtime_error("no ground truth in '" + dir.string() +
                           "': expected groundtruth.tum or sim/groundtruth.tum (or pass --gt FILE)");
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
  m.odometry = readTum(odometry);
  if (m.odometry.empty()) throw std::runtime_error("'" + odometry + "' has no poses");
  try {
    m.eval = evaluate(gt, m.odometry, config);
    m.errors = computeErrorSeries(gt, m.odometry, config);
  } catch (const EvalError& e) {
    throw std::runtime_error("cannot evaluate '" + odometry + "' against the ground truth: " + e.what());
  }
  if (isFile(dir / "observability.csv")) m.observability = readObservabilityCsv((dir / "observability.csv").string());
  if (isFile(dir / "extrinsics.csv")) m.extrinsics = readExtrinsicsCsv((dir / "extrinsics.csv").string());
  if (isFile(dir / "switches.csv")) m.switches = readSwitchesCsv((dir / "switches.csv").string());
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
  }
  return s;
}

ReportData loadReportData(const std::string& dir_name, const ReportOptions& options) {
  const fs::path dir(dir_name);
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw std::runtime_error("'" + dir_name + "' is not a directory");
  ReportData data;
  data.dir = dir_name;
  data.gt_file = findGroundTruth(dir, options.gt_file);
  data.ground_truth = sortedUnique(readTum(data.gt_file));
  if (data.ground_truth.empty()) throw std::runtime_error("the ground truth '" + data.gt_file + "' has no poses");

  data.calibration_file = options.calibration_file;
  if (data.calibration_file.empty() && isFile(dir / "sim" / "calibration.yaml")) {
    data.calibration_file = (dir / "sim" / "calibration.yaml").string();
  }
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
