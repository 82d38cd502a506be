#include "run_writer.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <stdexcept>

#include "lion/core/log_time.h"
#include "lion/estimator/extrinsic_verdict.h"
#include "lion/io/tum.h"

namespace lion::cli {

namespace {
std::string csvField(std::string s) {
  for (char& c : s) {
    if (c == ',' || c == '\n') c = ';';
  }
  return s;
}
/// What the rows of odometry.tum are, per method.
const char* odometryRate(PipelineMethod method) {
  switch (method) {
    case PipelineMethod::kLion: return "IMU rate, propagated from the latest smoothed keyframe";
    case PipelineMethod::kScanToScan: return "scan rate, one pose per scan end";
    case PipelineMethod::kWio: return "IMU rate";
    case PipelineMethod::kHero: return "IMU rate, the supervisor's active source";
  }
  return "";
}
}  // namespace

namespace {
/// ",12.380000000": seconds since the recording's first message (the log time base,
/// lion/core/log_time.h), beside the bag stamp `t`; ",nan" before the first message.
std::string sinceStartField(double t) {
  const std::optional<double> t0 = logTimeOrigin();
  char buf[48];
  std::snprintf(buf, sizeof(buf), ",%.9f", t0 ? t - *t0 : std::nan(""));
  return buf;
}
}  // namespace

RunWriter::RunWriter(const std::string& dir, PipelineMethod method, const ExtrinsicsConfig& extrinsics)
    : dir_(dir), method_(method), extrinsics_config_(extrinsics) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw std::runtime_error("cannot create output directory '" + dir + "': " + ec.message());
  odometry_ = open("odometry.tum", std::string("# t tx ty tz qx qy qz qw  (IMU body B in W, ") + odometryRate(method) + ")");
  if (emitsSwitches(method)) switches_ = open("switches.csv", "t,from,to,reason,t_since_start");
  if (!emitsKeyframes(method)) return;
  keyframes_ = open("keyframes.tum", "# t tx ty tz qx qy qz qw  (smoothed keyframes, IMU body B in W)");
  observability_ = open("observability.csv",
                        "t,kappa,lambda_min,lambda_mid,lambda_max,"
                        "e_min_x,e_min_y,e_min_z,e_mid_x,e_mid_y,e_mid_z,e_max_x,e_max_y,e_max_z,kappa_schur,degenerate,kappa_scan,kappa_map");
  extrinsics_ = open("extrinsics.csv", "t,tx,ty,tz,qx,qy,qz,qw,sigma_rx,sigma_ry,sigma_rz,sigma_tx,sigma_ty,sigma_tz,"
                        "time_offset,sigma_time_offset,time_offset_applied,"
                        "observed_rx,observed_ry,observed_rz,observed_tx,observed_ty,observed_tz");
  states_ = open("states.csv", "t,vx,vy,vz,bax,bay,baz,bgx,bgy,bgz,lidar_used,standstill");
  health_ = open("health.csv",
                 "t,state,imu_rate,lidar_rate,wheel_rate,imu_max_gap,lidar_max_gap,imu_dropped,lidar_dropped,"
                 "scans,scans_without_lidar,kappa,frontend_ms,backend_ms,gicp_first_try,gicp_recovered,gicp_failed,reason,"
                 "t_since_start");
}

LineFile RunWriter::open(const std::string& name, const std::string& header) {
  LineFile f((std::filesystem::path(dir_) / name).string());
  f.line(header);
  return f;
}

void RunWriter::odometry(const OdometryOutput& o) {
  odometry_.line(formatTumLine(o.t, o.T_W_B));
  ++odometry_lines_;
}

