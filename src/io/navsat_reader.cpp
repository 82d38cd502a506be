// sensor_msgs/NavSatFix from a ROS1 bag through librosbag_storage.
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/NavSatFix.h>

#include <algorithm>

#include "lion/io/bag_reader.h"
#include "lion/io/navsat.h"

namespace lion {

std::vector<NavSatFix> readNavSatFixes(const std::string& bag_path, const std::string& topic) {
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
  std::stable_sort(out.begin(), out.end(), [](const NavSatFix& a, const NavSatFix& b) { return a.t < b.t; });
  return out;
}

}  // namespace lion
