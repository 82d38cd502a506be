// A rosbag2 bag directory as a RecordingReader: metadata.yaml names the storage files
// (mcap or sqlite3, recognised again from each file's content) and the topics; the files
// are read one after the other, in the order metadata.yaml lists them.
#include <yaml-cpp/yaml.h>
#include <zstd.h>

#include <filesystem>
#include <map>

#include "lion/io/bag_reader.h"
#include "recording_backends.h"

namespace lion::detail {
namespace {

namespace fs = std::filesystem;

struct Rosbag2Metadata {
  int version = 0;
  std::string storage;
  std::vector<std::string> files;
  std::vector<RecordingTopic> topics;
  std::string compression_format, compression_mode;
  RecordingSpan span;  ///< starting_time and duration
};

Rosbag2Metadata parseMetadata(const std::string& dir) {
  const std::string file = (fs::path(dir) / "metadata.yaml").string();
  Rosbag2Metadata m;
  try {
    const YAML::Node root = YAML::LoadFile(file);
    const YAML::Node info = root["rosbag2_bagfile_information"];
    if (!info || !info.IsMap()) throw BagError("'" + file + "': no rosbag2_bagfile_information map");
    m.version = info["version"].as<int>(0);
    m.storage = info["storage_identifier"].as<std::string>("");
    if (const YAML::Node files = info["relative_file_paths"]; files && files.IsSequence()) {
      for (const YAML::Node& f : files) m.files.push_back(f.as<std::string>());
    }
    const YAML::Node start = info["starting_time"], duration = info["duration"];
    if (start && start.IsMap() && start["nanoseconds_since_epoch"] && duration && duration.IsMap() &&
        duration["nanoseconds"]) {
      m.span.known = true;
      m.span.start_ns = start["nanoseconds_since_epoch"].as<std::int64_t>();
      m.span.end_ns = m.span.start_ns + duration["nanoseconds"].as<std::int64_t>();
    }
    m.compression_format = info["compression_format"].as<std::string>("");
    m.compression_mode = info["compression_mode"].as<std::string>("");
    if (const YAML::Node topics = info["topics_with_message_count"]; topics && topics.IsSequence()) {
      for (const YAML::Node& t : topics) {
        const YAML::Node md = t["topic_metadata"];
        RecordingTopic topic;
        topic.name = md["name"].as<std::string>("");
        topic.type = md["type"].as<std::string>("");
        topic.encoding = md["serialization_format"].as<std::string>("");
        topic.message_count = t["message_count"].as<std::uint64_t>(0);
        topic.count_known = static_cast<bool>(t["message_count"]);
        if (topic.name.empty()) throw BagError("'" + file + "': a topic without a name");
        m.topics.push_back(std::move(topic));
      }
    }
  } catch (const BagError&) {
    throw;
  } catch (const std::exception& e) {
    throw BagError("rosbag2 metadata '" + file + "' cannot be read: " + e.what());
  }
  if (m.files.empty()) throw BagError("rosbag2 metadata '" + file + "': relative_file_paths lists no file");
  return m;
}

class Rosbag2Directory : public RecordingReader {
 public:
  explicit Rosbag2Directory(const std::string& dir) : dir_(dir), meta_(parseMetadata(dir)) {
    checkCompression();
    std::vector<std::string> missing;
    for (const std::string& f : meta_.files) {
      const fs::path p = fs::path(dir) / f;
      std::error_code ec;
      if (!fs::is_regular_file(p, ec)) missing.push_back(p.string());
    }
    if (!missing.empty()) {
      std::string list;
      for (const std::string& f : missing) list += (list.empty() ? "" : ", ") + f;
      throw BagError("rosbag2 bag '" + dir + "': metadata.yaml names " + std::to_string(missing.size()) +
                     " file(s) that do not exist: " + list);
    }
    for (RecordingTopic& t : meta_.topics) {
      index_[t.name] = topics_.size();
      topics_.push_back(t);
    }
    // The storage files' own topic tables: definitions, and topics metadata.yaml omits.
    for (const std::string& f : meta_.files) {
      auto reader = openRecording((fs::path(dir) / f).string());
      for (const RecordingTopic& t : reader->topics()) {
        auto [it, fresh] = index_.emplace(t.name, topics_.size());
        if (fresh) {
          topics_.push_back(t);
          topics_.back().count_known = false;
        } else if (topics_[it->second].definition.empty()) {
          topics_[it->second].definition = t.definition;
          topics_[it->second].definition_encoding = t.definition_encoding;
        }
      }
    }
  }

