// CdrReader on real bytes: std_msgs/msg/String messages rosbag2 recorded into MCAP
// (../shared/data/rosbag2_test_bags/mcap_talker, from ros2/rosbag2).
#include <gtest/gtest.h>

#include <filesystem>
#include <regex>

#include "lion/io/cdr.h"
#include "lion/io/mcap_reader.h"

namespace lion {
namespace {

const std::string kTalker = std::string(LION_SHARED_DIR) + "/data/rosbag2_test_bags/mcap_talker/talker.mcap";

TEST(CdrReal, TalkerStringsDecode) {
  if (!std::filesystem::exists(kTalker)) GTEST_SKIP() << "rosbag2 test bag not found: " << kTalker;
  McapReader reader(kTalker);
  McapMessage msg;
  std::vector<std::string> strings;
  while (reader.next(msg)) {
    if (msg.channel->topic != "/topic") continue;
    ASSERT_NE(msg.schema, nullptr);
    EXPECT_EQ(msg.schema->name, "std_msgs/msg/String");
    EXPECT_EQ(msg.channel->message_encoding, "cdr");
    CdrReader r(msg.data);
    EXPECT_FALSE(r.bigEndian());
    strings.push_back(r.string());
    EXPECT_LT(r.remaining(), 4u);  // at most the padding to a multiple of 4
  }
  ASSERT_EQ(strings.size(), 10u);
  const std::regex hello("Hello, world! [0-9]+");  // rosbag2's test talker
  for (const std::string& s : strings) EXPECT_TRUE(std::regex_match(s, hello)) << s;
}

}  // namespace
}  // namespace lion
