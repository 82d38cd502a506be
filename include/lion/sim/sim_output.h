#pragma once
/// Writes a simulation run to a directory (what `lion simulate` produces):
///   <name>.bag         (format ros1) or <name>/ (formats mcap, sqlite3: a rosbag2 directory,
///                      metadata.yaml and <name>_0.mcap / <name>_0.db3, CDR, ROS 2 type names):
///                      /velodyne_points (PointCloud2, Velodyne layout: x y z intensity ring time),
///                      /imu/data (sensor_msgs/Imu), /wheel/odom (nav_msgs/Odometry twist),
///                      /ground_truth (geometry_msgs/PoseStamped, IMU body in W),
///                      /tf_static (imu_link -> velodyne, the true T_B_L);
///   groundtruth.tum    t tx ty tz qx qy qz qw of the IMU body in W, at the ground-truth rate;
///   calibration.yaml   a full lion config (lion::dumpConfig) with the true T_B_L, the IMU
///                      noise used, lidar ranges/rate and wheel noise;
///   world.svg          top view of the world with the driven path.
/// Everything is a function of the scenario and seed only: same seed, same bytes.
#include <functional>
#include <string>

#include "lion/config/lion_config.h"
#include "lion/io/bag_writer.h"
#include "lion/sim/simulator.h"

namespace lion::sim {

/// Container of the simulated recording: every format holds the same messages.
enum class SimBagFormat { kRos1, kMcap, kSqlite3 };
const char* toString(SimBagFormat f);
/// "ros1" | "mcap" | "sqlite3"; throws std::invalid_argument naming the choices.
SimBagFormat parseSimBagFormat(const std::string& name);

/// Topic and frame names of the bag, and its format.
struct SimOutputNames {
  SimBagFormat format = SimBagFormat::kRos1;
  /// Chunk compression of a ros1 bag (other formats ignore it; their writer chooses).
  BagCompression ros1_compression = BagCompression::kNone;
  std::string imu_topic = "/imu/data";
  std::string lidar_topic = "/velodyne_points";
  std::string wheel_topic = "/wheel/odom";
  std::string ground_truth_topic = "/ground_truth";
  std::string world = "world";        ///< W (ground truth)
  std::string imu = "imu_link";       ///< B
  std::string lidar = "velodyne";     ///< L
  std::string odom = "odom";          ///< wheel odometry parent
  std::string base = "base_link";     ///< wheel odometry child (aligned with B)
  /// Lidar scans as Livox CustomMsg (livox_ros_driver/CustomMsg in ROS 1,
  /// livox_ros_driver2/msg/CustomMsg in ROS 2) instead of a Velodyne-layout PointCloud2.
  bool livox_custom_msg = false;
};

/// The names a scenario's sensors are recorded under: the defaults above, or for the
/// livox-mid360 lidar those of livox_ros_driver2 (/livox/lidar as CustomMsg, /livox/imu,
/// frame livox_frame), in the given format.
SimOutputNames defaultOutputNames(const Scenario& scenario, SimBagFormat format = SimBagFormat::kRos1);

struct SimOutputResult {
  std::string bag_path, tum_path, calibration_path, svg_path;
  SimulatorStats stats;
  double path_length = 0.0;           ///< [m] driven in the simulated window
  double duration = 0.0;              ///< [s] simulated (up to the stop when stopped)
  bool stopped = false;               ///< ended early by stop_requested (the bag is still closed whole)
};

/// The lion config matching the simulated sensors (truth of T_B_L and the IMU noise), with
/// the topics of `names`.
LionConfig calibrationConfig(const Simulator& sim, const SimOutputNames& names = {});

/// Runs the simulator to the end and writes the files into out_dir (created if needed).
/// `stop_requested` (e.g. a signal's flag) is polled after each message: when it returns
/// true the simulation ends there, and the bag is closed with its index as at the end.
/// Throws std::runtime_error / BagError when a file cannot be written.
/// `on_time` (e.g. a progress line) is called after each message with its time [s].
SimOutputResult writeSimulation(Simulator& sim, const std::string& out_dir, const SimOutputNames& names = {},
                                const std::function<bool()>& stop_requested = {},
                                const std::function<void(double)>& on_time = {});

}  // namespace lion::sim
