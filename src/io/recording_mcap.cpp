// An MCAP file as a RecordingReader (our McapReader): messages in file order; channels of
// one topic merged into one RecordingTopic.
#include <map>

#include "lion/io/bag_reader.h"
#include "lion/io/mcap_reader.h"
#include "recording_backends.h"

namespace lion::detail {
namespace {

std::string compressionNote(const McapReadReport& r) {
  std::string s = "MCAP";
  if (!r.profile.empty()) s += ", profile " + r.profile;
  s += r.has_summary ? ", with summary" : ", no summary (read linearly)";
  return s;
}

class McapRecording : public RecordingReader {
 public:
  explicit McapRecording(const std::string& path) : path_(path) {
    try {
      reader_ = std::make_unique<McapReader>(path);
      if (reader_->report().has_summary) {
        for (const auto& [id, ch] : reader_->channels()) addChannel(ch, reader_->schemas());
        if (reader_->report().has_statistics) {
          for (RecordingTopic& t : topics_) t.count_known = true;
          for (const auto& [id, n] : reader_->report().statistics.channel_message_counts) {
            auto it = channel_topic_.find(id);
            if (it != channel_topic_.end()) topics_[it->second].message_count += n;
          }
        }
      } else {
        prescan();
      }
    } catch (const McapError& e) {
      throw BagError(e.what());
    }
  }

  RecordingFormat format() const override { return RecordingFormat::kMcap; }
  std::string describe() const override { return compressionNote(reader_->report()); }
  const std::vector<RecordingTopic>& topics() const override { return topics_; }
  RecordingSpan span() const override {
    const McapReadReport& r = reader_->report();
    if (!r.has_statistics || r.statistics.message_count == 0) return {};
    return {true, static_cast<std::int64_t>(r.statistics.message_start_time),
            static_cast<std::int64_t>(r.statistics.message_end_time)};
  }
  void selectTopics(const std::set<std::size_t>& topics) override {
    selected_ = topics;
    // Chunks holding none of the selected topics' channels are stepped over unread.
    std::set<std::uint16_t> channels;
    for (const auto& [id, topic] : channel_topic_) {
      if (topics.count(topic) != 0) channels.insert(id);
    }
    reader_->skipChunksWithout(channels);  // empty (every topic, or none known): every chunk
  }

  bool next(RecordedMessage& out) override {
    McapMessage m;
    try {
      while (reader_->next(m)) {
        auto it = channel_topic_.find(m.channel_id);
        if (it == channel_topic_.end()) {  // a channel the summary did not list
          if (m.channel == nullptr) continue;
          addChannel(*m.channel, reader_->schemas());
          it = channel_topic_.find(m.channel_id);
        }
        if (!selected_.empty() && selected_.count(it->second) == 0) continue;
        out.topic = it->second;
        out.log_time_ns = static_cast<std::int64_t>(m.log_time);
        out.data = std::move(m.data);
        return true;
      }
    } catch (const McapError& e) {
      throw BagError(e.what());
    }
    return false;
  }

  std::vector<std::string> warnings() const override { return reader_->report().warnings; }
  std::vector<std::string> damage() const override {
    if (!reader_->report().truncated) return {};
    return {"mcap '" + path_ + "': truncated: " + reader_->report().truncation};
  }

 private:
  void addChannel(const McapChannel& ch, const std::map<std::uint16_t, McapSchema>& schemas) {
    const McapSchema* schema = nullptr;
    if (auto s = schemas.find(ch.schema_id); s != schemas.end()) schema = &s->second;
    auto [it, fresh] = topic_index_.emplace(ch.topic, topics_.size());
    if (fresh) {
      RecordingTopic t;
      t.name = ch.topic;
      t.type = schema ? schema->name : "";
      t.encoding = ch.message_encoding;
      if (schema) {
        t.definition.assign(schema->data.begin(), schema->data.end());
        t.definition_encoding = schema->encoding;
      }
      topics_.push_back(std::move(t));
    } else {
      RecordingTopic& t = topics_[it->second];
      const std::string type = schema ? schema->name : "";
      if (t.type != type) t.type += "|" + type;
      if (t.encoding != ch.message_encoding) t.encoding += "|" + ch.message_encoding;
    }
    channel_topic_[ch.id] = it->second;
  }

  /// No summary: one pass over the file for its channels and counts (the topics must be
  /// known before the first message is handed out).
  void prescan() {
    McapReader scan(path_);
    McapMessage m;
    std::map<std::uint16_t, std::uint64_t> counts;
    while (scan.next(m)) ++counts[m.channel_id];
    for (const auto& [id, ch] : scan.channels()) addChannel(ch, scan.schemas());
    for (RecordingTopic& t : topics_) t.count_known = true;
    for (const auto& [id, n] : counts) {
      auto it = channel_topic_.find(id);
      if (it != channel_topic_.end()) topics_[it->second].message_count += n;
    }
  }

  std::string path_;
  std::unique_ptr<McapReader> reader_;
  std::vector<RecordingTopic> topics_;
  std::map<std::string, std::size_t> topic_index_;
  std::map<std::uint16_t, std::size_t> channel_topic_;
  std::set<std::size_t> selected_;
};

}  // namespace

std::unique_ptr<RecordingReader> openMcapRecording(const std::string& path) {
  return std::make_unique<McapRecording>(path);
}

}  // namespace lion::detail