void RunWriter::keyframe(const KeyframeOutput& k) {
  keyframes_.line(formatTumLine(k.t, k.T_W_B));
  const Quat q(k.T_B_L.linear());
  const Vec3& p = k.T_B_L.translation();
  char buf[384];
  const Vec6& sg = k.T_B_L_sigma;  // nan while the extrinsic is fixed or not yet computed
  // time_offset [s]: t_imu = t_lidar_stamp + time_offset, the estimate (its sigma nan
  // unless estimated); time_offset_applied: the offset the scans use.
  std::snprintf(buf, sizeof(buf), "%.9f,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.4g,%.4g,%.4g,%.4g,%.4g,%.4g,%.6g,%.4g,%.6g",
                k.t, p.x(), p.y(), p.z(), q.x(), q.y(), q.z(), q.w(), sg(0), sg(1), sg(2), sg(3), sg(4), sg(5),
                k.time_offset, k.time_offset_sigma, k.time_offset_applied);
  // The estimate the estimator uses (every axis); observed_*: the verdict of each axis.
  const ExtrinsicVerdict verdict = judgeExtrinsic(k.T_B_L, k.T_B_L, sg, extrinsics_config_);
  std::string line = buf;
  for (bool o : verdict.observed) line += o ? ",1" : ",0";
  extrinsics_.line(line);
  const Vec3& ba = k.bias.acc;
  const Vec3& bg = k.bias.gyro;
  std::snprintf(buf, sizeof(buf), "%.9f,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%d,%d", k.t, k.v_W.x(), k.v_W.y(),
                k.v_W.z(), ba.x(), ba.y(), ba.z(), bg.x(), bg.y(), bg.z(), k.lidar_used ? 1 : 0, k.standstill ? 1 : 0);
  states_.line(buf);
}

void RunWriter::observability(const ObservabilityOutput& o) {
  char buf[512];
  const auto& e = o.eigenvectors;
  std::snprintf(buf, sizeof(buf), "%.9f,%.6g,%.6g,%.6g,%.6g,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6g,%d,%.6g,%.6g", o.t,
                o.kappa, o.eigenvalues[0], o.eigenvalues[1], o.eigenvalues[2], e(0, 0), e(1, 0), e(2, 0), e(0, 1),
                e(1, 1), e(2, 1), e(0, 2), e(1, 2), e(2, 2), o.kappa_schur, o.degenerate ? 1 : 0, o.kappa_scan, o.kappa_map);
  observability_.line(buf);
}

void RunWriter::health(const HealthOutput& h) {
  char buf[512];
  std::snprintf(buf, sizeof(buf), "%.9f,%s,%.3f,%.3f,%.3f,%.4f,%.4f,%zu,%zu,%zu,%zu,%.4g,%.3f,%.3f,%zu,%zu,%zu,", h.t,
                toString(h.state), h.imu_rate, h.lidar_rate, h.wheel_rate, h.imu_max_gap, h.lidar_max_gap,
                h.imu_dropped, h.lidar_dropped, h.scans_processed, h.scans_without_lidar_factor, h.kappa, h.gicp_ms,
                h.smoother_ms, h.gicp_first_try, h.gicp_recovered, h.gicp_failed);
  health_.line(buf + csvField(h.reason) + sinceStartField(h.t));
}

void RunWriter::switchEvent(const hero::SwitchRecord& r) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.9f,", r.t);
  switches_.line(buf + csvField(r.from.empty() ? "none" : r.from) + ',' + csvField(r.to) + ',' + csvField(r.reason) +
                 sinceStartField(r.t));
}

PipelineSinks RunWriter::sinks() {
  PipelineSinks s;
  s.on_odometry = [this](const OdometryOutput& o) { odometry(o); };
  if (emitsKeyframes(method_)) {
    s.on_keyframe = [this](const KeyframeOutput& k) { keyframe(k); };
    s.on_observability = [this](const ObservabilityOutput& o) { observability(o); };
    s.on_health = [this](const HealthOutput& h) { health(h); };
  }
  if (emitsSwitches(method_)) s.on_switch = [this](const hero::SwitchRecord& r) { switchEvent(r); };
  return s;
}

std::string RunWriter::fileList() const {
  const std::string estimator = "keyframes.tum observability.csv extrinsics.csv states.csv health.csv";
  if (emitsSwitches(method_)) return "odometry.tum (supervised) switches.csv " + estimator + " (LION)";
  if (emitsKeyframes(method_)) return "odometry.tum " + estimator;
  return "odometry.tum";
}

std::vector<std::string> RunWriter::fileNames() const {
  std::vector<std::string> names;
  for (const LineFile* f : {&odometry_, &switches_, &keyframes_, &observability_, &extrinsics_, &states_, &health_}) {
    if (f->isOpen()) names.push_back(std::filesystem::path(f->path()).filename().string());
  }
  return names;
}

void RunWriter::close() {
  for (LineFile* f : {&odometry_, &keyframes_, &observability_, &extrinsics_, &states_, &health_, &switches_}) f->close();
}

}  // namespace lion::cli
