// FixedLagSmoother on synthetic data against ground truth.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdio>
#include <limits>

#include "smoother_runner.h"

namespace lion {
namespace {

const Vec3 kGravity(0.0, 0.0, -9.81);

double positionError(const KeyframeEstimate& e, const test::AnalyticTrajectory& traj) {
  return (e.state.T_W_B.translation() - traj.p_W(e.state.t)).norm();
}
double rotationError(const KeyframeEstimate& e, const test::AnalyticTrajectory& traj) {
  return rotationAngleBetween(e.state.T_W_B.linear(), traj.R_W_B(e.state.t));
}

TEST(Smoother, NoiselessDataFromTruthStaysAtTruth) {
  test::Scenario sc;
  sc.imu.true_bias.acc = Vec3(0.05, -0.03, 0.08);
  sc.imu.true_bias.gyro = Vec3(0.002, -0.001, 0.003);
  sc.initial_bias_guess = sc.imu.true_bias;
  sc.duration = 6.0;
  SmootherConfig cfg;
  FixedLagSmoother s(cfg, test::extrinsicsFrom(sc.T_B_L_true), kGravity);
  test::runScenario(sc, s);
  double max_p = 0.0, max_r = 0.0;
  for (const KeyframeEstimate& e : s.keyframes()) {
    max_p = std::max(max_p, positionError(e, sc.imu.traj));
    max_r = std::max(max_r, rotationError(e, sc.imu.traj));
  }
  std::printf("noiseless from truth: max pos err %.2e m, rot %.2e rad\n", max_p, max_r);
  EXPECT_LT(max_p, 1e-5);
  EXPECT_LT(max_r, 1e-6);
  EXPECT_LT((s.latest().bias.acc - sc.imu.true_bias.acc).norm(), 1e-5);
}

TEST(Smoother, NoiselessDataRecoversVelocityAndBiasesFromWrongGuess) {
  test::Scenario sc;
  sc.imu.true_bias.acc = Vec3(0.05, -0.03, 0.08);
  sc.imu.true_bias.gyro = Vec3(0.002, -0.001, 0.003);
  sc.duration = 10.0;
  // Loose priors: the MAP is then the truth up to the prior's (small) pull.
  sc.prior.velocity = 10.0;
  sc.prior.acc_bias = 1.0;
  sc.prior.gyro_bias = 0.1;
  SmootherConfig cfg;
  cfg.lidar_covariance_scale = 10.0;  // this test's scale (the default is 100)
  FixedLagSmoother s(cfg, test::extrinsicsFrom(sc.T_B_L_true), kGravity);
  // Initial velocity 0.36 m/s off, biases guessed zero.
  s.initialize([&] { NavState x = sc.imu.traj.state(0.0); x.v_W += Vec3(0.3, -0.2, 0.1); return x; }(), ImuBias{},
               sc.prior);
  for (int k = 1; k <= 100; ++k) {
    const double t0 = (k - 1) * 0.1, t1 = k * 0.1;
    const Preintegration pre = sc.imu.preintegrate(t0, t1, s.latest().bias);
    ASSERT_TRUE(s.addKeyframe(t1, pre, test::relativeLidar(sc.imu.traj, sc.T_B_L_true, t0, t1, 1e-3, 2e-3, nullptr)).ok);
  }
  double max_p = 0.0, max_r = 0.0, max_v = 0.0;
  for (const KeyframeEstimate& e : s.keyframes()) {
    max_p = std::max(max_p, positionError(e, sc.imu.traj));
    max_r = std::max(max_r, rotationError(e, sc.imu.traj));
    max_v = std::max(max_v, (e.state.v_W - sc.imu.traj.v_W(e.state.t)).norm());
  }
  const KeyframeEstimate last = s.latest();
  const double ba_err = (last.bias.acc - sc.imu.true_bias.acc).norm();
  const double bg_err = (last.bias.gyro - sc.imu.true_bias.gyro).norm();
  std::printf("noiseless from wrong v/bias: window max pos err %.2e m, rot %.2e rad, vel %.2e m/s, |dba| %.2e, "
              "|dbg| %.2e\n", max_p, max_r, max_v, ba_err, bg_err);
  EXPECT_LT(max_v, 1e-3);
  EXPECT_LT(ba_err, 1e-3);
  EXPECT_LT(bg_err, 1e-5);
  EXPECT_LT(max_r, 1e-4);
  EXPECT_LT(max_p, 2e-3);
}

TEST(Smoother, WindowKeepsItsSizeAndMarginalizes) {
  test::Scenario sc;
  sc.duration = 5.0;
  SmootherConfig cfg;  // window 3 s at 10 Hz -> 30 keyframes
  FixedLagSmoother s(cfg, test::extrinsicsFrom(sc.T_B_L_true), kGravity);
  int max_size = 0;
  test::runScenario(sc, s, [&](double t, const SmootherResult& r) {
    ASSERT_TRUE(r.ok) << r.message;
    max_size = std::max(max_size, r.window_size);
    if (t > 3.05) {
      EXPECT_EQ(r.window_size, 30) << "t=" << t;
      EXPECT_EQ(r.marginalized, 1);
      // Prior on the oldest pose + speed/bias (15) and the extrinsic (6).
      EXPECT_EQ(r.prior_rank, 21);
    }
  });
  EXPECT_EQ(max_size, 30);
  const auto kfs = s.keyframes();
  ASSERT_EQ(kfs.size(), 30u);
  EXPECT_NEAR(kfs.back().state.t - kfs.front().state.t, 2.9, 1e-9);
}

struct ExtrinsicErrors {
  double t5 = 0.0, t10 = 0.0, t20 = 0.0;  ///< translation error after 5, 10, 20 s [m]
  double rot20 = 0.0;                     ///< rotation error after 20 s [rad]
};

/// 20 s of calibration motion: the lever arm is seen through omega x t_B_L, so excite
/// rotation (rates up to ~1 rad/s); with IMU noise the translation is noise-limited
/// otherwise (measured 1.7 cm after 20 s at rot_scale 1, 6 mm at 3).
test::Scenario calibrationScenario(bool noisy) {
  test::Scenario sc;
  sc.duration = 20.0;
  sc.lidar_noise = noisy;
  sc.imu.add_noise = noisy;
  sc.lidar_sigma_rot = 5e-4;
  sc.lidar_sigma_trans = 1e-3;
  sc.imu.traj.rot_scale = 3.0;
  return sc;
}

ExtrinsicErrors calibrate(bool noisy) {
  const test::Scenario sc = calibrationScenario(noisy);
  // Start 0.1 m off in y and 3 deg off in rotation; prior sigmas 0.2 m / 5 deg (defaults).
  const Pose T_guess = makePose(sc.T_B_L_true.linear() * expSO3(Vec3(0.03, -0.03, 0.03)),
                                sc.T_B_L_true.translation() + Vec3(0.0, 0.1, 0.0));
  SmootherConfig cfg;
  cfg.compute_covariance = false;
  FixedLagSmoother s(cfg, test::extrinsicsFrom(T_guess), kGravity);
  ExtrinsicErrors out;
  test::runScenario(sc, s, [&](double t, const SmootherResult& r) {
    const double e = (r.T_B_L.translation() - sc.T_B_L_true.translation()).norm();
    if (std::abs(t - 5.0) < 1e-6) out.t5 = e;
    if (std::abs(t - 10.0) < 1e-6) out.t10 = e;
  });
  out.t20 = (s.extrinsic().translation() - sc.T_B_L_true.translation()).norm();
  out.rot20 = rotationAngleBetween(s.extrinsic().linear(), sc.T_B_L_true.linear());
  std::printf("%s: extrinsic translation error 0.1000 m (0 s) %.4f m (5 s) %.4f m (10 s) %.4f m (20 s); "
              "rotation 2.97 deg (0 s) %.4f deg (20 s)\n",
              noisy ? "noisy" : "noiseless", out.t5, out.t10, out.t20, out.rot20 * 180.0 / M_PI);
  return out;
}

TEST(Smoother, EstimatesExtrinsicOnlineNoiseless) {
  const ExtrinsicErrors e = calibrate(false);
  EXPECT_LT(e.t20, 0.01);
  EXPECT_LT(e.t10, 0.01);
  EXPECT_LT(e.rot20, 0.05 * M_PI / 180.0);
}

TEST(Smoother, EstimatesExtrinsicOnlineWithNoise) {
  const ExtrinsicErrors e = calibrate(true);
  EXPECT_LT(e.t20, 0.01);
  EXPECT_LT(e.t20, e.t5);
  EXPECT_LT(e.rot20, 0.2 * M_PI / 180.0);
}

// Closed form: with roll = pitch = 0 the robot only yaws about B's z axis, so no factor
// depends on the extrinsic translation along z ((R_Bi_Bj - I) e_z = 0, and omega x e_z = 0
// in the IMU): its marginal sigma must stay exactly at the prior. x and y are seen through
// the yaw, but a constant yaw rate confounds them with a constant accelerometer bias
// (omega x (omega x t) is constant in B), so they shrink only a little in 10 s.
TEST(Smoother, ExtrinsicCovarianceShowsWhatTheMotionObserves) {
  test::Scenario sc;
  sc.duration = 10.0;
  sc.imu.traj.rot_scale = 0.0;  // yaw at 0.2 rad/s only
  sc.T_B_L_true = makePose(Mat3::Identity(), Vec3(0.15, 0.1, 0.25));
  SmootherConfig cfg;
  cfg.lidar_covariance_scale = 1.0;  // the synthetic lidar information is the true one
  const ExtrinsicsConfig ext = test::extrinsicsFrom(sc.T_B_L_true);
  FixedLagSmoother s(cfg, ext, kGravity);
  int computed = 0;
  Mat6 last = Mat6::Zero();
  test::runScenario(sc, s, [&](double, const SmootherResult& r) {
    if (!r.extrinsic_covariance_valid) return;
    ++computed;
    last = r.extrinsic_covariance;
  });
  const Vec6 sigma = last.diagonal().cwiseSqrt();
  std::printf("yaw only, 10 s: extrinsic sigma translation (%.5f, %.5f, %.5f) m, rotation (%.5f, %.5f, %.5f) rad\n",
              sigma(3), sigma(4), sigma(5), sigma(0), sigma(1), sigma(2));
  EXPECT_GE(computed, 9);  // every extrinsics.covariance_interval (1 s) of keyframe time
  EXPECT_LE(computed, 11);
  EXPECT_NEAR(sigma(5), ext.prior_sigma_translation, 1e-4 * ext.prior_sigma_translation);
  EXPECT_LT(sigma(3), 0.9 * ext.prior_sigma_translation);
  EXPECT_LT(sigma(4), 0.9 * ext.prior_sigma_translation);
  EXPECT_LT(sigma.head<3>().maxCoeff(), 0.1 * ext.prior_sigma_rotation);  // the rotation is seen by the gyro
}

TEST(Smoother, ExtrinsicCovarianceCoversTheCalibrationError) {
  const test::Scenario sc = calibrationScenario(true);
  const Pose T_guess = makePose(sc.T_B_L_true.linear(), sc.T_B_L_true.translation() + Vec3(0.0, 0.1, 0.0));
  SmootherConfig cfg;
  cfg.lidar_covariance_scale = 1.0;  // the synthetic lidar information is the true one
  FixedLagSmoother s(cfg, test::extrinsicsFrom(T_guess), kGravity);
  Mat6 first = Mat6::Zero(), last = Mat6::Zero();
  test::runScenario(sc, s, [&](double, const SmootherResult& r) {
    if (!r.extrinsic_covariance_valid) return;
    if (first.isZero()) first = r.extrinsic_covariance;
    last = r.extrinsic_covariance;
  });
  const Vec3 err = s.extrinsic().translation() - sc.T_B_L_true.translation();
  const Vec3 sigma = last.diagonal().tail<3>().cwiseSqrt();
  std::printf("20 s: extrinsic error (%.4f, %.4f, %.4f) m, sigma (%.4f, %.4f, %.4f) m (after 1 s: %.4f m in z)\n",
              err.x(), err.y(), err.z(), sigma.x(), sigma.y(), sigma.z(), std::sqrt(first(5, 5)));
  for (int i = 0; i < 3; ++i) {
    EXPECT_LT(std::abs(err(i)), 3.0 * sigma(i)) << "axis " << i;
    EXPECT_LT(sigma(i), 0.01) << "axis " << i;
  }
  EXPECT_GT(std::sqrt(first(5, 5)), 3.0 * sigma.z());  // it shrank as the motion went on
}

// Long-baseline lidar links (LongBaselineConfig::keyframes): a factor from the
// keyframe 10 back adds information, so every marginal sigma of the extrinsic shrinks.
TEST(Smoother, LongBaselineLinksAddInformation) {
  struct Out {
    Vec6 sigma = Vec6::Zero();
    double error = 0.0;
    int added = 0, ignored = 0;
  };
  auto run = [](int link_keyframes) {
    test::Scenario sc;
    sc.duration = 10.0;
    sc.lidar_noise = true;
    sc.imu.add_noise = true;
    sc.link_keyframes = link_keyframes;
    SmootherConfig cfg;
    cfg.lidar_covariance_scale = 1.0;
    const Pose T_guess = makePose(sc.T_B_L_true.linear(), sc.T_B_L_true.translation() + Vec3(0.0, 0.1, 0.0));
    FixedLagSmoother s(cfg, test::extrinsicsFrom(T_guess), kGravity);
    Out out;
    test::runScenario(sc, s, [&](double, const SmootherResult& r) {
      EXPECT_TRUE(r.ok) << r.message;
      out.added += r.links_added;
      out.ignored += r.links_ignored;
      if (r.extrinsic_covariance_valid) out.sigma = r.extrinsic_covariance.diagonal().cwiseSqrt();
    });
    out.error = (s.extrinsic().translation() - sc.T_B_L_true.translation()).norm();
    return out;
  };
  const Out plain = run(0), linked = run(10);
  std::printf("10 s: extrinsic translation sigma (%.4f, %.4f, %.4f) m, error %.4f m; with links from 10 keyframes back "
              "(%.4f, %.4f, %.4f) m, error %.4f m (%d links)\n",
              plain.sigma(3), plain.sigma(4), plain.sigma(5), plain.error, linked.sigma(3), linked.sigma(4),
              linked.sigma(5), linked.error, linked.added);
  EXPECT_EQ(plain.added, 0);
  EXPECT_EQ(linked.added, 90);  // keyframes 11..100
  EXPECT_EQ(linked.ignored, 0);
  for (int i = 0; i < 6; ++i) EXPECT_LT(linked.sigma(i), plain.sigma(i)) << "tangent " << i;
  EXPECT_LT(linked.error, 3.0 * linked.sigma.tail<3>().norm());
}

TEST(Smoother, LidarLinkFromOutsideTheWindowIsIgnored) {
  test::Scenario sc;
  sc.duration = 1.0;
  SmootherConfig cfg;
  FixedLagSmoother s(cfg, test::extrinsicsFrom(sc.T_B_L_true), kGravity);
  test::runScenario(sc, s);
  const Preintegration pre = sc.imu.preintegrate(1.0, 1.1, s.latest().bias);
  const LidarMeasurement m = test::relativeLidar(sc.imu.traj, sc.T_B_L_true, 1.0, 1.1, 1e-3, 2e-3, nullptr);
  LidarMeasurement bad = test::relativeLidar(sc.imu.traj, sc.T_B_L_true, 0.5, 1.1, 1e-3, 2e-3, nullptr);
  bad.information(0, 0) = std::numeric_limits<double>::quiet_NaN();
  const LidarMeasurement good = test::relativeLidar(sc.imu.traj, sc.T_B_L_true, 0.5, 1.1, 1e-3, 2e-3, nullptr);
  // Before the window, between two keyframes (0.5 and 0.6), not finite, and one good one.
  const std::vector<LidarLink> links{{-5.0, good}, {0.55, good}, {0.5, bad}, {0.5, good}};
  const SmootherResult r = s.addKeyframe(1.1, pre, m, std::nullopt, links);
  EXPECT_TRUE(r.ok) << r.message;
  EXPECT_EQ(r.links_added, 1);
  EXPECT_EQ(r.links_ignored, 3);
}

/// Noisy IMU, lidar poses with 2 cm / 0.1 deg noise: relative (scan-to-scan) or absolute
/// in W (scan-to-map, as against a map without error). Returns the largest position error
/// of the latest keyframe over the run.
double maxLatestError(bool absolute, double duration) {
  test::Scenario sc;
  sc.imu.add_noise = true;
  std::mt19937 rng(17);
  SmootherConfig cfg;
  cfg.lidar_covariance_scale = 1.0;
  FixedLagSmoother s(cfg, test::extrinsicsFrom(sc.T_B_L_true, false), kGravity);
  s.initialize(sc.imu.traj.state(0.0), ImuBias{}, sc.prior);
  const double sr = 2e-3, st = 2e-2;
  double worst = 0.0;
  for (int k = 1; k <= static_cast<int>(std::lround(duration / 0.1)); ++k) {
    const double t0 = (k - 1) * 0.1, t1 = k * 0.1;
    const Preintegration pre = sc.imu.preintegrate(t0, t1, s.latest().bias);
    SmootherResult r;
    if (absolute) {
      const LidarMeasurement noisy = test::relativeLidar(sc.imu.traj, sc.T_B_L_true, t1, t1, sr, st, &rng);
      LidarMapMeasurement m;
      m.T_W_L = sc.imu.traj.T_W_B(t1) * sc.T_B_L_true * noisy.T_Lprev_Lcurr;  // truth * Exp(noise)
      m.information = noisy.information;
      r = s.addKeyframe(t1, pre, std::nullopt, std::nullopt, {}, m);
    } else {
      r = s.addKeyframe(t1, pre, test::relativeLidar(sc.imu.traj, sc.T_B_L_true, t0, t1, sr, st, &rng));
    }
    EXPECT_TRUE(r.ok) << r.message;
    worst = std::max(worst, positionError(s.latest(), sc.imu.traj));
  }
  return worst;
}

TEST(Smoother, MapFactorsBoundTheErrorWhereRelativeFactorsDrift) {
  const double relative = maxLatestError(false, 30.0), map = maxLatestError(true, 30.0);
  std::printf("30 s, 2 cm lidar noise: largest latest-keyframe error %.3f m relative, %.3f m with map factors\n",
              relative, map);
  EXPECT_LT(map, 0.05);  // a few sigma of one measurement, smoothed by the IMU
  EXPECT_LT(map, 0.5 * relative);
}

TEST(Smoother, IgnoresANonFiniteMapMeasurement) {
  test::Scenario sc;
  sc.duration = 1.0;
  FixedLagSmoother s(SmootherConfig{}, test::extrinsicsFrom(sc.T_B_L_true), kGravity);
  test::runScenario(sc, s);
  LidarMapMeasurement m;
  m.T_W_L = sc.imu.traj.T_W_B(1.1) * sc.T_B_L_true;
  m.information(2, 2) = std::numeric_limits<double>::quiet_NaN();
  const SmootherResult r =
      s.addKeyframe(1.1, sc.imu.preintegrate(1.0, 1.1, s.latest().bias), std::nullopt, std::nullopt, {}, m);
  EXPECT_TRUE(r.ok);
  EXPECT_NE(r.message.find("map measurement ignored"), std::string::npos) << r.message;
  EXPECT_LT(positionError(s.latest(), sc.imu.traj), 1e-3);
}

TEST(Smoother, FixedExtrinsicIsNotEstimated) {
  test::Scenario sc;
  sc.duration = 4.0;
  const Pose T_wrong = makePose(sc.T_B_L_true.linear(), sc.T_B_L_true.translation() + Vec3(0.0, 0.1, 0.0));
  SmootherConfig cfg;
  const ExtrinsicsConfig ext = test::extrinsicsFrom(T_wrong, /*online=*/false);
  FixedLagSmoother s(cfg, ext, kGravity);
  test::runScenario(sc, s, [&](double, const SmootherResult& r) {
    EXPECT_TRUE(r.ok) << r.message;
    EXPECT_FALSE(r.extrinsic_covariance_valid);
  });
  // Bitwise: the block was constant in every solve.
  EXPECT_EQ(s.extrinsic().matrix(), ext.T_B_L.toPose().matrix());
}

struct ErrorStats {
  double rmse_p = 0.0, rmse_r = 0.0;
};

ErrorStats runNoisy(bool marginalize) {
  test::Scenario sc;
  sc.duration = 20.0;
  sc.lidar_noise = true;
  sc.imu.add_noise = true;
  sc.lidar_sigma_rot = 0.005;
  sc.lidar_sigma_trans = 0.02;
  SmootherConfig cfg;
  cfg.marginalize = marginalize;
  cfg.compute_covariance = false;
  FixedLagSmoother s(cfg, test::extrinsicsFrom(sc.T_B_L_true, /*online=*/false), kGravity);
  double sp = 0.0, sr = 0.0;
  int n = 0;
  test::runScenario(sc, s, [&](double, const SmootherResult& r) {
    sp += std::pow(positionError(r.latest, sc.imu.traj), 2);
    sr += std::pow(rotationError(r.latest, sc.imu.traj), 2);
    ++n;
  });
  return {std::sqrt(sp / n), std::sqrt(sr / n)};
}

TEST(Smoother, MarginalizationBeatsDroppingOldStates) {
  const ErrorStats marg = runNoisy(true);
  const ErrorStats drop = runNoisy(false);
  std::printf("noisy 20 s: marginalize rmse %.4f m %.5f rad; drop rmse %.4f m %.5f rad\n", marg.rmse_p, marg.rmse_r,
              drop.rmse_p, drop.rmse_r);
  EXPECT_LE(marg.rmse_p, drop.rmse_p);
  EXPECT_LE(marg.rmse_r, drop.rmse_r * 1.05);
}

TEST(Smoother, DeterministicForTheSameInput) {
  test::Scenario sc;
  sc.duration = 4.0;
  sc.lidar_noise = true;
  sc.imu.add_noise = true;
  SmootherConfig cfg;
  FixedLagSmoother a(cfg, test::extrinsicsFrom(sc.T_B_L_true), kGravity);
  FixedLagSmoother b(cfg, test::extrinsicsFrom(sc.T_B_L_true), kGravity);
  test::runScenario(sc, a);
  test::runScenario(sc, b);
  const auto ka = a.keyframes(), kb = b.keyframes();
  ASSERT_EQ(ka.size(), kb.size());
  for (std::size_t i = 0; i < ka.size(); ++i) {
    EXPECT_EQ(ka[i].state.T_W_B.matrix(), kb[i].state.T_W_B.matrix());
    EXPECT_EQ(ka[i].state.v_W, kb[i].state.v_W);
    EXPECT_EQ(ka[i].bias.acc, kb[i].bias.acc);
  }
  EXPECT_EQ(a.extrinsic().matrix(), b.extrinsic().matrix());
}

TEST(Smoother, CovarianceOfLatestPoseIsPositiveDefinite) {
  test::Scenario sc;
  sc.duration = 4.0;
  SmootherConfig cfg;
  cfg.compute_covariance = true;
  FixedLagSmoother s(cfg, test::extrinsicsFrom(sc.T_B_L_true), kGravity);
  SmootherResult last;
  test::runScenario(sc, s, [&](double, const SmootherResult& r) { last = r; });
  ASSERT_TRUE(last.covariance_valid);
  EXPECT_LT((last.covariance - last.covariance.transpose()).norm(), 1e-9 * last.covariance.norm());
  Eigen::SelfAdjointEigenSolver<Mat6> es(last.covariance);
  EXPECT_GT(es.eigenvalues().minCoeff(), 0.0);
}

TEST(Smoother, RejectsBadInputAndKeepsTheWindow) {
  test::Scenario sc;
  SmootherConfig cfg;
  FixedLagSmoother s(cfg, test::extrinsicsFrom(sc.T_B_L_true), kGravity);
  const Preintegration pre = sc.imu.preintegrate(0.0, 0.1, ImuBias{});
  EXPECT_FALSE(s.addKeyframe(0.1, pre).ok);  // not initialized

  s.initialize(sc.imu.traj.state(0.0), ImuBias{});
  SmootherResult r = s.addKeyframe(0.1, pre);  // IMU only, no lidar
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_EQ(r.window_size, 2);
  EXPECT_FALSE(s.addKeyframe(0.1, pre).ok);  // duplicate time
  EXPECT_FALSE(s.addKeyframe(0.05, pre).ok);  // going back
  EXPECT_FALSE(s.addKeyframe(std::nan(""), pre).ok);
  EXPECT_FALSE(s.addKeyframe(0.2, Preintegration(ImuNoise{}, ImuBias{})).ok);  // empty
  EXPECT_EQ(s.keyframes().size(), 2u);

  // A NaN lidar measurement is ignored (logged), the IMU part is still used.
  LidarMeasurement bad;
  bad.information(0, 0) = std::nan("");
  const Preintegration pre2 = sc.imu.preintegrate(0.1, 0.2, ImuBias{});
  r = s.addKeyframe(0.2, pre2, bad);
  EXPECT_TRUE(r.ok);
  EXPECT_FALSE(r.message.empty());
  EXPECT_EQ(r.window_size, 3);
  EXPECT_LT(positionError(r.latest, sc.imu.traj), 1e-3);
}

TEST(Smoother, InvalidConfigThrows) {
  SmootherConfig cfg;
  cfg.window = -1.0;
  EXPECT_THROW(FixedLagSmoother(cfg, ExtrinsicsConfig{}, kGravity), ConfigError);
}

}  // namespace
}  // namespace lion

