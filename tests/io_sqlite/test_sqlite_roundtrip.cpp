// Sqlite3BagWriter -> Sqlite3BagReader: topics, definitions, bytes, order, selection, and
// the schema rosbag2 reads (DDL, schema row, metadata row).
#include <gtest/gtest.h>
#include <sqlite3.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <random>

#include "lion/io/rosbag2_sqlite.h"
#include "sqlite_test_util.h"

namespace lion {
namespace {

using test::readAll;

struct Written {
  std::size_t topic = 0;  ///< index in add order
  std::int64_t t = 0;
  std::vector<std::uint8_t> data;
};

/// Writes 3 topics (the third without messages) and `n` messages with shuffled and
/// repeated timestamps, one empty and one 3 MB message.
std::vector<Written> writeBag(const std::string& path, std::size_t n) {
  Sqlite3BagWriter w(path);
  const std::int64_t ids[3] = {
      w.addTopic("/imu", "sensor_msgs/msg/Imu", "cdr", "- history: 1\n  depth: 10", "std_msgs/Header header\n..."),
      w.addTopic("/points", "sensor_msgs/msg/PointCloud2", "cdr", "", "uint32 height\nuint32 width"),
      w.addTopic("/silent", "std_msgs/msg/String", "cdr", "", ""),
  };
  std::mt19937 rng(7);
  std::vector<Written> msgs;
  for (std::size_t i = 0; i < n; ++i) {
    Written m;
    m.topic = i % 3 == 0 ? 1 : 0;
    m.t = 1'000'000'000LL + static_cast<std::int64_t>(rng() % (n / 2 + 1)) * 1000;  // repeats: order by id
    const std::size_t size = i == 5 ? 0 : i == 17 ? (3u << 20) : 16 + rng() % 200;
    m.data.resize(size);
    for (auto& b : m.data) b = static_cast<std::uint8_t>(rng());
    w.write(ids[m.topic], m.t, m.data.data(), m.data.size());
    msgs.push_back(std::move(m));
  }
  w.close();
  // Reading order: (timestamp, insertion order).
  std::stable_sort(msgs.begin(), msgs.end(), [](const Written& a, const Written& b) { return a.t < b.t; });
  return msgs;
}

TEST(Sqlite3RoundTrip, TopicsDefinitionsBytesAndOrder) {
  test::TempDir dir("roundtrip");
  const std::string path = dir.file("rt_0.db3");
  const auto written = writeBag(path, 2500);  // crosses the writer's commit every 1000 messages
  EXPECT_FALSE(std::filesystem::exists(path + "-journal"));
  EXPECT_FALSE(std::filesystem::exists(path + "-wal"));

  Sqlite3BagReader r(path);
  EXPECT_FALSE(r.openedImmutable());
  EXPECT_EQ(r.schemaVersion(), 4);
  EXPECT_EQ(r.rosDistro(), "jazzy");
  ASSERT_EQ(r.topics().size(), 3u);
  EXPECT_EQ(r.topics()[0].name, "/imu");
  EXPECT_EQ(r.topics()[0].type, "sensor_msgs/msg/Imu");
  EXPECT_EQ(r.topics()[0].encoding, "cdr");
  EXPECT_EQ(r.topics()[0].definition, "std_msgs/Header header\n...");
  EXPECT_EQ(r.topics()[0].definition_encoding, "ros2msg");
  EXPECT_EQ(r.offeredQosProfiles(0), "- history: 1\n  depth: 10");
  EXPECT_EQ(r.topics()[1].definition, "uint32 height\nuint32 width");
  EXPECT_EQ(r.topics()[2].definition, "");
  EXPECT_EQ(r.topics()[2].definition_encoding, "");
  EXPECT_EQ(r.topics()[2].message_count, 0u);
  EXPECT_EQ(r.topics()[0].message_count + r.topics()[1].message_count, 2500u);
  EXPECT_EQ(r.topics()[1].message_count, 834u);
  EXPECT_THROW(r.offeredQosProfiles(3), std::out_of_range);

  const auto got = readAll(r);
  ASSERT_EQ(got.size(), written.size());
  for (std::size_t i = 0; i < got.size(); ++i) {
    ASSERT_EQ(got[i].topic, written[i].topic) << i;
    ASSERT_EQ(got[i].log_time_ns, written[i].t) << i;
    ASSERT_EQ(got[i].data, written[i].data) << i;
  }
  EXPECT_TRUE(r.warnings().empty());
}

TEST(Sqlite3RoundTrip, SelectTopicsRestrictsTheQuery) {
  test::TempDir dir("select");
  const std::string path = dir.file("sel.db3");
  const auto written = writeBag(path, 300);
  Sqlite3BagReader r(path);
  EXPECT_THROW(r.selectTopics({5}), BagError);
  r.selectTopics({1});
  const auto got = readAll(r);
  std::vector<const Written*> want;
  for (const auto& w : written) {
    if (w.topic == 1) want.push_back(&w);
  }
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t i = 0; i < got.size(); ++i) {
    EXPECT_EQ(got[i].topic, 1u);
    EXPECT_EQ(got[i].log_time_ns, want[i]->t);
    EXPECT_EQ(got[i].data, want[i]->data);
  }
  EXPECT_THROW(r.selectTopics({0}), BagError);  // after the first next()

