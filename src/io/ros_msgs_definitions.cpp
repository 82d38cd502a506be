// ROS 2 message definitions as rosbag2's MCAP storage writes them (schema encoding
// "ros2msg"): the type's .msg text, then each dependency not yet written, in sorted order,
// depth first, after "\n", a line of 80 '=' and "MSG: <dependency as the field names it>".
#include <functional>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include "lion/io/ros_msgs.h"

namespace lion {
namespace {

// .msg texts with comments and blank lines removed, fields, types, spacing and defaults as
// published in ros2/common_interfaces (std_msgs, geometry_msgs, sensor_msgs, nav_msgs;
// Apache-2.0), ros2/rcl_interfaces (builtin_interfaces; Apache-2.0), ros2/geometry2
// (tf2_msgs; Apache-2.0), Livox-SDK/livox_ros_driver2 (MIT), Humble and Jazzy branches.
const std::map<std::string, std::string>& messageTexts() {
  static const std::map<std::string, std::string> texts = {
      {"builtin_interfaces/Time", "int32 sec\nuint32 nanosec\n"},
      {"std_msgs/Header", "builtin_interfaces/Time stamp\nstring frame_id\n"},
      {"geometry_msgs/Vector3", "float64 x\nfloat64 y\nfloat64 z\n"},
      {"geometry_msgs/Point", "float64 x\nfloat64 y\nfloat64 z\n"},
      {"geometry_msgs/Quaternion", "float64 x 0\nfloat64 y 0\nfloat64 z 0\nfloat64 w 1\n"},
      {"geometry_msgs/Pose", "Point position\nQuaternion orientation\n"},
      {"geometry_msgs/PoseWithCovariance", "Pose pose\nfloat64[36] covariance\n"},
      {"geometry_msgs/PoseStamped", "std_msgs/Header header\nPose pose\n"},
      {"geometry_msgs/Twist", "Vector3  linear\nVector3  angular\n"},
      {"geometry_msgs/TwistWithCovariance", "Twist twist\nfloat64[36] covariance\n"},
      {"geometry_msgs/TwistStamped", "std_msgs/Header header\nTwist twist\n"},
      {"geometry_msgs/TwistWithCovarianceStamped", "std_msgs/Header header\nTwistWithCovariance twist\n"},
      {"geometry_msgs/Transform", "Vector3 translation\nQuaternion rotation\n"},
      {"geometry_msgs/TransformStamped", "std_msgs/Header header\nstring child_frame_id\nTransform transform\n"},
      {"tf2_msgs/TFMessage", "geometry_msgs/TransformStamped[] transforms\n"},
      {"sensor_msgs/Imu",
       "std_msgs/Header header\n"
       "geometry_msgs/Quaternion orientation\n"
       "float64[9] orientation_covariance\n"
       "geometry_msgs/Vector3 angular_velocity\n"
       "float64[9] angular_velocity_covariance\n"
       "geometry_msgs/Vector3 linear_acceleration\n"
       "float64[9] linear_acceleration_covariance\n"},
      {"sensor_msgs/NavSatStatus",
       "int8 STATUS_NO_FIX = -1\nint8 STATUS_FIX = 0\nint8 STATUS_SBAS_FIX = 1\nint8 STATUS_GBAS_FIX = 2\n"
       "int8 status\n"
       "uint16 SERVICE_GPS = 1\nuint16 SERVICE_GLONASS = 2\nuint16 SERVICE_COMPASS = 4\nuint16 SERVICE_GALILEO = 8\n"
       "uint16 service\n"},
      {"sensor_msgs/NavSatFix",
       "std_msgs/Header header\n"
       "NavSatStatus status\n"
       "float64 latitude\nfloat64 longitude\nfloat64 altitude\n"
       "float64[9] position_covariance\n"
       "uint8 COVARIANCE_TYPE_UNKNOWN = 0\nuint8 COVARIANCE_TYPE_APPROXIMATED = 1\n"
       "uint8 COVARIANCE_TYPE_DIAGONAL_KNOWN = 2\nuint8 COVARIANCE_TYPE_KNOWN = 3\n"
       "uint8 position_covariance_type\n"},
      {"sensor_msgs/PointField",
       "uint8 INT8    = 1\nuint8 UINT8   = 2\nuint8 INT16   = 3\nuint8 UINT16  = 4\n"
       "uint8 INT32   = 5\nuint8 UINT32  = 6\nuint8 FLOAT32 = 7\nuint8 FLOAT64 = 8\n"
       "string name\nuint32 offset\nuint8  datatype\nuint32 count\n"},
      {"sensor_msgs/PointCloud2",
       "std_msgs/Header header\n"
       "uint32 height\nuint32 width\n"
       "PointField[] fields\n"
       "bool    is_bigendian\nuint32  point_step\nuint32  row_step\nuint8[] data\n"
       "bool is_dense\n"},
      {"nav_msgs/Odometry",
       "std_msgs/Header header\nstring child_frame_id\n"
       "geometry_msgs/PoseWithCovariance pose\ngeometry_msgs/TwistWithCovariance twist\n"},
      {"livox_ros_driver2/CustomPoint",
       "uint32 offset_time\nfloat32 x\nfloat32 y\nfloat32 z\nuint8 reflectivity\nuint8 tag\nuint8 line\n"},
      {"livox_ros_driver2/CustomMsg",
       "std_msgs/Header header\nuint64 timebase\nuint32 point_num\nuint8  lidar_id\nuint8[3]  rsvd\n"
       "CustomPoint[] points\n"},
  };
  return texts;
}

bool isPrimitive(const std::string& type) {
  static const std::set<std::string> primitives = {"bool",  "byte",   "char",  "float32", "float64", "int8",   "uint8",
                                                   "int16", "uint16", "int32", "uint32",  "int64",   "uint64", "string"};
  return primitives.count(type) > 0;
}

/// The message types a .msg text uses, as rosbag2 names them: "pkg/Type" as written, or
/// "<package>/Type" for a type of the same package; sorted.
std::set<std::string> dependencies(const std::string& text, const std::string& package) {
  std::set<std::string> deps;
  std::istringstream lines(text);
  std::string line;
  while (std::getline(lines, line)) {
    std::istringstream fields(line);
    std::string type;
    if (!(fields >> type)) continue;
    type = type.substr(0, type.find('['));
    if (isPrimitive(type)) continue;
    deps.insert(type.find('/') == std::string::npos ? package + "/" + type : type);
  }
  return deps;
}

const std::string& textOf(const std::string& key) {
  const auto it = messageTexts().find(key);
  if (it == messageTexts().end()) throw std::logic_error("no message text for dependency " + key);
  return it->second;
}

}  // namespace

std::string ros2MessageDefinition(const std::string& type) {
  // "pkg/msg/Type" -> "pkg/Type", the key of the table and the name rosbag2 writes.
  const std::size_t slash = type.find("/msg/");
  const std::string key = slash == std::string::npos ? "" : type.substr(0, slash) + "/" + type.substr(slash + 5);
  if (key.empty() || messageTexts().count(key) == 0) {
    throw std::invalid_argument("no ROS 2 message definition for type '" + type + "'");
  }
  std::set<std::string> seen;
  const std::string rule(80, '=');
  std::function<std::string(const std::string&)> append = [&](const std::string& name) {
    const std::string& text = textOf(name);
    std::string out = text;
    for (const std::string& dep : dependencies(text, name.substr(0, name.find('/')))) {
      if (!seen.insert(dep).second) continue;
      out += "\n" + rule + "\nMSG: " + dep + "\n" + append(dep);
    }
    return out;
  };
  return append(key);
}

}  // namespace lion
