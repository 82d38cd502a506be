#pragma once
// Internal to lion_io: the typed decoding of a recorded message (lion/io/recording.h)
// whatever its serialization: ROS 1 through the ROS 1 message headers, CDR through
// lion/io/ros_msgs.h. Every decoder throws std::runtime_error (CdrError, PointCloudError)
// naming the problem; none reads outside the bytes.
#include <cstdint>
#include <string>
#include <vector>

#include "lion/core/types.h"
#include "lion/io/pointcloud2.h"
#include "lion/io/recording.h"
#include "lion/io/ros_msgs.h"

namespace lion::detail {

/// The message types LION decodes.
enum class MsgKind : std::uint8_t {
  kImu, kPointCloud2, kLivoxCustom, kOdometry, kTwistStamped, kTwistWithCovarianceStamped, kPoseStamped,
  kTfMessage, kOther
};
MsgKind msgKindOf(const std::string& type);
/// "" when the topic's serialization format is one LION decodes (ros1, cdr), else why not.
std::string encodingProblem(const RecordingTopic& topic);
bool isCdr(const RecordingTopic& topic);

/// The header stamp of a message whose first field is a std_msgs/Header (the caller knows
/// it is); false when the bytes are too short.
bool headerStamp(const RecordingTopic& topic, const std::vector<std::uint8_t>& data, double& stamp);

/// t = header stamp, or the record time when the stamp is zero.
ImuSample decodeImu(const RecordingTopic& topic, const std::vector<std::uint8_t>& data, std::int64_t record_ns);
WheelSample decodeWheel(const RecordingTopic& topic, MsgKind kind, const std::vector<std::uint8_t>& data,
                        std::int64_t record_ns, double speed_noise, double yaw_rate_noise);
/// A PointCloud2 or Livox CustomMsg as a RawPointCloud (stamp: header stamp, or the record
/// time when zero). `data` may be consumed.
RawPointCloud decodeCloud(const RecordingTopic& topic, MsgKind kind, std::vector<std::uint8_t>& data,
                          std::int64_t record_ns, RosHeader* header = nullptr);
TfMessageMsg decodeTf(const RecordingTopic& topic, const std::vector<std::uint8_t>& data);
/// frame_id of a stamped message's header ("" when it has none).
std::string headerFrame(const RecordingTopic& topic, MsgKind kind, const std::vector<std::uint8_t>& data);

}  // namespace lion::detail
