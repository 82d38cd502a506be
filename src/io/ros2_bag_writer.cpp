// Ros2BagWriter: sensor messages as CDR into a rosbag2 directory (MCAP or sqlite3 storage).
#include "lion/io/ros2_bag_writer.h"

#include <ros/time.h>
#include <spdlog/spdlog.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "lion/io/bag_reader.h"
#include "lion/io/mcap_reader.h"
#include "lion/io/mcap_writer.h"
#include "lion/io/pointcloud2.h"
#include "lion/io/ros_msgs.h"
#include "lion/io/rosbag2_sqlite.h"

namespace lion {
namespace {

namespace fs = std::filesystem;

/// The QoS profile rosbag2 stores per topic (history unknown, reliable, volatile or
/// transient local, infinite durations written as zero as rosbag2 does for defaults).
std::string qosProfile(bool transient_local) {
  std::ostringstream s;
  s << "- history: 3\n  depth: 0\n  reliability: 1\n  durability: " << (transient_local ? 1 : 2)
    << "\n  deadline:\n    sec: 0\n    nsec: 0\n  lifespan:\n    sec: 0\n    nsec: 0\n  liveliness: 1\n"
       "  liveliness_lease_duration:\n    sec: 0\n    nsec: 0\n  avoid_ros_namespace_conventions: false";
  return s.str();
}

/// The header as ROS 1's ros::Time(t) rounds it, so both formats carry the same stamp.
RosHeader header(double t, const std::string& frame_id, const std::string& what) {
  if (!std::isfinite(t) || t < 0.0 || t > 2147483647.0) {
    throw BagError("bag writer: " + what + ": time " + std::to_string(t) + " s cannot be stored as ROS time");
  }
  const ros::Time rt(t);
  RosHeader h;
  h.sec = static_cast<std::int32_t>(rt.sec);
  h.nanosec = rt.nsec;
  h.frame_id = frame_id;
  return h;
}

std::int64_t recordNs(const RosHeader& h) {
  const std::int64_t ns = static_cast<std::int64_t>(h.sec) * 1000000000LL + h.nanosec;
  return ns < 1 ? 1 : ns;  // as the ROS 1 writer: never below 1 ns
}

std::string yamlQuoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '\n') out += "\\n";
    else if (c == '"') out += "\\\"";
    else if (c == '\\') out += "\\\\";
    else out += c;
  }
  return out + "\"";
}

struct TopicInfo {
  std::string name, type, qos;
  std::uint64_t count = 0;
  std::uint16_t mcap_channel = 0;
  std::int64_t sqlite_id = 0;
};

}  // namespace

const char* toString(Rosbag2Storage s) { return s == Rosbag2Storage::kMcap ? "mcap" : "sqlite3"; }

struct Ros2BagWriter::Impl {
  std::string dir, file_name;
  Rosbag2Storage storage = Rosbag2Storage::kMcap;
  std::unique_ptr<McapWriter> mcap;
  std::unique_ptr<Sqlite3BagWriter> sqlite;
  std::map<std::string, std::uint16_t> mcap_schemas;  ///< type -> schema id
  std::map<std::string, TopicInfo> topics;
  std::vector<std::string> topic_order;
  std::uint64_t messages = 0;
  std::int64_t first_ns = 0, last_ns = 0;
  bool open = false;

  TopicInfo& topic(const std::string& name, const std::string& type, bool transient_local) {
    auto it = topics.find(name);
    if (it != topics.end()) {
      if (it->second.type != type) {
        throw BagError("bag writer: '" + dir + "', topic " + name + ": written as " + it->second.type + ", now " + type);
      }
      return it->second;
    }
    TopicInfo t{name, type, qosProfile(transient_local)};
    const std::string definition = ros2MessageDefinition(type);
    if (mcap) {
      auto schema = mcap_schemas.find(type);
      if (schema == mcap_schemas.end()) schema = mcap_schemas.emplace(type, mcap->addSchema(type, "ros2msg", definition)).first;
      t.mcap_channel = mcap->addChannel(schema->second, name, "cdr", {{"offered_qos_profiles", t.qos}});
    } else {
      t.sqlite_id = sqlite->addTopic(name, type, "cdr", t.qos, definition);
    }
    topic_order.push_back(name);
    return topics.emplace(name, std::move(t)).first->second;
  }

