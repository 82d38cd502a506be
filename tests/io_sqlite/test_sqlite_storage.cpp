// Sqlite3BagReader on rosbag2's own test bags (../shared/data/rosbag2_test_bags): the
// topics, types, formats and counts of each .db3 equal the metadata.yaml beside it.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cstring>
#include <filesystem>
#include <map>

#include "lion/io/rosbag2_sqlite.h"
#include "sqlite_test_util.h"

namespace lion {
namespace {

namespace fs = std::filesystem;
using test::readAll;

const fs::path kBags = fs::path(LION_SHARED_DIR) / "data" / "rosbag2_test_bags";

#define SKIP_WITHOUT_BAGS()                                                                          \
  if (!fs::is_directory(kBags)) GTEST_SKIP() << "rosbag2 test bags absent: " << kBags.string() \
                                             << " (LION_SHARED_DIR)"

struct ExpectedTopic {
  std::string type, format;
  std::uint64_t count = 0;
};

/// The sqlite3 bag directories: those whose metadata.yaml names storage sqlite3.
std::vector<fs::path> sqliteBagDirs() {
  std::vector<fs::path> dirs;
  for (const auto& entry : fs::directory_iterator(kBags)) {
    const fs::path meta = entry.path() / "metadata.yaml";
    if (!fs::exists(meta)) continue;
    const YAML::Node info = YAML::LoadFile(meta.string())["rosbag2_bagfile_information"];
    if (info["storage_identifier"].as<std::string>() == "sqlite3") dirs.push_back(entry.path());
  }
  std::sort(dirs.begin(), dirs.end());
  return dirs;
}

std::set<std::string> dirListing(const fs::path& dir) {
  std::set<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.insert(e.path().filename().string());
  return names;
}

TEST(Sqlite3BagReaderShared, EveryDb3MatchesItsMetadataYaml) {
  SKIP_WITHOUT_BAGS();
  const auto dirs = sqliteBagDirs();
  ASSERT_GE(dirs.size(), 4u) << "expected the sqlite3 bags of rosbag2's test data in " << kBags;
  for (const auto& dir : dirs) {
    SCOPED_TRACE(dir.string());
    const YAML::Node info = YAML::LoadFile((dir / "metadata.yaml").string())["rosbag2_bagfile_information"];
    std::map<std::string, ExpectedTopic> expected;
    for (const auto& t : info["topics_with_message_count"]) {
      const YAML::Node m = t["topic_metadata"];
      expected[m["name"].as<std::string>()] = {m["type"].as<std::string>(), m["serialization_format"].as<std::string>(),
                                               t["message_count"].as<std::uint64_t>()};
    }
    const auto before = dirListing(dir);
    std::map<std::string, ExpectedTopic> found;  // summed over the files listed
    std::uint64_t total = 0;
    for (const auto& rel : info["relative_file_paths"]) {
      const std::string file = (dir / rel.as<std::string>()).string();
      Sqlite3BagReader reader(file);
      EXPECT_EQ(reader.format(), RecordingFormat::kSqlite3);
      EXPECT_NE(reader.describe().find("sqlite3"), std::string::npos) << reader.describe();
      // The shared bags sit in read-only directories: opened without locks or -shm writes.
      EXPECT_TRUE(reader.openedImmutable()) << reader.describe();
      for (const auto& t : reader.topics()) {
        EXPECT_TRUE(t.count_known);
        auto& f = found[t.name];
        if (!f.type.empty()) {
          EXPECT_EQ(f.type, t.type) << "topic " << t.name << " changes type across files";
        }
        f.type = t.type;
        f.format = t.encoding;
        f.count += t.message_count;
      }
      const auto msgs = readAll(reader);
      std::vector<std::uint64_t> per_topic(reader.topics().size(), 0);
      for (std::size_t i = 0; i < msgs.size(); ++i) {
        ASSERT_LT(msgs[i].topic, reader.topics().size());
        ++per_topic[msgs[i].topic];
        if (i > 0) {
          ASSERT_LE(msgs[i - 1].log_time_ns, msgs[i].log_time_ns) << file << " message " << i;
        }
      }
      for (std::size_t k = 0; k < per_topic.size(); ++k) {
        EXPECT_EQ(per_topic[k], reader.topics()[k].message_count) << file << " " << reader.topics()[k].name;
      }
      total += msgs.size();
      EXPECT_TRUE(reader.warnings().empty());
    }
    ASSERT_EQ(found.size(), expected.size());
    for (const auto& [name, e] : expected) {
      ASSERT_TRUE(found.count(name)) << "topic " << name << " of metadata.yaml not in the .db3";
      EXPECT_EQ(found[name].type, e.type) << name;
      EXPECT_EQ(found[name].format, e.format) << name;
      EXPECT_EQ(found[name].count, e.count) << name;
    }
    EXPECT_EQ(total, info["message_count"].as<std::uint64_t>());
    EXPECT_EQ(dirListing(dir), before) << "reading created or removed files in the shared directory";
  }
}

TEST(Sqlite3BagReaderShared, EmptyBagWithWalAndShmFilesReadsZeroMessages) {
  SKIP_WITHOUT_BAGS();
  const fs::path file = kBags / "empty_bag" / "empty_bag_0.db3";
  if (!fs::exists(file)) GTEST_SKIP() << file << " absent";
  Sqlite3BagReader reader(file.string());
  EXPECT_TRUE(reader.openedImmutable());
  EXPECT_NE(reader.describe().find("immutable=1"), std::string::npos) << reader.describe();
  ASSERT_EQ(reader.topics().size(), 2u);
  for (const auto& t : reader.topics()) EXPECT_EQ(t.message_count, 0u);
  EXPECT_EQ(reader.schemaVersion(), 0);  // an early bag: no schema table
  EXPECT_NE(reader.offeredQosProfiles(0).find("history"), std::string::npos);
  RecordedMessage m;
  EXPECT_FALSE(reader.next(m));
  EXPECT_FALSE(reader.next(m));
}

TEST(Sqlite3BagReaderShared, TalkerTopicDecodesAsStdMsgsStringCdr) {
  SKIP_WITHOUT_BAGS();
  const fs::path file = kBags / "sqlite3_talker" / "talker.db3";
  if (!fs::exists(file)) GTEST_SKIP() << file << " absent";
  Sqlite3BagReader reader(file.string());
  EXPECT_EQ(reader.schemaVersion(), 4);
  EXPECT_EQ(reader.rosDistro(), "rolling");
  std::size_t topic = reader.topics().size();
  for (std::size_t i = 0; i < reader.topics().size(); ++i) {
    if (reader.topics()[i].name == "/topic") topic = i;
  }
  ASSERT_LT(topic, reader.topics().size());
  const RecordingTopic& t = reader.topics()[topic];
  EXPECT_EQ(t.type, "std_msgs/msg/String");
  EXPECT_EQ(t.encoding, "cdr");
  EXPECT_EQ(t.definition, "string data");
  EXPECT_EQ(t.definition_encoding, "ros2msg");
  EXPECT_EQ(reader.typeDescriptionHash(topic), "");  // the topics table's column (the definitions have their own)

  reader.selectTopics({topic});
  const auto msgs = readAll(reader);
  ASSERT_EQ(msgs.size(), 10u);
  const std::string prefix = "Hello, world! ";  // the talker's text, then the count
  for (std::size_t i = 0; i < msgs.size(); ++i) {
    const auto& d = msgs[i].data;
    EXPECT_EQ(msgs[i].topic, topic);
    ASSERT_GE(d.size(), 8u);
    EXPECT_EQ(d[0], 0x00);
    EXPECT_EQ(d[1], 0x01);  // CDR little-endian
    EXPECT_EQ(d[2], 0x00);
    EXPECT_EQ(d[3], 0x00);
    std::uint32_t len = 0;
    std::memcpy(&len, d.data() + 4, 4);
    ASSERT_GE(len, 1u);
    ASSERT_LE(8u + len, d.size());
    EXPECT_EQ(d[8 + len - 1], 0) << "the CDR string's NUL";
    const std::string text(reinterpret_cast<const char*>(d.data() + 8), len - 1);
    ASSERT_EQ(text.rfind(prefix, 0), 0u) << text;
    const std::string number = text.substr(prefix.size());
    ASSERT_FALSE(number.empty()) << text;
    ASSERT_EQ(number.find_first_not_of("0123456789"), std::string::npos) << text;
    EXPECT_EQ(std::stoul(number), i) << text;
  }
}

}  // namespace
}  // namespace lion
