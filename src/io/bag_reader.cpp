// BagReader: IMU, lidar and wheel messages of a recording (ROS 1 bag, MCAP, sqlite3,
// rosbag2 directory) as one stream in header-stamp order.
#include "lion/io/bag_reader.h"

#include <spdlog/spdlog.h>

#include <cmath>
#include <algorithm>
#include <set>

#include "lion/config/lion_config.h"
#include "lion/core/log_limiter.h"
#include "lion/io/recording.h"
#include "lion/io/ros_convert.h"
#include "message_decode.h"

namespace lion {
namespace {

using detail::MsgKind;

/// Whether a topic of this message type can feed this sensor.
bool feeds(SensorMessage::Kind sensor, MsgKind type) {
  switch (sensor) {
    case SensorMessage::Kind::kImu: return type == MsgKind::kImu;
    case SensorMessage::Kind::kLidar: return type == MsgKind::kPointCloud2 || type == MsgKind::kLivoxCustom;
    case SensorMessage::Kind::kWheel:
      return type == MsgKind::kOdometry || type == MsgKind::kTwistStamped ||
             type == MsgKind::kTwistWithCovarianceStamped;
  }
  return false;
}

const char* expectedTypes(SensorMessage::Kind sensor) {
  switch (sensor) {
    case SensorMessage::Kind::kImu: return "sensor_msgs/Imu";
    case SensorMessage::Kind::kLidar: return "sensor_msgs/PointCloud2 or livox_ros_driver(2)/CustomMsg";
    case SensorMessage::Kind::kWheel:
      return "nav_msgs/Odometry, geometry_msgs/TwistStamped or geometry_msgs/TwistWithCovarianceStamped";
  }
  return "";
}

/// A configured topic of the recording, and how to decode it.
struct TopicPlan {
  SensorMessage::Kind sensor = SensorMessage::Kind::kImu;
  MsgKind type = MsgKind::kOther;
};

std::int64_t toNs(double t) { return static_cast<std::int64_t>(std::llround(t * 1e9)); }

/// Messages of different sensors with the same stamp come out IMU, wheel, lidar (the IMU
/// sample at t before what is integrated up to t): the order does not depend on how the
/// container interleaves them (a ROS 1 bag's index and an MCAP's write order differ), so
/// every format of one recording feeds the same sequence.
int tieRank(SensorMessage::Kind k) {
  switch (k) {
    case SensorMessage::Kind::kImu: return 0;
    case SensorMessage::Kind::kWheel: return 1;
    case SensorMessage::Kind::kLidar: return 2;
  }
  return 3;
}

struct Pending {
  std::int64_t stamp_ns = 0;
  std::uint64_t seq = 0;  ///< read order: ties within one sensor broken by it
  std::string topic;
  SensorMessage msg;
};
struct Later {
  bool operator()(const Pending& a, const Pending& b) const {
    if (a.stamp_ns != b.stamp_ns) return a.stamp_ns > b.stamp_ns;
    const int ra = tieRank(a.msg.kind), rb = tieRank(b.msg.kind);
    return ra != rb ? ra > rb : a.seq > b.seq;
  }
};

}  // namespace

BagReaderOptions bagReaderOptionsFromConfig(const LionConfig& config) {
  BagReaderOptions o;
  o.imu_topic = config.imu.topic;
  o.lidar_topic = config.lidar.topic;
  o.wheel_topic = config.wheel.topic;
  o.cloud.time_field = cfg::enumName(config.lidar.time_field);
  o.cloud.min_range = config.lidar.min_range;
  o.cloud.max_range = config.lidar.max_range;
  o.cloud.derive_time_from_azimuth = config.lidar.derive_time_from_azimuth;
  o.cloud.sweep_period = 1.0 / config.lidar.rate;
  o.wheel_speed_noise = config.wheel.speed_noise;
  o.wheel_yaw_rate_noise = config.wheel.yaw_rate_noise;
  return o;
}

struct BagReader::Impl {
  std::string path;
  BagReaderOptions options;
  std::unique_ptr<RecordingReader> recording;
  bool exhausted = false;
  std::uint64_t read_count = 0;
  std::map<std::size_t, TopicPlan> plans;  ///< by topic index of the recording
  RecordedMessage raw;

