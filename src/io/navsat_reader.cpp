// sensor_msgs/NavSatFix from any recording: a ROS 1 bag through librosbag_storage, the
// ROS 2 containers (rosbag2 directory, MCAP, sqlite3) through RecordingReader and the CDR
// decoder.
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/NavSatFix.h>

#include <algorithm>
#include <memory>

#include "lion/io/bag_reader.h"
#include "lion/io/cdr.h"
#include "lion/io/navsat.h"
#include "lion/io/recording.h"
#include "lion/io/ros_msgs.h"

namespace lion {
namespace {

std::vector<NavSatFix> readRos1NavSatFixes(const std::string& bag_path, const std::string& topic) {
  rosbag::Bag bag;
  try {
    bag.open(bag_path, rosbag::bagmode::Read);
  } catch (const std::exception& e) {
    throw BagError("cannot open bag '" + bag_path + "': " + e.what());
  }
  std::vector<NavSatFix> out;
  try {
    rosbag::View view(bag, rosbag::TopicQuery(topic));
    if (view.size() == 0) throw BagError("bag '" + bag_path + "' has no messages on topic '" + topic + "'");
    for (const rosbag::MessageInstance& m : view) {
      if (m.getDataType() != "sensor_msgs/NavSatFix") {
        throw BagError("bag '" + bag_path + "': topic '" + topic + "' carries " + m.getDataType() +
                       ", not sensor_msgs/NavSatFix");
      }
      const auto msg = m.instantiate<sensor_msgs::NavSatFix>();
      if (!msg) throw BagError("bag '" + bag_path + "': cannot decode a NavSatFix on '" + topic + "'");
      NavSatFix f;
      f.t = msg->header.stamp.isZero() ? m.getTime().toSec() : msg->header.stamp.toSec();
      f.latitude = msg->latitude;
      f.longitude = msg->longitude;
      f.altitude = msg->altitude;
      f.status = msg->status.status;
      for (int i = 0; i < 9; ++i) f.position_covariance(i / 3, i % 3) = msg->position_covariance[static_cast<std::size_t>(i)];
      f.covariance_type = msg->position_covariance_type;
      out.push_back(f);
    }
  } catch (const BagError&) {
    throw;
  } catch (const std::exception& e) {
    throw BagError("bag '" + bag_path + "', topic '" + topic + "': " + e.what());
  }
  return out;
}

std::vector<NavSatFix> readCdrNavSatFixes(const std::string& path, const std::string& topic) {
  const std::unique_ptr<RecordingReader> reader = openRecording(path);
  const std::vector<RecordingTopic>& topics = reader->topics();
  std::size_t index = topics.size();
  for (std::size_t i = 0; i < topics.size(); ++i) {
    if (topics[i].name == topic) index = i;
  }
  if (index == topics.size()) throw BagError("'" + path + "' has no messages on topic '" + topic + "'");
  const RecordingTopic& t = topics[index];
  if (canonicalTypeName(t.type) != "sensor_msgs/NavSatFix") {
    throw BagError("'" + path + "': topic '" + topic + "' carries " + t.type + ", not sensor_msgs/NavSatFix");
  }
  if (t.encoding != "cdr") {
    throw BagError("'" + path + "': topic '" + topic + "' is encoded as '" + t.encoding + "', not cdr");
  }
  reader->selectTopics({index});
  std::vector<NavSatFix> out;
  RecordedMessage m;
  while (reader->next(m)) {
    NavSatFixMsg msg;
    try {
      msg = decodeNavSatFixCdr(m.data);
    } catch (const CdrError& e) {
      throw BagError("'" + path + "', topic '" + topic + "': " + e.what());
    }
    NavSatFix f;
    f.t = msg.header.zero() ? nsToSeconds(m.log_time_ns) : msg.header.stamp();
    f.latitude = msg.latitude;
    f.longitude = msg.longitude;
    f.altitude = msg.altitude;
    f.status = msg.status;
    for (int i = 0; i < 9; ++i) f.position_covariance(i / 3, i % 3) = msg.position_covariance[static_cast<std::size_t>(i)];
    f.covariance_type = msg.position_covariance_type;
    out.push_back(f);
  }
  if (out.empty()) throw BagError("'" + path + "' has no messages on topic '" + topic + "'");
  return out;
}

}  // namespace

std::vector<NavSatFix> readNavSatFixes(const std::string& bag_path, const std::string& topic) {
  std::vector<NavSatFix> out = detectRecordingFormat(bag_path) == RecordingFormat::kRos1Bag
                                   ? readRos1NavSatFixes(bag_path, topic)
                                   : readCdrNavSatFixes(bag_path, topic);
  std::stable_sort(out.begin(), out.end(), [](const NavSatFix& a, const NavSatFix& b) { return a.t < b.t; });
  return out;
}

}  // namespace lion
