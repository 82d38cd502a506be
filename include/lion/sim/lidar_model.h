#pragma once
/// Simulated lidar: spinning presets (VLP-16, OS1-64, OS0-64, OS0-128, HDL-64E) and the
/// Livox Mid-360 (`livox-mid360`: 4 lines, a non-repetitive pattern, lion/sim/livox_pattern.h).
///
/// Timing: the head turns at rate * (1 + e) revolutions per second (e drawn per run, a
/// free-running motor) and fires a column every firing_period seconds (VLP-16: 55.296 us,
/// all 16 lasers of a column at the column's time; OS1-64: 1 / (1024 rate)). A sweep is
/// the set of columns whose encoder angle lies in one revolution [0, 2 pi): the column
/// azimuths therefore differ from sweep to sweep. The scan stamp is the time of the
/// sweep's first column (sweep start, as the Velodyne driver stamps); each point carries
/// dt = its column's firing time - stamp, in [0, 1 / rate).
///
/// livox-mid360: a column is one firing of the 4 lines every 20 us, each line along its own
/// direction of LivoxMid360Pattern at the firing time (ring = line 0..3); a frame is the set
/// of firings in one 1 / rate window of the device clock (the same sweep bookkeeping: the
/// "revolutions" count frames), stamped with its first firing. Mixed pixels pair consecutive
/// firings of a line only (no vertical neighbours in a non-repetitive pattern).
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
  std::string model = "vlp16";          ///< vlp16 | os1-64 | os0-64 | os0-128 | hdl64 | livox-mid360
  double rate = 10.0;                   ///< nominal revolutions per second [Hz]
  double rate_error_sigma = 0.002;      ///< per-run fractional motor speed error std [-]
  double min_range = 0.4;               ///< [m]
  double max_range = 0.0;               ///< [m] (0: the model's, VLP-16 100 m, OS1-64 120 m, OS0 50 m, HDL-64E 120 m, Mid-360 70 m)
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

  // Field error sources (docs/modules/sim-field.md, "## Lidar"). Every one defaults to off;
  // each draws from its own random stream, so switching one on leaves the others' draws alone.
  // lidar-intrinsics: per-laser calibration errors, drawn once per run (each ring's beam is
  // cast along nominal + error and reported along the nominal direction).
  double laser_elevation_error_deg = 0.0;  ///< per-laser elevation error std [deg]
  double laser_azimuth_error_deg = 0.0;    ///< per-laser azimuth error std [deg]
  double laser_range_offset = 0.0;         ///< per-laser residual range offset std [m]
  // lidar-mixed-pixels: a beam whose footprint straddles a depth step returns a mix.
  double beam_divergence_h = 0.0;          ///< full horizontal beam divergence [rad] (0: off)
  double beam_divergence_v = 0.0;          ///< full vertical beam divergence [rad] (0: no vertical mixing)
  /// Depth steps shorter than this merge into one echo at the energy-weighted range (a point
  /// in mid-air); longer ones give two echoes and the strongest is reported [m].
  double mixed_pixel_merge_distance = 1.0;
  // lidar-range-bias: SNR-dependent noise, low-SNR range walk, grazing-incidence bias.
  /// Range noise std grows with low SNR (Ouster OS1 shape: x1 above SNR 250, x2 at 100,
  /// x6.7 at 12) over range_noise, the high-SNR floor.
  bool snr_range_noise = false;
  /// SNR of a return at the detection limit (reflectivity * cos(incidence) =
  /// detection_reflectivity at max_range); SNR scales with reflectivity * cos / range^2 [-].
  double snr_at_detection = 10.0;
  double range_walk = 0.0;                 ///< low-SNR bias, reads long: 0 at SNR >= 250, this at SNR 12 (log scale) [m]
  double grazing_bias = 0.0;               ///< grazing returns read short by grazing_bias * range * tan(incidence) [rad]
  // lidar-dust: dust clouds (bursts) and drips close to the sensor.
  double dust_rate = 0.0;                  ///< dust-cloud onset rate while standing [1/s]
  double dust_rate_per_metre = 0.0;        ///< extra onset rate per metre driven (clouds raised by the robot) [1/m]
  double dust_duration = 2.0;              ///< mean duration of a cloud (exponential) [s]
  double dust_sector = 1.0;                ///< azimuth width of a cloud, centred at a random azimuth [rad]
  double dust_density = 0.3;               ///< probability that a beam through the cloud is blocked by it [-]
  double dust_min_range = 0.3;             ///< [m]
  double dust_max_range = 3.0;             ///< [m]
  double drip_points = 0.0;                ///< mean spurious drip returns per scan (0.3 to 1.5 m) [-]
  // lidar-dark-surfaces: persistent patches (3D value noise of the hit position, cells of
  // surface_patch_size) that are dark (reflectivity scaled down) or wet (specular floor).
  double dark_patch_fraction = 0.0;        ///< fraction of the surface area in dark patches [-]
  double dark_reflectivity_scale = 0.1;    ///< reflectivity factor in a dark patch [-]
  double wet_patch_fraction = 0.0;         ///< fraction of the floor area in wet (specular) patches [-]
  double wet_max_incidence = 0.35;         ///< a wet patch returns only below this incidence angle [rad]
  double surface_patch_size = 2.0;         ///< value-noise cell size of the patches [m]
  // lidar-clock: the lidar clock against the IMU's (host-receipt stamping, no PTP / PPS).
  double time_offset = 0.0;                ///< header stamp and point times = true time + time_offset [s]
  double stamp_jitter = 0.0;               ///< per-packet stamp jitter std (each packet of columns) [s]
  int packet_columns = 0;                  ///< columns per data packet (0: the model's: VLP-16 24, HDL-64E 6, Ouster 16)

  template <class V>
  void visit(V& v) {
    v("model", model, cfg::oneOf({"vlp16", "os1-64", "os0-64", "os0-128", "hdl64", "livox-mid360"}));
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
    v("laser_elevation_error_deg", laser_elevation_error_deg, cfg::range(0.0, 2.0));
    v("laser_azimuth_error_deg", laser_azimuth_error_deg, cfg::range(0.0, 2.0));
    v("laser_range_offset", laser_range_offset, cfg::range(0.0, 0.5));
    v("beam_divergence_h", beam_divergence_h, cfg::range(0.0, 0.05));
    v("beam_divergence_v", beam_divergence_v, cfg::range(0.0, 0.05));
    v("mixed_pixel_merge_distance", mixed_pixel_merge_distance, cfg::range(0.0, 100.0));
    v("snr_range_noise", snr_range_noise);
    v("snr_at_detection", snr_at_detection, cfg::range(1.0, 1.0e4));
    v("range_walk", range_walk, cfg::range(0.0, 1.0));
    v("grazing_bias", grazing_bias, cfg::range(0.0, 0.05));
    v("dust_rate", dust_rate, cfg::range(0.0, 100.0));
    v("dust_rate_per_metre", dust_rate_per_metre, cfg::range(0.0, 100.0));
    v("dust_duration", dust_duration, cfg::range(0.01, 1000.0));
    v("dust_sector", dust_sector, cfg::range(0.01, 6.283185307179586));
    v("dust_density", dust_density, cfg::range(0.0, 1.0));
    v("dust_min_range", dust_min_range, cfg::range(0.0, 100.0));
    v("dust_max_range", dust_max_range, cfg::range(0.0, 100.0));
    v("drip_points", drip_points, cfg::range(0.0, 10000.0));
    v("dark_patch_fraction", dark_patch_fraction, cfg::range(0.0, 1.0));
    v("dark_reflectivity_scale", dark_reflectivity_scale, cfg::range(0.0, 1.0));
    v("wet_patch_fraction", wet_patch_fraction, cfg::range(0.0, 1.0));
    v("wet_max_incidence", wet_max_incidence, cfg::range(0.0, 1.5707963267948966));
    v("surface_patch_size", surface_patch_size, cfg::range(0.05, 1000.0));
    v("time_offset", time_offset, cfg::range(-0.05, 0.05));
    v("stamp_jitter", stamp_jitter, cfg::range(0.0, 0.01));
    v("packet_columns", packet_columns, cfg::range(0, 100000));
  }
  std::string validate() const;
};

