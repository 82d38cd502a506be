#pragma once
/// Files written by `lion run`: odometry.tum (IMU rate), and for the methods with a LION
/// estimator inside keyframes.tum, observability.csv, extrinsics.csv, states.csv (velocity,
/// biases), health.csv; for the
/// supervisor switches.csv. Each line is written as it is emitted.
#include <fstream>
#include <string>
#include <vector>

#include "lion/core/types.h"
#include "lion/estimator/outputs.h"

namespace lion::cli {

class RunWriter {
 public:
  /// Creates DIR (and parents) and opens the files; throws std::runtime_error.
  /// estimator_files: false for methods without keyframes (wio): odometry.tum only.
  explicit RunWriter(const std::string& dir, bool estimator_files = true);
  /// Also write switches.csv (t,from,to,reason).
  void enableSwitches();
  void switchEvent(double t, const std::string& from, const std::string& to, const std::string& reason);
  void odometry(const OdometryOutput& o);
  void keyframe(const KeyframeOutput& k);
  void observability(const ObservabilityOutput& o);
  void health(const HealthOutput& h);
  /// Flushes and checks every stream; throws when a write failed (disk full, ...).
  void close();
  std::size_t odometryLines() const { return odometry_lines_; }

 private:
  std::ofstream open(const std::string& name, const std::string& header);
  std::string dir_;
  std::ofstream odometry_, keyframes_, observability_, extrinsics_, states_, health_, switches_;
  std::size_t odometry_lines_ = 0;
};

}  // namespace lion::cli
