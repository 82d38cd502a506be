// summarizeBag(): per-topic type, count, rates and duration, and the point layout of each
// point-cloud topic (for `lion info`), for any recording format.
#include <algorithm>
#include <sstream>

#include "bag_common.h"
#include "lion/io/bag_reader.h"
#include "lion/io/recording.h"
#include "message_decode.h"

namespace lion {
namespace {

using detail::MsgKind;

/// True when the message definition's first field is a std_msgs/Header.
bool startsWithHeader(const std::string& definition) {
  std::istringstream in(definition);
  std::string line;
  while (std::getline(in, line)) {
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    std::istringstream fields(line.substr(first));
    std::string type;
    fields >> type;
    return type == "Header" || type == "std_msgs/Header" || type == "std_msgs/msg/Header";
  }
  return false;
}

struct TopicAccumulator {
  BagTopicSummary summary;
  MsgKind kind = MsgKind::kOther;
  bool has_header = false;
  std::vector<double> record_times, stamps;
  bool cloud_done = false;
};

void inspectFirstCloud(const RecordingTopic& topic, MsgKind kind, RecordedMessage& m,
                       const PointCloudDecodeOptions& options, BagTopicSummary& s) {
  try {
    RawPointCloud raw = detail::decodeCloud(topic, kind, m.data, m.log_time_ns);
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
  std::unique_ptr<RecordingReader> rec = openRecording(path);
  out.format = rec->describe();
  const std::vector<RecordingTopic>& topics = rec->topics();
  std::vector<TopicAccumulator> acc(topics.size());
  for (std::size_t i = 0; i < topics.size(); ++i) {
    const RecordingTopic& t = topics[i];
    TopicAccumulator& a = acc[i];
    a.summary.topic = t.name;
    a.summary.type = t.type;
    a.summary.encoding = t.encoding;
    a.kind = detail::msgKindOf(t.type);
    a.summary.decodable = detail::encodingProblem(t).empty();
    a.has_header = a.summary.decodable && (startsWithHeader(t.definition) ||
                                           (a.kind != MsgKind::kOther && a.kind != MsgKind::kTfMessage));
    a.summary.is_cloud = a.kind == MsgKind::kPointCloud2 || a.kind == MsgKind::kLivoxCustom;
    a.summary.indexed_count = t.message_count;
    a.summary.indexed_count_known = t.count_known;
  }
  RecordedMessage m;
  std::size_t index = 0;
  try {
    while (rec->next(m)) {
      ++index;
      TopicAccumulator& a = acc.at(m.topic);
      ++a.summary.count;
      a.record_times.push_back(nsToSeconds(m.log_time_ns));
      double stamp = 0.0;
      if (a.has_header && detail::headerStamp(topics[m.topic], m.data, stamp)) {
        if (!a.stamps.empty() && stamp < a.stamps.back()) ++a.summary.stamp_reorders;
        a.stamps.push_back(stamp);
      }
      if (a.summary.is_cloud && a.summary.decodable && !a.cloud_done) {
        inspectFirstCloud(topics[m.topic], a.kind, m, cloud_options, a.summary);
        a.cloud_done = true;
      }
    }
  } catch (const BagError& e) {
    throw BagError(std::string(e.what()) + " (after " + std::to_string(index) + " messages)");
  }
  out.warnings = rec->warnings();
  out.damage = rec->damage();
  bool first = true;
  for (TopicAccumulator& a : acc) {
    BagTopicSummary& s = a.summary;
    if (!a.record_times.empty()) {
      s.first_time = a.record_times.front();
      s.last_time = a.record_times.back();
      s.duration = s.last_time - s.first_time;
      out.start = first ? s.first_time : std::min(out.start, s.first_time);
      out.end = first ? s.last_time : std::max(out.end, s.last_time);
      first = false;
    }
    const double period_record = detail::medianPeriod(a.record_times);  // in read order, as rosbag info
    s.rate_record = period_record > 0.0 ? 1.0 / period_record : 0.0;
    std::sort(a.stamps.begin(), a.stamps.end());
    const double period_stamp = detail::medianPeriod(a.stamps);
    s.rate_stamp = period_stamp > 0.0 ? 1.0 / period_stamp : 0.0;
    out.messages += s.count;
    out.topics.push_back(std::move(s));
  }
  std::sort(out.topics.begin(), out.topics.end(),
            [](const BagTopicSummary& x, const BagTopicSummary& y) { return x.topic < y.topic; });
  out.duration = out.end - out.start;
  return out;
}

}  // namespace lion
