// CdrReader on real bytes: std_msgs/msg/String messages rosbag2 recorded into MCAP
// (../shared/data/rosbag2_test_bags/mcap_talker, from ros2/rosbag2).
#include <gtest/gtest.h>

#include <filesystem>
#include <algorithm>
#include <cctype>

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
  const std::string hello = "Hello, world! ";  // rosbag2's test talker, then the count
  for (std::size_t i = 0; i < strings.size(); ++i) {
    const std::string& s = strings[i];
    ASSERT_EQ(s.rfind(hello, 0), 0u) << s;
    const std::string count = s.substr(hello.size());
    EXPECT_TRUE(!count.empty() && std::all_of(count.begin(), count.end(), [](char c) { return std::isdigit(c) != 0; }))
        << s;
  }
}

const std::string kCdrTest = std::string(LION_SHARED_DIR) + "/data/rosbag2_test_bags/mcap_cdr_test/cdr_test_0.mcap";

/// test_msgs/msg/BasicTypes in the order of its .msg, checked against Defaults.msg's values.
void expectDefaults(CdrReader& r) {
  EXPECT_TRUE(r.boolean());
  EXPECT_EQ(r.u8(), 50);    // byte
  EXPECT_EQ(r.u8(), 100);   // char
  EXPECT_EQ(r.f32(), 1.125f);
  EXPECT_EQ(r.f64(), 1.125);  // 8-aligned: after 4 bytes of padding in the first element
  EXPECT_EQ(r.i8(), -50);
  EXPECT_EQ(r.u8(), 200);
  EXPECT_EQ(r.i16(), -1000);
  EXPECT_EQ(r.u16(), 2000);
  EXPECT_EQ(r.i32(), -30000);
  EXPECT_EQ(r.u32(), 60000u);
  EXPECT_EQ(r.i64(), -40000000);
  EXPECT_EQ(r.u64(), 50000000u);
}

TEST(CdrReal, RosbagArraysDefaultsAreEightByteAligned) {
  if (!std::filesystem::exists(kCdrTest)) GTEST_SKIP() << "rosbag2 test bag not found: " << kCdrTest;
  McapReader reader(kCdrTest);
  McapMessage msg;
  std::size_t checked = 0;
  while (reader.next(msg)) {
    if (msg.channel->topic == "/test_topic") {  // test_msgs/msg/BasicTypes: int32_value = 123, the rest 0
      CdrReader r(msg.data);
      r.skip(3);      // bool, byte, char
      EXPECT_EQ(r.f32(), 0.0f);
      EXPECT_EQ(r.f64(), 0.0);
      r.skip(2);      // int8, uint8
      EXPECT_EQ(r.i16(), 0);
      EXPECT_EQ(r.u16(), 0);
      EXPECT_EQ(r.i32(), 123);
      EXPECT_EQ(r.u32(), 0u);
      EXPECT_EQ(r.i64(), 0);
      EXPECT_EQ(r.u64(), 0u);
      EXPECT_EQ(r.remaining(), 0u);
      ++checked;
    }
    if (msg.channel->topic != "/array_topic") continue;
    // test_msgs/msg/Arrays: its defaults_values (Defaults[3]) start at offset 355 from the
    // header (bool at an odd offset: the first element's float64 needs 4 bytes of padding
    // to reach a multiple of 8, the next two none). Read the three in a row.
    CdrReader r(msg.data);
    r.skip(355);
    ASSERT_EQ(msg.data[4 + 355], 1);
    ASSERT_EQ(msg.data[4 + 356], 50);
    for (int i = 0; i < 3; ++i) {
      SCOPED_TRACE(i);
      expectDefaults(r);
    }
    EXPECT_EQ(r.position(), 504u);
    ++checked;
  }
  EXPECT_EQ(checked, 7u);
}

}  // namespace
}  // namespace lion
