#pragma once
/// The bounded reordering buffer between lion_node's subscribers and the estimator
/// (ROS-free, unit-tested in tests/ros/).
///
/// Messages of the three topics arrive over separate connections, slightly out of stamp
/// order. push() holds each one until a message stamped `window` later has arrived (or the
/// buffer holds `max_held`), then releases it, in (stamp, arrival) order, to a FIFO that
/// the estimator thread drains with pop(). flush() releases everything (end of data).
///
/// Policies, each counted in Stats:
///  - late: a message older than one already released (it missed the window) is still
///    released, at once, when it is newer than the last released message of its own
///    stream: the estimator needs each stream ordered, and handles a lidar scan that
///    arrives after the IMU (a driver that stamps the sweep start and publishes at its end).
///  - out of order: a message not newer than the last released one of its own stream
///    (duplicate or going back in time) is dropped.
///  - overload: when the estimator falls behind and more than `max_queued_scans` lidar
///    scans wait in the released FIFO, the oldest waiting scan is dropped. IMU and wheel
///    messages are never dropped for overload (they are cheap; the IMU carries the
///    odometry output), so what piles up is bounded by max_queued_scans scan periods.
#include <cstddef>
#include <cstdint>
#include <deque>
#include <vector>

#include "lion/core/sensor_message.h"

namespace lion::node {

struct ReorderOptions {
  double window = 0.1;                ///< hold time, in stamp time [s]
  std::size_t max_held = 20000;       ///< messages held in the window at most (oldest released first)
  std::size_t max_queued_scans = 5;   ///< released scans waiting for the estimator, at most
};

struct ReorderStats {
  std::size_t received[3] = {0, 0, 0};   ///< per SensorMessage::Kind (imu, lidar, wheel)
  std::size_t released = 0;
  std::size_t late = 0;                  ///< released out of global order (missed the window)
  std::size_t dropped_out_of_order = 0;  ///< not newer than its own stream's last released
  std::size_t dropped_overload = 0;      ///< lidar scans skipped because the estimator fell behind
  std::size_t forced_releases = 0;       ///< released early because max_held was reached
  std::size_t max_held_seen = 0;
  std::size_t max_queued_seen = 0;       ///< longest released FIFO seen
};

class ReorderBuffer {
 public:
  explicit ReorderBuffer(ReorderOptions options = {});

  /// Takes a message (its stamp is msg.t). Returns false when it was dropped (out of order).
  bool push(SensorMessage msg);
  /// Releases every held message (end of data, or no data for a while).
  void flush();
  /// The next released message, in order; false when none is ready.
  bool pop(SensorMessage& out);

  std::size_t held() const { return held_.size(); }
  std::size_t queued() const { return ready_.size(); }
  std::size_t queuedScans() const { return queued_scans_; }
  const ReorderStats& stats() const { return stats_; }
  const ReorderOptions& options() const { return options_; }

 private:
  struct Held {
    std::int64_t stamp_ns = 0;
    std::uint64_t seq = 0;
    SensorMessage msg;
  };
  void releaseReady();
  void releaseTop();
  void enqueue(SensorMessage msg);

  ReorderOptions options_;
  std::int64_t window_ns_ = 0;
  std::vector<Held> held_;                 ///< min-heap on (stamp, seq)
  std::deque<SensorMessage> ready_;        ///< released, waiting for pop()
  std::size_t queued_scans_ = 0;
  std::uint64_t seq_ = 0;
  bool any_ = false, any_released_ = false;
  std::int64_t newest_ns_ = 0, last_released_ns_ = 0;
  bool any_stream_[3] = {false, false, false};
  std::int64_t last_stream_ns_[3] = {0, 0, 0};  ///< last released (or held) stamp per stream
  ReorderStats stats_;
};

}  // namespace lion::node
