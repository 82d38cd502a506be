#pragma once
/// The simulator's streaming API: a strictly time-ordered stream of IMU samples, wheel
/// odometry, ground truth and lidar scans, produced on demand (nothing but the trajectory
/// spline is held in memory, so a 1500 s run streams in constant memory).
///
/// Order: by message time t (IMU/wheel/ground truth: their stamp; lidar: the scan stamp,
/// i.e. the sweep start, as a bag reader ordering by header stamp delivers them); equal
/// times in the order IMU, wheel, ground truth, lidar. A consumer that deskews a scan needs
/// the IMU up to stamp + 1 / rate, which follows the scan in the stream.
#include <cstdint>
#include <functional>
#include <memory>

#include "lion/core/types.h"
#include "lion/sim/imu_model.h"
#include "lion/sim/lidar_model.h"
#include "lion/sim/scenario.h"
#include "lion/sim/terrain_follower.h"
#include "lion/sim/wheel_model.h"
#include "lion/sim/world.h"

namespace lion::sim {

/// Ground truth of the IMU body B in the odometry frame W.
struct GroundTruthSample {
  double t = 0.0;                 ///< [s]
  Pose T_W_B = Pose::Identity();
  Vec3 v_W = Vec3::Zero();        ///< [m/s]
  Vec3 omega_B = Vec3::Zero();    ///< [rad/s]
};

struct SimMessage {
  enum class Kind : std::uint8_t { kImu = 0, kWheel = 1, kGroundTruth = 2, kLidar = 3 };
  Kind kind = Kind::kImu;
  double t = 0.0;                 ///< [s]
  ImuSample imu;
  WheelSample wheel;
  GroundTruthSample ground_truth;
  LidarScan lidar;
};

struct SimulatorOptions {
  std::uint64_t seed = 1;         ///< world, route and every sensor's noise
  double duration = 0.0;          ///< [s]; <= 0: the scenario's duration
  bool imu = true, wheel = true, ground_truth = true, lidar = true;  ///< streams to produce
};

/// Counts of what was produced so far.
struct SimulatorStats {
  std::size_t imu = 0, wheel = 0, ground_truth = 0, scans = 0, points = 0, rays = 0;
};

class Simulator {
 public:
  /// Builds the world from the scenario (World::build(scenario.world, seed)) and plans the
  /// route and trajectory. Throws ConfigError / std::runtime_error on bad input.
  Simulator(const Scenario& scenario, const SimulatorOptions& options);
  /// Uses the given world (tests build meshes through World::fromMesh).
  Simulator(const Scenario& scenario, std::shared_ptr<const World> world, const SimulatorOptions& options);
  ~Simulator();
  Simulator(const Simulator&) = delete;
  Simulator& operator=(const Simulator&) = delete;

  /// The next message in time order; false at the end of the run.
  bool next(SimMessage& out);

  struct Callbacks {
    std::function<void(const ImuSample&)> imu;
    std::function<void(const WheelSample&)> wheel;
    std::function<void(const GroundTruthSample&)> ground_truth;
    std::function<void(const LidarScan&)> lidar;
  };
  /// Runs to the end, calling the callback of each message's kind (null ones are skipped).
  void run(const Callbacks& callbacks);

  const Scenario& scenario() const;
  const World& world() const;
  std::shared_ptr<const World> worldPtr() const;
  const GroundTruthTrajectory& trajectory() const;
  Pose T_B_L() const;
  double startTime() const;
  double endTime() const;
  const LidarSpec& lidarSpec() const;
  const SimulatorStats& stats() const;
  /// The IMU biases at the start of the run (the truth behind calibration.yaml).
  Vec3 initialAccelBias() const;
  Vec3 initialGyroBias() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace lion::sim
