#pragma once
/// The lidar-IMU time offset from rotations: the lidar's rotation between two registered
/// scans against the gyroscope over the same interval moved by the offset (a hand-eye
/// alignment in time, the rotational idea of LI-Init, run online through the recording).
///
/// Convention: t_imu = t_lidar_stamp + td (extrinsics.time_offset). The lidar frame's
/// rotation over [s1, s2] of the IMU clock, from the gyroscope with bias b_g removed:
///   Q(s1, s2) = R_L_B R_B(s1)^T R_B(s2) R_B_L,  R_B from the readings (trapezoidal)
/// A registered scan (reference time t = its end, lidar clock) was deskewed with the offset
/// o applied at the time (the IMU over [. + o]) while its points were taken at [. + td]. A
/// point taken at u then sits rotated by Q(t + o, u + td) Q(u + o, t + o) against the frame
/// of t + o; the registration returns the frame of t + o turned by the points' mean of that,
///   D = Exp(sum_j w_j Log(Q(t + o, u_j + td) Q(u_j + o, t + o))),  u_j = t - lag_j - dc,
/// over the scan's point-time bins j (share w_j, time lag_j before the end), dc one shift
/// for all scans (the registration does not weight every point alike). At o = td, D = I.
/// One pair (a, b) of consecutive registered scans with measured rotation R_La_Lb:
///   r = Log((D_a^T Q(t_a + o_a, t_b + o_b) D_b)^T R_La_Lb)  in R^3
/// so a scan deskewed with a wrong offset still informs the right one. Unknowns
/// x = [td, dc, b_g]; dr/dtd and dr/ddc by central differences of the exact residual,
/// dr/db_g ~ (t_b - t_a) R_L_B to first order (it ignores the rotation by D and Q, so the bias
/// is estimated approximately; it is a nuisance here).
///
/// Noise: per lidar axis, sigma_r from the residuals (1.4826 MAD), Huber at 3 sigma, plus
/// the model's own error: kModelError of the offset's effect J_td (o - td) on each pair (the
/// registrations of a ground robot's vibrating roll and pitch follow the deskew only in
/// part). The prior (extrinsics.time_offset, time_offset_sigma) and dc's (0 +- 30 ms) enter
/// the normal equations, so the estimate is the posterior mode: the prior until the motion
/// observes td, through the change of the rotation rate between a pair's ends (a constant
/// rate does not observe it). Its std is the larger of the curvature's and the sandwich
/// H^-1 (sum over 1 s blocks of the score products) H^-1: neighbouring pairs' residuals are
/// correlated. The estimate is `usable` (to be applied to the scans) once its std is below
/// apply_sigma with pairs over at least min_span seconds, unless the pairs deskewed near it
/// fit worse than those deskewed with the prior (checkFit). The estimator applies it first
/// where it departs from the prior by more than 3 sigma (an offset the data cannot tell
/// from the prior is not applied: it would only add its noise).
/// It does not depend on the smoother, the translation, or where the map placed old clouds.
#include <array>
#include <cstddef>
#include <deque>
#include <vector>

#include "lion/core/so3.h"

namespace lion {

struct TimeOffsetEstimatorOptions {
  double prior = 0.0;                 ///< [s] extrinsics.time_offset
  double prior_sigma = 0.02;          ///< [s] extrinsics.time_offset_sigma
  double apply_sigma = 0.002;         ///< [s] extrinsics.time_offset_apply_sigma
  double min_span = 10.0;             ///< [s] pairs' total duration before the estimate is usable
  double max_shift = 0.25;            ///< [s] |td - prior| bound (the gyroscope history kept)
  std::size_t max_pairs = 3000;       ///< the oldest pairs are dropped beyond this
  double max_age = 300.0;             ///< [s] pairs older than this behind the newest reading are dropped
  double max_reading_gap = 0.05;      ///< [s] an interval between readings longer than this is a gap: no pair across it
  std::size_t solve_every = 10;       ///< pairs between two solves (at least a quarter of the pairs held)
  int iterations = 4;                 ///< Gauss-Newton iterations per solve
  double min_rotation_noise = 1e-5;   ///< [rad] floor of sigma_r
  double centroid_shift_sigma = 0.03; ///< [s] prior std of dc (0 prior)
};

struct TimeOffsetEstimate {
  double offset = 0.0;           ///< [s] posterior mode of td (the prior before the first solve)
  double sigma = 0.0;            ///< [s] its std (the prior's before the first solve)
  double centroid_shift = 0.0;   ///< [s] dc
  Vec3 gyro_bias = Vec3::Zero(); ///< [rad/s] estimated with it
  Vec3 rotation_noise = Vec3::Zero();  ///< [rad] sigma_r per lidar axis (0: not solved yet)
  std::size_t pairs = 0;         ///< pairs used in the last solve
  double span = 0.0;             ///< [s] their total duration
  bool solved = false;
  /// The residuals of the pairs deskewed with offsets near the estimate against those
  /// deskewed with the prior (median of the normalized norms; 0: not compared); worse_fit:
  /// that ratio exceeds 1.3, the estimate made the fit worse and is not to be used.
  double fit_ratio = 0.0;
  bool worse_fit = false;
  /// Per lidar axis: the td its residuals alone give and its std (inf: no information); the
  /// axes that observe it (std < 10 ms) disagree by more than 3 combined sigma.
  Vec3 axis_offset = Vec3::Zero(), axis_sigma = Vec3::Zero();
  bool axes_disagree = false;
  bool usable = false;           ///< sigma <= apply_sigma, span >= min_span, not worse_fit, axes agree
  bool departs_from_prior = false;  ///< |offset - prior| > 3 sigma: the data reject the prior
};

class TimeOffsetEstimator {
 public:
  static constexpr std::size_t kTimeBins = 5;
  /// A registered scan's times.
  struct ScanTimes {
    double t = 0.0;        ///< reference (end) time, lidar clock [s]
    double applied = 0.0;  ///< offset applied to the scan [s]
    /// The points' times in kTimeBins equal bins: mean time before t [s] and share of the
    /// points, for the bins used (lag[0] the earliest).
    std::array<double, kTimeBins> lag{}, weight{};
    std::size_t bins = 0;
  };
  /// A scan's times from its points' dt (relative to the stamp), the stamp and the reference
  /// time `end` (both in the IMU clock: shifted by the offset applied) and that offset.
  /// Without per-point times: one bin at the stamp; the estimate then is the offset of the
  /// instant the registration represents (the sweep's effective middle), not of the stamp.
  static ScanTimes scanTimes(const std::vector<float>& point_dt, double stamp, double end, double applied);

