#include "lion/sim/sim_output.h"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "lion/io/bag_writer.h"
#include "lion/io/ros2_bag_writer.h"
#include "lion/io/tum.h"

namespace lion::sim {

SimOutputNames defaultOutputNames(const Scenario& scenario, SimBagFormat format) {
  SimOutputNames n;
  n.format = format;
  if (scenario.lidar.model == "livox-mid360") {
    n.lidar_topic = "/livox/lidar";
    n.imu_topic = "/livox/imu";
    n.lidar = "livox_frame";
    n.imu = "livox_imu";
    n.livox_custom_msg = true;
  }
  return n;
}

LionConfig calibrationConfig(const Simulator& sim, const SimOutputNames& names) {
  const Scenario& sc = sim.scenario();
  LionConfig c;
  const auto pos = [](double x) { return std::max(x, 1e-9); };  // the config wants positive densities
  c.imu.accel_noise_density = pos(sc.imu.noiseless ? 0.0 : sc.imu.accel_noise_density);
  c.imu.gyro_noise_density = pos(sc.imu.noiseless ? 0.0 : sc.imu.gyro_noise_density);
  c.imu.accel_random_walk = pos(sc.imu.noiseless ? 0.0 : sc.imu.accel_random_walk);
  c.imu.gyro_random_walk = pos(sc.imu.noiseless ? 0.0 : sc.imu.gyro_random_walk);
  c.imu.gravity = sc.imu.gravity;
  c.imu.rate = sc.imu.rate;
  c.lidar.min_range = sc.lidar.min_range;
  c.lidar.max_range = sim.lidarSpec().max_range;
  if (sc.lidar.max_range > 0.0) c.lidar.max_range = sc.lidar.max_range;
  c.lidar.rate = sc.lidar.rate;
  c.lidar.time_field = LidarTimeField::kTime;
  if (sc.lidar.motion_compensated) {
    // Deskewed clouds without a time field: every point belongs to the stamp.
    c.lidar.time_field = LidarTimeField::kNone;
    c.lidar.derive_time_from_azimuth = false;
  }
  c.wheel.speed_noise = pos(sc.wheel.noiseless ? 0.0 : sc.wheel.speed_noise);
  c.wheel.yaw_rate_noise = pos(sc.wheel.noiseless ? 0.0 : sc.wheel.yaw_rate_noise);
  c.extrinsics.T_B_L = PoseConfig::fromPose(sim.T_B_L());
  c.imu.topic = names.imu_topic;
  c.lidar.topic = names.lidar_topic;
  c.wheel.topic = names.wheel_topic;
  if (names.livox_custom_msg) c.lidar.time_field = LidarTimeField::kAuto;  // offset_time
  validateConfig(c);
  return c;
}

const char* toString(SimBagFormat f) {
  switch (f) {
    case SimBagFormat::kRos1: return "ros1";
    case SimBagFormat::kMcap: return "mcap";
    case SimBagFormat::kSqlite3: return "sqlite3";
  }
  return "ros1";
}

SimBagFormat parseSimBagFormat(const std::string& name) {
  if (name == "ros1") return SimBagFormat::kRos1;
  if (name == "mcap") return SimBagFormat::kMcap;
  if (name == "sqlite3") return SimBagFormat::kSqlite3;
  throw std::invalid_argument("unknown bag format '" + name + "' (ros1 | mcap | sqlite3)");
}

namespace {

std::unique_ptr<SensorBagWriter> makeBagWriter(const SimOutputNames& names, const std::string& path) {
  switch (names.format) {
    case SimBagFormat::kRos1: return std::make_unique<BagWriter>(path, names.ros1_compression);
    case SimBagFormat::kMcap: return std::make_unique<Ros2BagWriter>(path, Rosbag2Storage::kMcap);
    case SimBagFormat::kSqlite3: return std::make_unique<Ros2BagWriter>(path, Rosbag2Storage::kSqlite3);
  }
  return std::make_unique<BagWriter>(path);
}

std::string header(const Simulator& sim) {
  char buf[512];
  const Vec3 ba = sim.initialAccelBias(), bg = sim.initialGyroBias();
  std::snprintf(buf, sizeof(buf),
                "# lion simulate: scenario '%s' (truth of the simulated sensors)\n"
                "# initial accel bias [m/s^2]: %.6f %.6f %.6f\n"
                "# initial gyro bias [rad/s]: %.6f %.6f %.6f\n",
                sim.scenario().name.c_str(), ba.x(), ba.y(), ba.z(), bg.x(), bg.y(), bg.z());
  return buf;
}
}  // namespace

SimOutputResult writeSimulation(Simulator& sim, const std::string& out_dir, const SimOutputNames& frames,
                                const std::function<bool()>& stop_requested,
                                const std::function<void(double)>& on_time) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(out_dir, ec);
  if (ec) throw std::runtime_error("cannot create output directory '" + out_dir + "': " + ec.message());
  SimOutputResult res;
  const fs::path dir(out_dir);
  res.bag_path = (dir / (sim.scenario().name + (frames.format == SimBagFormat::kRos1 ? ".bag" : ""))).string();
  if (frames.format != SimBagFormat::kRos1) fs::remove_all(res.bag_path, ec);  // a rosbag2 directory is made anew
  res.tum_path = (dir / "groundtruth.tum").string();
  res.calibration_path = (dir / "calibration.yaml").string();
  res.svg_path = (dir / "world.svg").string();

