#include "lion/core/log_time.h"
#include "lion/backend/fixed_lag_smoother.h"

#include <ceres/covariance.h>
#include <ceres/problem.h>
#include <ceres/solver.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <cmath>

#include "lion/backend/imu_factor.h"
#include "lion/backend/marginalization.h"

namespace lion {
namespace {
constexpr BlockShape kPoseShape{BlockType::kPose, 7};
constexpr BlockShape kSpeedBiasShape{BlockType::kVector, 9};

bool finitePose(const Pose& T) { return T.matrix().allFinite(); }

/// A lidar pose and information the smoother can use: finite, the information symmetric.
bool usableLidarMeasurement(const Pose& T, const Mat6& information) {
  return finitePose(T) && information.allFinite() &&
         (information - information.transpose()).norm() <= 1e-6 * (1.0 + information.norm());
}

bool preintegrationFinite(const Preintegration& p) {
  return std::isfinite(p.deltaTime()) && p.deltaR().allFinite() && p.deltaV().allFinite() &&
         p.deltaP().allFinite() && p.covariance().allFinite();
}

/// Levenberg-Marquardt with sparse normal Cholesky, silent; logs the timings at debug level.
ceres::Solver::Summary runSolver(ceres::Problem& problem, const SmootherConfig& config) {
  ceres::Solver::Options opts;
  opts.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
  opts.max_num_iterations = config.max_iterations;
  opts.num_threads = config.num_threads;
  opts.logging_type = ceres::SILENT;
  opts.minimizer_progress_to_stdout = false;
  // Start close to Gauss-Newton: the weakly observable directions (extrinsic translation,
  // accelerometer bias) are strongly correlated with others, and Ceres' default initial
  // damping (radius 1e4) makes LM crawl along them (11+ iterations per scan instead of 4-5,
  // same optimum).
  opts.initial_trust_region_radius = 1e8;
  ceres::Solver::Summary summary;
  ceres::Solve(opts, &problem, &summary);
  spdlog::debug(
      "FixedLagSmoother: solve {:.2f} ms (preprocess {:.2f}, residuals {:.2f}, jacobians {:.2f}, linear solver {:.2f}), "
      "{} iterations, {}",
      1e3 * summary.total_time_in_seconds, 1e3 * summary.preprocessor_time_in_seconds,
      1e3 * summary.residual_evaluation_time_in_seconds, 1e3 * summary.jacobian_evaluation_time_in_seconds,
      1e3 * summary.linear_solver_time_in_seconds, summary.iterations.size(), summary.message);
  return summary;
}

SolverReport solverReport(const ceres::Solver::Summary& summary, bool states_finite) {
  SolverReport r;
  r.iterations = static_cast<int>(summary.iterations.size());
  r.initial_cost = summary.initial_cost;
  r.final_cost = summary.final_cost;
  r.solve_time_ms = summary.total_time_in_seconds * 1e3;
  r.converged = summary.termination_type == ceres::CONVERGENCE;
  r.usable = summary.IsSolutionUsable() && states_finite;
  return r;
}
}  // namespace

FixedLagSmoother::FixedLagSmoother(const SmootherConfig& config, const ExtrinsicsConfig& extrinsics, const Vec3& g_W)
    : config_(config), extrinsics_config_(extrinsics), g_W_(g_W) {
  validateConfig(config_);
  validateConfig(extrinsics_config_);
  if (!g_W_.allFinite()) throw std::invalid_argument("FixedLagSmoother: gravity must be finite");
  poseToParams(extrinsics_config_.T_B_L.toPose(), T_B_L_);
}

FixedLagSmoother::~FixedLagSmoother() = default;

BlockShape FixedLagSmoother::shapeOf(const double* block) const {
  if (block == T_B_L_) return kPoseShape;
  for (const auto& kf : window_) {
    if (block == kf->pose) return kPoseShape;
    if (block == kf->speed_bias) return kSpeedBiasShape;
  }
  throw std::logic_error("FixedLagSmoother: unknown parameter block");
}

void FixedLagSmoother::addFactor(FactorKind kind, std::unique_ptr<ceres::CostFunction> cost,
                                 std::vector<double*> blocks, std::unique_ptr<ceres::LossFunction> loss) {
  Factor f;
  f.kind = kind;
  f.cost = std::move(cost);
  f.loss = std::move(loss);
  for (double* b : blocks) f.shapes.push_back(shapeOf(b));
  f.blocks = std::move(blocks);
  factors_.push_back(std::move(f));
}

void FixedLagSmoother::initialize(const NavState& state, const ImuBias& bias, const StatePriorSigmas& sigmas) {
  window_.clear();
  factors_.clear();
  dropped_any_ = false;
  last_extrinsic_covariance_t_.reset();
  poseToParams(extrinsics_config_.T_B_L.toPose(), T_B_L_);

  auto kf = std::make_unique<Keyframe>();
  kf->t = state.t;
  poseToParams(state.T_W_B, kf->pose);
  Eigen::Map<Eigen::Matrix<double, 9, 1>> sb(kf->speed_bias);
  sb << state.v_W, bias.acc, bias.gyro;
  window_.push_back(std::move(kf));
  Keyframe& k0 = *window_.back();

  Eigen::VectorXd w(15);
  w << Vec3::Constant(1.0 / sigmas.rotation), Vec3::Constant(1.0 / sigmas.position),
      Vec3::Constant(1.0 / sigmas.velocity), Vec3::Constant(1.0 / sigmas.acc_bias),
      Vec3::Constant(1.0 / sigmas.gyro_bias);
  std::vector<Eigen::VectorXd> x0{Eigen::Map<const Eigen::VectorXd>(k0.pose, 7),
                                  Eigen::Map<const Eigen::VectorXd>(k0.speed_bias, 9)};
  addFactor(FactorKind::kStatePrior,
            std::make_unique<LinearPriorFactor>(std::vector<BlockShape>{kPoseShape, kSpeedBiasShape}, std::move(x0),
                                                Eigen::MatrixXd(w.asDiagonal()), Eigen::VectorXd::Zero(15)),
            {k0.pose, k0.speed_bias});

  if (extrinsics_config_.estimate_online) {
    Eigen::VectorXd we(6);
    we << Vec3::Constant(1.0 / extrinsics_config_.prior_sigma_rotation),
        Vec3::Constant(1.0 / extrinsics_config_.prior_sigma_translation);
    addFactor(FactorKind::kExtrinsicPrior,
              std::make_unique<LinearPriorFactor>(std::vector<BlockShape>{kPoseShape},
                                                  std::vector<Eigen::VectorXd>{Eigen::Map<const Eigen::VectorXd>(T_B_L_, 7)},
                                                  Eigen::MatrixXd(we.asDiagonal()), Eigen::VectorXd::Zero(6)),
              {T_B_L_});
  }
  spdlog::debug("FixedLagSmoother: initialized at {}", sinceStartAndStamp(state.t, 6));
}

KeyframeEstimate FixedLagSmoother::estimateOf(const Keyframe& kf) const {
  KeyframeEstimate e;
  e.state.t = kf.t;
  e.state.T_W_B = paramsToPose(kf.pose);
  const Eigen::Map<const Eigen::Matrix<double, 9, 1>> sb(kf.speed_bias);
  e.state.v_W = sb.segment<3>(0);
  e.bias.acc = sb.segment<3>(3);
  e.bias.gyro = sb.segment<3>(6);
  return e;
}

std::vector<KeyframeEstimate> FixedLagSmoother::keyframes() const {
  std::vector<KeyframeEstimate> out;
  out.reserve(window_.size());
  for (const auto& kf : window_) out.push_back(estimateOf(*kf));
  return out;
}

KeyframeEstimate FixedLagSmoother::latest() const {
  return window_.empty() ? KeyframeEstimate{} : estimateOf(*window_.back());
}

Pose FixedLagSmoother::extrinsic() const { return paramsToPose(T_B_L_); }

std::unique_ptr<ceres::LossFunction> FixedLagSmoother::lidarLoss() const {
  if (config_.lidar_robust_kernel == RobustKernel::kHuber) return std::make_unique<ceres::HuberLoss>(config_.lidar_robust_width);
  if (config_.lidar_robust_kernel == RobustKernel::kCauchy) return std::make_unique<ceres::CauchyLoss>(config_.lidar_robust_width);
  return nullptr;
}

bool FixedLagSmoother::addLidarFactor(const LidarMeasurement& m, Keyframe& from, Keyframe& to, double t) {
  if (!usableLidarMeasurement(m.T_Lprev_Lcurr, m.information)) {
    if (input_log_.allow(t)) {
      spdlog::warn("FixedLagSmoother: lidar measurement at {} is not finite/symmetric; ignored{}", sinceStartAndStamp(t, 6), input_log_.suppressedNote());
    }
    return false;
  }
  addFactor(FactorKind::kLidar, makeLidarFactor(m.T_Lprev_Lcurr, m.information / config_.lidar_covariance_scale),
            {from.pose, to.pose, T_B_L_}, lidarLoss());
  return true;
}

bool FixedLagSmoother::addLidarMapFactor(const LidarMapMeasurement& m, Keyframe& cur) {
  if (!usableLidarMeasurement(m.T_W_L, m.information)) {
    if (input_log_.allow(cur.t)) {
      spdlog::warn("FixedLagSmoother: lidar map measurement at {} is not finite/symmetric; ignored{}", sinceStartAndStamp(cur.t, 6), input_log_.suppressedNote());
    }
    return false;
  }
  addFactor(FactorKind::kLidar, makeLidarMapFactor(m.T_W_L, m.information / config_.lidar_covariance_scale),
            {cur.pose, T_B_L_}, lidarLoss());
  return true;
}

void FixedLagSmoother::addLinkFactors(const std::vector<LidarLink>& links, Keyframe& cur, SmootherResult& res) {
  for (const LidarLink& link : links) {
    Keyframe* from = nullptr;
    for (auto it = window_.rbegin() + 1; it != window_.rend(); ++it) {
      if ((*it)->t == link.t_from) {
        from = it->get();
        break;
      }
    }
    if (!from) {
      if (input_log_.allow(link.t_from)) {
        spdlog::warn("FixedLagSmoother: lidar link from {} ignored: no such keyframe in the window{}", sinceStartAndStamp(link.t_from, 6), input_log_.suppressedNote());
      }
      ++res.links_ignored;
    } else if (addLidarFactor(link.measurement, *from, cur, cur.t)) {
      ++res.links_added;
    } else {
      ++res.links_ignored;
    }
  }
}

void FixedLagSmoother::addWheelFactor(const WheelVelocityMeasurement& wheel, Keyframe& cur) {
  if (!wheel.v_B.allFinite() || !wheel.information.allFinite()) {
    if (input_log_.allow(cur.t)) {
      spdlog::warn("FixedLagSmoother: wheel measurement at {} is not finite; ignored{}", sinceStartAndStamp(cur.t, 6), input_log_.suppressedNote());
    }
    return;
  }
  addFactor(FactorKind::kWheel, makeWheelFactor(wheel), {cur.pose, cur.speed_bias});
}

std::string FixedLagSmoother::keyframeInputError(double t, const Preintegration& preint) const {
  if (!initialized()) return "not initialized";
  const double t_prev = window_.back()->t;
  if (!std::isfinite(t) || t <= t_prev) return "keyframe time does not increase";
  if (!preintegrationFinite(preint) || preint.deltaTime() <= 0.0) return "pre-integration is empty or not finite";
  // Not an IMU gap (the imu module's ImuGapRule flags those): a pre-integration that does
  // not span the keyframe interval means the caller integrated the wrong samples.
  const double mismatch = std::abs(preint.deltaTime() - (t - t_prev));
  if (mismatch > 0.01 + 0.1 * (t - t_prev)) {
    if (input_log_.allow(t)) {
      spdlog::warn("FixedLagSmoother: pre-integration covers {:.4f} s but keyframes are {:.4f} s apart{}",
                   preint.deltaTime(), t - t_prev, input_log_.suppressedNote());
    }
  }
  return "";
}

bool FixedLagSmoother::appendPredictedKeyframe(double t, const Preintegration& preint) {
  const KeyframeEstimate prev_est = estimateOf(*window_.back());
  const NavState pred = preint.predict(prev_est.state, prev_est.bias, g_W_);
  if (!pred.T_W_B.matrix().allFinite() || !pred.v_W.allFinite()) return false;
  auto kf = std::make_unique<Keyframe>();
  kf->t = t;
  poseToParams(pred.T_W_B, kf->pose);
  Eigen::Map<Eigen::Matrix<double, 9, 1>> sb(kf->speed_bias);
  sb << pred.v_W, prev_est.bias.acc, prev_est.bias.gyro;
  Keyframe& prev_kf = *window_.back();
  window_.push_back(std::move(kf));
  Keyframe& cur = *window_.back();
  addFactor(FactorKind::kImu, std::make_unique<ImuFactor>(preint, g_W_),
            {prev_kf.pose, prev_kf.speed_bias, cur.pose, cur.speed_bias});
  return true;
}

SmootherResult FixedLagSmoother::addKeyframe(double t, const Preintegration& preint,
                                             const std::optional<LidarMeasurement>& lidar,
                                             const std::optional<WheelVelocityMeasurement>& wheel,
                                             const std::vector<LidarLink>& links,
                                             const std::optional<LidarMapMeasurement>& lidar_map) {
  const auto t_start = std::chrono::steady_clock::now();
  SmootherResult res;
  auto reject = [&](const std::string& why) {
    if (solve_log_.allow(t)) {
      spdlog::warn("FixedLagSmoother: keyframe at {} rejected: {}{}", sinceStartAndStamp(t, 6), why, solve_log_.suppressedNote());
    }
    res.ok = false;
    res.message = why;
    res.latest = latest();
    res.T_B_L = extrinsic();
    res.window_size = static_cast<int>(window_.size());
    return res;
  };
  const std::string input_error = keyframeInputError(t, preint);
  if (!input_error.empty()) return reject(input_error);
  if (!appendPredictedKeyframe(t, preint)) return reject("IMU prediction not finite");
  Keyframe& prev_kf = **(window_.rbegin() + 1);
  Keyframe& cur = *window_.back();

  if (lidar && !addLidarFactor(*lidar, prev_kf, cur, t)) {
    res.message = "lidar measurement ignored (not finite or not symmetric)";
  }
  addLinkFactors(links, cur, res);
  if (lidar_map && !addLidarMapFactor(*lidar_map, cur)) {
    res.message = "lidar map measurement ignored (not finite or not symmetric)";
  }
  if (wheel) addWheelFactor(*wheel, cur);

  SmootherResult solved = solve();
  solved.message = res.message.empty() ? solved.message : res.message;
  solved.links_added = res.links_added;
  solved.links_ignored = res.links_ignored;
  solved.marginalized = shrinkWindow(solved.prior_rank);
  solved.window_size = static_cast<int>(window_.size());
  solved.total_time_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t_start).count();
  return solved;
}

