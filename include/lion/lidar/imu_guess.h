#pragma once
/// Initial guesses for scan-to-scan GICP.
#include "lion/core/se3.h"

namespace lion {

/// The lidar motion between two scans from the body motion the IMU predicts:
/// T_Lprev_Lcurr = T_B_L^-1 T_Bprev_Bcurr T_B_L, with T_Bprev_Bcurr = (R_Bprev_Bcurr,
/// t_Bprev_Bcurr) (rotation from the pre-integrated gyro, translation from the propagated
/// velocity, both expressed in Bprev).
Pose lidarGuessFromImu(const Mat3& R_Bprev_Bcurr, const Vec3& t_Bprev_Bcurr, const Pose& T_B_L);

/// Translation of Bcurr in Bprev predicted from the state at the previous scan and the
/// pre-integrated position delta over dt (Forster et al.):
/// t = R_W_Bprev^T (v_W dt + 1/2 g_W dt^2) + deltaP.
Vec3 bodyTranslationFromImu(const Mat3& R_W_Bprev, const Vec3& v_W, const Vec3& g_W, double dt, const Vec3& deltaP);

/// Constant-velocity guess without IMU: the previous relative motion (over dt_prev [s])
/// scaled on the manifold to dt_curr [s]: Exp(dt_curr / dt_prev Log(T_prev)).
/// dt_prev <= 0 gives the identity.
Pose constantVelocityGuess(const Pose& T_Lprevprev_Lprev, double dt_prev, double dt_curr);

}  // namespace lion
