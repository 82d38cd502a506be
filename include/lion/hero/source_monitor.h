#pragma once
/// The confidence tests of one odometry source under the supervisor: output timeout,
/// required inputs with their timeouts (a lidar gap, an IMU gap), input failures reported
/// by the caller (NaN, saturation, empty scans), the source's own health, and for a lidar
/// source the kappa(A_tt) degeneracy test with hysteresis.
#include <array>
#include <optional>
#include <string>

#include "lion/config/hero_config.h"
#include "lion/core/types.h"

namespace lion::hero {

enum class SourceInput : std::uint8_t { kImu = 0, kLidar = 1, kWheel = 2 };
const char* toString(SourceInput input);

/// What a source's tests say at one time.
struct SourceVerdict {
  bool ok = false;
  std::string reason;        ///< why not ok ("" when ok)
};

struct SourceTests {
  double output_timeout = 0.1;
  /// Required inputs and their timeouts [s]; 0 = not required.
  std::array<double, 3> input_timeout = {0.0, 0.0, 0.0};
  bool uses_kappa = false;
  double kappa_high = 10.0;
  double kappa_low = 7.0;
};

/// The tests a source gets from the config: lion needs IMU and lidar and uses kappa; wio
/// needs IMU and wheel.
SourceTests sourceTestsFromConfig(HeroSource source, const HeroConfig& config);

class SourceMonitor {
 public:
  SourceMonitor(std::string name, SourceTests tests);

  const std::string& name() const { return name_; }
  /// The source produced an output at t with its own health state.
  void output(double t, HealthState health, const std::string& health_reason = "");
  /// A valid input arrived at t (it resets that input's timeout).
  void input(SourceInput kind, double t);
  /// An input failed at t (NaN, saturation, empty scan): the source fails until the next
  /// valid input of that kind.
  void inputFailure(SourceInput kind, double t, const std::string& what);
  /// kappa(A_tt) of a scan at t (hysteresis between kappa_low and kappa_high). aided: the
  /// source constrained the scan's degenerate direction otherwise (LION's wheel factor), so
  /// the scan never counts as degenerate.
  void kappa(double t, double value, bool aided = false);

  /// Runs every test at time t.
  SourceVerdict evaluate(double t) const;
  /// Time since which the source has passed every test, as of the last update() call.
  std::optional<double> healthySince() const { return healthy_since_; }
  /// Re-evaluates at t and tracks healthySince(); returns the verdict.
  SourceVerdict update(double t);

  bool degenerate() const { return degenerate_; }
  double lastKappa() const { return last_kappa_; }
  std::optional<double> lastOutputTime() const { return last_output_; }

 private:
  std::string name_;
  SourceTests tests_;
  std::optional<double> last_output_;
  HealthState health_ = HealthState::kInitializing;
  std::string health_reason_;
  std::array<std::optional<double>, 3> last_input_{};
  std::array<std::string, 3> input_failure_{};
  bool degenerate_ = false;
  double last_kappa_ = 0.0;
  std::optional<double> healthy_since_;
};

}  // namespace lion::hero