void FixedLagSmoother::buildProblem(ceres::Problem& problem) {
  for (const auto& kf : window_) {
    problem.AddParameterBlock(kf->pose, 7, &manifold_);
    problem.AddParameterBlock(kf->speed_bias, 9);
  }
  problem.AddParameterBlock(T_B_L_, 7, &manifold_);
  if (!extrinsics_config_.estimate_online) problem.SetParameterBlockConstant(T_B_L_);
  if (!config_.marginalize && dropped_any_) problem.SetParameterBlockConstant(window_.front()->pose);
  for (const Factor& f : factors_) problem.AddResidualBlock(f.cost.get(), f.loss.get(), f.blocks);
}

FixedLagSmoother::StateSnapshot FixedLagSmoother::snapshotStates() const {
  StateSnapshot snapshot;
  for (const auto& kf : window_) {
    snapshot.emplace_back(kf->pose, kf->pose + 7);
    snapshot.emplace_back(kf->speed_bias, kf->speed_bias + 9);
  }
  snapshot.emplace_back(T_B_L_, T_B_L_ + 7);
  return snapshot;
}

void FixedLagSmoother::restoreStates(const StateSnapshot& snapshot) {
  std::size_t s = 0;
  for (const auto& kf : window_) {
    std::copy(snapshot[s].begin(), snapshot[s].end(), kf->pose);
    std::copy(snapshot[s + 1].begin(), snapshot[s + 1].end(), kf->speed_bias);
    s += 2;
  }
  std::copy(snapshot[s].begin(), snapshot[s].end(), T_B_L_);
}

