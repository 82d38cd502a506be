#pragma once
/// Lidar pose factors with the lidar-IMU time offset td (extrinsics.estimate_time_offset,
/// t_imu = t_lidar_stamp + td): the factors of lidar_factor.h with each keyframe's body pose
/// moved to the time its scan was taken. A keyframe j sits at its scan's stamp shifted by
/// the offset applied then (KeyframeClock::time_offset_applied, a_j); the scan was taken at
/// the keyframe time plus dt_j = td - a_j, where the body pose is, to first order in dt_j,
///
///   T_W_B(t_j + dt_j) = (R_j Exp(omega_j dt_j), p_j + v_j dt_j),   omega_j = gyro_j - b_g,j
///
/// (R_j, p_j: the keyframe pose; v_j: its velocity in W; gyro_j: the gyroscope's reading at
/// t_j, KeyframeClock::gyro_B; b_g,j: its gyro bias), i.e. T_W_Bj Exp([omega_j; R_j^T v_j] dt_j)
/// to first order. The estimator applies its latest estimate to every new scan, so dt_j
/// stays small (at most the prior's error on the first keyframes).
///
/// Relative factor. Blocks: pose T_W_Bi (7), speed_bias_i (9), pose T_W_Bj (7),
/// speed_bias_j (9), T_B_L (7), td (1).
///   predicted  T_Li_Lj = T_B_L^-1 T_W_B(t_i + dt_i)^-1 T_W_B(t_j + dt_j) T_B_L
/// Absolute (map) factor. Blocks: pose T_W_Bj (7), speed_bias_j (9), T_B_L (7), td (1).
///   predicted  T_W_Lj = T_W_B(t_j + dt_j) T_B_L
/// Error and whitening as lidar_factor.h: e = [Log(dR); dt] of T_meas^-1 T_pred, r = S e.
/// speed_bias = [v_W, b_a, b_g]. Jacobians (td's included) by ceres::AutoDiffCostFunction.
#include <ceres/cost_function.h>

#include <memory>

#include "lion/backend/smoother_types.h"
#include "lion/core/se3.h"

namespace lion {

/// `information` must be finite and symmetric.
std::unique_ptr<ceres::CostFunction> makeLidarFactorWithTimeOffset(const Pose& T_Li_Lj, const Mat6& information,
                                                                   const KeyframeClock& clock_i,
                                                                   const KeyframeClock& clock_j);
std::unique_ptr<ceres::CostFunction> makeLidarMapFactorWithTimeOffset(const Pose& T_W_L, const Mat6& information,
                                                                      const KeyframeClock& clock_j);

/// The factors' body pose model in doubles: T_W_B (at t) moved by dt [s] with velocity v_W
/// and body rate omega_B (bias removed).
Pose bodyPoseAfter(const Pose& T_W_B, const Vec3& v_W, const Vec3& omega_B, double dt);

}  // namespace lion
