// Lidar front-end kernels, one thread: preprocessing (crop, deskew, voxel grid,
// covariances, k-d tree) and GICP on a VLP-16-like scan (16 rings x 1800 azimuths =
// 28,800 rays, 10 Hz) ray cast in a mine-like gallery with pillars; also the real pair.
// Run: build/bin/bench_gicp --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <vector>

#include "lion/io/point_cloud_file.h"
#include "lion/lidar/gicp.h"
#include "lion/lidar/observability.h"
#include "lion/lidar/preprocess.h"

namespace {
using lion::Pose;
using lion::Vec3;

struct Box {
  Vec3 lo, hi;
};

/// Slab test: entry and exit distance of a ray through a box (exit < entry: no hit).
void slabs(const Box& b, const Vec3& o, const Vec3& d, double* t_in, double* t_out) {
  double a = -std::numeric_limits<double>::infinity(), z = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 3; ++k) {
    const double inv = 1.0 / d[k];
    double t0 = (b.lo[k] - o[k]) * inv, t1 = (b.hi[k] - o[k]) * inv;
    if (t0 > t1) std::swap(t0, t1);
    a = std::max(a, t0);
    z = std::min(z, t1);
  }
  *t_in = a;
  *t_out = z;
}

/// A 120 x 8 x 4 m gallery with a row of pillars; rays from inside hit the walls (exit
/// distance of the outer box) or a pillar (entry distance).
struct Gallery {
  Box outer{Vec3(-60, -4, -1.5), Vec3(60, 4, 2.5)};
  std::vector<Box> pillars;
  Gallery() {
    for (int i = -10; i <= 10; ++i) pillars.push_back({Vec3(6.0 * i - 0.5, 1.5, -1.5), Vec3(6.0 * i + 0.5, 2.5, 2.5)});
    pillars.push_back({Vec3(3, -4, -1.5), Vec3(4, -3, 0.5)});
  }
  double cast(const Vec3& o, const Vec3& d) const {
    double tin, best;
    slabs(outer, o, d, &tin, &best);
    for (const Box& p : pillars) {
      double a, z;
      slabs(p, o, d, &a, &z);
      if (a <= z && a > 0.0 && a < best) best = a;
    }
    return best;
  }
};

/// The sensor moves at v [m/s] along x and turns at w [rad/s] about z during the sweep.
struct Motion {
  double v = 1.0, w = 0.2;
  Pose T_W_L(double t) const { return lion::makePose(lion::expSO3(Vec3(0, 0, w * t)), Vec3(v * t, 0.3 * v * t, 0.0)); }
};