  Sqlite3BagReader silent(path);
  silent.selectTopics({2});
  RecordedMessage m;
  EXPECT_FALSE(silent.next(m));
}

std::string columnText(sqlite3_stmt* st, int col) {
  const unsigned char* t = sqlite3_column_text(st, col);
  return t ? reinterpret_cast<const char*>(t) : "";
}

TEST(Sqlite3RoundTrip, SchemaAsRosbag2JazzyWritesIt) {
  test::TempDir dir("schema");
  const std::string path = dir.file("schema.db3");
  writeBag(path, 10);
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READONLY, nullptr), SQLITE_OK);
  std::map<std::string, std::string> sql;
  sqlite3_stmt* st = nullptr;
  ASSERT_EQ(sqlite3_prepare_v2(db, "SELECT name, sql FROM sqlite_master", -1, &st, nullptr), SQLITE_OK);
  while (sqlite3_step(st) == SQLITE_ROW) sql[columnText(st, 0)] = columnText(st, 1);
  sqlite3_finalize(st);
  EXPECT_EQ(sql["topics"],
            "CREATE TABLE topics(id INTEGER PRIMARY KEY,name TEXT NOT NULL,type TEXT NOT NULL,"
            "serialization_format TEXT NOT NULL,offered_qos_profiles TEXT NOT NULL,type_description_hash TEXT NOT "
            "NULL)");
  EXPECT_EQ(sql["messages"],
            "CREATE TABLE messages(id INTEGER PRIMARY KEY,topic_id INTEGER NOT NULL,timestamp INTEGER NOT NULL, "
            "data BLOB NOT NULL)");
  EXPECT_EQ(sql["timestamp_idx"], "CREATE INDEX timestamp_idx ON messages (timestamp ASC)");
  EXPECT_TRUE(sql.count("schema") && sql.count("metadata") && sql.count("message_definitions"));

  ASSERT_EQ(sqlite3_prepare_v2(db, "PRAGMA journal_mode", -1, &st, nullptr), SQLITE_OK);
  ASSERT_EQ(sqlite3_step(st), SQLITE_ROW);
  EXPECT_EQ(columnText(st, 0), "delete");
  sqlite3_finalize(st);

  ASSERT_EQ(sqlite3_prepare_v2(db, "SELECT metadata_version, metadata FROM metadata", -1, &st, nullptr), SQLITE_OK);
  ASSERT_EQ(sqlite3_step(st), SQLITE_ROW);
  EXPECT_EQ(sqlite3_column_int(st, 0), 7);
  const YAML::Node meta = YAML::Load(columnText(st, 1));
  sqlite3_finalize(st);
  sqlite3_close(db);
  EXPECT_EQ(meta["storage_identifier"].as<std::string>(), "sqlite3");
  EXPECT_EQ(meta["message_count"].as<int>(), 10);
  EXPECT_EQ(meta["relative_file_paths"][0].as<std::string>(), "schema.db3");
  ASSERT_EQ(meta["topics_with_message_count"].size(), 3u);
  EXPECT_EQ(meta["topics_with_message_count"][0]["topic_metadata"]["offered_qos_profiles"].as<std::string>(),
            "- history: 1\n  depth: 10");
  EXPECT_EQ(meta["files"][0]["message_count"].as<int>(), 10);
}

TEST(Sqlite3RoundTrip, WriterRejectsMisuse) {
  test::TempDir dir("misuse");
  Sqlite3BagWriter w(dir.file("m.db3"));
  const std::int64_t id = w.addTopic("/a", "std_msgs/msg/String", "cdr", "", "string data");
  EXPECT_EQ(w.addTopic("/a", "std_msgs/msg/String", "cdr", "", "string data"), id);
  EXPECT_THROW(w.addTopic("/a", "std_msgs/msg/Int32", "cdr", "", ""), BagError);
  const std::uint8_t b[4] = {0, 1, 0, 0};
  EXPECT_THROW(w.write(id + 10, 0, b, 4), BagError);
  w.write(id, 0, b, 4);
  w.close();
  EXPECT_THROW(w.write(id, 0, b, 4), BagError);
  Sqlite3BagReader r(dir.file("m.db3"));
  EXPECT_EQ(r.topics().size(), 1u);
  EXPECT_EQ(r.topics()[0].message_count, 1u);

  const std::string bad = dir.file("no_such_dir/x.db3");
  const std::string msg = test::bagErrorOf([&] { Sqlite3BagWriter x(bad); });
  EXPECT_NE(msg.find(bad), std::string::npos) << msg;
}

}  // namespace
}  // namespace lion
