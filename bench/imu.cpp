// IMU kernels: ns per Preintegration::integrate(), per ImuPropagator sample (the IMU-rate
// output: propagate() + output()), and per residual + residual Jacobians evaluation.
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "lion/imu/imu_propagator.h"
#include "lion/imu/preintegration.h"

namespace {

using lion::ImuSample;
using lion::Vec3;

/// 200 Hz readings of a moving, rotating body (deterministic).
std::vector<ImuSample> makeSamples(int n) {
  std::vector<ImuSample> s(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) {
    const double t = k * 0.005;
    s[static_cast<std::size_t>(k)] = ImuSample{t, Vec3(0.3 * std::sin(t), 0.2 * std::cos(2 * t), 9.81 + 0.1 * std::sin(3 * t)),
                                               Vec3(0.1 * std::sin(0.5 * t), -0.2 * std::cos(t), 0.3)};
  }
  return s;
}

void BM_PreintegrationIntegrate(benchmark::State& state) {
  const auto samples = makeSamples(2000);
  lion::Preintegration pre(lion::ImuNoise{}, lion::ImuBias{});
  std::size_t k = 0;
  for (auto _ : state) {
    if (k == samples.size()) {
      k = 0;
      pre.reset(lion::ImuBias{});
    }
    pre.integrate(samples[k].acc_B, samples[k].omega_B, 0.005);
    ++k;
    benchmark::DoNotOptimize(pre.covariance().data());
  }
}
BENCHMARK(BM_PreintegrationIntegrate);

void BM_PropagatorSample(benchmark::State& state) {
  auto samples = makeSamples(2000);
  lion::ImuPropagator prop;
  lion::NavState x0;
  prop.reset(x0, lion::ImuBias{}, lion::Mat9::Identity() * 1e-4);
  std::size_t k = 0;
  double t_offset = 0.0;
  for (auto _ : state) {
    if (k == samples.size()) {  // continue in time: a long horizon, as between smoother updates
      k = 0;
      t_offset += samples.size() * 0.005;
    }
    ImuSample s = samples[k++];
    s.t += t_offset + 0.005;
    benchmark::DoNotOptimize(prop.propagate(s));
    lion::OdometryOutput out = prop.output();
    benchmark::DoNotOptimize(out.covariance.data());
  }
}
BENCHMARK(BM_PropagatorSample);

void BM_ResidualAndJacobians(benchmark::State& state) {
  const auto samples = makeSamples(20);
  lion::Preintegration pre(lion::ImuNoise{}, lion::ImuBias{});
  for (const auto& s : samples) pre.integrate(s.acc_B, s.omega_B, 0.005);
  lion::NavState i, j = pre.predict(i, lion::ImuBias{}, Vec3(0, 0, -9.81));
  j.v_W.x() += 0.01;
  for (auto _ : state) {
    benchmark::DoNotOptimize(pre.residual(i, lion::ImuBias{}, j, lion::ImuBias{}, Vec3(0, 0, -9.81)).data());
    benchmark::DoNotOptimize(pre.residualJacobians(i, lion::ImuBias{}, j, lion::ImuBias{}, Vec3(0, 0, -9.81)).pose_i.data());
  }
}
BENCHMARK(BM_ResidualAndJacobians);

}  // namespace

BENCHMARK_MAIN();