bool FixedLagSmoother::statesFinite() const {
  bool finite = true;
  for (const auto& kf : window_) {
    finite = finite && Eigen::Map<const Eigen::Matrix<double, 7, 1>>(kf->pose).allFinite() &&
             Eigen::Map<const Eigen::Matrix<double, 9, 1>>(kf->speed_bias).allFinite();
  }
  return finite && Eigen::Map<const Eigen::Matrix<double, 7, 1>>(T_B_L_).allFinite();
}

SmootherResult FixedLagSmoother::solve() {
  SmootherResult res;
  res.ok = true;
  ceres::Problem::Options popts;
  popts.cost_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  popts.manifold_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  popts.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  ceres::Problem problem(popts);
  buildProblem(problem);
  const StateSnapshot before = snapshotStates();  // restored if the solve goes wrong

  const ceres::Solver::Summary summary = runSolver(problem, config_);
  res.solver = solverReport(summary, statesFinite());
  if (!res.solver.usable) {
    if (solve_log_.allow(window_.back()->t)) {
      spdlog::warn("FixedLagSmoother: solve not usable ({}); keeping the initial guess{}", summary.message,
                   solve_log_.suppressedNote());
    }
    restoreStates(before);
    res.message = "solver failed: " + summary.message;
  }
  computeCovariances(problem, res);
  res.latest = latest();
  res.T_B_L = extrinsic();
  return res;
}

