// Bounded reordering buffer of lion_node (see reorder_buffer.h).
#include "reorder_buffer.h"

#include <algorithm>
#include <cmath>

namespace lion::node {
namespace {

std::int64_t toNs(double t) { return static_cast<std::int64_t>(std::llround(t * 1e9)); }
std::size_t index(SensorMessage::Kind k) { return static_cast<std::size_t>(k); }

struct Later {
  template <class H>
  bool operator()(const H& a, const H& b) const {
    return a.stamp_ns != b.stamp_ns ? a.stamp_ns > b.stamp_ns : a.seq > b.seq;
  }
};

}  // namespace

ReorderBuffer::ReorderBuffer(ReorderOptions options)
    : options_(options), window_ns_(toNs(std::max(0.0, options.window))) {}

bool ReorderBuffer::push(SensorMessage msg) {
  const std::size_t k = index(msg.kind);
  ++stats_.received[k];
  const std::int64_t ns = toNs(msg.t);
  if (any_stream_[k] && ns <= last_stream_ns_[k]) {
    ++stats_.dropped_out_of_order;
    return false;
  }
  if (any_released_ && ns < last_released_ns_) {
    // Missed the window, but still in order for its own stream: released at once.
    ++stats_.late;
    any_stream_[k] = true;
    last_stream_ns_[k] = ns;
    enqueue(std::move(msg));
    return true;
  }
  newest_ns_ = any_ ? std::max(newest_ns_, ns) : ns;
  any_ = true;
  held_.push_back({ns, seq_++, std::move(msg)});
  std::push_heap(held_.begin(), held_.end(), Later());
  stats_.max_held_seen = std::max(stats_.max_held_seen, held_.size());
  releaseReady();
  return true;
}

void ReorderBuffer::flush() {
  while (!held_.empty()) releaseTop();
}

bool ReorderBuffer::pop(SensorMessage& out) {
  if (ready_.empty()) return false;
  out = std::move(ready_.front());
  ready_.pop_front();
  if (out.kind == SensorMessage::Kind::kLidar) --queued_scans_;
  return true;
}

void ReorderBuffer::releaseReady() {
  while (!held_.empty() && held_.front().stamp_ns <= newest_ns_ - window_ns_) releaseTop();
  while (held_.size() > options_.max_held) {
    ++stats_.forced_releases;
    releaseTop();
  }
}

void ReorderBuffer::releaseTop() {
  std::pop_heap(held_.begin(), held_.end(), Later());
  Held h = std::move(held_.back());
  held_.pop_back();
  const std::size_t k = index(h.msg.kind);
  if (any_stream_[k] && h.stamp_ns <= last_stream_ns_[k]) {  // a duplicate held in the same window
    ++stats_.dropped_out_of_order;
    return;
  }
  any_stream_[k] = true;
  last_stream_ns_[k] = h.stamp_ns;
  any_released_ = true;
  last_released_ns_ = std::max(last_released_ns_, h.stamp_ns);
  enqueue(std::move(h.msg));
}

void ReorderBuffer::enqueue(SensorMessage msg) {
  ++stats_.released;
  const bool scan = msg.kind == SensorMessage::Kind::kLidar;
  ready_.push_back(std::move(msg));
  if (scan && ++queued_scans_ > options_.max_queued_scans) {
    auto oldest = std::find_if(ready_.begin(), ready_.end(),
                               [](const SensorMessage& m) { return m.kind == SensorMessage::Kind::kLidar; });
    ready_.erase(oldest);
    --queued_scans_;
    ++stats_.dropped_overload;
  }
  stats_.max_queued_seen = std::max(stats_.max_queued_seen, ready_.size());
}

}  // namespace lion::node
