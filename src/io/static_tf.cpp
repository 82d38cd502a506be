// The extrinsic a recording states in its frames and /tf_static (see lion/io/static_tf.h).
#include "lion/io/static_tf.h"

#include <cmath>
#include <cstdio>
#include <deque>
#include <map>

#include "lion/config/lion_config.h"
#include "lion/core/so3.h"
#include "lion/io/bag_reader.h"
#include "lion/io/recording.h"
#include "message_decode.h"

namespace lion {
namespace {

using detail::MsgKind;

std::size_t topicIndex(const RecordingReader& rec, const std::string& name) {
  const auto& topics = rec.topics();
  for (std::size_t i = 0; i < topics.size(); ++i) {
    if (topics[i].name == name) return i;
  }
  return topics.size();
}

/// frame_id of the first decodable message on `topic` ("" when none; `present` false when
/// the recording has no such topic).
std::string firstFrame(const std::string& path, const std::string& topic, bool& present) {
  auto rec = openRecording(path);
  const std::size_t i = topicIndex(*rec, topic);
  present = i < rec->topics().size();
  if (!present) return "";
  rec->selectTopics({i});
  RecordedMessage m;
  const MsgKind kind = detail::msgKindOf(rec->topics()[i].type);
  while (rec->next(m)) {
    const std::string f = detail::headerFrame(rec->topics()[i], kind, m.data);
    if (!f.empty()) return f;
  }
  return "";
}

struct Edge {
  std::string to;
  Pose T_from_to;
};

std::string stripSlash(const std::string& f) { return !f.empty() && f[0] == '/' ? f.substr(1) : f; }

}  // namespace

StaticExtrinsic readStaticExtrinsic(const std::string& path, const std::string& imu_topic,
                                    const std::string& lidar_topic, const std::string& tf_topic) {
  StaticExtrinsic out;
  std::map<std::string, std::vector<Edge>> graph;
  {
    auto rec = openRecording(path);
    const std::size_t i = topicIndex(*rec, tf_topic);
    if (i < rec->topics().size() && detail::msgKindOf(rec->topics()[i].type) == MsgKind::kTfMessage &&
        detail::encodingProblem(rec->topics()[i]).empty()) {
      rec->selectTopics({i});
      RecordedMessage m;
      while (rec->next(m)) {
        TfMessageMsg tf;
        try {
          tf = detail::decodeTf(rec->topics()[i], m.data);
        } catch (const std::exception&) {
          continue;  // an undecodable TF message adds nothing
        }
        for (const TransformStampedMsg& t : tf.transforms) {
          const Pose T = makePose(t.rotation.normalized(), t.translation);
          const std::string parent = stripSlash(t.header.frame_id), child = stripSlash(t.child_frame_id);
          graph[parent].push_back({child, T});
          graph[child].push_back({parent, T.inverse()});
          ++out.transforms;
        }
      }
    }
  }
  bool imu_present = false, lidar_present = false;
  out.imu_frame = stripSlash(firstFrame(path, imu_topic, imu_present));
  out.lidar_frame = stripSlash(firstFrame(path, lidar_topic, lidar_present));
  if (!imu_present || !lidar_present) {
    out.why_not = "no " + (imu_present ? "lidar topic " + lidar_topic : "IMU topic " + imu_topic) + " in the recording";
    return out;
  }
  if (out.imu_frame.empty() || out.lidar_frame.empty()) {
    out.why_not = "no frame_id on the " + (out.imu_frame.empty() ? "IMU topic " + imu_topic : "lidar topic " + lidar_topic);
    return out;
  }
  if (out.imu_frame == out.lidar_frame) {
    out.found = true;
    out.chain = out.imu_frame + " (the IMU and the lidar share one frame)";
    return out;
  }
  // Breadth-first over the static tree from the IMU frame: T_imu_frame.
  std::map<std::string, std::pair<Pose, std::string>> reached;  // frame -> (T_imu_frame, previous frame)
  reached[out.imu_frame] = {Pose::Identity(), ""};
  std::deque<std::string> queue{out.imu_frame};
  while (!queue.empty()) {
    const std::string f = queue.front();
    queue.pop_front();
    for (const Edge& e : graph[f]) {
      if (reached.count(e.to)) continue;
      reached[e.to] = {reached[f].first * e.T_from_to, f};
      queue.push_back(e.to);
    }
  }
  const auto it = reached.find(out.lidar_frame);
  if (it == reached.end()) {
    out.why_not = out.transforms == 0 ? "no static transform on " + tf_topic
                                      : tf_topic + " does not link " + out.imu_frame + " and " + out.lidar_frame;
    return out;
  }
  out.found = true;
  out.T_B_L = it->second.first;
  std::string chain = out.lidar_frame;
  for (std::string f = it->second.second; !f.empty(); f = reached[f].second) chain = f + " -> " + chain;
  out.chain = chain;
  return out;
}

std::string describeExtrinsic(const Pose& T) {
  const Vec3 t = T.translation();
  char buf[160];
  const Vec3 phi = logQuat(Quat(T.linear())) * (180.0 / M_PI);
  std::snprintf(buf, sizeof buf, "t [%.4f %.4f %.4f] m, rotation vector [%.3f %.3f %.3f] deg", t.x(), t.y(), t.z(),
                phi.x(), phi.y(), phi.z());
  return buf;
}

ExtrinsicChoice chooseExtrinsic(const LionConfig& config, bool config_sets_T_B_L, const StaticExtrinsic& tf) {
  ExtrinsicChoice c;
  const Pose configured = config.extrinsics.T_B_L.toPose();
  const std::string tf_name = "/tf_static (" + tf.chain + ")";
  if (tf.found && config.extrinsics.from_tf && !config_sets_T_B_L) {
    c.T_B_L = tf.T_B_L;
    c.source = tf_name;
    return c;
  }
  c.T_B_L = configured;
  c.source = config_sets_T_B_L ? "config file" : "default (identity)";
  if (tf.found) {
    const double dt = (tf.T_B_L.translation() - configured.translation()).norm();
    const double dr = logQuat(Quat(tf.T_B_L.linear().transpose() * configured.linear())).norm() * 180.0 / M_PI;
    if (dt > 0.01 || dr > 0.5) {
      char buf[256];
      std::snprintf(buf, sizeof buf, "the extrinsic in use (%s) differs from the recording's %s by %.3f m and %.2f deg",
                    c.source.c_str(), tf_name.c_str(), dt, dr);
      c.warning = std::string(buf) + "; recording's: " + describeExtrinsic(tf.T_B_L) +
                  (config.extrinsics.from_tf ? "" : " (extrinsics.from_tf is off)");
    }
  }
  return c;
}

}  // namespace lion