lion::LidarScan vlp16Scan(const Gallery& g, const Motion& m, double stamp) {
  lion::LidarScan scan;
  scan.stamp = stamp;
  const int azimuths = 1800;
  for (int a = 0; a < azimuths; ++a) {
    const double dt = 0.1 * a / azimuths;
    const Pose T = m.T_W_L(stamp + dt);
    const double az = 2.0 * M_PI * a / azimuths;
    for (int ring = 0; ring < 16; ++ring) {
      const double el = (-15.0 + 2.0 * ring) * M_PI / 180.0;
      const Vec3 d_L(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
      const double r = g.cast(T.translation(), T.linear() * d_L);
      if (!(r > 0.0) || r > 100.0) continue;
      lion::LidarPoint p;
      p.p_L = (r * d_L).cast<float>();
      p.dt = static_cast<float>(dt);
      p.ring = static_cast<std::uint16_t>(ring);
      scan.points.push_back(p);
    }
  }
  return scan;
}

struct Fixture {
  Gallery gallery;
  Motion motion;
  lion::LidarScan scan0, scan1;
  lion::PreprocessConfig pre;
  lion::RangeLimits range{0.5, 100.0};
  Fixture() : scan0(vlp16Scan(gallery, motion, 0.0)), scan1(vlp16Scan(gallery, motion, 0.1)) {}
  lion::LidarMotion deskewFor(const lion::LidarScan& s) const {
    const double t_end = lion::scanEndTime(s);
    const Pose T_end_inv = motion.T_W_L(t_end).inverse();
    return [this, T_end_inv](double t) { return T_end_inv * motion.T_W_L(t); };
  }
};

const Fixture& fixture() {
  static const Fixture f;
  return f;
}

void BM_Preprocess(benchmark::State& state) {
  const Fixture& f = fixture();
  lion::PreprocessConfig pre = f.pre;
  pre.voxel_size = static_cast<double>(state.range(0)) / 100.0;
  const lion::LidarMotion motion = f.deskewFor(f.scan1);
  std::size_t out = 0;
  for (auto _ : state) {
    const auto r = lion::preprocessScan(f.scan1, pre, f.range, motion);
    out = r.cloud->size();
    benchmark::DoNotOptimize(r.cloud.get());
  }
  state.counters["points_in"] = static_cast<double>(f.scan1.points.size());
  state.counters["points_out"] = static_cast<double>(out);
}
BENCHMARK(BM_Preprocess)->Arg(25)->Arg(50)->Unit(benchmark::kMillisecond);

void BM_Gicp(benchmark::State& state) {
  const Fixture& f = fixture();
  lion::PreprocessConfig pre = f.pre;
  pre.voxel_size = static_cast<double>(state.range(0)) / 100.0;
  const auto target = lion::preprocessScan(f.scan0, pre, f.range, f.deskewFor(f.scan0));
  const auto source = lion::preprocessScan(f.scan1, pre, f.range, f.deskewFor(f.scan1));
  const Pose truth =
      f.motion.T_W_L(lion::scanEndTime(f.scan0)).inverse() * f.motion.T_W_L(lion::scanEndTime(f.scan1));
  // state.range(1): 0 = identity guess (the full 0.1 m / 1.1 deg motion), 1 = an IMU-like
  // guess 2 cm and 0.1 deg off.
  const Pose guess = state.range(1) == 0 ? Pose::Identity()
                                         : truth * lion::makePose(lion::expSO3(Vec3(0, 0, 0.0017)), Vec3(0.02, 0, 0));
  const lion::Gicp gicp(lion::GicpConfig{});
  lion::GicpResult r;
  for (auto _ : state) {
    r = gicp.align(*target.cloud, *source.cloud, guess);
    benchmark::DoNotOptimize(r.H.data());
  }
  state.counters["iterations"] = r.iterations;
  state.counters["err_mm"] = (r.T_target_source.translation() - truth.translation()).norm() * 1000.0;
  state.counters["points"] = static_cast<double>(source.cloud->size());
}
BENCHMARK(BM_Gicp)->Args({25, 0})->Args({50, 0})->Args({50, 1})->Unit(benchmark::kMillisecond);

void BM_Observability(benchmark::State& state) {
  const Fixture& f = fixture();
  const auto source = lion::preprocessScan(f.scan1, f.pre, f.range, f.deskewFor(f.scan1));
  lion::ObservabilityConfig cfg;
  for (auto _ : state) benchmark::DoNotOptimize(lion::computeObservability(*source.cloud, cfg).kappa);
}
BENCHMARK(BM_Observability)->Unit(benchmark::kMicrosecond);

void BM_RealPair(benchmark::State& state) {
  if (!std::filesystem::exists(LION_SHARED_DIR "/data/gicp_pair/target.ply")) {
    state.SkipWithError("shared data not found: " LION_SHARED_DIR "/data/gicp_pair (the workspace's ../shared is absent)");
    return;
  }
  static const lion::LidarScan tgt = lion::readPointCloudFile(LION_SHARED_DIR "/data/gicp_pair/target.ply");
  static const lion::LidarScan src = lion::readPointCloudFile(LION_SHARED_DIR "/data/gicp_pair/source.ply");
  const Fixture& f = fixture();
  const auto target = lion::preprocessScan(tgt, f.pre, f.range);
  const lion::Gicp gicp(lion::GicpConfig{});
  for (auto _ : state) {
    const auto source = lion::preprocessScan(src, f.pre, f.range);
    const auto r = gicp.align(*target.cloud, *source.cloud);
    benchmark::DoNotOptimize(r.H.data());
  }
}
BENCHMARK(BM_RealPair)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
