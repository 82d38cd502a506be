// A rosbag2 sqlite3 file (.db3) as a RecordingReader (lion/io/rosbag2_sqlite.h).
#include "lion/io/rosbag2_sqlite.h"
#include "recording_backends.h"

namespace lion::detail {

std::unique_ptr<RecordingReader> openSqlite3Recording(const std::string& path) {
  return std::make_unique<Sqlite3BagReader>(path);
}

}  // namespace lion::detail
