// ros2MessageDefinition: the concatenated .msg texts as rosbag2's MCAP storage writes them.
#include <gtest/gtest.h>

#include <set>
#include <stdexcept>

#include "lion/io/ros_msgs.h"

namespace lion {
namespace {

const std::string kRule = "\n" + std::string(80, '=') + "\n";

TEST(Ros2MessageDefinition, ImuIsItsTextThenEachDependencyOnceSortedDepthFirst) {
  const std::string expected =
      "std_msgs/Header header\n"
      "geometry_msgs/Quaternion orientation\n"
      "float64[9] orientation_covariance\n"
      "geometry_msgs/Vector3 angular_velocity\n"
      "float64[9] angular_velocity_covariance\n"
      "geometry_msgs/Vector3 linear_acceleration\n"
      "float64[9] linear_acceleration_covariance\n" +
      kRule + "MSG: geometry_msgs/Quaternion\nfloat64 x 0\nfloat64 y 0\nfloat64 z 0\nfloat64 w 1\n" + kRule +
      "MSG: geometry_msgs/Vector3\nfloat64 x\nfloat64 y\nfloat64 z\n" + kRule +
      "MSG: std_msgs/Header\nbuiltin_interfaces/Time stamp\nstring frame_id\n" + kRule +
      "MSG: builtin_interfaces/Time\nint32 sec\nuint32 nanosec\n";
  EXPECT_EQ(ros2MessageDefinition("sensor_msgs/msg/Imu"), expected);
}

std::vector<std::string> msgLines(const std::string& def) {
  std::vector<std::string> out;
  const std::string tag = "\nMSG: ";
  for (std::size_t at = def.find(tag); at != std::string::npos; at = def.find(tag, at + 1)) {
    const std::size_t begin = at + tag.size();
    out.push_back(def.substr(begin, def.find('\n', begin) - begin));
  }
  return out;
}

TEST(Ros2MessageDefinition, EveryTypeListsItsDependenciesOnce) {
  using V = std::vector<std::string>;
  const std::vector<std::pair<std::string, V>> types = {
      {"sensor_msgs/msg/PointCloud2", V{"sensor_msgs/PointField", "std_msgs/Header", "builtin_interfaces/Time"}},
      {"nav_msgs/msg/Odometry",
       V{"geometry_msgs/PoseWithCovariance", "geometry_msgs/Pose", "geometry_msgs/Point", "geometry_msgs/Quaternion",
         "geometry_msgs/TwistWithCovariance", "geometry_msgs/Twist", "geometry_msgs/Vector3", "std_msgs/Header",
         "builtin_interfaces/Time"}},
      {"geometry_msgs/msg/PoseStamped", V{"geometry_msgs/Pose", "geometry_msgs/Point", "geometry_msgs/Quaternion",
                                          "std_msgs/Header", "builtin_interfaces/Time"}},
      {"geometry_msgs/msg/TwistStamped",
       V{"geometry_msgs/Twist", "geometry_msgs/Vector3", "std_msgs/Header", "builtin_interfaces/Time"}},
      {"geometry_msgs/msg/TwistWithCovarianceStamped",
       V{"geometry_msgs/TwistWithCovariance", "geometry_msgs/Twist", "geometry_msgs/Vector3", "std_msgs/Header",
         "builtin_interfaces/Time"}},
      {"tf2_msgs/msg/TFMessage",
       V{"geometry_msgs/TransformStamped", "geometry_msgs/Transform", "geometry_msgs/Quaternion",
         "geometry_msgs/Vector3", "std_msgs/Header", "builtin_interfaces/Time"}},
      {"livox_ros_driver2/msg/CustomMsg",
       V{"livox_ros_driver2/CustomPoint", "std_msgs/Header", "builtin_interfaces/Time"}},
  };
  for (const auto& [type, deps] : types) {
    SCOPED_TRACE(type);
    const std::string def = ros2MessageDefinition(type);
    EXPECT_EQ(msgLines(def), deps);
    EXPECT_EQ(def.find('#'), std::string::npos);
    EXPECT_EQ(def.back(), '\n');
  }
  const std::string cloud = ros2MessageDefinition("sensor_msgs/msg/PointCloud2");
  EXPECT_EQ(cloud.rfind("std_msgs/Header header\nuint32 height\nuint32 width\nPointField[] fields\n", 0), 0u);
  EXPECT_NE(cloud.find("uint8 FLOAT64 = 8\nstring name\nuint32 offset\nuint8  datatype\nuint32 count\n"),
            std::string::npos);
  const std::string livox = ros2MessageDefinition("livox_ros_driver2/msg/CustomMsg");
  EXPECT_EQ(livox.rfind("std_msgs/Header header\nuint64 timebase\nuint32 point_num\nuint8  lidar_id\n"
                        "uint8[3]  rsvd\nCustomPoint[] points\n",
                        0),
            0u);
}

TEST(Ros2MessageDefinition, OtherTypesThrowInvalidArgument) {
  EXPECT_THROW(ros2MessageDefinition("std_msgs/msg/String"), std::invalid_argument);
  EXPECT_THROW(ros2MessageDefinition("sensor_msgs/Imu"), std::invalid_argument);
  EXPECT_THROW(ros2MessageDefinition(""), std::invalid_argument);
}

}  // namespace
}  // namespace lion