void FixedLagSmoother::computeCovariances(ceres::Problem& problem, SmootherResult& res) {
  // One ceres::Covariance for both: the latest pose's (smoother.compute_covariance) and,
  // every extrinsics.covariance_interval, the extrinsic's (how well the motion so far has
  // observed T_B_L, direction by direction).
  const double t_now = window_.back()->t;
  const bool want_pose = config_.compute_covariance && res.solver.usable;
  const bool want_extrinsic =
      extrinsics_config_.estimate_online && extrinsics_config_.covariance_interval > 0.0 && res.solver.usable &&
      (!last_extrinsic_covariance_t_ || t_now - *last_extrinsic_covariance_t_ >= extrinsics_config_.covariance_interval - 1e-9);
  if (!want_pose && !want_extrinsic) return;
  double* pose = window_.back()->pose;
  std::vector<std::pair<const double*, const double*>> blocks;
  if (want_pose) blocks.emplace_back(pose, pose);
  if (want_extrinsic) {
    blocks.emplace_back(T_B_L_, T_B_L_);
    last_extrinsic_covariance_t_ = t_now;
  }
  ceres::Covariance::Options copts;
  copts.num_threads = config_.num_threads;
  ceres::Covariance covariance(copts);
  const bool computed = covariance.Compute(blocks, &problem);
  if (want_pose) readPoseCovariance(covariance, computed, res);
  if (want_extrinsic) readExtrinsicCovariance(covariance, computed, res);
}

