#pragma once
/// Files written by `lion run`: odometry.tum (IMU rate), and for the methods with a LION
/// estimator inside keyframes.tum, observability.csv, extrinsics.csv, states.csv (velocity,
/// biases), health.csv; for the
/// supervisor switches.csv. Each file is a LineFile: it holds whole lines, so a kill leaves
/// complete lines, and a write error names the file and errno's text.
#include <string>
#include <vector>

#include "lion/config/sensor_config.h"
#include "lion/core/types.h"
#include "lion/estimator/outputs.h"
#include "lion/pipeline/pipeline.h"
#include "line_file.h"

namespace lion::cli {

class RunWriter {
 public:
  /// Creates DIR (and parents) and opens the files of what the method emits
  /// (emitsKeyframes, emitsSwitches); throws std::runtime_error. extrinsics: the prior
  /// sigmas behind extrinsics.csv's observed_* columns (judgeExtrinsic, 1: observed).
  RunWriter(const std::string& dir, PipelineMethod method, const ExtrinsicsConfig& extrinsics = {});
  /// Sinks that write every output of a pipeline to these files.
  PipelineSinks sinks();
  /// The files written, for the run summary.
  std::string fileList() const;
  /// Their names, for run.txt.
  std::vector<std::string> fileNames() const;

  void switchEvent(const hero::SwitchRecord& r);
  void odometry(const OdometryOutput& o);
  void keyframe(const KeyframeOutput& k);
  void observability(const ObservabilityOutput& o);
  void health(const HealthOutput& h);
  /// Writes out and closes every file, one after the other with no output in between (the
  /// files end at the same data time); throws naming the file when a write failed.
  void close();
  std::size_t odometryLines() const { return odometry_lines_; }

 private:
  LineFile open(const std::string& name, const std::string& header);
  std::string dir_;
  PipelineMethod method_;
  ExtrinsicsConfig extrinsics_config_;
  LineFile odometry_, keyframes_, observability_, extrinsics_, states_, health_, switches_;
  std::size_t odometry_lines_ = 0;
};

}  // namespace lion::cli
