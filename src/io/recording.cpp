// Recording format detection (by content) and opening (see lion/io/recording.h).
#include "lion/io/recording.h"

#include <cstring>
#include <filesystem>
#include <fstream>

#include "lion/io/bag_reader.h"
#include "recording_backends.h"

namespace lion {
namespace {

constexpr char kRos1Magic[] = "#ROSBAG V2.0\n";
constexpr unsigned char kMcapMagic[] = {0x89, 'M', 'C', 'A', 'P', '0', '\r', '\n'};
constexpr char kSqliteMagic[] = "SQLite format 3";  // then a NUL: 16 bytes

std::string hexBytes(const unsigned char* p, std::size_t n) {
  static const char* digits = "0123456789ABCDEF";
  std::string s;
  for (std::size_t i = 0; i < n; ++i) {
    if (i) s += ' ';
    s += digits[p[i] >> 4];
    s += digits[p[i] & 15];
  }
  return s;
}

RecordingFormat formatOfFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw BagError("recording '" + path + "': cannot be opened for reading");
  unsigned char head[16] = {};
  in.read(reinterpret_cast<char*>(head), sizeof head);
  const auto n = static_cast<std::size_t>(in.gcount());
  if (n == 0) throw BagError("recording '" + path + "': empty file (0 bytes)");
  if (n >= 13 && std::memcmp(head, kRos1Magic, 13) == 0) return RecordingFormat::kRos1Bag;
  if (n >= 8 && std::memcmp(head, kMcapMagic, 8) == 0) return RecordingFormat::kMcap;
  if (n >= 16 && std::memcmp(head, kSqliteMagic, 16) == 0) return RecordingFormat::kSqlite3;
  if (n >= 11 && std::memcmp(head, "#ROSBAG V1.", 11) == 0) {
    throw BagError("recording '" + path + "': a ROS 1 bag of format version 1.x; only version 2.0 is read "
                   "(convert it with `rosbag fix` / `rosbag reindex` on a ROS 1 machine)");
  }
  const bool lfs = n >= 7 && std::memcmp(head, "version", 7) == 0;
  throw BagError("recording '" + path + "': not a ROS 1 bag, MCAP or sqlite3 file (first bytes " +
                 hexBytes(head, std::min<std::size_t>(n, 8)) + ")" +
                 (lfs ? "; it looks like a git-lfs pointer, not the file's content" : ""));
}

}  // namespace

const char* toString(RecordingFormat f) {
  switch (f) {
    case RecordingFormat::kRos1Bag: return "ROS 1 bag";
    case RecordingFormat::kMcap: return "MCAP";
    case RecordingFormat::kSqlite3: return "sqlite3 (rosbag2)";
    case RecordingFormat::kRosbag2Directory: return "rosbag2 directory";
  }
  return "unknown";
}

RecordingFormat detectRecordingFormat(const std::string& path) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(status)) throw BagError("recording '" + path + "': file not found");
  if (std::filesystem::is_directory(status)) {
    if (std::filesystem::exists(std::filesystem::path(path) / "metadata.yaml", ec)) {
      return RecordingFormat::kRosbag2Directory;
    }
    throw BagError("recording '" + path + "': a directory without metadata.yaml (not a rosbag2 bag directory)");
  }
  if (!std::filesystem::is_regular_file(status)) throw BagError("recording '" + path + "': not a regular file");
  return formatOfFile(path);
}

std::unique_ptr<RecordingReader> openRecording(const std::string& path) {
  switch (detectRecordingFormat(path)) {
    case RecordingFormat::kRos1Bag: return detail::openRos1Recording(path);
    case RecordingFormat::kMcap: return detail::openMcapRecording(path);
    case RecordingFormat::kSqlite3: return detail::openSqlite3Recording(path);
    case RecordingFormat::kRosbag2Directory: return detail::openRosbag2Directory(path);
  }
  throw BagError("recording '" + path + "': unknown format");
}

double nsToSeconds(std::int64_t ns) {
  std::int64_t sec = ns / 1000000000LL, nsec = ns % 1000000000LL;
  if (nsec < 0) {
    nsec += 1000000000LL;
    --sec;
  }
  return static_cast<double>(sec) + 1e-9 * static_cast<double>(nsec);
}

std::string canonicalTypeName(const std::string& type) {
  const auto pos = type.find("/msg/");
  if (pos == std::string::npos) return type;
  return type.substr(0, pos) + "/" + type.substr(pos + 5);
}

}  // namespace lion
