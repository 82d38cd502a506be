#pragma once
// Internal to lion_io: the RecordingReader of each container (lion/io/recording.h).
#include <memory>
#include <string>

#include "lion/io/recording.h"

namespace lion::detail {

std::unique_ptr<RecordingReader> openRos1Recording(const std::string& path);
std::unique_ptr<RecordingReader> openMcapRecording(const std::string& path);
std::unique_ptr<RecordingReader> openSqlite3Recording(const std::string& path);
std::unique_ptr<RecordingReader> openRosbag2Directory(const std::string& dir);

}  // namespace lion::detail