/// Fixed geometry of a lidar model.
struct LidarSpec {
  std::string name;
  std::vector<double> elevations;       ///< [rad], index = ring (0 lowest); livox-mid360: one entry per line (its mean elevation; the beams follow the pattern)
  double firing_period = 0.0;           ///< column period [s]
  double max_range = 100.0;             ///< [m]
  int packet_columns = 1;               ///< columns per data packet (VLP-16: 12 blocks x 2 firings = 24)
  bool livox_pattern = false;           ///< beam directions from LivoxMid360Pattern (not ring elevation x encoder azimuth)
};
/// columns > 0 overrides the model's firing period with 1 / (columns * rate).
LidarSpec lidarSpec(const std::string& model, double rate, int columns = 0);

/// Reflectivity in [0, 1] of a material (drives detection range and intensity).
double reflectivity(Material m);

/// Corner values of the last value-noise cell evaluated (lidar-dark-surfaces).
struct NoiseCell {
  bool valid = false;
  long long ix = 0, iy = 0, iz = 0;
  double v[2][2][2] = {};
};

class LidarModel {
 public:
  /// Sweeps start at or after t_start. Throws std::invalid_argument for a bad config.
  LidarModel(const LidarModelConfig& config, const Pose& T_B_L, std::uint64_t seed, double t_start);