  void write(const std::string& name, const std::string& type, const RosHeader& h, const std::vector<std::uint8_t>& data,
             bool transient_local = false) {
    if (!open) throw BagError("bag writer: '" + dir + "' is closed; cannot write to " + name);
    TopicInfo& t = topic(name, type, transient_local);
    const std::int64_t ns = recordNs(h);
    try {
      if (mcap) {
        mcap->write(t.mcap_channel, static_cast<std::uint32_t>(t.count), static_cast<std::uint64_t>(ns),
                    static_cast<std::uint64_t>(ns), data.data(), data.size());
      } else {
        sqlite->write(t.sqlite_id, ns, data.data(), data.size());
      }
    } catch (const McapError& e) {
      throw BagError(std::string("bag writer: ") + e.what());
    }
    ++t.count;
    if (messages == 0 || ns < first_ns) first_ns = ns;
    if (messages == 0 || ns > last_ns) last_ns = ns;
    ++messages;
  }

  void writeMetadata() const {
    const std::string path = (fs::path(dir) / "metadata.yaml").string();
    std::ofstream out(path);
    if (!out) throw BagError("bag writer: cannot write '" + path + "'");
    const std::int64_t duration = messages ? last_ns - first_ns : 0;
    out << "rosbag2_bagfile_information:\n"
        << "  version: 5\n"
        << "  storage_identifier: " << toString(storage) << "\n"
        << "  duration:\n    nanoseconds: " << duration << "\n"
        << "  starting_time:\n    nanoseconds_since_epoch: " << (messages ? first_ns : 0) << "\n"
        << "  message_count: " << messages << "\n"
        << "  topics_with_message_count:\n";
    for (const std::string& name : topic_order) {
      const TopicInfo& t = topics.at(name);
      out << "    - topic_metadata:\n"
          << "        name: " << t.name << "\n"
          << "        type: " << t.type << "\n"
          << "        serialization_format: cdr\n"
          << "        offered_qos_profiles: " << yamlQuoted(t.qos) << "\n"
          << "      message_count: " << t.count << "\n";
    }
    out << "  compression_format: \"\"\n  compression_mode: \"\"\n"
        << "  relative_file_paths:\n    - " << file_name << "\n"
        << "  files:\n    - path: " << file_name << "\n"
        << "      starting_time:\n        nanoseconds_since_epoch: " << (messages ? first_ns : 0) << "\n"
        << "      duration:\n        nanoseconds: " << duration << "\n"
        << "      message_count: " << messages << "\n";
    if (!out) throw BagError("bag writer: error while writing '" + path + "'");
  }
};

Ros2BagWriter::Ros2BagWriter(const std::string& dir, Rosbag2Storage storage) : impl_(std::make_unique<Impl>()) {
  Impl& d = *impl_;
  d.dir = dir;
  d.storage = storage;
  std::error_code ec;
  if (fs::exists(dir, ec) && !(fs::is_directory(dir, ec) && fs::is_empty(dir, ec))) {
    throw BagError("bag writer: '" + dir + "' exists and is not an empty directory");
  }
  fs::create_directories(dir, ec);
  if (ec) throw BagError("bag writer: cannot create directory '" + dir + "': " + ec.message());
  const std::string stem = fs::path(dir).filename().empty() ? fs::path(dir).parent_path().filename().string()
                                                            : fs::path(dir).filename().string();
  d.file_name = stem + "_0." + (storage == Rosbag2Storage::kMcap ? "mcap" : "db3");
  const std::string file = (fs::path(dir) / d.file_name).string();
  try {
    if (storage == Rosbag2Storage::kMcap) {
      d.mcap = std::make_unique<McapWriter>(file);
    } else {
      d.sqlite = std::make_unique<Sqlite3BagWriter>(file);
    }
  } catch (const McapError& e) {
    throw BagError(std::string("bag writer: ") + e.what());
  }
  d.open = true;
}

Ros2BagWriter::~Ros2BagWriter() {
  try {
    close();
  } catch (const std::exception& e) {
    spdlog::error("bag writer: closing '{}' failed: {}", impl_->dir, e.what());
  }
}

std::string Ros2BagWriter::path() const { return impl_->dir; }

