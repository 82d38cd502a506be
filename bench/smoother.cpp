// Back-end cost per keyframe: FixedLagSmoother::addKeyframe (solve + marginalization
// [+ covariance of the latest pose]) at 10 Hz keyframes with a 3 s window (30 states),
// one thread. Synthetic data (analytic trajectory, noisy IMU and lidar), prepared outside
// the timed region; the window is filled before timing starts.
#include <benchmark/benchmark.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <vector>

#include "../tests/backend/synthetic.h"  // the analytic trajectory of the back-end tests
#include "lion/backend/fixed_lag_smoother.h"

namespace {
using namespace lion;  // NOLINT: bench translation unit only

struct Keyframe {
  double t;
  Preintegration pre;
  LidarMeasurement lidar;
};

struct Data {
  test::AnalyticTrajectory traj;
  Pose T_B_L = makePose(expSO3(Vec3(0.02, -0.03, 1.57)), Vec3(0.15, 0.1, 0.25));
  std::vector<Keyframe> keyframes;
};

const Data& data() {
  static const Data d = [] {
    Data out;
    test::ImuSimulator sim;
    sim.add_noise = true;
    std::mt19937 rng(3);
    for (int k = 1; k <= 400; ++k) {
      const double t0 = 0.1 * (k - 1), t1 = 0.1 * k;
      out.keyframes.push_back({t1, sim.preintegrate(t0, t1, ImuBias{}),
                               test::relativeLidar(sim.traj, out.T_B_L, t0, t1, 1e-3, 2e-3, &rng)});
    }
    return out;
  }();
  return d;
}

void BM_SmootherKeyframe(benchmark::State& state) {
  spdlog::set_level(spdlog::level::warn);
  const Data& d = data();
  SmootherConfig cfg;
  cfg.compute_covariance = state.range(0) != 0;
  cfg.marginalize = true;
  ExtrinsicsConfig ext;
  ext.T_B_L = PoseConfig::fromPose(d.T_B_L);
  FixedLagSmoother smoother(cfg, ext, Vec3(0.0, 0.0, -9.81));
  constexpr std::size_t kWarmup = 35;  // > 30: window full, marginalizing every keyframe
  std::size_t k = 0;
  auto restart = [&] {
    smoother.initialize(d.traj.state(0.0), ImuBias{});
    for (k = 0; k < kWarmup; ++k) smoother.addKeyframe(d.keyframes[k].t, d.keyframes[k].pre, d.keyframes[k].lidar);
  };
  restart();
  std::vector<double> ms;
  double iterations = 0.0;
  for (auto _ : state) {
    if (k >= d.keyframes.size()) {
      state.PauseTiming();
      restart();
      state.ResumeTiming();
    }
    const auto t0 = std::chrono::steady_clock::now();
    const SmootherResult r = smoother.addKeyframe(d.keyframes[k].t, d.keyframes[k].pre, d.keyframes[k].lidar);
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    iterations += r.solver.iterations;
    benchmark::DoNotOptimize(r.latest.state.T_W_B);
    ++k;
  }
  std::sort(ms.begin(), ms.end());
  state.counters["median_wall_ms"] = ms.empty() ? 0.0 : ms[ms.size() / 2];
  state.counters["solver_iterations"] = ms.empty() ? 0.0 : iterations / static_cast<double>(ms.size());
  state.counters["window"] = static_cast<double>(smoother.keyframes().size());
}
BENCHMARK(BM_SmootherKeyframe)->ArgName("covariance")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->MinTime(3.0);

}  // namespace

BENCHMARK_MAIN();