  std::vector<Pending> buffer;  ///< min-heap on (stamp, seq) through std::push_heap/pop_heap
  std::int64_t window_ns = 0;
  bool any_read = false, any_emitted = false;
  std::int64_t max_read_ns = 0, last_emitted_ns = 0;
  std::map<std::string, std::int64_t> last_emitted_per_topic;
  BagReadStats stats;

  std::unique_ptr<CloudDecoder> clouds;  ///< layout detected once per field table
  LogLimiter undecodable_log;

  std::string where(const std::string& topic) const {
    return "bag '" + path + "', topic " + topic + ", message #" + std::to_string(read_count);
  }

  void checkTopics() {
    const std::vector<RecordingTopic>& topics = recording->topics();
    const std::pair<const std::string*, SensorMessage::Kind> wanted[] = {
        {&options.imu_topic, SensorMessage::Kind::kImu},
        {&options.lidar_topic, SensorMessage::Kind::kLidar},
        {&options.wheel_topic, SensorMessage::Kind::kWheel}};
    std::set<std::string> used;
    for (const auto& [topic, sensor] : wanted) {
      if (topic->empty()) continue;
      if (!used.insert(*topic).second) throw BagError("bag '" + path + "': topic " + *topic + " is configured for two sensors");
      std::size_t index = topics.size();
      for (std::size_t i = 0; i < topics.size(); ++i) {
        if (topics[i].name == *topic) index = i;
      }
      if (index == topics.size()) {
        std::string present;
        for (const RecordingTopic& t : topics) present += (present.empty() ? "" : ", ") + t.name;
        const std::string msg = "bag '" + path + "': topic " + *topic + " (" + expectedTypes(sensor) +
                                ") not found; topics in the bag: " + (present.empty() ? "none" : present);
        if (options.require_all_topics) throw BagError(msg);
        spdlog::warn("{}", msg);
        continue;
      }
      const RecordingTopic& t = topics[index];
      const MsgKind type = detail::msgKindOf(t.type);
      if (!feeds(sensor, type)) {
        throw BagError("bag '" + path + "': topic " + *topic + " has type " + t.type + ", expected " +
                       expectedTypes(sensor));
      }
      if (const std::string why = detail::encodingProblem(t); !why.empty()) throw BagError("bag '" + path + "': " + why);
      plans[index] = TopicPlan{sensor, type};
    }
  }

  /// Reads and decodes the next message into the reorder buffer; false at the end.
  bool readOne() {
    if (!recording->next(raw)) return false;
    const RecordingTopic& rt = recording->topics()[raw.topic];
    const std::string& topic = rt.name;
    ++read_count;
    auto plan = plans.find(raw.topic);
    if (plan == plans.end()) return true;  // a topic not asked for (a container that cannot filter)
    Pending p;
    p.topic = topic;
    p.seq = read_count;
    try {
      decode(rt, plan->second, p.msg);
    } catch (const std::exception& e) {  // the message's bytes, not the container's framing: skip it
      skipUndecodable(topic, nsToSeconds(raw.log_time_ns), e.what());
      return true;
    }
    p.stamp_ns = toNs(p.msg.t);
    if (any_emitted && p.stamp_ns < last_emitted_ns) {
      if (stats.dropped_late++ == 0) {
        spdlog::warn("{}: stamp {:.9f} s is older than the {:.3f} s reorder window allows; dropped (counted in "
                     "dropped_late)", where(topic), p.msg.t, options.reorder_window);
      }
      return true;
    }
    if (any_read && p.stamp_ns < max_read_ns) ++stats.reordered;
    max_read_ns = any_read ? std::max(max_read_ns, p.stamp_ns) : p.stamp_ns;
    any_read = true;
    buffer.push_back(std::move(p));
    std::push_heap(buffer.begin(), buffer.end(), Later());
    return true;
  }

  void skipUndecodable(const std::string& topic, double record_time, const std::string& reason) {
    const std::size_t n = ++stats.undecodable[topic];
    const std::string what = "topic " + topic + ", record time " + fmt::format("{:.9f}", record_time) + " s: " + reason;
    if (stats.first_undecodable.empty()) stats.first_undecodable = what;
    if (undecodable_log.allow(record_time)) {
      spdlog::warn("bag '{}', message #{}: undecodable message skipped ({} so far on {}), {}{}", path, read_count, n,
                   topic, what, undecodable_log.suppressedNote());
    }
  }