  explicit TimeOffsetEstimator(const TimeOffsetEstimatorOptions& o = {});

  /// One gyroscope reading (IMU clock), in time order (others and non-finite ones are
  /// ignored); readings older than the pairs need are dropped.
  void addGyro(double t, const Vec3& omega_B);
  /// The rotation R_La_Lb between two registered scans a, b (a.t < b.t). Solves every
  /// solve_every pairs with the extrinsic rotation R_B_L given; true when it solved.
  bool addRotation(const ScanTimes& a, const ScanTimes& b, const Mat3& R_La_Lb, const Mat3& R_B_L);
  /// Solves now with the pairs the gyroscope covers.
  void solve(const Mat3& R_B_L);
  const TimeOffsetEstimate& estimate() const { return estimate_; }
  std::size_t pairs() const { return pairs_.size(); }

 private:
  struct Pair {
    ScanTimes a, b;
    Mat3 R_La_Lb;
  };
  struct Unknowns {
    double td = 0.0, dc = 0.0;
    Vec3 b_g = Vec3::Zero();
  };
  struct Linearized {
    Vec3 r;
    Eigen::Matrix<double, 3, 5> J;  ///< d r / d [td, dc, b_g]
  };
  /// The body attitude from the gyroscope (bias b_g removed) at the readings, trapezoidal.
  struct Attitude {
    std::vector<double> t;
    std::vector<Vec3> w;
    std::vector<Mat3> R;
    /// gaps_before[k]: how many of the intervals (t[j], t[j+1]), j < k, are longer than
    /// max_reading_gap (k = 0 .. t.size()).
    std::vector<std::size_t> gaps_before;
    double max_reading_gap = 0.05;
    Vec3 b_g = Vec3::Zero();
    bool at(double s, Mat3& R_out) const;
    /// Q(s1, s2) of the lidar frame; false outside the readings or across a gap.
    bool between(double s1, double s2, const Mat3& R_B_L, Mat3& Q) const;
  };
  Attitude attitude(const Vec3& b_g) const;
  /// D of a scan (see the header); false when the gyroscope does not cover it.
  static bool registeredFrame(const ScanTimes& s, double td, double dc, const Attitude& att, const Mat3& R_B_L, Mat3& D);
  /// The pair's residual; false when the gyroscope does not cover it.
  static bool residual(const Pair& p, double td, double dc, const Attitude& att, const Mat3& R_B_L, Vec3& r);
  static bool linearize(const Pair& p, const Unknowns& x, const Attitude& att, const Mat3& R_B_L, Linearized& out);
  void dropOldGyro();
  struct PairOffsets {
    double a, b;
  };
  /// Each lidar axis's td and std and whether they agree (TimeOffsetEstimate::axes_disagree).
  void checkAxes(double td, const Vec3& axis_H, const Vec3& axis_g, const std::vector<Vec3>& axis_block_scores);
  /// Compares the fit of the pairs deskewed near the estimate td (within tol) and with the prior.
  void checkFit(const std::vector<Linearized>& lin, const std::vector<PairOffsets>& offsets, const Vec3& sigma_r,
                double td, double tol);

  TimeOffsetEstimatorOptions opt_;
  std::deque<Pair> pairs_;
  std::deque<double> gyro_t_;
  std::deque<Vec3> gyro_;
  std::size_t since_solve_ = 0;
  TimeOffsetEstimate estimate_;
};

}  // namespace lion