  RecordingFormat format() const override { return RecordingFormat::kRosbag2Directory; }
  std::string describe() const override {
    return "rosbag2 directory (metadata version " + std::to_string(meta_.version) + "), storage " +
           (meta_.storage.empty() ? std::string("unnamed") : meta_.storage) + ", " +
           std::to_string(meta_.files.size()) + " file" + (meta_.files.size() == 1 ? "" : "s") +
           (meta_.compression_mode.empty() ? "" : ", " + meta_.compression_format + " per " + meta_.compression_mode);
  }
  const std::vector<RecordingTopic>& topics() const override { return topics_; }
  RecordingSpan span() const override { return meta_.span; }
  void selectTopics(const std::set<std::size_t>& topics) override { selected_ = topics; }

  bool next(RecordedMessage& out) override {
    while (true) {
      if (!current_) {
        if (file_ >= meta_.files.size()) return false;
        openFile(meta_.files[file_++]);
      }
      if (current_->next(out)) {
        out.topic = file_topic_.at(out.topic);
        if (per_message_zstd_) decompress(out);
        return true;
      }
      for (const std::string& w : current_->warnings()) warnings_.push_back(w);
      for (const std::string& w : current_->damage()) damage_.push_back(w);
      current_.reset();
    }
  }

  std::vector<std::string> warnings() const override { return collect(warnings_, &RecordingReader::warnings); }
  std::vector<std::string> damage() const override { return collect(damage_, &RecordingReader::damage); }

 private:
  /// The files done and the one being read.
  std::vector<std::string> collect(const std::vector<std::string>& done,
                                   std::vector<std::string> (RecordingReader::*of)() const) const {
    std::vector<std::string> w = done;
    if (current_) {
      for (const std::string& x : ((*current_).*of)()) w.push_back(x);
    }
    return w;
  }

  void checkCompression() {
    if (meta_.compression_mode.empty() || meta_.compression_mode == "NONE") return;
    if (meta_.compression_format != "zstd") {
      throw BagError("rosbag2 bag '" + dir_ + "': compression format '" + meta_.compression_format +
                     "' is not supported (zstd is)");
    }
    if (meta_.compression_mode == "MESSAGE") {
      per_message_zstd_ = true;
      return;
    }
    throw BagError("rosbag2 bag '" + dir_ + "': compressed per " + meta_.compression_mode +
                   " (zstd); decompress the files first (`zstd -d` on each, then list the plain names in "
                   "metadata.yaml), or record with MCAP's own chunk compression");
  }

  void openFile(const std::string& rel) {
    current_ = openRecording((fs::path(dir_) / rel).string());
    file_topic_.clear();
    std::set<std::size_t> wanted;
    const auto& topics = current_->topics();
    for (std::size_t i = 0; i < topics.size(); ++i) {
      const std::size_t mine = index_.at(topics[i].name);
      file_topic_[i] = mine;
      if (selected_.empty() || selected_.count(mine)) wanted.insert(i);
    }
    if (!selected_.empty() && wanted.empty()) {
      current_.reset();  // nothing wanted in this file
      return;
    }
    current_->selectTopics(wanted);
  }

  void decompress(RecordedMessage& m) const {
    const unsigned long long size = ZSTD_getFrameContentSize(m.data.data(), m.data.size());
    if (size == ZSTD_CONTENTSIZE_ERROR || size == ZSTD_CONTENTSIZE_UNKNOWN || size > (1ull << 31)) {
      throw BagError("rosbag2 bag '" + dir_ + "', topic " + topics_[m.topic].name +
                     ": a message is not a zstd frame with a known size");
    }
    std::vector<std::uint8_t> plain(static_cast<std::size_t>(size));
    const std::size_t n = ZSTD_decompress(plain.data(), plain.size(), m.data.data(), m.data.size());
    if (ZSTD_isError(n) || n != plain.size()) {
      throw BagError("rosbag2 bag '" + dir_ + "', topic " + topics_[m.topic].name +
                     ": zstd message decompression failed: " + (ZSTD_isError(n) ? ZSTD_getErrorName(n) : "short"));
    }
    m.data = std::move(plain);
  }

  std::string dir_;
  Rosbag2Metadata meta_;
  std::vector<RecordingTopic> topics_;
  std::map<std::string, std::size_t> index_;
  std::set<std::size_t> selected_;
  std::size_t file_ = 0;
  std::unique_ptr<RecordingReader> current_;
  std::map<std::size_t, std::size_t> file_topic_;
  bool per_message_zstd_ = false;
  std::vector<std::string> warnings_, damage_;
};

}  // namespace

std::unique_ptr<RecordingReader> openRosbag2Directory(const std::string& dir) {
  return std::make_unique<Rosbag2Directory>(dir);
}

}  // namespace lion::detail
