// ROS 1 serialization of livox_ros_driver/CustomMsg: little endian, no alignment, strings
// as uint32 length + bytes (no NUL), variable arrays as uint32 count + elements, fixed
// arrays as the elements only.
#include <cstring>

#include "lion/io/ros_msgs.h"

namespace lion {
namespace {

constexpr const char* kType = "livox_ros_driver/CustomMsg (ROS 1)";
constexpr std::size_t kPointSize = 4 + 3 * 4 + 3;  // offset_time, x y z, reflectivity tag line

/// Bounds-checked little-endian reader of a ROS 1 message.
class Ros1Reader {
 public:
  explicit Ros1Reader(const std::vector<std::uint8_t>& data) : data_(data) {}

  template <class U>
  U unsignedLe(const char* what) {
    need(sizeof(U), what);
    U v = 0;
    for (std::size_t i = 0; i < sizeof(U); ++i) v = static_cast<U>(v | (static_cast<U>(data_[pos_ + i]) << (8 * i)));
    pos_ += sizeof(U);
    return v;
  }
  std::uint8_t u8(const char* what) { return unsignedLe<std::uint8_t>(what); }
  std::uint32_t u32(const char* what) { return unsignedLe<std::uint32_t>(what); }
  std::uint64_t u64(const char* what) { return unsignedLe<std::uint64_t>(what); }
  float f32(const char* what) {
    const std::uint32_t bits = u32(what);
    float v;
    std::memcpy(&v, &bits, sizeof v);
    return v;
  }
  std::string string(const char* what) {
    const std::uint32_t n = u32(what);
    need(n, what);
    std::string s(reinterpret_cast<const char*>(data_.data() + pos_), n);
    pos_ += n;
    return s;
  }
  /// An array count, checked against the bytes left for elements of element_size bytes.
  std::uint32_t count(std::size_t element_size, const char* what) {
    const std::uint32_t n = u32(what);
    if (n > remaining() / element_size) {
      throw CdrError(std::string("malformed ") + kType + ": " + what + " claims " + std::to_string(n) + " elements of " +
                     std::to_string(element_size) + " bytes, only " + std::to_string(remaining()) + " bytes left");
    }
    return n;
  }
  std::size_t remaining() const { return data_.size() - pos_; }

 private:
  void need(std::size_t n, const char* what) const {
    if (n > remaining()) {
      throw CdrError(std::string("malformed ") + kType + ": truncated: " + what + " needs " + std::to_string(n) +
                     " bytes at offset " + std::to_string(pos_) + ", " + std::to_string(remaining()) + " left");
    }
  }
  const std::vector<std::uint8_t>& data_;
  std::size_t pos_ = 0;
};

template <class U>
void appendLe(std::vector<std::uint8_t>& buf, U v) {
  for (std::size_t i = 0; i < sizeof(U); ++i) buf.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
}

void appendF32(std::vector<std::uint8_t>& buf, float v) {
  std::uint32_t bits;
  std::memcpy(&bits, &v, sizeof bits);
  appendLe(buf, bits);
}

}  // namespace

LivoxCustomMsg decodeLivoxCustomMsgRos1(const std::vector<std::uint8_t>& data) {
  Ros1Reader r(data);
  LivoxCustomMsg m;
  r.u32("header.seq");
  m.header.sec = static_cast<std::int32_t>(r.u32("header.stamp.sec"));
  m.header.nanosec = r.u32("header.stamp.nsec");
  m.header.frame_id = r.string("header.frame_id");
  m.timebase = r.u64("timebase");
  m.point_num = r.u32("point_num");
  m.lidar_id = r.u8("lidar_id");
  for (std::uint8_t& b : m.rsvd) b = r.u8("rsvd");
  const std::uint32_t n = r.count(kPointSize, "points");
  m.points.resize(n);
  for (LivoxPoint& p : m.points) {
    p.offset_time = r.u32("point offset_time");
    p.x = r.f32("point x");
    p.y = r.f32("point y");
    p.z = r.f32("point z");
    p.reflectivity = r.u8("point reflectivity");
    p.tag = r.u8("point tag");
    p.line = r.u8("point line");
  }
  if (r.remaining() != 0) {
    throw CdrError(std::string("malformed ") + kType + ": " + std::to_string(r.remaining()) +
                   " bytes after the last point (a different message type?)");
  }
  return m;
}

std::vector<std::uint8_t> encodeLivoxCustomMsgRos1(const LivoxCustomMsg& m, std::uint32_t seq) {
  if (m.header.frame_id.size() > 0xffffffffu || m.points.size() > 0xffffffffu) {
    throw CdrError(std::string(kType) + ": frame_id or points too long for a uint32 length");
  }
  std::vector<std::uint8_t> buf;
  buf.reserve(4 * 4 + m.header.frame_id.size() + 8 + 4 + 4 + 4 + m.points.size() * kPointSize);
  appendLe(buf, seq);
  appendLe(buf, static_cast<std::uint32_t>(m.header.sec));
  appendLe(buf, m.header.nanosec);
  appendLe(buf, static_cast<std::uint32_t>(m.header.frame_id.size()));
  buf.insert(buf.end(), m.header.frame_id.begin(), m.header.frame_id.end());
  appendLe(buf, m.timebase);
  appendLe(buf, m.point_num);
  buf.push_back(m.lidar_id);
  buf.insert(buf.end(), m.rsvd.begin(), m.rsvd.end());
  appendLe(buf, static_cast<std::uint32_t>(m.points.size()));
  for (const LivoxPoint& p : m.points) {
    appendLe(buf, p.offset_time);
    appendF32(buf, p.x);
    appendF32(buf, p.y);
    appendF32(buf, p.z);
    buf.push_back(p.reflectivity);
    buf.push_back(p.tag);
    buf.push_back(p.line);
  }
  return buf;
}

}  // namespace lion
