// summarizeBag(): per-topic type, count, rates and duration, and the point layout of each
// PointCloud2 topic (for `lion info`).
#include <rosbag/view.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cstring>
#include <sstream>

#include "bag_common.h"
#include "lion/io/bag_reader.h"

namespace lion {
namespace {

/// True when the message definition's first field is a std_msgs/Header (then the
/// serialized message starts with seq uint32, stamp sec uint32, nsec uint32).
bool startsWithHeader(const std::string& definition) {
  std::istringstream in(definition);
  std::string line;
  while (std::getline(in, line)) {
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    std::istringstream fields(line.substr(first));
    std::string type;
    fields >> type;
    return type == "Header" || type == "std_msgs/Header";
  }
  return false;
}

struct TopicAccumulator {
  BagTopicSummary summary;
  bool has_header = false;
  std::vector<double> record_times, stamps;
  bool cloud_done = false;
};

void inspectFirstCloud(const rosbag::MessageInstance& m, std::vector<std::uint8_t>& bytes,
                       const PointCloudDecodeOptions& options, BagTopicSummary& s) {
  try {
    detail::checkSerializedPointCloud2(bytes);
    auto msg = detail::deserializeMessage<sensor_msgs::PointCloud2>(bytes);
    const double stamp = detail::stampOrRecordTime(msg.header.stamp, m.getTime());
    RawPointCloud raw = detail::toRawPointCloud(std::move(msg));
    raw.stamp = stamp;
    s.first_cloud_points = static_cast<std::size_t>(raw.width) * raw.height;
    s.layout = detectLayout(raw, options);
    decodePointCloud(raw, s.layout, options);  // the first cloud must decode as well
  } catch (const std::exception& e) {
    s.cloud_error = e.what();
  }
}

}  // namespace

BagSummary summarizeBag(const std::string& path, const PointCloudDecodeOptions& cloud_options) {
  BagSummary out;
  out.path = path;
  rosbag::Bag bag;
  detail::openBagForReading(bag, path);
  std::map<std::string, TopicAccumulator> acc;
  std::size_t index = 0;
  std::string topic;
  try {
    rosbag::View view(bag);
    for (const rosbag::ConnectionInfo* c : view.getConnections()) {
      TopicAccumulator& a = acc[c->topic];
      a.summary.topic = c->topic;
      if (a.summary.type.empty()) {
        a.summary.type = c->datatype;
      } else if (a.summary.type.find(c->datatype) == std::string::npos) {
        a.summary.type += "|" + c->datatype;
      }
      a.has_header = startsWithHeader(c->msg_def);
      a.summary.is_cloud = c->datatype == "sensor_msgs/PointCloud2";
    }
    for (const rosbag::MessageInstance& m : view) {
      ++index;
      topic = m.getTopic();
      TopicAccumulator& a = acc[topic];
      ++a.summary.count;
      a.record_times.push_back(m.getTime().toSec());
      const bool need_cloud = a.summary.is_cloud && !a.cloud_done;
      if (a.has_header || need_cloud) {
        std::vector<std::uint8_t> bytes = detail::serializedBytes(m);
        if (a.has_header && bytes.size() >= 12) {
          std::uint32_t sec = 0, nsec = 0;
          std::memcpy(&sec, bytes.data() + 4, 4);
          std::memcpy(&nsec, bytes.data() + 8, 4);
          const double stamp = static_cast<double>(sec) + 1e-9 * static_cast<double>(nsec);
          if (!a.stamps.empty() && stamp < a.stamps.back()) ++a.summary.stamp_reorders;
          a.stamps.push_back(stamp);
        }
        if (need_cloud) {
          inspectFirstCloud(m, bytes, cloud_options, a.summary);
          a.cloud_done = true;
        }
      }
    }
  } catch (const std::exception& e) {
    throw BagError("bag '" + path + "'" + (topic.empty() ? "" : ", topic " + topic) + ", message #" +
                   std::to_string(index) + ": cannot be read (truncated or corrupted?): " + e.what());
  }
  bool first = true;
  for (auto& [name, a] : acc) {
    BagTopicSummary& s = a.summary;
    if (!a.record_times.empty()) {
      s.first_time = a.record_times.front();
      s.last_time = a.record_times.back();
      s.duration = s.last_time - s.first_time;
      out.start = first ? s.first_time : std::min(out.start, s.first_time);
      out.end = first ? s.last_time : std::max(out.end, s.last_time);
      first = false;
    }
    const double period_record = detail::medianPeriod(a.record_times);
    s.rate_record = period_record > 0.0 ? 1.0 / period_record : 0.0;
    std::sort(a.stamps.begin(), a.stamps.end());
    const double period_stamp = detail::medianPeriod(a.stamps);
    s.rate_stamp = period_stamp > 0.0 ? 1.0 / period_stamp : 0.0;
    out.messages += s.count;
    out.topics.push_back(std::move(s));
  }
  out.duration = out.end - out.start;
  return out;
}

}  // namespace lion
