// Sqlite3BagReader in read-only locations: opened with immutable=1, nothing created or
// changed beside the file, and a warning when a -wal file holds content it cannot read.
#include <gtest/gtest.h>
#include <sqlite3.h>

#include <filesystem>
#include <set>

#include "lion/io/rosbag2_sqlite.h"
#include "sqlite_test_util.h"

namespace lion {
namespace {

namespace fs = std::filesystem;
using test::readAll;

std::set<std::string> listing(const fs::path& dir) {
  std::set<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) {
    names.insert(e.path().filename().string() + " " + std::to_string(fs::file_size(e.path())) + " " +
                 std::to_string(fs::last_write_time(e.path()).time_since_epoch().count()));
  }
  return names;
}

/// Makes `dir` read-only for the scope (restored so the temp dir can be removed).
struct ReadOnlyDir {
  explicit ReadOnlyDir(const fs::path& d) : dir(d) {
    fs::permissions(dir, fs::perms::owner_read | fs::perms::owner_exec | fs::perms::group_read |
                             fs::perms::group_exec | fs::perms::others_read | fs::perms::others_exec);
  }
  ~ReadOnlyDir() { fs::permissions(dir, fs::perms::owner_all, fs::perm_options::add); }
  fs::path dir;
};

TEST(Sqlite3ReadOnly, ReadOnlyDirectoryIsReadImmutableAndLeftUnchanged) {
  test::TempDir tmp("rodir");
  const fs::path sub = fs::path(tmp.file("ro"));
  fs::create_directories(sub);
  const std::string path = (sub / "bag.db3").string();
  {
    Sqlite3BagWriter w(path);
    const auto id = w.addTopic("/a", "std_msgs/msg/String", "cdr", "", "string data");
    const std::uint8_t b[5] = {0, 1, 0, 0, 9};
    for (int i = 0; i < 20; ++i) w.write(id, 100 - i, b, sizeof b);
  }
  ReadOnlyDir ro(sub);
  const auto before = listing(sub);
  Sqlite3BagReader r(path);
  EXPECT_TRUE(r.openedImmutable());
  EXPECT_NE(r.describe().find("immutable=1 (read-only location)"), std::string::npos) << r.describe();
  const auto msgs = readAll(r);
  ASSERT_EQ(msgs.size(), 20u);
  EXPECT_EQ(msgs.front().log_time_ns, 81);
  EXPECT_EQ(msgs.back().log_time_ns, 100);
  EXPECT_TRUE(r.warnings().empty());
  EXPECT_EQ(listing(sub), before);
}

void exec(sqlite3* db, const char* sql) {
  char* err = nullptr;
  const int rc = sqlite3_exec(db, sql, nullptr, nullptr, &err);
  const std::string msg = err ? err : "";
  sqlite3_free(err);
  ASSERT_EQ(rc, SQLITE_OK) << sql << ": " << msg;
}

/// A WAL-mode bag whose tables are checkpointed into the .db3 and whose 3 messages are only
/// in the -wal file: the three files copied to `dest` while the writer is still open.
void makeWalBag(const fs::path& work, const fs::path& dest) {
  fs::create_directories(work);
  const fs::path src = work / "wal.db3";
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(src.c_str(), &db), SQLITE_OK);
  exec(db, "PRAGMA journal_mode=WAL; PRAGMA wal_autocheckpoint=0;");
  exec(db,
       "CREATE TABLE topics(id INTEGER PRIMARY KEY,name TEXT NOT NULL,type TEXT NOT NULL,"
       "serialization_format TEXT NOT NULL,offered_qos_profiles TEXT NOT NULL);"
       "CREATE TABLE messages(id INTEGER PRIMARY KEY,topic_id INTEGER NOT NULL,timestamp INTEGER NOT NULL, "
       "data BLOB NOT NULL);"
       "INSERT INTO topics VALUES (1, '/w', 'std_msgs/msg/String', 'cdr', '');");
  exec(db, "PRAGMA wal_checkpoint(TRUNCATE);");
  exec(db, "INSERT INTO messages (topic_id, timestamp, data) VALUES (1, 1, x'00010000'), (1, 2, x'00010000'), "
           "(1, 3, x'00010000');");
  fs::create_directories(dest);
  for (const char* suffix : {"", "-wal", "-shm"}) {
    fs::copy_file(src.string() + suffix, dest / (std::string("wal.db3") + suffix));
  }
  sqlite3_close(db);
}

TEST(Sqlite3ReadOnly, WalContentIsReadWhereWritableAndWarnedAboutWhereNot) {
  test::TempDir tmp("wal");
  const fs::path work(tmp.file("work")), rw(tmp.file("rw")), ro(tmp.file("ro"));
  fs::create_directories(work);
  makeWalBag(work, rw);
  makeWalBag(work / "again", ro);  // a second source: the first was checkpointed on close

  {
    Sqlite3BagReader r((rw / "wal.db3").string());
    EXPECT_FALSE(r.openedImmutable());
    ASSERT_EQ(r.topics().size(), 1u);
    EXPECT_EQ(r.topics()[0].message_count, 3u);
    EXPECT_EQ(readAll(r).size(), 3u);
  }
  ReadOnlyDir guard(ro);
  const auto before = listing(ro);
  Sqlite3BagReader r((ro / "wal.db3").string());
  EXPECT_TRUE(r.openedImmutable());
  ASSERT_EQ(r.warnings().size(), 1u);
  EXPECT_NE(r.warnings()[0].find("-wal"), std::string::npos) << r.warnings()[0];
  EXPECT_NE(r.warnings()[0].find("wal.db3"), std::string::npos) << r.warnings()[0];
  EXPECT_EQ(readAll(r).size(), 0u) << "immutable=1 reads the .db3 alone";
  EXPECT_EQ(listing(ro), before);
}

}  // namespace
}  // namespace lion
