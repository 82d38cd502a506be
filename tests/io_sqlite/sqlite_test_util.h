#pragma once
// Helpers of the sqlite3 storage tests: a per-test temporary directory, reading a whole
// recording, raw sqlite3 access for building odd databases.
#include <gtest/gtest.h>
#include <sqlite3.h>
#include <unistd.h>

#include <filesystem>
#include <string>
#include <vector>

#include "lion/io/bag_reader.h"
#include "lion/io/rosbag2_sqlite.h"

namespace lion::test {

/// A fresh directory under the system temp dir, removed on destruction.
class TempDir {
 public:
  explicit TempDir(const std::string& tag) {
    path_ = std::filesystem::temp_directory_path() /
            ("lion_sqlite_" + tag + "_" + std::to_string(::getpid()));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  std::string file(const std::string& name) const { return (path_ / name).string(); }

 private:
  std::filesystem::path path_;
};

inline std::vector<RecordedMessage> readAll(RecordingReader& r) {
  std::vector<RecordedMessage> out;
  RecordedMessage m;
  while (r.next(m)) out.push_back(m);
  return out;
}

/// Runs SQL on a database opened read-write (test setup), failing the test on an error.
inline void rawExec(const std::string& path, const std::string& sql) {
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
  char* err = nullptr;
  const int rc = sqlite3_exec(db, sql.c_str(), nullptr, nullptr, &err);
  const std::string msg = err ? err : "";
  sqlite3_free(err);
  sqlite3_close(db);
  ASSERT_EQ(rc, SQLITE_OK) << msg;
}

/// The message of the BagError that `f` throws ("" when it throws none).
template <class F>
std::string bagErrorOf(F&& f) {
  try {
    f();
  } catch (const BagError& e) {
    return e.what();
  }
  return "";
}

}  // namespace lion::test
