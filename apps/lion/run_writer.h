#pragma once
/// Files written by `lion run`: odometry.tum (IMU rate), keyframes.tum, observability.csv,
/// extrinsics.csv, health.csv. Each line is written as the estimator emits it.
#include <fstream>
#include <string>

#include "lion/core/types.h"
#include "lion/estimator/outputs.h"

namespace lion::cli {

class RunWriter {
 public:
  /// Creates DIR (and parents) and opens the files; throws std::runtime_error.
  explicit RunWriter(const std::string& dir);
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
  std::ofstream odometry_, keyframes_, observability_, extrinsics_, health_;
  std::size_t odometry_lines_ = 0;
};

}  // namespace lion::cli