namespace lion {
namespace {

/// Max position error over the run with one gross lidar outlier (0.5 m) at t = 2 s.
double errorWithOutlier(RobustKernel kernel) {
  test::Scenario sc;
  sc.duration = 4.0;
  SmootherConfig cfg;
  cfg.compute_covariance = false;
  cfg.lidar_robust_kernel = kernel;
  FixedLagSmoother s(cfg, test::extrinsicsFrom(sc.T_B_L_true, false), kGravity);
  s.initialize(sc.imu.traj.state(0.0), ImuBias{}, sc.prior);
  double worst = 0.0;
  for (int k = 1; k <= 40; ++k) {
    const double t0 = (k - 1) * 0.1, t1 = k * 0.1;
    LidarMeasurement m = test::relativeLidar(sc.imu.traj, sc.T_B_L_true, t0, t1, 1e-3, 2e-3, nullptr);
    if (k == 20) m.T_Lprev_Lcurr.translation() += Vec3(0.5, 0.0, 0.0);
    const SmootherResult r = s.addKeyframe(t1, sc.imu.preintegrate(t0, t1, s.latest().bias), m);
    worst = std::max(worst, positionError(r.latest, sc.imu.traj));
  }
  return worst;
}

TEST(Smoother, RobustKernelLimitsALidarOutlier) {
  const double plain = errorWithOutlier(RobustKernel::kNone);
  const double huber = errorWithOutlier(RobustKernel::kHuber);
  const double cauchy = errorWithOutlier(RobustKernel::kCauchy);
  std::printf("0.5 m lidar outlier: max position error none %.4f m, huber %.4f m, cauchy %.4f m\n", plain, huber,
              cauchy);
  EXPECT_LT(huber, 0.5 * plain);
  EXPECT_LT(cauchy, 0.5 * plain);
}

}  // namespace
}  // namespace lion
