#pragma once
// Internal to lion_io: what the bag reader and the bag summary share (opening a bag with
// errors that name the file, raw message bytes with their lengths checked before
// deserialization, PointCloud2 -> RawPointCloud).
#include <rosbag/bag.h>
#include <rosbag/message_instance.h>

#include <sensor_msgs/PointCloud2.h>

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "lion/io/pointcloud2.h"
#include "lion/io/ros_convert.h"

namespace lion::detail {

/// Checks the record framing of a bag v2.0 file (see bag_integrity.cpp); throws BagError.
void checkBagIntegrity(const std::string& path);

/// Opens `path` for reading (after checkBagIntegrity); throws BagError naming the file (missing, not a bag, truncated).
void openBagForReading(rosbag::Bag& bag, const std::string& path);

/// The serialized bytes of one message (throws on a record that cannot be read).
std::vector<std::uint8_t> serializedBytes(const rosbag::MessageInstance& m);

/// Walks a serialized sensor_msgs/PointCloud2 and checks every length prefix against the
/// bytes left, so a corrupted length cannot make the deserializer allocate gigabytes.
/// Throws std::runtime_error describing the problem.
void checkSerializedPointCloud2(const std::vector<std::uint8_t>& bytes);

/// Deserializes a message of type M from its bytes; throws std::runtime_error
/// "malformed serialized <type> (<why>)" on an overrun.
template <class M>
M deserializeMessage(const std::vector<std::uint8_t>& bytes) {
  M msg;
  // IStream takes a mutable pointer but only reads through it.
  ros::serialization::IStream stream(const_cast<std::uint8_t*>(bytes.data()), static_cast<std::uint32_t>(bytes.size()));
  try {
    ros::serialization::deserialize(stream, msg);
  } catch (const ros::Exception& e) {
    throw std::runtime_error(std::string("malformed serialized ") + ros::message_traits::datatype<M>() + " (" +
                             e.what() + ")");
  }
  return msg;
}

/// Moves the data out of msg.
RawPointCloud toRawPointCloud(sensor_msgs::PointCloud2&& msg);

/// Header stamp in seconds, or the record time when the stamp is zero.
double stampOrRecordTime(const ros::Time& stamp, const ros::Time& record_time);

/// Median of the periods of a time series (sorted copy); 0 when fewer than two times.
double medianPeriod(const std::vector<double>& times);

}  // namespace lion::detail
