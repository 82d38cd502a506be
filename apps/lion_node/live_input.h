#pragma once
/// lion_node's input between threads (ROS-free, unit-tested in tests/ros/): subscriber
/// callbacks push() messages into the reorder buffer; the worker thread drains it as a
/// MessageSource, so the node runs the same feed loop (lion/pipeline/feed.h) as `lion run`.
///
/// next() blocks until the buffer releases a message or stop() is called (then it returns
/// false). While it waits it wakes every poll_period and calls on_poll (the node's periodic
/// ~health); after idle_flush without input it releases what the buffer still holds (the
/// end of a bag, a stalled driver).
#include <chrono>
#include <condition_variable>
#include <functional>
#include <mutex>

#include "lion/core/sensor_message.h"
#include "reorder_buffer.h"

namespace lion::node {

struct LiveInputOptions {
  ReorderOptions reorder;
  double idle_flush = 0.5;      ///< release held messages after this long without input [s wall]
  double poll_period = 0.02;    ///< next() wakes at least this often while waiting [s wall]
};

/// What publishHealth reports about the input.
struct LiveInputState {
  ReorderStats stats;
  std::size_t held = 0, queued = 0, queued_scans = 0;
  bool any_input = false;
  std::chrono::steady_clock::time_point last_input;
};

class LiveInput : public MessageSource {
 public:
  using WallClock = std::chrono::steady_clock;
  explicit LiveInput(LiveInputOptions options);

  /// Any thread. Returns false when the buffer dropped the message (out of order).
  bool push(SensorMessage msg);
  /// Ends next() (now or at its next wake-up) with false.
  void stop();
  /// The consumer thread.
  bool next(SensorMessage& out) override;
  /// Called from next() on the consumer thread, at each wake-up, without the lock held.
  std::function<void()> on_poll;

  LiveInputState state() const;

 private:
  LiveInputOptions options_;
  mutable std::mutex mutex_;
  std::condition_variable cv_;
  ReorderBuffer buffer_;              ///< guarded by mutex_
  WallClock::time_point last_input_;  ///< guarded by mutex_
  bool any_input_ = false;            ///< guarded by mutex_
  bool stop_ = false;                 ///< guarded by mutex_
};

}  // namespace lion::node
