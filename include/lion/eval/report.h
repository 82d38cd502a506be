#pragma once
/// `lion report DIR`: one self-contained HTML page (inline SVG, no network) with the
/// paper's figures remade on a directory of runs (docs/modules/eval.md):
///  - loadReportData() reads the ground truth, the true extrinsic (calibration YAML) and
///    every method directory (odometry.tum, and optionally observability.csv,
///    extrinsics.csv, switches.csv) and evaluates each method (evaluate());
///  - renderReportHtml() draws the figures (report_svg.h) and the tables.
#include <optional>
#include <string>
#include <vector>

#include "lion/eval/eval_config.h"
#include "lion/eval/evaluate.h"
#include "lion/io/tum.h"

namespace lion {

/// One row of observability.csv: kappa(A_tt), its eigenvalues (ascending) and
/// eigenvectors (columns min, mid, max; in the lidar frame).
struct ObservabilitySample {
  double t = 0.0;
  double kappa = 0.0;
  Vec3 eigenvalues = Vec3::Zero();
  Mat3 eigenvectors = Mat3::Identity();
  double kappa_schur = 0.0;
  bool degenerate = false;
};

/// One row of extrinsics.csv: the online estimate of T_B_L.
struct ExtrinsicSample {
  double t = 0.0;
  Vec3 translation = Vec3::Zero();
  Quat rotation = Quat::Identity();
};

/// One row of switches.csv (the HeRO supervisor): output source from -> to at t.
struct SwitchEvent {
  double t = 0.0;
  std::string from;
  std::string to;
  std::string reason;
};

/// Errors of a method against the ground truth at every associated pose, the estimate
/// re-expressed so its first pose equals the ground truth's (as the paper's t(m), R(rad)).
struct ErrorSeries {
  std::vector<double> t;               ///< [s] (absolute stamps)
  std::vector<double> position_error;  ///< ||p_gt - p_est'|| [m]
  std::vector<double> attitude_error;  ///< ||Log(R_gt^T R_est')|| [rad]
  std::vector<Vec3> position;          ///< p_est' (the re-expressed estimate) [m]
};

struct ReportMethod {
  std::string name;  ///< the directory's name
  std::string dir;
  Trajectory odometry;
  EvalResult eval;
  ErrorSeries errors;
  std::vector<ObservabilitySample> observability;  ///< empty without observability.csv
  std::vector<ExtrinsicSample> extrinsics;         ///< empty without extrinsics.csv
  std::vector<SwitchEvent> switches;               ///< empty without switches.csv
  /// The run's map in W from map.pcd (or map.ply) in the method's directory (`lion run
  /// --map`), decimated to ReportOptions::max_map_points; empty without one.
  std::vector<Vec3> map_points;
};

struct ReportOptions {
  std::string gt_file;           ///< "" = DIR/groundtruth.tum, else DIR/sim/groundtruth.tum
  std::string calibration_file;  ///< "" = DIR/sim/calibration.yaml when present
  std::optional<double> kappa_threshold;  ///< overrides the calibration's observability.kappa_threshold
  EvalConfig eval;
  std::size_t max_points = 2000;  ///< per plotted curve (longer series are decimated)
  std::size_t max_map_points = 30000;  ///< per map top view
  std::string title = "LION report";
};

struct ReportData {
  std::string dir;
  std::string gt_file;
  Trajectory ground_truth;  ///< sorted, unique stamps
  std::string calibration_file;           ///< "" when none
  std::optional<Pose> T_B_L_true;         ///< from the calibration
  std::optional<double> kappa_threshold;  ///< from the options or the calibration
  std::vector<ReportMethod> methods;      ///< lion first, then alphabetical
  std::vector<std::string> warnings;      ///< skipped methods and files
};

/// Reads DIR. Throws std::runtime_error (naming the file, and the line for a malformed
/// one) when DIR, the ground truth or the calibration cannot be read, or when no method
/// could be loaded. A method whose files cannot be read or evaluated is skipped (logged,
/// and listed in `warnings`).
ReportData loadReportData(const std::string& dir, const ReportOptions& options);

/// The CSV readers (header checked by column name; throw std::runtime_error "path:line: ...").
std::vector<ObservabilitySample> readObservabilityCsv(const std::string& path);
std::vector<ExtrinsicSample> readExtrinsicsCsv(const std::string& path);
std::vector<SwitchEvent> readSwitchesCsv(const std::string& path);

/// Per-pose errors as in computePaperMetrics() (throws EvalError as evaluate()).
ErrorSeries computeErrorSeries(const Trajectory& gt, const Trajectory& est, const EvalConfig& config);

/// The whole page: figures, metrics table, switches, warnings. Deterministic.
std::string renderReportHtml(const ReportData& data, const ReportOptions& options);

/// Writes the page to `path` (throws std::runtime_error).
void writeReportFile(const std::string& path, const std::string& html);

}  // namespace lion
