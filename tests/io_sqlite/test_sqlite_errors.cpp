// Sqlite3BagReader on bad input: each failure is a BagError naming the file and the problem.
#include <gtest/gtest.h>
#include <sqlite3.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>

#include "lion/io/rosbag2_sqlite.h"
#include "sqlite_test_util.h"

namespace lion {
namespace {

using test::bagErrorOf;

/// Opens `path` and reads every message; the BagError's message, or "".
std::string openAndReadError(const std::string& path) {
  return bagErrorOf([&] {
    Sqlite3BagReader r(path);
    RecordedMessage m;
    while (r.next(m)) {
    }
  });
}

/// A bag of 2000 messages of 1 kB (about 500 pages).
void writeSizedBag(const std::string& path) {
  Sqlite3BagWriter w(path);
  const auto id = w.addTopic("/data", "std_msgs/msg/String", "cdr", "", "string data");
  std::vector<std::uint8_t> data(1000);
  for (int i = 0; i < 2000; ++i) {
    for (std::size_t k = 0; k < data.size(); ++k) data[k] = static_cast<std::uint8_t>(i + k);
    w.write(id, i * 1000, data.data(), data.size());
  }
  w.close();
}

#define EXPECT_ERROR_MENTIONS(msg, path, problem)                                    \
  do {                                                                               \
    EXPECT_NE((msg).find(path), std::string::npos) << "no file name in: " << (msg);  \
    if (std::getenv("LION_PRINT_ERRORS")) std::printf("%s\n", (msg).c_str());      \
    EXPECT_NE((msg).find(problem), std::string::npos) << "no '" << (problem) << "' in: " << (msg); \
  } while (0)

TEST(Sqlite3BagErrors, MissingFile) {
  test::TempDir dir("missing");
  const std::string path = dir.file("absent.db3");
  const std::string msg = openAndReadError(path);
  EXPECT_ERROR_MENTIONS(msg, path, "not found");
}

TEST(Sqlite3BagErrors, RandomBytesAreNotADatabase) {
  test::TempDir dir("random");
  const std::string path = dir.file("random.db3");
  {
    std::mt19937 rng(3);
    std::ofstream f(path, std::ios::binary);
    for (int i = 0; i < 8192; ++i) f.put(static_cast<char>(rng()));
  }
  const std::string msg = openAndReadError(path);
  EXPECT_ERROR_MENTIONS(msg, path, "not an SQLite database");
}

TEST(Sqlite3BagErrors, DatabaseWithoutRosbag2Tables) {
  test::TempDir dir("notbag");
  const std::string no_topics = dir.file("no_topics.db3");
  test::rawExec(no_topics, "CREATE TABLE foo(x INTEGER); CREATE TABLE messages(id INTEGER PRIMARY KEY);");
  std::string msg = openAndReadError(no_topics);
  EXPECT_ERROR_MENTIONS(msg, no_topics, "not a rosbag2 sqlite3 bag");
  EXPECT_NE(msg.find("'topics'"), std::string::npos) << msg;

  const std::string no_messages = dir.file("no_messages.db3");
  test::rawExec(no_messages, "CREATE TABLE topics(id INTEGER PRIMARY KEY, name TEXT, type TEXT);");
  msg = openAndReadError(no_messages);
  EXPECT_ERROR_MENTIONS(msg, no_messages, "no 'messages' table");

  const std::string empty = dir.file("empty.db3");
  std::ofstream(empty).close();  // SQLite reads a 0-byte file as an empty database
  msg = openAndReadError(empty);
  EXPECT_ERROR_MENTIONS(msg, empty, "not a rosbag2 sqlite3 bag");
}

TEST(Sqlite3BagErrors, TruncatedDatabaseIsCorrupt) {
  test::TempDir dir("truncated");
  const std::string path = dir.file("trunc.db3");
  writeSizedBag(path);
  const auto size = std::filesystem::file_size(path);
  std::filesystem::resize_file(path, size / 2);
  const std::string msg = openAndReadError(path);
  EXPECT_ERROR_MENTIONS(msg, path, "corrupt");
}

TEST(Sqlite3BagErrors, DamagedPagesAreCorrupt) {
  test::TempDir dir("damaged");
  const std::string path = dir.file("damaged.db3");
  writeSizedBag(path);
  const auto size = std::filesystem::file_size(path);
  {
    // Pages 2.. up to a third of the file overwritten (page 1, the schema, kept).
    std::fstream f(path, std::ios::binary | std::ios::in | std::ios::out);
    f.seekp(4096);
    for (std::uintmax_t i = 4096; i < size / 3; ++i) f.put(static_cast<char>(0xA5));
  }
  const std::string msg = openAndReadError(path);
  EXPECT_ERROR_MENTIONS(msg, path, "corrupt");
}

/// A page (4096 bytes) of the `messages` overflow chains whose next-page pointer is set:
/// found with the dbstat table, checked in the file.
std::uint32_t innerOverflowPage(const std::string& path) {
  sqlite3* db = nullptr;
  EXPECT_EQ(sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READONLY, nullptr), SQLITE_OK);
  sqlite3_stmt* st = nullptr;
  EXPECT_EQ(sqlite3_prepare_v2(db,
                               "SELECT pageno FROM dbstat WHERE name = 'messages' AND pagetype = 'overflow' "
                               "ORDER BY pageno DESC",
                               -1, &st, nullptr),
            SQLITE_OK)
      << sqlite3_errmsg(db);
  std::vector<std::uint32_t> pages;
  while (sqlite3_step(st) == SQLITE_ROW) pages.push_back(static_cast<std::uint32_t>(sqlite3_column_int64(st, 0)));
  sqlite3_finalize(st);
  sqlite3_close(db);
  std::ifstream f(path, std::ios::binary);
  for (const std::uint32_t p : pages) {
    unsigned char next[4] = {};
    f.seekg(static_cast<std::streamoff>(p - 1) * 4096);
    f.read(reinterpret_cast<char*>(next), 4);
    if (next[0] | next[1] | next[2] | next[3]) return p;
  }
  return 0;
}

TEST(Sqlite3BagErrors, CorruptionMetWhileReadingIsABagError) {
  test::TempDir dir("midread");
  const std::string path = dir.file("midread.db3");
  {
    Sqlite3BagWriter w(path);
    const auto id = w.addTopic("/big", "std_msgs/msg/String", "cdr", "", "");
    std::vector<std::uint8_t> data(20000, 7);  // overflow chains of about 5 pages
    for (int i = 0; i < 100; ++i) w.write(id, i, data.data(), data.size());
  }
  const std::uint32_t page = innerOverflowPage(path);
  ASSERT_GT(page, 1u);
  {
    // The chain's next-page pointer beyond the file: the catalogue (which reads no
    // overflow pages) passes, the blob read of that message fails.
    std::fstream f(path, std::ios::binary | std::ios::in | std::ios::out);
    f.seekp(static_cast<std::streamoff>(page - 1) * 4096);
    const char bad[4] = {0x7f, 0x00, 0x00, 0x00};
    f.write(bad, 4);
  }
  Sqlite3BagReader r(path);
  RecordedMessage m;
  std::size_t read = 0;
  const std::string msg = bagErrorOf([&] {
    while (r.next(m)) ++read;
  });
  EXPECT_ERROR_MENTIONS(msg, path, "corrupt");
  EXPECT_GT(read, 0u);
  EXPECT_LT(read, 100u);
  // The error stays: no restart from the first message.
  EXPECT_EQ(bagErrorOf([&] { r.next(m); }), msg);
}

TEST(Sqlite3BagErrors, LockedDatabaseFailsWithinSeconds) {
  test::TempDir dir("locked");
  const std::string path = dir.file("locked.db3");
  writeSizedBag(path);
  sqlite3* holder = nullptr;
  ASSERT_EQ(sqlite3_open(path.c_str(), &holder), SQLITE_OK);
  ASSERT_EQ(sqlite3_exec(holder, "BEGIN EXCLUSIVE;", nullptr, nullptr, nullptr), SQLITE_OK);
  const auto t0 = std::chrono::steady_clock::now();
  const std::string msg = openAndReadError(path);
  const double waited = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  sqlite3_exec(holder, "ROLLBACK;", nullptr, nullptr, nullptr);
  sqlite3_close(holder);
  EXPECT_ERROR_MENTIONS(msg, path, "locked");
  EXPECT_LT(waited, 10.0);
  EXPECT_GE(waited, 1.0) << "the busy timeout should wait before giving up";
  // Released: the same file reads.
  EXPECT_EQ(openAndReadError(path), "");
}

}  // namespace
}  // namespace lion
