#include "config_from_bag.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include "lion/config/yaml_io.h"
#include "lion/io/bag_reader.h"
#include "lion/io/recording.h"
#include "lion/io/static_tf.h"

namespace lion::cli {
namespace {

std::string fmt(const char* f, double a) {
  char buf[96];
  std::snprintf(buf, sizeof(buf), f, a);
  return buf;
}

/// The topics of one sensor kind, most messages first (then by name).
std::vector<const BagTopicSummary*> candidates(const BagSummary& s, bool (*is_kind)(const BagTopicSummary&)) {
  std::vector<const BagTopicSummary*> out;
  for (const BagTopicSummary& t : s.topics) {
    if (t.decodable && is_kind(t)) out.push_back(&t);
  }
  std::stable_sort(out.begin(), out.end(), [](const BagTopicSummary* a, const BagTopicSummary* b) {
    return a->count != b->count ? a->count > b->count : a->topic < b->topic;
  });
  return out;
}

bool isImu(const BagTopicSummary& t) { return canonicalTypeName(t.type) == "sensor_msgs/Imu"; }
bool isLidar(const BagTopicSummary& t) { return t.is_cloud; }
bool isWheel(const BagTopicSummary& t) {
  const std::string type = canonicalTypeName(t.type);
  return type == "nav_msgs/Odometry" || type == "geometry_msgs/TwistStamped" ||
         type == "geometry_msgs/TwistWithCovarianceStamped";
}

std::string describeTopic(const BagTopicSummary& t) {
  return t.topic + " (" + t.type + ", " + std::to_string(t.count) + " messages)";
}

/// The YAML text being written: comment lines above a key, keys left out (written as
/// comments instead).
struct Annotations {
  std::map<std::string, std::vector<std::string>> above;  ///< dotted key -> comment lines above it
  std::set<std::string> omitted;                          ///< dotted keys written only as comments
};

/// Writes the fields of a section as YAML lines "key: value  # description [unit]".
class CommentedWriter {
 public:
  CommentedWriter(std::ostringstream& out, const Annotations& notes, std::string prefix, int indent)
      : out_(out), notes_(notes), prefix_(std::move(prefix)), indent_(indent) {}

  template <class T>
  void operator()(const char* key, T& value, const cfg::Constraint& = {}, const char* doc = "") {
    const std::string path = prefix_.empty() ? key : prefix_ + "." + key;
    const std::string pad(static_cast<std::size_t>(indent_), ' ');
    if (auto it = notes_.above.find(path); it != notes_.above.end()) {
      for (const std::string& line : it->second) out_ << pad << "# " << line << "\n";
    }
    const bool omit = notes_.omitted.count(path) > 0;
    const std::string lead = pad + (omit ? "# " : "");
    if constexpr (cfg::kIsSection<T>) {
      out_ << lead << key << ":" << comment(doc) << "\n";
      if (omit) {
        std::ostringstream sub;
        CommentedWriter w(sub, notes_, path, 2);
        value.visit(w);
        std::istringstream lines(sub.str());
        for (std::string line; std::getline(lines, line);) out_ << lead << line << "\n";
      } else {
        CommentedWriter w(out_, notes_, path, indent_ + 2);
        value.visit(w);
      }
    } else {
      YAML::Emitter e;
      e.SetDoublePrecision(10);  // as the dump writes a double, also inside a list
      cfg::emitValue(e, value);
      out_ << lead << key << ": " << e.c_str() << comment(doc) << "\n";
    }
  }

