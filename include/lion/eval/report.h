#pragma once
/// `lion report DIR`: one self-contained HTML page (inline SVG, no network) on a directory
/// of runs (docs/modules/eval.md):
///  - loadReportData() reads the ground truth when there is one, the true extrinsic
///    (calibration YAML), every method directory (odometry.tum, and optionally
///    observability.csv, extrinsics.csv, switches.csv, health.csv, run.txt) and evaluates
///    each method against the ground truth (evaluate()) and against a GPS track of the
///    recording (comparePositionTrack()) when the recording holds one;
///  - renderReportHtml() draws the figures (report_svg.h) and the tables: the paper's
///    figures with a ground truth, the run's own figures (trajectory, speed, kappa, health,
///    cost) always.
#include <optional>
#include <string>
#include <vector>

#include "lion/eval/eval_config.h"
#include "lion/eval/evaluate.h"
#include "lion/eval/position_track.h"
#include "lion/io/navsat.h"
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

/// One row of health.csv: the state (OK, WARN, ERROR, INITIALIZING) and the cost of the scan.
struct HealthSample {
  double t = 0.0;
  std::string state;
  double kappa = 0.0;        ///< nan when the row has none
  double frontend_ms = 0.0;  ///< front-end (deskew, registration, observability) time of the scan
  double backend_ms = 0.0;   ///< smoother time of the scan (0 for scan-to-scan)
  std::string reason;
};

/// Errors of a method against the ground truth at every associated pose, the estimate
/// re-expressed so its first pose equals the ground truth's (as the paper's t(m), R(rad)).
struct ErrorSeries {
  std::vector<double> t;               ///< [s] (absolute stamps)
  std::vector<double> position_error;  ///< ||p_gt - p_est'|| [m]
  std::vector<double> attitude_error;  ///< ||Log(R_gt^T R_est')|| [rad]
  std::vector<Vec3> position;          ///< p_est' (the re-expressed estimate) [m]
  std::vector<Vec3> position_gt;       ///< p_gt at the same stamps [m]
  /// Signed horizontal error across the ground truth's direction of travel (left of it
  /// positive) [m], and the ground-truth path length travelled [m], per pose.
  std::vector<double> lateral_error;
  std::vector<double> distance;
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
  std::vector<HealthSample> health;                ///< empty without health.csv
  std::string bag;  ///< the recording the run read (run.txt's "bag:"), "" when unknown
  /// The comparison against the GPS track (ReportData::gps), when there is one and it overlaps.
  std::optional<PositionTrackResult> gps;
  bool evaluated = false;  ///< `eval` and `errors` hold the comparison with the ground truth
  /// True when every extrinsics.csv row holds the same T_B_L (not estimated online).
  bool extrinsicFixed() const;
  /// The run's map in W from map.pcd (or map.ply) in the method's directory (`lion run
  /// --map`), decimated to ReportOptions::max_map_points; empty without one.
  std::vector<Vec3> map_points;
};

struct ReportOptions {
  /// "" = DIR/groundtruth.tum, else DIR/sim/groundtruth.tum, else none (the report without
  /// ground truth).
  std::string gt_file;
  /// "" = DIR/calibration.yaml (as `lion simulate --out DIR` writes it), else
  /// DIR/sim/calibration.yaml when present.
  std::string calibration_file;
  /// The recording holding a GPS track (sensor_msgs/NavSatFix; any format openRecording
  /// reads): "" = the bag of the first method's run.txt, when that file exists. No GPS
  /// comparison when none is found.
  std::string gps_bag;
  /// "" = the one NavSatFix topic of the recording (none when it has zero or several).
  std::string gps_topic;
  PositionTrackOptions gps;
  std::optional<double> kappa_threshold;  ///< overrides the calibration's observability.kappa_threshold
  EvalConfig eval;
  std::size_t max_points = 2000;  ///< per plotted curve (longer series are decimated)
  std::size_t max_map_points = 30000;  ///< per map top view
  std::string title = "LION report";
};

struct ReportData {
  std::string dir;
  std::string gt_file;      ///< "" without ground truth
  Trajectory ground_truth;  ///< sorted, unique stamps; empty without ground truth
  std::string calibration_file;           ///< "" when none
  std::optional<Pose> T_B_L_true;         ///< from the calibration
  std::optional<double> kappa_threshold;  ///< from the options or the calibration
  std::vector<ReportMethod> methods;      ///< lion first, then alphabetical
  std::vector<std::string> warnings;      ///< skipped methods and files
  std::string gps_bag, gps_topic;         ///< where the GPS track came from ("" without one)
  std::vector<StampedPosition> gps;       ///< the GPS fixes in ENU at the first fix
  /// Start of the time axes: the earliest stamp of the data read (ground truth, GPS, each
  /// method's files), i.e. the start of the recording's data.
  double t0 = 0.0;
  /// Range of the ground truth's direction of travel (unwrapped, horizontal) [deg]; 0
  /// without ground truth. Below kStraightPathHeadingDeg the rotation ATE is flagged.
  double gt_heading_change_deg = 0.0;
  bool hasGroundTruth() const { return !ground_truth.empty(); }
};

/// A ground-truth path whose heading changes less than this is "nearly straight": the
/// rotation of an alignment about it is not fixed by the positions [deg].
constexpr double kStraightPathHeadingDeg = 10.0;

/// Range (max - min) of the unwrapped horizontal heading of a trajectory's direction of
/// travel, sampled every `step` metres of horizontal path [deg]; 0 for a shorter path.
double headingChangeDeg(const Trajectory& trajectory, double step = 1.0);

/// The "bag:" line of DIR/run.txt ("" when the file or the line is absent).
std::string readRunBag(const std::string& method_dir);

/// The topic of `recording` carrying sensor_msgs/NavSatFix when it has exactly one, else
/// "" (throws BagError when the recording cannot be opened).
std::string findNavSatTopic(const std::string& recording);

/// Reads DIR. Throws std::runtime_error (naming the file, and the line for a malformed
/// one) when DIR, a ground truth that exists or was given, the calibration or a GPS track
/// that was asked for (gps_topic given) cannot be read, or when no method could be loaded. A method whose files cannot be read or evaluated is skipped (logged,
/// and listed in `warnings`).
ReportData loadReportData(const std::string& dir, const ReportOptions& options);

/// The CSV readers (header checked by column name; throw std::runtime_error "path:line: ...").
std::vector<ObservabilitySample> readObservabilityCsv(const std::string& path);
std::vector<ExtrinsicSample> readExtrinsicsCsv(const std::string& path);
std::vector<SwitchEvent> readSwitchesCsv(const std::string& path);
std::vector<HealthSample> readHealthCsv(const std::string& path);

/// Per-pose errors as in computePaperMetrics() (throws EvalError as evaluate()).
ErrorSeries computeErrorSeries(const Trajectory& gt, const Trajectory& est, const EvalConfig& config);

/// The whole page: figures, metrics table, switches, warnings. Deterministic.
std::string renderReportHtml(const ReportData& data, const ReportOptions& options);

/// Writes the page to `path` (throws std::runtime_error).
void writeReportFile(const std::string& path, const std::string& html);

}  // namespace lion