  {
    std::ofstream cal(res.calibration_path);
    if (!cal) throw std::runtime_error("cannot write '" + res.calibration_path + "'");
    cal << header(sim) << dumpConfig(calibrationConfig(sim, frames));
  }
  {
    std::ofstream svg(res.svg_path);
    if (!svg) throw std::runtime_error("cannot write '" + res.svg_path + "'");
    svg << sim.world().topViewSvg(sim.trajectory().path_xy_M);
  }

  std::ofstream tum(res.tum_path);
  if (!tum) throw std::runtime_error("cannot write '" + res.tum_path + "'");
  tum << "# ground truth: IMU body B in the odometry frame W (t tx ty tz qx qy qz qw)\n";
  const std::unique_ptr<SensorBagWriter> writer = makeBagWriter(frames, res.bag_path);
  SensorBagWriter& bag = *writer;
  bag.writeStaticTransform(sim.startTime(), sim.T_B_L(), frames.imu, frames.lidar);
  SimMessage msg;
  Vec3 last_p = Vec3::Zero();
  bool have_p = false;
  double next_log = sim.startTime() + 60.0;
  double t_last = sim.startTime();
  while (!(res.stopped = stop_requested && stop_requested()) && sim.next(msg)) {
    t_last = msg.t;
    if (on_time) on_time(msg.t);
    switch (msg.kind) {
      case SimMessage::Kind::kImu:
        bag.writeImu(frames.imu_topic, msg.imu, frames.imu);
        break;
      case SimMessage::Kind::kWheel:
        bag.writeWheelOdometry(frames.wheel_topic, msg.wheel, frames.odom, frames.base);
        break;
      case SimMessage::Kind::kGroundTruth: {
        const GroundTruthSample& g = msg.ground_truth;
        bag.writePose(frames.ground_truth_topic, g.t, g.T_W_B, frames.world);
        tum << formatTumLine(g.t, g.T_W_B) << '\n';
        const Vec3 p = g.T_W_B.translation();
        if (have_p) res.path_length += (p - last_p).norm();
        last_p = p;
        have_p = true;
        break;
      }
      case SimMessage::Kind::kLidar:
        if (frames.livox_custom_msg) {
          bag.writeLivoxCloud(frames.lidar_topic, msg.lidar, frames.lidar);
        } else {
          bag.writeVelodyneCloud(frames.lidar_topic, msg.lidar, frames.lidar);
        }
        break;
    }
    if (msg.t >= next_log) {
      spdlog::info("simulate: {:.0f} / {:.0f} s", msg.t - sim.startTime(), sim.endTime() - sim.startTime());
      next_log += 60.0;
    }
  }
  bag.close();
  if (!tum) throw std::runtime_error("error while writing '" + res.tum_path + "'");
  res.stats = sim.stats();
  res.duration = (res.stopped ? t_last : sim.endTime()) - sim.startTime();
  return res;
}

}  // namespace lion::sim