  /// Stamp of the next complete sweep as reported (sweep start + time_offset + the stamp
  /// jitter of its first packet) [s]: the message time of the scan.
  double nextStamp() const;
  double nextSweepEnd() const;              ///< firing time of its last column [s]
  /// Simulates the next sweep from the body pose T_M_B(t) in the mesh frame.
  LidarScan nextSweep(const World& world, const std::function<Pose(double)>& T_M_B);

  const LidarSpec& spec() const { return spec_; }
  double revolutionsPerSecond() const { return rev_rate_; }
  std::size_t raysCast() const { return rays_cast_; }
  /// The per-run per-laser errors (lidar-intrinsics), index = ring: [rad], [rad], [m].
  const std::vector<double>& laserElevationErrors() const { return d_el_; }
  const std::vector<double>& laserAzimuthErrors() const { return d_az_; }
  const std::vector<double>& laserRangeOffsets() const { return d_range_; }
  /// True when the point at p_M lies in a dark (lidar-dark-surfaces) patch; `wet` when in a
  /// wet one (applied to floors only: normal_z > 0.7).
  bool inDarkPatch(const Vec3& p_M) const;
  bool inWetPatch(const Vec3& p_M) const;
  /// Stamp jitter of the packet holding column k (lidar-clock) [s].
  double packetJitter(long long k) const;
  bool dustActive() const { return dust_active_; }

 private:
  double firingTime(long long k) const { return t_ref_ + phase_ + static_cast<double>(k) * spec_.firing_period; }
  double revolutions(long long k) const { return r0_ + rev_rate_ * (phase_ + static_cast<double>(k) * spec_.firing_period); }
  long long firstColumnOf(long long sweep) const;
  /// lidar-dark-surfaces flags of the hit h of ray (kWetPatch: no return, kDarkPatch: dark).
  static constexpr std::uint8_t kWetPatch = 1, kDarkPatch = 2;
  std::uint8_t patchFlags(const Ray& ray, const RayHit& h, double cos_wet_max) const;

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
  std::vector<double> ray_az_;       ///< livox_pattern: nominal azimuth of ray c * n_rings + r [rad]
  std::vector<Pose, Eigen::aligned_allocator<Pose>> col_T_L0_L_;  ///< motion_compensated: column pose in L(stamp)
  // Field error sources (each its own stream, see the config).
  std::uint64_t seed_ = 0;
  std::vector<double> d_el_, d_az_, d_range_;   ///< lidar-intrinsics, per ring
  Rng mixed_rng_, dust_rng_;
  std::vector<float> mixed_range_;              ///< lidar-mixed-pixels: range per cast ray (< 0: unchanged)
  std::vector<float> mixed_f_;                  ///< footprint fraction on the other surface of that ray
  std::vector<float> spurious_;                 ///< lidar-dust: spurious return range per ray (< 0: none)
  std::vector<std::uint8_t> patch_flags_;       ///< lidar-dark-surfaces: patchFlags() per cast ray
  bool dust_active_ = false;
  double dust_az_ = 0.0;                        ///< azimuth of the cloud's centre in L [rad]
  double dark_threshold_ = 2.0, wet_threshold_ = 2.0;  ///< value-noise thresholds (> 1: no patch)
  std::uint64_t dark_seed_ = 0, wet_seed_ = 0, clock_seed_ = 0;
  mutable NoiseCell dark_cache_, wet_cache_;    ///< last cell of each patch field (not thread-safe, as the model)
};

}  // namespace lion::sim
