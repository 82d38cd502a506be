#include "lion/lidar/imu_guess.h"

namespace lion {

Pose lidarGuessFromImu(const Mat3& R_Bprev_Bcurr, const Vec3& t_Bprev_Bcurr, const Pose& T_B_L) {
  return T_B_L.inverse() * makePose(R_Bprev_Bcurr, t_Bprev_Bcurr) * T_B_L;
}

Vec3 bodyTranslationFromImu(const Mat3& R_W_Bprev, const Vec3& v_W, const Vec3& g_W, double dt, const Vec3& deltaP) {
  return R_W_Bprev.transpose() * (v_W * dt + 0.5 * g_W * dt * dt) + deltaP;
}

Pose constantVelocityGuess(const Pose& T_Lprevprev_Lprev, double dt_prev, double dt_curr) {
  if (!(dt_prev > 0.0)) return Pose::Identity();
  return expSE3((dt_curr / dt_prev) * logSE3(T_Lprevprev_Lprev));
}

}  // namespace lion
