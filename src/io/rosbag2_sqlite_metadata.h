#pragma once
// The YAML a rosbag2 .db3 keeps in its `metadata` table (the BagMetadata of its file, as
// rosbag2's sqlite3 storage stores and reads it back). Internal to lion_io.
#include <cstdint>
#include <string>
#include <vector>

namespace lion {
namespace detail {

struct Rosbag2MetadataTopic {
  std::string name, type, serialization_format, offered_qos_profiles;
  std::uint64_t message_count = 0;
};

struct Rosbag2FileMetadata {
  std::string file_name;              ///< the .db3's name (relative_file_paths, files)
  std::int64_t start_ns = 0;          ///< first message time (INT64_MAX when there is none, as rosbag2)
  std::int64_t duration_ns = 0;
  std::uint64_t message_count = 0;
  std::vector<Rosbag2MetadataTopic> topics;
};

/// Metadata format version written (rosbag2's metadata version 7 layout).
constexpr int kRosbag2MetadataVersion = 7;

/// The metadata YAML (no `rosbag2_bagfile_information` root key, as the table holds it).
std::string rosbag2MetadataYaml(const Rosbag2FileMetadata& m);

}  // namespace detail
}  // namespace lion
