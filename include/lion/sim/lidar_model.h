#pragma once
/// Simulated spinning lidar (presets: VLP-16, OS1-64, OS0-64, OS0-128, HDL-64E).
///
/// Timing: the head turns at rate * (1 + e) revolutions per second (e drawn per run, a
/// free-running motor) and fires a column every firing_period seconds (VLP-16: 55.296 us,
/// all 16 lasers of a column at the column's time; OS1-64: 1 / (1024 rate)). A sweep is
/// the set of columns whose encoder angle lies in one revolution [0, 2 pi): the column
/// azimuths therefore differ from sweep to sweep. The scan stamp is the time of the
/// sweep's first column (sweep start, as the Velodyne driver stamps); each point carries
/// dt = its column's firing time - stamp, in [0, 1 / rate).
///
/// Geometry: each column is cast from the lidar pose at its own firing time,
/// T_M_L(t) = T_M_B(t) * T_B_L (motion distortion), with a small beam-angle jitter; the
/// reported point is range (+ noise) along the nominal beam direction. Returns closer than
/// min_range or blocked by the robot body (a box in B) are dropped; so are, with a
/// probability that grows with range, returns beyond the detection range of the surface
/// (max_range * sqrt(reflectivity * cos(incidence) / detection_reflectivity), capped at
/// max_range): grazing and far returns drop out. Intensity follows reflectivity and incidence.
///
/// Motion-compensated output (motion_compensated: true, KITTI style): every point is
/// expressed in the lidar frame at the scan stamp (the sweep start), p_L0 = T_M_L(stamp)^-1
/// T_M_L(t_column) p_Lcolumn, using the exact ground-truth motion; every dt is 0 and the scan's
/// time_source is PointTimeSource::kNone (the bag's cloud then has no per-point time field).
#include <Eigen/Core>
#include <functional>
#include <string>
#include <vector>

#include "lion/config/field.h"
#include "lion/core/types.h"
#include "lion/sim/random.h"
#include "lion/sim/world.h"

namespace lion::sim {

struct LidarModelConfig : cfg::Section {
  std::string model = "vlp16";          ///< vlp16 | os1-64 | os0-64 | os0-128 | hdl64
  double rate = 10.0;                   ///< nominal revolutions per second [Hz]
  double rate_error_sigma = 0.002;      ///< per-run fractional motor speed error std [-]
  double min_range = 0.4;               ///< [m]
  double max_range = 0.0;               ///< [m] (0: the model's, VLP-16 100 m, OS1-64 120 m, OS0 50 m, HDL-64E 120 m)
  /// Columns (firings) per revolution (0: the model's: VLP-16 and HDL-64E fire at a fixed
  /// period, 55.296 us and 48 us; the Ouster presets 1024 per revolution). When set, a column
  /// is fired every 1 / (columns * rate) s.
  int columns = 0;
  double range_noise = 0.03;            ///< range noise std [m]
  double beam_jitter = 0.0002;          ///< beam angle jitter std [rad] (about 0.01 deg)
  double dropout = 0.005;               ///< probability that any return is lost [-]
  double detection_reflectivity = 0.25; ///< reflectivity * cos(incidence) that reaches max_range [-]
  bool mask_body = true;                ///< drop returns blocked by the robot body box
  std::vector<double> body_min{-0.55, -0.35, -0.45};  ///< body box corner in B [m]
  std::vector<double> body_max{0.55, 0.35, 0.05};     ///< body box corner in B [m]
  bool noiseless = false;               ///< no range noise, jitter or random dropouts
  /// Deskewed output: points in the lidar frame at the scan stamp, no per-point time.
  bool motion_compensated = false;

  template <class V>
  void visit(V& v) {
    v("model", model, cfg::oneOf({"vlp16", "os1-64", "os0-64", "os0-128", "hdl64"}));
    v("rate", rate, cfg::range(1.0, 50.0));
    v("rate_error_sigma", rate_error_sigma, cfg::range(0.0, 0.1));
    v("min_range", min_range, cfg::nonNegative());
    v("max_range", max_range, cfg::nonNegative());
    v("columns", columns, cfg::range(0, 100000));
    v("range_noise", range_noise, cfg::range(0.0, 1.0));
    v("beam_jitter", beam_jitter, cfg::range(0.0, 0.05));
    v("dropout", dropout, cfg::range(0.0, 1.0));
    v("detection_reflectivity", detection_reflectivity, cfg::range(0.01, 10.0));
    v("mask_body", mask_body);
    v("body_min", body_min, cfg::ofSize(3));
    v("body_max", body_max, cfg::ofSize(3));
    v("noiseless", noiseless);
    v("motion_compensated", motion_compensated);
  }
  std::string validate() const;
};

/// Fixed geometry of a lidar model.
struct LidarSpec {
  std::string name;
  std::vector<double> elevations;       ///< [rad], index = ring (0 lowest)
  double firing_period = 0.0;           ///< column period [s]
  double max_range = 100.0;             ///< [m]
};
/// columns > 0 overrides the model's firing period with 1 / (columns * rate).
LidarSpec lidarSpec(const std::string& model, double rate, int columns = 0);

/// Reflectivity in [0, 1] of a material (drives detection range and intensity).
double reflectivity(Material m);

class LidarModel {
 public:
  /// Sweeps start at or after t_start. Throws std::invalid_argument for a bad config.
  LidarModel(const LidarModelConfig& config, const Pose& T_B_L, std::uint64_t seed, double t_start);

  double nextStamp() const;                 ///< stamp (start) of the next complete sweep [s]
  double nextSweepEnd() const;              ///< firing time of its last column [s]
  /// Simulates the next sweep from the body pose T_M_B(t) in the mesh frame.
  LidarScan nextSweep(const World& world, const std::function<Pose(double)>& T_M_B);

  const LidarSpec& spec() const { return spec_; }
  double revolutionsPerSecond() const { return rev_rate_; }
  std::size_t raysCast() const { return rays_cast_; }

 private:
  double firingTime(long long k) const { return t_ref_ + phase_ + static_cast<double>(k) * spec_.firing_period; }
  double revolutions(long long k) const { return r0_ + rev_rate_ * (phase_ + static_cast<double>(k) * spec_.firing_period); }
  long long firstColumnOf(long long sweep) const;

  LidarModelConfig config_;
  LidarSpec spec_;
  Pose T_B_L_;
  Rng rng_;
  double t_ref_ = 0.0, phase_ = 0.0, r0_ = 0.0, rev_rate_ = 10.0, max_range_ = 100.0;
  long long sweep_ = 1;
  std::size_t rays_cast_ = 0;
  std::vector<Ray> rays_;            ///< reused per sweep (no allocations in the steady state)
  std::vector<RayHit> hits_;
  std::vector<Eigen::Vector3f> dir_L_;
  std::vector<float> col_dt_;
  std::vector<Pose, Eigen::aligned_allocator<Pose>> col_T_L0_L_;  ///< motion_compensated: column pose in L(stamp)
};

}  // namespace lion::sim