  void decode(const RecordingTopic& rt, const TopicPlan& plan, SensorMessage& out) {
    out.kind = plan.sensor;
    switch (plan.sensor) {
      case SensorMessage::Kind::kImu:
        out.imu = detail::decodeImu(rt, raw.data, raw.log_time_ns);
        out.t = out.imu.t;
        break;
      case SensorMessage::Kind::kWheel:
        out.wheel = detail::decodeWheel(rt, plan.type, raw.data, raw.log_time_ns, options.wheel_speed_noise,
                                        options.wheel_yaw_rate_noise);
        out.t = out.wheel.t;
        break;
      case SensorMessage::Kind::kLidar: {
        if (!clouds) clouds = std::make_unique<CloudDecoder>(options.cloud);
        RawPointCloud cloud;
        try {
          cloud = detail::decodeCloud(rt, plan.type, raw.data, raw.log_time_ns);
        } catch (const CdrError& e) {
          throw PointCloudError(e.what());
        }
        out.lidar = clouds->decode(cloud, where(rt.name));
        out.t = out.lidar.stamp;
        stats.dropped_points += out.lidar.dropped_invalid;
        break;
      }
    }
    if (!std::isfinite(out.t)) throw std::runtime_error("non-finite stamp");
  }

  bool ready() const {
    if (buffer.empty()) return false;
    if (exhausted || buffer.size() > options.reorder_max_messages) return true;
    return buffer.front().stamp_ns < max_read_ns - window_ns;
  }
};

BagReader::BagReader(const std::string& path, BagReaderOptions options) : impl_(std::make_unique<Impl>()) {
  Impl& d = *impl_;
  d.path = path;
  d.options = std::move(options);
  if (!(d.options.reorder_window >= 0.0)) throw BagError("bag '" + path + "': reorder_window must be >= 0");
  d.window_ns = toNs(d.options.reorder_window);
  d.recording = openRecording(path);
  d.checkTopics();
  std::set<std::size_t> selected;
  for (const auto& [index, plan] : d.plans) {
    selected.insert(index);
    d.stats.messages[d.recording->topics()[index].name] = 0;
  }
  d.recording->selectTopics(selected);
  if (selected.empty()) d.exhausted = true;
}

BagReader::~BagReader() = default;

bool BagReader::next(SensorMessage& out) {
  Impl& d = *impl_;
  while (true) {
    if (d.ready()) {
      std::pop_heap(d.buffer.begin(), d.buffer.end(), Later());
      Pending p = std::move(d.buffer.back());
      d.buffer.pop_back();
      auto last = d.last_emitted_per_topic.find(p.topic);
      if (last != d.last_emitted_per_topic.end() && last->second == p.stamp_ns) {
        if (d.stats.dropped_duplicates++ == 0) {
          spdlog::warn("bag '{}', topic {}: duplicate stamp {:.9f} s dropped (counted in dropped_duplicates)",
                       d.path, p.topic, p.msg.t);
        }
        continue;
      }
      d.last_emitted_per_topic[p.topic] = p.stamp_ns;
      d.last_emitted_ns = p.stamp_ns;
      d.any_emitted = true;
      ++d.stats.messages[p.topic];
      out = std::move(p.msg);
      return true;
    }
    if (d.exhausted) return false;
    if (!d.readOne()) d.exhausted = true;
  }
}

const BagReadStats& BagReader::stats() const { return impl_->stats; }

std::size_t BagReadStats::undecodableTotal() const {
  std::size_t n = 0;
  for (const auto& [topic, count] : undecodable) n += count;
  return n;
}

std::string undecodableSummary(const BagReadStats& stats) {
  const std::size_t n = stats.undecodableTotal();
  if (n == 0) return "";
  std::string per_topic;
  for (const auto& [topic, count] : stats.undecodable) {
    if (count > 0) per_topic += topic + ": " + std::to_string(count) + ", ";
  }
  return std::to_string(n) + " undecodable message" + (n == 1 ? "" : "s") + " skipped (" + per_topic +
         "first: " + stats.first_undecodable + ")";
}

bool BagReader::hasSensor(SensorMessage::Kind kind) const {
  for (const auto& [index, plan] : impl_->plans) {
    if (plan.sensor == kind) return true;
  }
  return false;
}

const RecordingReader& BagReader::recording() const { return *impl_->recording; }

const PointCloudLayout* BagReader::lidarLayout() const { return impl_->clouds ? impl_->clouds->layout() : nullptr; }

}  // namespace lion
