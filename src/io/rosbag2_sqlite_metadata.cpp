// The metadata YAML of a rosbag2 .db3 file, in rosbag2's metadata version 7 layout.
#include "rosbag2_sqlite_metadata.h"

#include <yaml-cpp/yaml.h>

namespace lion {
namespace detail {

namespace {
void timeAndDuration(YAML::Emitter& e, std::int64_t start_ns, std::int64_t duration_ns) {
  e << YAML::Key << "starting_time" << YAML::Value << YAML::BeginMap << YAML::Key << "nanoseconds_since_epoch"
    << YAML::Value << start_ns << YAML::EndMap;
  e << YAML::Key << "duration" << YAML::Value << YAML::BeginMap << YAML::Key << "nanoseconds" << YAML::Value
    << duration_ns << YAML::EndMap;
}
}  // namespace

std::string rosbag2MetadataYaml(const Rosbag2FileMetadata& m) {
  YAML::Emitter e;
  e << YAML::BeginMap;
  e << YAML::Key << "version" << YAML::Value << kRosbag2MetadataVersion;
  e << YAML::Key << "storage_identifier" << YAML::Value << "sqlite3";
  timeAndDuration(e, m.start_ns, m.duration_ns);
  e << YAML::Key << "message_count" << YAML::Value << m.message_count;
  e << YAML::Key << "topics_with_message_count" << YAML::Value << YAML::BeginSeq;
  for (const auto& t : m.topics) {
    e << YAML::BeginMap << YAML::Key << "topic_metadata" << YAML::Value << YAML::BeginMap;
    e << YAML::Key << "name" << YAML::Value << YAML::DoubleQuoted << t.name;
    e << YAML::Key << "type" << YAML::Value << YAML::DoubleQuoted << t.type;
    e << YAML::Key << "serialization_format" << YAML::Value << YAML::DoubleQuoted << t.serialization_format;
    e << YAML::Key << "offered_qos_profiles" << YAML::Value << YAML::DoubleQuoted << t.offered_qos_profiles;
    e << YAML::Key << "type_description_hash" << YAML::Value << YAML::DoubleQuoted << "";
    e << YAML::EndMap;
    e << YAML::Key << "message_count" << YAML::Value << t.message_count << YAML::EndMap;
  }
  e << YAML::EndSeq;
  e << YAML::Key << "compression_format" << YAML::Value << YAML::DoubleQuoted << "";
  e << YAML::Key << "compression_mode" << YAML::Value << YAML::DoubleQuoted << "";
  e << YAML::Key << "relative_file_paths" << YAML::Value << YAML::BeginSeq << m.file_name << YAML::EndSeq;
  e << YAML::Key << "files" << YAML::Value << YAML::BeginSeq << YAML::BeginMap;
  e << YAML::Key << "path" << YAML::Value << m.file_name;
  timeAndDuration(e, m.start_ns, m.duration_ns);
  e << YAML::Key << "message_count" << YAML::Value << m.message_count;
  e << YAML::EndMap << YAML::EndSeq;
  e << YAML::Key << "custom_data" << YAML::Value << YAML::Null;
  e << YAML::EndMap;
  return std::string(e.c_str()) + "\n";
}

}  // namespace detail
}  // namespace lion
