// ROS 2 (CDR) decoders and encoders of the ROS messages LION reads and writes. Field
// order as in the .msg definitions (lion/io/ros_msgs.h, ros_msgs_definitions.cpp).
#include "lion/io/ros_msgs.h"

namespace lion {
namespace {

// Smallest serialized sizes (alignment padding excluded), to bound sequence lengths.
constexpr std::size_t kMinPointField = 4 + 4 + 1 + 4;             // name length, offset, datatype, count
constexpr std::size_t kMinTransformStamped = 4 + 4 + 4 + 4 + 7 * 8;  // stamp, frame_id, child_frame_id, transform
constexpr std::size_t kMinCustomPoint = 4 + 3 * 4 + 3;             // offset_time, x y z, reflectivity tag line

/// Runs a decoder, prefixing its CdrError with the type ("malformed sensor_msgs/msg/Imu: ...").
template <class F>
auto decodeAs(const char* type, const std::vector<std::uint8_t>& data, F body) {
  try {
    CdrReader r(data);
    return body(r);
  } catch (const CdrError& e) {
    throw CdrError(std::string("malformed ") + type + ": " + e.what());
  }
}

// ---- reading --------------------------------------------------------------------------

RosHeader readHeader(CdrReader& r) {
  RosHeader h;
  h.sec = r.i32();
  h.nanosec = r.u32();
  h.frame_id = r.string();
  return h;
}

Vec3 readVec3(CdrReader& r) {
  const double x = r.f64(), y = r.f64(), z = r.f64();
  return Vec3(x, y, z);
}

Quat readQuat(CdrReader& r) {
  const double x = r.f64(), y = r.f64(), z = r.f64(), w = r.f64();
  return Quat(w, x, y, z);
}

template <std::size_t N>
void readDoubles(CdrReader& r, std::array<double, N>& out) {
  for (double& v : out) v = r.f64();
}

TwistMsg readTwist(CdrReader& r) {
  TwistMsg t;
  t.linear = readVec3(r);
  t.angular = readVec3(r);
  return t;
}

TransformStampedMsg readTransformStamped(CdrReader& r) {
  TransformStampedMsg t;
  t.header = readHeader(r);
  t.child_frame_id = r.string();
  t.translation = readVec3(r);
  t.rotation = readQuat(r);
  return t;
}

CloudField readPointField(CdrReader& r) {
  CloudField f;
  f.name = r.string();
  f.offset = r.u32();
  f.datatype = r.u8();
  f.count = r.u32();
  return f;
}

LivoxPoint readCustomPoint(CdrReader& r) {
  LivoxPoint p;
  p.offset_time = r.u32();
  p.x = r.f32();
  p.y = r.f32();
  p.z = r.f32();
  p.reflectivity = r.u8();
  p.tag = r.u8();
  p.line = r.u8();
  return p;
}

// ---- writing --------------------------------------------------------------------------

void writeHeader(CdrWriter& w, const RosHeader& h) {
  w.i32(h.sec);
  w.u32(h.nanosec);
  w.string(h.frame_id);
}

void writeVec3(CdrWriter& w, const Vec3& v) {
  w.f64(v.x());
  w.f64(v.y());
  w.f64(v.z());
}

void writeQuat(CdrWriter& w, const Quat& q) {
  w.f64(q.x());
  w.f64(q.y());
  w.f64(q.z());
  w.f64(q.w());
}

template <std::size_t N>
void writeDoubles(CdrWriter& w, const std::array<double, N>& values) {
  for (double v : values) w.f64(v);
}

void writeTwist(CdrWriter& w, const TwistMsg& t) {
  writeVec3(w, t.linear);
  writeVec3(w, t.angular);
}

std::uint32_t checkedCount(std::size_t n, const char* what) {
  if (n > 0xffffffffu) throw CdrError(std::string(what) + ": " + std::to_string(n) + " elements do not fit a CDR sequence");
  return static_cast<std::uint32_t>(n);
}

}  // namespace

// ---- decoders -------------------------------------------------------------------------

RosHeader decodeHeaderCdr(const std::vector<std::uint8_t>& data) {
  return decodeAs("std_msgs/msg/Header", data, [](CdrReader& r) { return readHeader(r); });
}

ImuMsg decodeImuCdr(const std::vector<std::uint8_t>& data) {
  return decodeAs("sensor_msgs/msg/Imu", data, [](CdrReader& r) {
    ImuMsg m;
    m.header = readHeader(r);
    m.orientation = readQuat(r);
    readDoubles(r, m.orientation_covariance);
    m.angular_velocity = readVec3(r);
    readDoubles(r, m.angular_velocity_covariance);
    m.linear_acceleration = readVec3(r);
    readDoubles(r, m.linear_acceleration_covariance);
    return m;
  });
}

OdometryMsg decodeOdometryCdr(const std::vector<std::uint8_t>& data) {
  return decodeAs("nav_msgs/msg/Odometry", data, [](CdrReader& r) {
    OdometryMsg m;
    m.header = readHeader(r);
    m.child_frame_id = r.string();
    m.position = readVec3(r);
    m.orientation = readQuat(r);
    readDoubles(r, m.pose_covariance);
    m.twist = readTwist(r);
    readDoubles(r, m.twist_covariance);
    return m;
  });
}

PoseStampedMsg decodePoseStampedCdr(const std::vector<std::uint8_t>& data) {
  return decodeAs("geometry_msgs/msg/PoseStamped", data, [](CdrReader& r) {
    PoseStampedMsg m;
    m.header = readHeader(r);
    m.position = readVec3(r);
    m.orientation = readQuat(r);
    return m;
  });
}

TwistStampedMsg decodeTwistStampedCdr(const std::vector<std::uint8_t>& data) {
  return decodeAs("geometry_msgs/msg/TwistStamped", data, [](CdrReader& r) {
    TwistStampedMsg m;
    m.header = readHeader(r);
    m.twist = readTwist(r);
    return m;
  });
}

TwistWithCovarianceStampedMsg decodeTwistWithCovarianceStampedCdr(const std::vector<std::uint8_t>& data) {
  return decodeAs("geometry_msgs/msg/TwistWithCovarianceStamped", data, [](CdrReader& r) {
    TwistWithCovarianceStampedMsg m;
    m.header = readHeader(r);
    m.twist = readTwist(r);
    readDoubles(r, m.covariance);
    return m;
  });
}

NavSatFixMsg decodeNavSatFixCdr(const std::vector<std::uint8_t>& data) {
  return decodeAs("sensor_msgs/msg/NavSatFix", data, [](CdrReader& r) {
    NavSatFixMsg m;
    m.header = readHeader(r);
    m.status = r.i8();
    m.service = r.u16();
    m.latitude = r.f64();
    m.longitude = r.f64();
    m.altitude = r.f64();
    readDoubles(r, m.position_covariance);
    m.position_covariance_type = r.u8();
    return m;
  });
}

TfMessageMsg decodeTfMessageCdr(const std::vector<std::uint8_t>& data) {
  return decodeAs("tf2_msgs/msg/TFMessage", data, [](CdrReader& r) {
    TfMessageMsg m;
    const std::uint32_t n = r.sequenceLength(kMinTransformStamped);
    m.transforms.reserve(n);
    for (std::uint32_t i = 0; i < n; ++i) m.transforms.push_back(readTransformStamped(r));
    return m;
  });
}

LivoxCustomMsg decodeLivoxCustomMsgCdr(const std::vector<std::uint8_t>& data) {
  return decodeAs("livox_ros_driver2/msg/CustomMsg", data, [](CdrReader& r) {
    LivoxCustomMsg m;
    m.header = readHeader(r);
    m.timebase = r.u64();
    m.point_num = r.u32();
    m.lidar_id = r.u8();
    for (std::uint8_t& b : m.rsvd) b = r.u8();
    const std::uint32_t n = r.sequenceLength(kMinCustomPoint);
    m.points.reserve(n);
    for (std::uint32_t i = 0; i < n; ++i) m.points.push_back(readCustomPoint(r));
    return m;
  });
}

RawPointCloud decodePointCloud2Cdr(const std::vector<std::uint8_t>& data, RosHeader* header) {
  return decodeAs("sensor_msgs/msg/PointCloud2", data, [header](CdrReader& r) {
    RawPointCloud c;
    const RosHeader h = readHeader(r);
    c.stamp = h.stamp();
    c.height = r.u32();
    c.width = r.u32();
    const std::uint32_t n_fields = r.sequenceLength(kMinPointField);
    c.fields.reserve(n_fields);
    for (std::uint32_t i = 0; i < n_fields; ++i) c.fields.push_back(readPointField(r));
    c.is_bigendian = r.boolean();
    c.point_step = r.u32();
    c.row_step = r.u32();
    r.bytes(r.sequenceLength(1), c.data);
    c.is_dense = r.boolean();
    if (header) *header = h;
    return c;
  });
}

// ---- encoders -------------------------------------------------------------------------

std::vector<std::uint8_t> encodeImuCdr(const ImuMsg& m) {
  CdrWriter w;
  writeHeader(w, m.header);
  writeQuat(w, m.orientation);
  writeDoubles(w, m.orientation_covariance);
  writeVec3(w, m.angular_velocity);
  writeDoubles(w, m.angular_velocity_covariance);
  writeVec3(w, m.linear_acceleration);
  writeDoubles(w, m.linear_acceleration_covariance);
  return w.take();
}

std::vector<std::uint8_t> encodeOdometryCdr(const OdometryMsg& m) {
  CdrWriter w;
  writeHeader(w, m.header);
  w.string(m.child_frame_id);
  writeVec3(w, m.position);
  writeQuat(w, m.orientation);
  writeDoubles(w, m.pose_covariance);
  writeTwist(w, m.twist);
  writeDoubles(w, m.twist_covariance);
  return w.take();
}

std::vector<std::uint8_t> encodePoseStampedCdr(const PoseStampedMsg& m) {
  CdrWriter w;
  writeHeader(w, m.header);
  writeVec3(w, m.position);
  writeQuat(w, m.orientation);
  return w.take();
}

std::vector<std::uint8_t> encodeTwistStampedCdr(const TwistStampedMsg& m) {
  CdrWriter w;
  writeHeader(w, m.header);
  writeTwist(w, m.twist);
  return w.take();
}

std::vector<std::uint8_t> encodeNavSatFixCdr(const NavSatFixMsg& m) {
  CdrWriter w;
  writeHeader(w, m.header);
  w.i8(m.status);
  w.u16(m.service);
  w.f64(m.latitude);
  w.f64(m.longitude);
  w.f64(m.altitude);
  writeDoubles(w, m.position_covariance);
  w.u8(m.position_covariance_type);
  return w.take();
}

std::vector<std::uint8_t> encodeTwistWithCovarianceStampedCdr(const TwistWithCovarianceStampedMsg& m) {
  CdrWriter w;
  writeHeader(w, m.header);
  writeTwist(w, m.twist);
  writeDoubles(w, m.covariance);
  return w.take();
}

std::vector<std::uint8_t> encodeTfMessageCdr(const TfMessageMsg& m) {
  CdrWriter w;
  w.sequenceLength(checkedCount(m.transforms.size(), "tf2_msgs/msg/TFMessage transforms"));
  for (const TransformStampedMsg& t : m.transforms) {
    writeHeader(w, t.header);
    w.string(t.child_frame_id);
    writeVec3(w, t.translation);
    writeQuat(w, t.rotation);
  }
  return w.take();
}

std::vector<std::uint8_t> encodeLivoxCustomMsgCdr(const LivoxCustomMsg& m) {
  CdrWriter w;
  writeHeader(w, m.header);
  w.u64(m.timebase);
  w.u32(m.point_num);
  w.u8(m.lidar_id);
  w.bytes(m.rsvd.data(), m.rsvd.size());
  w.sequenceLength(checkedCount(m.points.size(), "livox_ros_driver2/msg/CustomMsg points"));
  for (const LivoxPoint& p : m.points) {
    w.u32(p.offset_time);
    w.f32(p.x);
    w.f32(p.y);
    w.f32(p.z);
    w.u8(p.reflectivity);
    w.u8(p.tag);
    w.u8(p.line);
  }
  return w.take();
}

std::vector<std::uint8_t> encodePointCloud2Cdr(const RawPointCloud& c, const RosHeader& header) {
  CdrWriter w;
  writeHeader(w, header);
  w.u32(c.height);
  w.u32(c.width);
  w.sequenceLength(checkedCount(c.fields.size(), "sensor_msgs/msg/PointCloud2 fields"));
  for (const CloudField& f : c.fields) {
    w.string(f.name);
    w.u32(f.offset);
    w.u8(f.datatype);
    w.u32(f.count);
  }
  w.boolean(c.is_bigendian);
  w.u32(c.point_step);
  w.u32(c.row_step);
  w.sequenceLength(checkedCount(c.data.size(), "sensor_msgs/msg/PointCloud2 data"));
  w.bytes(c.data.data(), c.data.size());
  w.boolean(c.is_dense);
  return w.take();
}

}  // namespace lion
