// A ROS 1 bag (v2.0) as a RecordingReader, through librosbag_storage: messages in record-time order.
#include <rosbag/view.h>

#include <map>

#include "bag_common.h"
#include "lion/io/bag_reader.h"
#include "recording_backends.h"

namespace lion::detail {
namespace {

class Ros1Recording : public RecordingReader {
 public:
  explicit Ros1Recording(const std::string& path) : path_(path) {
    openBagForReading(bag_, path);
    try {
      rosbag::View all(bag_);
      std::map<std::string, std::size_t> index;
      for (const rosbag::ConnectionInfo* c : all.getConnections()) {
        auto [it, fresh] = index.emplace(c->topic, topics_.size());
        if (fresh) {
          RecordingTopic t;
          t.name = c->topic;
          t.type = c->datatype;
          t.encoding = "ros1";
          t.definition = c->msg_def;
          t.definition_encoding = "ros1msg";
          topics_.push_back(std::move(t));
        } else if (topics_[it->second].type != c->datatype) {
          topics_[it->second].type += "|" + c->datatype;  // two types on one topic: decoding refuses it
        }
      }
      if (all.size() > 0) {
        span_.known = true;
        span_.start_ns = static_cast<std::int64_t>(all.getBeginTime().toNSec());
        span_.end_ns = static_cast<std::int64_t>(all.getEndTime().toNSec());
      }
      for (RecordingTopic& t : topics_) {
        rosbag::View v(bag_, rosbag::TopicQuery(t.name));
        t.message_count = v.size();
        t.count_known = true;
      }
    } catch (const BagError&) {
      throw;
    } catch (const std::exception& e) {
      throw BagError("bag '" + path + "': cannot be indexed (corrupted?): " + e.what());
    }
  }

  RecordingFormat format() const override { return RecordingFormat::kRos1Bag; }
  std::string describe() const override { return "ROS 1 bag"; }
  const std::vector<RecordingTopic>& topics() const override { return topics_; }
  RecordingSpan span() const override { return span_; }

  void selectTopics(const std::set<std::size_t>& topics) override {
    selected_.clear();
    for (std::size_t i : topics) selected_.push_back(topics_.at(i).name);
  }

  bool next(RecordedMessage& out) override {
    if (!view_) start();
    if (it_ == view_->end()) return false;
    const rosbag::MessageInstance& m = *it_;
    ++count_;
    try {
      out.topic = index_.at(m.getTopic());
      out.log_time_ns = static_cast<std::int64_t>(m.getTime().toNSec());
      out.data = serializedBytes(m);
    } catch (const std::exception& e) {
      throw BagError("bag '" + path_ + "', topic " + m.getTopic() + ", message #" + std::to_string(count_) +
                     ": cannot be read (corrupted bag?): " + e.what());
    }
    try {
      ++it_;
    } catch (const std::exception& e) {
      throw BagError("bag '" + path_ + "': cannot step past message #" + std::to_string(count_) +
                     " (corrupted bag?): " + e.what());
    }
    return true;
  }

 private:
  void start() {
    for (std::size_t i = 0; i < topics_.size(); ++i) index_[topics_[i].name] = i;
    try {
      view_ = selected_.empty() ? std::make_unique<rosbag::View>(bag_)
                                : std::make_unique<rosbag::View>(bag_, rosbag::TopicQuery(selected_));
      it_ = view_->begin();
    } catch (const std::exception& e) {
      throw BagError("bag '" + path_ + "': cannot be indexed (corrupted?): " + e.what());
    }
  }

  std::string path_;
  rosbag::Bag bag_;
  std::vector<RecordingTopic> topics_;
  RecordingSpan span_;
  std::vector<std::string> selected_;
  std::map<std::string, std::size_t> index_;
  std::unique_ptr<rosbag::View> view_;
  rosbag::View::iterator it_;
  std::size_t count_ = 0;
};

}  // namespace

std::unique_ptr<RecordingReader> openRos1Recording(const std::string& path) {
  return std::make_unique<Ros1Recording>(path);
}

}  // namespace lion::detail
