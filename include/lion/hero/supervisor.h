#pragma once
/// The supervisor (the paper's HeRO): several odometry sources in, one continuous odometry
/// stream out. Each source has a SourceMonitor (its confidence tests); the output follows
/// the most preferred source that passes them. On a switch the output continues from the
/// last emitted pose by composing the new source's relative motion (no jump): out = C *
/// T_W_B(source), with the offset C fixed at the switch. Every switch is recorded with its
/// reason. A failing active source is left at once; a preferred source is taken back once
/// it has passed every test for recover_hold and the active one has been held min_hold.
///
/// Feed every output of every source with addOutput() in time order per source (the
/// sources share the IMU clock, so their outputs interleave by stamp); the supervised
/// output is emitted when the active source produces one newer than the last emission.
#include <deque>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "lion/config/hero_config.h"
#include "lion/core/types.h"
#include "lion/hero/source_monitor.h"

namespace lion::hero {

struct SwitchRecord {
  double t = 0.0;
  std::string from;     ///< "" for the start of the output
  std::string to;
  std::string reason;
};

struct SupervisedOutput {
  OdometryOutput odometry;   ///< in the supervisor's output frame (health: ERROR when no source passes)
  int source = -1;           ///< index of the source it came from
};

class Supervisor {
 public:
  /// Sources and tests from the config (hero.sources, in order of preference). Throws
  /// ConfigError / std::invalid_argument.
  explicit Supervisor(const HeroConfig& config);
  /// Explicit sources (name, tests), first = preferred; min_hold, recover_hold,
  /// startup_wait and continuity come from config.
  Supervisor(const HeroConfig& config, std::vector<std::pair<std::string, SourceTests>> sources);

  std::size_t numSources() const { return monitors_.size(); }
  /// Index of a source by name, or -1.
  int sourceIndex(const std::string& name) const;
  SourceMonitor& monitor(int source) { return monitors_.at(static_cast<std::size_t>(source)); }
  const SourceMonitor& monitor(int source) const { return monitors_.at(static_cast<std::size_t>(source)); }

  /// One output of a source. Returns the supervised output when this call emits one.
  std::optional<SupervisedOutput> addOutput(int source, const OdometryOutput& output);

  /// The active source (-1 before the output starts).
  int active() const { return active_; }
  const std::string& activeName() const;
  const std::vector<SwitchRecord>& switches() const { return switches_; }
  /// Seconds each source was the active one (by output time).
  const std::vector<double>& activeTime() const { return active_time_; }
  std::function<void(const SwitchRecord&)> on_switch;

 private:
  void decide(double t);
  void switchTo(int source, double t, const std::string& reason);
  /// Pose of a source at time t from its recent outputs (interpolated; clamped at the ends).
  std::optional<Pose> poseAt(int source, double t) const;
  Pose offsetFor(const Pose& T_out, const Pose& T_src) const;

  HeroConfig config_;
  std::vector<SourceMonitor> monitors_;
  std::vector<std::deque<OdometryOutput>> history_;
  std::vector<double> active_time_;
  std::vector<SwitchRecord> switches_;
  int active_ = -1;
  double active_since_ = 0.0;
  Pose C_ = Pose::Identity();                 ///< output = C_ * source pose
  std::optional<OdometryOutput> last_emitted_;
  std::optional<double> first_output_t_;
  bool all_failing_ = false;
};

}  // namespace lion::hero
