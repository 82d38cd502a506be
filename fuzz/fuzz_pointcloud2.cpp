// Fuzz target: the bytes of one serialized point cloud, decoded as the bag reader decodes a
// message (length walk, deserialization, layout detection, decoding; see
// detail::decodeCloud): as a ROS 1 sensor_msgs/PointCloud2, as a CDR (ROS 2) one and as a
// CDR Livox CustomMsg; each once with the default options and once deriving times from the
// azimuth. Property: a LidarScan or a PointCloudError / CdrError, nothing else.
#include <vector>

#include "fuzz_target.h"
#include "lion/io/ros_convert.h"
#include "message_decode.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  lion::fuzz::quietLogs();
  const auto topic = [](const char* type, const char* encoding) {
    lion::RecordingTopic t;
    t.name = "/cloud";
    t.type = type;
    t.encoding = encoding;
    return t;
  };
  const lion::RecordingTopic ros1 = topic("sensor_msgs/PointCloud2", "ros1");
  const lion::RecordingTopic cdr = topic("sensor_msgs/msg/PointCloud2", "cdr");
  const lion::RecordingTopic livox = topic("livox_ros_driver2/msg/CustomMsg", "cdr");
  const std::pair<const lion::RecordingTopic*, lion::detail::MsgKind> kinds[] = {
      {&ros1, lion::detail::MsgKind::kPointCloud2},
      {&cdr, lion::detail::MsgKind::kPointCloud2},
      {&livox, lion::detail::MsgKind::kLivoxCustom}};
  for (const auto& [t, kind] : kinds) {
    for (bool azimuth : {false, true}) {
      lion::PointCloudDecodeOptions options;
      options.derive_time_from_azimuth = azimuth;
      lion::CloudDecoder decoder(options);
      std::vector<std::uint8_t> bytes(data, data + size);
      try {
        const lion::RawPointCloud raw = lion::detail::decodeCloud(*t, kind, bytes, 100000000000LL);
        const lion::LidarScan scan = decoder.decode(raw, "fuzz");
        (void)scan;
      } catch (const lion::PointCloudError&) {
      } catch (const lion::CdrError&) {
      }
    }
  }
  return 0;
}
