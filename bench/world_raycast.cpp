// Ray casting speed of the simulator's worlds: one VLP-16 sweep (16 rings x 1800 azimuths =
// 28800 rays) in the default room-and-pillar mine, single thread. Compares the packet path
// (World::castRays, rtcIntersect16 on AVX-512, else rtcIntersect8) with one rtcIntersect1 per ray (World::castRay).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "lion/sim/mine.h"
#include "lion/sim/world.h"
#include "lion/sim/world_spec.h"

namespace {

const lion::sim::World& mineWorld() {
  static const std::unique_ptr<lion::sim::World> world = [] {
    lion::sim::WorldSpec spec;
    spec.kind = "mine";
    return lion::sim::World::build(spec, 1);
  }();
  return *world;
}

// A VLP-16 sweep from the middle of an entry, 0.7 m above the floor.
std::vector<lion::sim::Ray> vlp16Sweep(const lion::sim::World& w) {
  lion::sim::MineSpec m;
  const Eigen::Vector2d c = 0.5 * (lion::sim::mineIntersection(m, 2, 3) + lion::sim::mineIntersection(m, 2, 4));
  const float z = w.floorHeight(static_cast<float>(c.x()), static_cast<float>(c.y())) + 0.7f;
  std::vector<lion::sim::Ray> rays;
  for (int az = 0; az < 1800; ++az)
    for (int ring = 0; ring < 16; ++ring) {
      const double el = (-15.0 + 2.0 * ring) * M_PI / 180.0, a = az * 0.2 * M_PI / 180.0;
      lion::sim::Ray r;
      r.origin_W = Eigen::Vector3f(static_cast<float>(c.x()), static_cast<float>(c.y()), z);
      r.dir_W = Eigen::Vector3f(static_cast<float>(std::cos(el) * std::cos(a)), static_cast<float>(std::cos(el) * std::sin(a)),
                                static_cast<float>(std::sin(el)));
      rays.push_back(r);
    }
  return rays;
}

/// Times World::castRays on one ray set (packets), counting rays per second.
void timeCastRays(benchmark::State& state, const lion::sim::World& w, const std::vector<lion::sim::Ray>& rays) {
  std::vector<lion::sim::RayHit> hits;
  for (auto _ : state) {
    w.castRays(rays, hits);
    benchmark::DoNotOptimize(hits.data());
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) * static_cast<int64_t>(rays.size()));
  state.counters["rays_per_s"] = benchmark::Counter(static_cast<double>(rays.size()), benchmark::Counter::kIsIterationInvariantRate);
}

void BM_Vlp16SweepPackets(benchmark::State& state) {
  const auto& w = mineWorld();
  const auto rays = vlp16Sweep(w);
  timeCastRays(state, w, rays);
}
BENCHMARK(BM_Vlp16SweepPackets)->Unit(benchmark::kMillisecond);

// The same rays in blocks of N adjacent columns, ring by ring (the lidar model's order, N = 16):
// each packet holds one ring over adjacent columns instead of the rings of one column.
void BM_Vlp16SweepPacketsRingMajor(benchmark::State& state) {
  const auto& w = mineWorld();
  const auto col_major = vlp16Sweep(w);
  const std::size_t block = static_cast<std::size_t>(state.range(0));
  std::vector<lion::sim::Ray> rays;
  for (std::size_t b = 0; b < 1800; b += block)
    for (std::size_t ring = 0; ring < 16; ++ring)
      for (std::size_t c = b; c < std::min<std::size_t>(b + block, 1800); ++c) rays.push_back(col_major[c * 16 + ring]);
  timeCastRays(state, w, rays);
}
BENCHMARK(BM_Vlp16SweepPacketsRingMajor)->Unit(benchmark::kMillisecond)->Arg(8)->Arg(16);

void BM_Vlp16SweepSingleRays(benchmark::State& state) {
  const auto& w = mineWorld();
  const auto rays = vlp16Sweep(w);
  std::vector<lion::sim::RayHit> hits(rays.size());
  for (auto _ : state) {
    for (std::size_t i = 0; i < rays.size(); ++i) hits[i] = w.castRay(rays[i]);
    benchmark::DoNotOptimize(hits.data());
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) * static_cast<int64_t>(rays.size()));
  state.counters["rays_per_s"] = benchmark::Counter(static_cast<double>(rays.size()), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_Vlp16SweepSingleRays)->Unit(benchmark::kMillisecond);

void BM_BuildSmallMine(benchmark::State& state) {
  lion::sim::WorldSpec spec;
  spec.kind = "mine";
  spec.mine.entries = 3;
  spec.mine.crosscuts = 3;
  for (auto _ : state) benchmark::DoNotOptimize(lion::sim::World::build(spec, 1).get());
}
BENCHMARK(BM_BuildSmallMine)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
