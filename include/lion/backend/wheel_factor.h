#pragma once
/// Wheel velocity factor on one keyframe (beyond the paper): the body-frame
/// velocity R_W_B^T v_W equals the velocity the wheels measure, v_B = R_B_O (v_forward,
/// 0, 0) — forward speed from the wheel encoders, zero lateral and vertical speed of the
/// wheel frame O (the non-holonomic constraints of a ground robot). The lever arm between
/// O and B is neglected (its omega x r term is below the wheel noise at Husky rates).
/// Parameter blocks: pose T_W_B (7, PoseManifold), speed_bias [v_W, b_a, b_g] (9).
///   residual r = S (R_W_B^T v_W - v_B),  S^T S = information (3x3).
/// Jacobians by ceres::AutoDiffCostFunction.
#include <ceres/cost_function.h>

#include <memory>

#include "lion/core/se3.h"

namespace lion {

struct WheelVelocityMeasurement {
  Vec3 v_B = Vec3::Zero();                ///< measured velocity of B in B [m/s]
  Mat3 information = Mat3::Identity();    ///< [1/(m/s)^2]
};

/// From a forward speed of the wheel frame O and the sigmas along O's axes.
WheelVelocityMeasurement makeWheelVelocity(double v_forward, const Mat3& R_B_O, double sigma_forward,
                                           double sigma_lateral, double sigma_vertical);

std::unique_ptr<ceres::CostFunction> makeWheelFactor(const WheelVelocityMeasurement& m);

}  // namespace lion
