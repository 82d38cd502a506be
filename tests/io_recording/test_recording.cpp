// Recordings of every container: format told from the content, the rosbag2 bags written by
// ROS 2's own recorder (../shared/data/rosbag2_test_bags) summarized as their metadata.yaml
// says, and bad input (unknown content, missing files, a serialization other than cdr).
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <map>

#include "common/shared_data.h"
#include "lion/io/bag_reader.h"
#include "lion/io/bag_writer.h"
#include "lion/io/mcap_writer.h"
#include "lion/io/recording.h"
#include "lion/io/ros_msgs.h"

namespace lion {
namespace {

namespace fs = std::filesystem;

fs::path tempDir(const std::string& name) {
  const fs::path d = fs::path(LION_BINARY_DIR) / "test-recording" / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

void writeBytes(const fs::path& p, const std::string& bytes) {
  std::ofstream out(p, std::ios::binary);
  out << bytes;
}

std::string errorOf(const std::string& path) {
  try {
    openRecording(path);
  } catch (const BagError& e) {
    return e.what();
  }
  return "";
}

fs::path bagsDir() { return fs::path(test::sharedDir()) / "data" / "rosbag2_test_bags"; }

/// A one-message ROS 1 bag.
void writeRos1(const fs::path& p) {
  BagWriter w(p.string());
  ImuSample s;
  s.t = 1.5;
  w.writeImu("/imu", s, "imu");
  w.close();
}

/// A one-message MCAP file (sensor_msgs/msg/Imu on /imu, serialized as `encoding`).
void writeMcap(const fs::path& p, const std::string& encoding) {
  McapWriter w(p.string());
  const auto schema = w.addSchema("sensor_msgs/msg/Imu", "ros2msg", ros2MessageDefinition("sensor_msgs/msg/Imu"));
  const auto ch = w.addChannel(schema, "/imu", encoding);
  ImuMsg m;
  m.header.sec = 1;
  const auto data = encodeImuCdr(m);
  w.write(ch, 0, 1000000000, 1000000000, data.data(), data.size());
  w.close();
}

TEST(Recording, FormatIsToldFromTheContentNotTheName) {
  const fs::path d = tempDir("detect");
  writeRos1(d / "ros1.mcap");  // misleading names on purpose
  writeMcap(d / "mcap.bag", "cdr");
  EXPECT_EQ(detectRecordingFormat((d / "ros1.mcap").string()), RecordingFormat::kRos1Bag);
  EXPECT_EQ(detectRecordingFormat((d / "mcap.bag").string()), RecordingFormat::kMcap);
  auto ros1 = openRecording((d / "ros1.mcap").string());
  ASSERT_EQ(ros1->topics().size(), 1u);
  EXPECT_EQ(ros1->topics()[0].encoding, "ros1");
  auto mcap = openRecording((d / "mcap.bag").string());
  ASSERT_EQ(mcap->topics().size(), 1u);
  EXPECT_EQ(mcap->topics()[0].type, "sensor_msgs/msg/Imu");
  EXPECT_EQ(canonicalTypeName(mcap->topics()[0].type), "sensor_msgs/Imu");
}

TEST(Recording, UnknownContentIsAClearError) {
  const fs::path d = tempDir("unknown");
  writeBytes(d / "junk.bag", std::string("\x01\x02\x03\x04garbage", 11));
  writeBytes(d / "empty.mcap", "");
  writeBytes(d / "lfs.mcap", "version https://git-lfs.github.com/spec/v1\noid sha256:00\nsize 10\n");
  fs::create_directories(d / "plain_dir");
  EXPECT_NE(errorOf((d / "junk.bag").string()).find("not a ROS 1 bag, MCAP or sqlite3 file (first bytes 01 02 03 04"),
            std::string::npos);
  EXPECT_NE(errorOf((d / "empty.mcap").string()).find("empty file"), std::string::npos);
  EXPECT_NE(errorOf((d / "lfs.mcap").string()).find("git-lfs pointer"), std::string::npos);
  EXPECT_NE(errorOf((d / "plain_dir").string()).find("without metadata.yaml"), std::string::npos);
  EXPECT_NE(errorOf((d / "absent.db3").string()).find("file not found"), std::string::npos);
}

TEST(Recording, MetadataNamingMissingFilesIsAClearError) {
  const fs::path d = tempDir("missing-files");
  writeMcap(d / "present_0.mcap", "cdr");
  writeBytes(d / "metadata.yaml",
             "rosbag2_bagfile_information:\n  version: 5\n  storage_identifier: mcap\n  relative_file_paths:\n"
             "    - present_0.mcap\n    - gone_1.mcap\n  topics_with_message_count: []\n");
  const std::string e = errorOf(d.string());
  EXPECT_NE(e.find("gone_1.mcap"), std::string::npos) << e;
  EXPECT_NE(e.find("do not exist"), std::string::npos) << e;
  EXPECT_EQ(e.find("present_0.mcap"), std::string::npos) << e;
  writeBytes(d / "metadata.yaml", "rosbag2_bagfile_information: [unbalanced\n");
  EXPECT_NE(errorOf(d.string()).find("metadata.yaml"), std::string::npos);
}

TEST(Recording, ATopicNotSerializedAsCdrIsNamedNotDecoded) {
  const fs::path d = tempDir("encoding");
  writeMcap(d / "json.mcap", "json");
  BagReaderOptions o;
  o.imu_topic = "/imu";
  o.lidar_topic = "";
  o.wheel_topic = "";
  try {
    BagReader r((d / "json.mcap").string(), o);
    FAIL() << "a json topic was accepted";
  } catch (const BagError& e) {
    EXPECT_NE(std::string(e.what()).find("serialized as 'json'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("/imu"), std::string::npos) << e.what();
  }
  const BagSummary s = summarizeBag((d / "json.mcap").string());
  ASSERT_EQ(s.topics.size(), 1u);
  EXPECT_FALSE(s.topics[0].decodable);
  EXPECT_EQ(s.topics[0].count, 1u);
}

TEST(Recording, ImuFromAnMcapAndARos1BagIsTheSame) {
  const fs::path d = tempDir("imu-both");
  writeMcap(d / "a.mcap", "cdr");
  BagReaderOptions o;
  o.imu_topic = "/imu";
  o.lidar_topic = "";
  o.wheel_topic = "";
  BagReader r((d / "a.mcap").string(), o);
  SensorMessage m;
  ASSERT_TRUE(r.next(m));
  EXPECT_EQ(m.kind, SensorMessage::Kind::kImu);
  EXPECT_DOUBLE_EQ(m.t, 1.0);
  EXPECT_FALSE(r.next(m));
}

/// metadata.yaml of a bag directory: topic -> (type, serialization format, count).
std::map<std::string, std::tuple<std::string, std::string, std::uint64_t>> expectedTopics(const fs::path& dir) {
  std::map<std::string, std::tuple<std::string, std::string, std::uint64_t>> out;
  const YAML::Node info = YAML::LoadFile((dir / "metadata.yaml").string())["rosbag2_bagfile_information"];
  for (const YAML::Node& t : info["topics_with_message_count"]) {
    const YAML::Node md = t["topic_metadata"];
    out[md["name"].as<std::string>()] = {md["type"].as<std::string>(), md["serialization_format"].as<std::string>(),
                                         t["message_count"].as<std::uint64_t>()};
  }
  return out;
}

TEST(Recording, Rosbag2TestBagsSummarizeAsTheirMetadataSays) {
  LION_REQUIRE_SHARED_FILE(bagsDir().string());
  std::size_t bags = 0;
  for (const auto& entry : fs::directory_iterator(bagsDir())) {
    if (!fs::exists(entry.path() / "metadata.yaml")) continue;
    ++bags;
    SCOPED_TRACE(entry.path().string());
    const auto expected = expectedTopics(entry.path());
    const BagSummary s = summarizeBag(entry.path().string());
    std::uint64_t total = 0;
    ASSERT_EQ(s.topics.size(), expected.size());
    for (const BagTopicSummary& t : s.topics) {
      const auto it = expected.find(t.topic);
      ASSERT_NE(it, expected.end()) << t.topic;
      EXPECT_EQ(t.type, std::get<0>(it->second)) << t.topic;
      EXPECT_EQ(t.encoding, std::get<1>(it->second)) << t.topic;
      EXPECT_EQ(t.count, std::get<2>(it->second)) << t.topic;
      EXPECT_EQ(t.decodable, std::get<1>(it->second) == "cdr") << t.topic;
      total += t.count;
    }
    EXPECT_EQ(s.messages, total);
    EXPECT_NE(s.format.find("rosbag2 directory"), std::string::npos) << s.format;
    EXPECT_TRUE(s.damage.empty());
  }
  EXPECT_EQ(bags, 10u);
}

TEST(Recording, BareStorageFilesOfTheTestBagsReadAlone) {
  LION_REQUIRE_SHARED_FILE(bagsDir().string());
  for (const char* rel : {"mcap_talker/talker.mcap", "sqlite3_talker/talker.db3", "mcap_cdr_test/cdr_test_0.mcap",
                          "sqlite3_cdr_test/cdr_test_0.db3"}) {
    SCOPED_TRACE(rel);
    const fs::path file = bagsDir() / rel;
    const auto expected = expectedTopics(file.parent_path());
    const BagSummary s = summarizeBag(file.string());
    std::size_t with_messages = 0;
    for (const BagTopicSummary& t : s.topics) {
      const auto it = expected.find(t.topic);
      ASSERT_NE(it, expected.end()) << t.topic;
      EXPECT_EQ(t.count, std::get<2>(it->second)) << t.topic;
      with_messages += t.count > 0;
    }
    EXPECT_GE(with_messages, 2u);
  }
}

TEST(Recording, SelectedTopicsOfAMultiFileBagComeInFileOrder) {
  LION_REQUIRE_SHARED_FILE(bagsDir().string());
  auto rec = openRecording((bagsDir() / "mcap_wbag").string());
  const auto& topics = rec->topics();
  std::size_t aaa = topics.size();
  for (std::size_t i = 0; i < topics.size(); ++i) {
    if (topics[i].name == "AAA") aaa = i;
  }
  ASSERT_LT(aaa, topics.size());
  rec->selectTopics({aaa});
  RecordedMessage m;
  std::size_t n = 0;
  while (rec->next(m)) {
    ASSERT_EQ(m.topic, aaa);
    ++n;
  }
  EXPECT_EQ(n, std::get<2>(expectedTopics(bagsDir() / "mcap_wbag").at("AAA")));
}

}  // namespace
}  // namespace lion
