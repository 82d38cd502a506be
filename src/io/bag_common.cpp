// Shared bag helpers of lion_io (see bag_common.h).
#include "bag_common.h"

#include <rosbag/exceptions.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include "lion/io/bag_reader.h"

namespace lion::detail {

void openBagForReading(rosbag::Bag& bag, const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw BagError("bag '" + path + "': file not found");
  if (!std::filesystem::is_regular_file(path, ec)) throw BagError("bag '" + path + "': not a regular file");
  checkBagIntegrity(path);
  try {
    bag.open(path, rosbag::bagmode::Read);
  } catch (const rosbag::BagUnindexedException& e) {
    throw BagError("bag '" + path + "': unindexed (truncated or not closed properly; try `rosbag reindex`): " +
                   e.what());
  } catch (const rosbag::BagException& e) {
    throw BagError("bag '" + path + "': cannot be opened (truncated or corrupted?): " + e.what());
  } catch (const std::exception& e) {
    throw BagError("bag '" + path + "': cannot be opened: " + e.what());
  }
}

std::vector<std::uint8_t> serializedBytes(const rosbag::MessageInstance& m) {
  const std::uint32_t size = m.size();
  std::vector<std::uint8_t> bytes(size);
  ros::serialization::OStream stream(bytes.data(), size);
  m.write(stream);
  return bytes;
}

namespace {

/// Sequential reader over serialized bytes that checks each read against the end.
class ByteWalker {
 public:
  explicit ByteWalker(const std::vector<std::uint8_t>& b) : b_(b) {}
  std::uint32_t u32(const char* what) {
    need(4, what);
    std::uint32_t v = 0;
    std::memcpy(&v, b_.data() + pos_, 4);
    pos_ += 4;
    return v;
  }
  void skip(std::uint64_t n, const char* what) {
    need(n, what);
    pos_ += static_cast<std::size_t>(n);
  }
  void string(const char* what) { skip(u32(what), what); }
  std::size_t left() const { return b_.size() - pos_; }

 private:
  void need(std::uint64_t n, const char* what) const {
    if (n > left()) {
      throw std::runtime_error(std::string("serialized PointCloud2 is cut short in '") + what + "' (needs " +
                               std::to_string(n) + " bytes, " + std::to_string(left()) + " left)");
    }
  }
  const std::vector<std::uint8_t>& b_;
  std::size_t pos_ = 0;
};

}  // namespace

void checkSerializedPointCloud2(const std::vector<std::uint8_t>& bytes) {
  ByteWalker w(bytes);
  w.skip(12, "header");  // seq, stamp.sec, stamp.nsec
  w.string("header.frame_id");
  w.skip(8, "height/width");
  const std::uint32_t n_fields = w.u32("fields");
  // Each PointField takes at least 13 bytes (name length, offset, datatype, count).
  if (static_cast<std::uint64_t>(n_fields) * 13 > w.left()) {
    throw std::runtime_error("serialized PointCloud2 claims " + std::to_string(n_fields) + " fields in " +
                             std::to_string(w.left()) + " bytes");
  }
  for (std::uint32_t i = 0; i < n_fields; ++i) {
    w.string("fields.name");
    w.skip(9, "fields");
  }
  w.skip(9, "is_bigendian/point_step/row_step");
  w.skip(w.u32("data"), "data");
  w.skip(1, "is_dense");
}

RawPointCloud toRawPointCloud(sensor_msgs::PointCloud2&& msg) {
  RawPointCloud c;
  c.stamp = msg.header.stamp.toSec();
  c.height = msg.height;
  c.width = msg.width;
  c.fields.reserve(msg.fields.size());
  for (const auto& f : msg.fields) c.fields.push_back(CloudField{f.name, f.offset, f.datatype, f.count});
  c.is_bigendian = msg.is_bigendian != 0;
  c.point_step = msg.point_step;
  c.row_step = msg.row_step;
  c.data = std::move(msg.data);
  c.is_dense = msg.is_dense != 0;
  return c;
}

double stampOrRecordTime(const ros::Time& stamp, const ros::Time& record_time) {
  return stamp.isZero() ? record_time.toSec() : stamp.toSec();
}

double medianPeriod(const std::vector<double>& times) {
  if (times.size() < 2) return 0.0;
  std::vector<double> periods(times.size() - 1);
  for (std::size_t i = 1; i < times.size(); ++i) periods[i - 1] = times[i] - times[i - 1];
  std::sort(periods.begin(), periods.end());
  const std::size_t n = periods.size();
  return n % 2 == 1 ? periods[n / 2] : 0.5 * (periods[n / 2 - 1] + periods[n / 2]);
}

}  // namespace lion::detail