 private:
  static std::string comment(const char* doc) { return doc && *doc ? std::string("  # ") + doc : std::string(); }
  std::ostringstream& out_;
  const Annotations& notes_;
  std::string prefix_;
  int indent_;
};

/// Forwards the sensor sections of LionConfig (imu, lidar, wheel, extrinsics) to a writer.
struct SensorSections {
  CommentedWriter& writer;
  template <class T>
  void operator()(const char* key, T& value, const cfg::Constraint& c = {}, const char* doc = "") {
    const std::string k = key;
    if (k == "imu" || k == "lidar" || k == "wheel" || k == "extrinsics") writer(key, value, c, doc);
  }
};

/// One sensor: the topic written, and the comment and notes about the choice.
void chooseTopic(const std::vector<const BagTopicSummary*>& found, const char* sensor, const char* kinds,
                 const std::string& key, std::string& topic, Annotations& a, std::vector<ConfigNote>& notes) {
  std::vector<std::string>& above = a.above[key];
  if (found.empty()) {
    above.push_back(std::string("no ") + sensor + " topic (" + kinds + ") in the recording: left at the default");
    notes.push_back({true, std::string("no ") + sensor + " topic (" + kinds + ") in the recording: " + key +
                           " left at '" + topic + "'"});
    return;
  }
  topic = found.front()->topic;
  above.push_back("from the recording: " + describeTopic(*found.front()));
  if (found.size() > 1) {
    std::string others;
    for (std::size_t i = 1; i < found.size(); ++i) others += (i > 1 ? ", " : "") + describeTopic(*found[i]);
    above.push_back(std::to_string(found.size()) + " " + sensor + " topics: the one with the most messages is " +
                    "written; the others: " + others);
    notes.push_back({true, std::to_string(found.size()) + " " + sensor + " topics: " + key + ": " + topic +
                               " (most messages) written; the others: " + others});
  }
}

/// The rate of a topic from its header stamps (else its record times), within [lo, hi].
void setRate(const BagTopicSummary* t, double lo, double hi, const std::string& key, double& rate, Annotations& a) {
  if (!t) return;
  const bool stamps = t->rate_stamp > 0.0;
  const double r = stamps ? t->rate_stamp : t->rate_record;
  if (r <= 0.0) {
    a.above[key].push_back("too few messages on " + t->topic + " to measure a rate: left at the default");
    return;
  }
  rate = std::min(hi, std::max(lo, std::round(r * 1000.0) / 1000.0));  // to 0.001 Hz
  a.above[key].push_back("from the recording: " + fmt("%.3f Hz", r) + ", 1 / median " +
                         (stamps ? "header-stamp" : "record-time") + " period of " + t->topic);
}

/// lidar.time_field (and the layout comments) from the first cloud's detected layout.
void setLidarLayout(const BagTopicSummary* t, LidarConfig& lidar, Annotations& a) {
  if (!t) return;
  std::vector<std::string>& above = a.above["lidar.time_field"];
  if (!t->cloud_error.empty()) {
    above.push_back("the first cloud of " + t->topic + " cannot be decoded (" + t->cloud_error +
                    "): left at the default");
    return;
  }
  const PointCloudLayout& l = t->layout;
  above.push_back("detected in the first cloud (" + std::to_string(t->first_cloud_points) + " points): " +
                  l.describe());
  if (l.time_source == PointTimeSource::kMeasured) {
    above.push_back("time field '" + l.time_field + "', unit: " + toString(l.time_unit));
    bool known = false;
    for (std::size_t i = 0; i < enumNames(LidarTimeField{}).size(); ++i) {
      if (l.time_field == enumNames(LidarTimeField{})[i]) {
        lidar.time_field = static_cast<LidarTimeField>(i);
        known = true;
      }
    }
    if (!known) above.push_back("not one of the names this key takes: auto finds it");
  } else {
    lidar.time_field = LidarTimeField::kNone;
    above.push_back("the cloud has no per-point time field (none): the points are used at the stamp");
    a.above["lidar.derive_time_from_azimuth"].push_back(
        "no per-point time in the cloud: true derives it from the azimuth of a spinning sweep; keep false if the "
        "driver or dataset already motion-compensated the clouds");
  }
}

/// extrinsics.T_B_L from /tf_static, or a comment that it must be set.
void setExtrinsic(const std::string& path, LionConfig& config, Annotations& a, std::vector<ConfigNote>& notes) {
  StaticExtrinsic tf;
  try {
    tf = readStaticExtrinsic(path, config.imu.topic, config.lidar.topic);
  } catch (const BagError& e) {
    tf.why_not = e.what();
  }
  std::vector<std::string>& above = a.above["extrinsics.T_B_L"];
  if (tf.found) {
    config.extrinsics.T_B_L = PoseConfig::fromPose(tf.T_B_L);
    above.push_back("from /tf_static: IMU frame '" + tf.imu_frame + "', lidar frame '" + tf.lidar_frame +
                    "', chain " + tf.chain + ": " + describeExtrinsic(tf.T_B_L));
    notes.push_back({false, "extrinsics.T_B_L from /tf_static (" + tf.chain + "): " + describeExtrinsic(tf.T_B_L)});
    return;
  }
  a.omitted.insert("extrinsics.T_B_L");
  above.push_back("NOT in the recording (" + tf.why_not + "): T_B_L MUST be set before a run (the pose of the lidar "
                  "in the IMU frame: it maps lidar points into B); a run without it assumes the identity. Template:");
  notes.push_back({true, "no extrinsic in the recording (" + tf.why_not +
                             "): extrinsics.T_B_L must be set in the written config (commented out)"});
}

std::string header(const std::string& path, const BagSummary& s) {
  std::ostringstream h;
  h << "# LION config written by `lion config --from-bag` from the recording\n"
    << "#   " << path << " (" << s.format << ", " << fmt("%.1f", s.duration) << " s, " << s.messages
    << " messages).\n"
    << "# The sensor sections only: every other key keeps its default (`lion config --dump` lists\n"
    << "# them all, docs/configuration.md describes them). The IMU noise below is LION's default:\n"
    << "# set it from the IMU's datasheet or an Allan variance. Use with: lion run BAG --config FILE\n";
  return h.str();
}

}  // namespace

ConfigFromBag configFromBag(const std::string& path, const LionConfig& base) {
  const BagSummary s = summarizeBag(path, bagReaderOptionsFromConfig(base).cloud);
  ConfigFromBag out;
  LionConfig c = base;
  Annotations a;
  const auto imus = candidates(s, isImu), lidars = candidates(s, isLidar), wheels = candidates(s, isWheel);
  chooseTopic(imus, "IMU", "sensor_msgs/Imu", "imu.topic", c.imu.topic, a, out.notes);
  chooseTopic(lidars, "lidar", "sensor_msgs/PointCloud2 or Livox CustomMsg", "lidar.topic", c.lidar.topic, a,
              out.notes);
  chooseTopic(wheels, "wheel odometry", "nav_msgs/Odometry, TwistStamped or TwistWithCovarianceStamped",
              "wheel.topic", c.wheel.topic, a, out.notes);
  const BagTopicSummary* imu = imus.empty() ? nullptr : imus.front();
  const BagTopicSummary* lidar = lidars.empty() ? nullptr : lidars.front();
  setRate(imu, 1.0, 10000.0, "imu.rate", c.imu.rate, a);
  setRate(lidar, 0.1, 1000.0, "lidar.rate", c.lidar.rate, a);
  setLidarLayout(lidar, c.lidar, a);
  if (!wheels.empty()) {
    a.above["wheel.T_B_wheel"].push_back("not read from the recording: the pose of the wheel (base) frame in the "
                                         "IMU frame B; set it when the two differ");
  }
  setExtrinsic(path, c, a, out.notes);

  std::ostringstream y;
  y << header(path, s);
  CommentedWriter writer(y, a, "", 0);
  SensorSections sensors{writer};
  c.visit(sensors);
  out.yaml = y.str();
  try {
    out.config = loadConfigString(out.yaml);
  } catch (const ConfigError& e) {
    throw std::logic_error(std::string("lion config --from-bag wrote a config that does not load: ") + e.what());
  }
  return out;
}

}  // namespace lion::cli