void Ros2BagWriter::writeImu(const std::string& topic, const ImuSample& imu, const std::string& frame_id) {
  ImuMsg m;
  m.header = header(imu.t, frame_id, topic);
  m.orientation_covariance[0] = -1.0;  // REP 145: no orientation estimate
  m.angular_velocity = imu.omega_B;
  m.linear_acceleration = imu.acc_B;
  impl_->write(topic, "sensor_msgs/msg/Imu", m.header, encodeImuCdr(m));
}

void Ros2BagWriter::writeVelodyneCloud(const std::string& topic, const LidarScan& scan, const std::string& frame_id) {
  const RawPointCloud raw = encodeVelodyne(scan);
  const RosHeader h = header(raw.stamp, frame_id, topic);
  impl_->write(topic, "sensor_msgs/msg/PointCloud2", h, encodePointCloud2Cdr(raw, h));
}

void Ros2BagWriter::writeLivoxCloud(const std::string& topic, const LidarScan& scan, const std::string& frame_id) {
  const LivoxCustomMsg m = livoxFromScan(scan, header(scan.stamp, frame_id, topic));
  impl_->write(topic, "livox_ros_driver2/msg/CustomMsg", m.header, encodeLivoxCustomMsgCdr(m));
}

void Ros2BagWriter::writeWheelOdometry(const std::string& topic, const WheelSample& wheel, const std::string& frame_id,
                                       const std::string& child_frame_id) {
  OdometryMsg m;
  m.header = header(wheel.t, frame_id, topic);
  m.child_frame_id = child_frame_id;
  m.twist.linear.x() = wheel.v_forward;
  m.twist.angular.z() = wheel.yaw_rate;
  m.twist_covariance[0] = wheel.var_v_forward;  // row-major 6x6 over (x y z rx ry rz)
  m.twist_covariance[35] = wheel.var_yaw_rate;
  impl_->write(topic, "nav_msgs/msg/Odometry", m.header, encodeOdometryCdr(m));
}

void Ros2BagWriter::writeOdometry(const std::string& topic, const OdometryOutput& odom, const std::string& frame_id,
                                  const std::string& child_frame_id) {
  OdometryMsg m;
  m.header = header(odom.t, frame_id, topic);
  m.child_frame_id = child_frame_id;
  m.position = odom.T_W_B.translation();
  m.orientation = Quat(odom.T_W_B.linear()).normalized();
  // Our covariance is over [phi; rho]; ROS orders (x y z rx ry rz): swap the blocks.
  for (int r = 0; r < 6; ++r) {
    for (int c = 0; c < 6; ++c) {
      m.pose_covariance[static_cast<std::size_t>(6 * r + c)] = odom.covariance((r + 3) % 6, (c + 3) % 6);
    }
  }
  m.twist.linear = odom.T_W_B.linear().transpose() * odom.v_W;  // ROS twist: in the child frame (B)
  m.twist.angular = odom.omega_B;
  impl_->write(topic, "nav_msgs/msg/Odometry", m.header, encodeOdometryCdr(m));
}

void Ros2BagWriter::writePose(const std::string& topic, double t, const Pose& T, const std::string& frame_id) {
  PoseStampedMsg m;
  m.header = header(t, frame_id, topic);
  m.position = T.translation();
  m.orientation = Quat(T.linear()).normalized();
  impl_->write(topic, "geometry_msgs/msg/PoseStamped", m.header, encodePoseStampedCdr(m));
}

void Ros2BagWriter::writeStaticTransform(double t, const Pose& T_parent_child, const std::string& parent,
                                         const std::string& child) {
  TransformStampedMsg tf;
  tf.header = header(t, parent, "/tf_static");
  tf.child_frame_id = child;
  tf.translation = T_parent_child.translation();
  tf.rotation = Quat(T_parent_child.linear()).normalized();
  TfMessageMsg m;
  m.transforms.push_back(tf);
  impl_->write("/tf_static", "tf2_msgs/msg/TFMessage", tf.header, encodeTfMessageCdr(m), /*transient_local=*/true);
}

void Ros2BagWriter::close() {
  Impl& d = *impl_;
  if (!d.open) return;
  d.open = false;
  try {
    if (d.mcap) d.mcap->close();
    if (d.sqlite) d.sqlite->close();
  } catch (const McapError& e) {
    throw BagError(std::string("bag writer: ") + e.what());
  }
  d.writeMetadata();
}

}  // namespace lion