void FixedLagSmoother::readPoseCovariance(const ceres::Covariance& covariance, bool computed, SmootherResult& res) const {
  const double* pose = window_.back()->pose;
  Eigen::Matrix<double, 6, 6, Eigen::RowMajor> C;
  if (computed && covariance.GetCovarianceBlockInTangentSpace(pose, pose, C.data())) {
    // Tangent translation is in W; the right perturbation's is in B: rho_B = R^T dt_W.
    Mat6 A = Mat6::Identity();
    A.bottomRightCorner<3, 3>() = paramsToPose(pose).linear().transpose();
    res.covariance = A * Mat6(C) * A.transpose();
    res.covariance_valid = res.covariance.allFinite();
  } else {
    if (solve_log_.allow(window_.back()->t)) {
      spdlog::warn("FixedLagSmoother: covariance of the latest pose could not be computed{}", solve_log_.suppressedNote());
    }
  }
}

void FixedLagSmoother::readExtrinsicCovariance(const ceres::Covariance& covariance, bool computed,
                                               SmootherResult& res) const {
  Eigen::Matrix<double, 6, 6, Eigen::RowMajor> C;
  if (computed && covariance.GetCovarianceBlockInTangentSpace(T_B_L_, T_B_L_, C.data())) {
    res.extrinsic_covariance = Mat6(C);  // tangent [phi; rho]: rho is the translation in B
    res.extrinsic_covariance_valid = res.extrinsic_covariance.allFinite();
  } else {
    if (solve_log_.allow(window_.back()->t)) {
      spdlog::warn("FixedLagSmoother: covariance of the extrinsic could not be computed{}", solve_log_.suppressedNote());
    }
  }
}

