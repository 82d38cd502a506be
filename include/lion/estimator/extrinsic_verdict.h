#pragma once
/// Which axes of the online extrinsic T_B_L the motion observed, and the calibrated extrinsic
/// that follows: per axis (rotation rx ry rz [rad], then translation tx ty tz [m], the
/// smoother's tangent order: the rotation perturbed on the right, the translation additive)
/// the posterior sigma against the prior sigma (extrinsics.prior_sigma_*). An axis is
/// `observed` when
///   sigma < max_prior_ratio * prior_sigma   (the data, not the prior, sets the estimate)
///   and sigma < max_sigma_rotation / max_sigma_translation   (good enough to be used);
/// a NaN sigma (covariance not computed) is `not observed`. The calibrated extrinsic takes
/// the estimate on the observed axes and keeps the configured value on the others. The
/// estimator itself uses its full estimate; only what LION writes out as the calibration
/// (the run summary's calibrated line, `lion calibrate`'s snippet) is masked.
#include <array>
#include <string>

#include "lion/config/lion_config.h"
#include "lion/config/sensor_config.h"
#include "lion/core/se3.h"

namespace lion {

struct ExtrinsicVerdictRule {
  double max_prior_ratio = 0.5;        ///< observed: sigma below this fraction of the prior sigma
  double max_sigma_translation = 0.03;  ///< and below this [m]
  double max_sigma_rotation = 0.01745;  ///< and below this [rad] (1 deg)
};

/// Axis names in tangent order: rx ry rz tx ty tz.
const std::array<const char*, 6>& extrinsicAxisNames();

struct ExtrinsicVerdict {
  std::array<bool, 6> observed{};  ///< per axis, tangent order [rx ry rz tx ty tz]
  Pose calibrated = Pose::Identity();  ///< the estimate on the observed axes, the configured value elsewhere

  bool anyObserved() const;
  bool allObserved() const;
  /// "observed" / "not observed" for one axis.
  const char* word(int axis) const;
};

/// configured: extrinsics.T_B_L (the prior's mean); estimate, sigma: the smoother's
/// (KeyframeOutput / EstimatorSummary T_B_L, T_B_L_sigma). force: every axis taken as observed
/// for the calibrated pose (the verdicts stay what the sigmas say).
ExtrinsicVerdict judgeExtrinsic(const Pose& configured, const Pose& estimate, const Vec6& sigma,
                                const ExtrinsicsConfig& config, const ExtrinsicVerdictRule& rule = {},
                                bool force = false);

/// The settings of a calibration run (`lion calibrate`, the calibration tests) on top of a
/// config: the extrinsic estimated online from extrinsics.T_B_L, the lidar-IMU time offset
/// estimated online from extrinsics.time_offset but not applied (time_offset_estimator.h: its
/// model needs no applied offset; applying a ground robot's 20 s estimate, a few ms off, left
/// the extrinsic up to 16 mm off where it is within 8.4 mm without), the scan-to-scan front-end
/// (online estimation needs it), and long-baseline links to the keyframe 10 scans back
/// (long_baseline.keyframes, when the config leaves them off): they see the lever arm over ten
/// times the rotation (x, y within 7 mm on `calibration` against 12 mm without).
void configureCalibrationRun(LionConfig& config);

}  // namespace lion
