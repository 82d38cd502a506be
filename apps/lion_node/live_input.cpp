#include "live_input.h"

#include <utility>

namespace lion::node {

LiveInput::LiveInput(LiveInputOptions options) : options_(options), buffer_(options.reorder) {}

bool LiveInput::push(SensorMessage msg) {
  bool kept = false;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    kept = buffer_.push(std::move(msg));
    last_input_ = WallClock::now();
    any_input_ = true;
  }
  cv_.notify_one();
  return kept;
}

void LiveInput::stop() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  cv_.notify_all();
}

bool LiveInput::next(SensorMessage& out) {
  const auto poll = std::chrono::duration<double>(options_.poll_period);
  const auto idle_flush = std::chrono::duration<double>(options_.idle_flush);
  while (true) {
    if (on_poll) on_poll();
    std::unique_lock<std::mutex> lock(mutex_);
    cv_.wait_for(lock, poll, [this] { return stop_ || buffer_.queued() > 0; });
    if (stop_) return false;
    if (buffer_.queued() == 0 && buffer_.held() > 0 && WallClock::now() - last_input_ > idle_flush) buffer_.flush();
    if (buffer_.pop(out)) return true;
  }
}

LiveInputState LiveInput::state() const {
  std::lock_guard<std::mutex> lock(mutex_);
  LiveInputState s;
  s.stats = buffer_.stats();
  s.held = buffer_.held();
  s.queued = buffer_.queued();
  s.queued_scans = buffer_.queuedScans();
  s.any_input = any_input_;
  s.last_input = last_input_;
  return s;
}

}  // namespace lion::node