std::vector<std::size_t> FixedLagSmoother::factorsTouching(const Keyframe& kf) const {
  std::vector<std::size_t> touching;
  for (std::size_t i = 0; i < factors_.size(); ++i) {
    const auto& b = factors_[i].blocks;
    if (std::find(b.begin(), b.end(), kf.pose) != b.end() || std::find(b.begin(), b.end(), kf.speed_bias) != b.end()) {
      touching.push_back(i);
    }
  }
  return touching;
}

int FixedLagSmoother::shrinkWindow(int& prior_rank) {
  int removed = 0;
  prior_rank = 0;
  while (window_.size() > 2 && window_.back()->t - window_.front()->t >= config_.window - 1e-6) {
    removeOldest(prior_rank);
    ++removed;
  }
  return removed;
}

void FixedLagSmoother::removeOldest(int& prior_rank) {
  Keyframe& old = *window_.front();
  const std::vector<std::size_t> touching = factorsTouching(old);
  std::unique_ptr<LinearPriorFactor> prior;
  std::vector<double*> prior_blocks;
  if (config_.marginalize) {
    std::vector<FactorRef> refs;
    for (std::size_t i : touching) {
      refs.push_back({factors_[i].cost.get(), factors_[i].blocks, factors_[i].shapes, factors_[i].loss.get()});
    }
    std::vector<double*> constant;
    if (!extrinsics_config_.estimate_online) constant.push_back(T_B_L_);
    MarginalizationResult m = marginalize(refs, {old.pose, old.speed_bias}, constant);
    prior = std::move(m.prior);
    prior_blocks = std::move(m.kept_blocks);
    prior_rank = m.rank;
  } else {
    dropped_any_ = true;
  }
  for (auto it = touching.rbegin(); it != touching.rend(); ++it) factors_.erase(factors_.begin() + *it);
  window_.pop_front();
  if (prior) addFactor(FactorKind::kMarginalization, std::move(prior), std::move(prior_blocks));
}

}  // namespace lion
