// The LION pipeline fed by the feed loop gives bit for bit what the Estimator gives when
// driven directly with the same messages; so does the timed pipeline of `lion bench`,
// which also times every scan.
#include <gtest/gtest.h>

#include <vector>

#include "lion/estimator/estimator.h"
#include "lion/pipeline/factory.h"
#include "lion/pipeline/feed.h"
#include "lion/pipeline/timed_pipeline.h"
#include "recorded_run.h"

namespace lion::test {
namespace {

struct Collected {
  std::vector<OdometryOutput> odometry;
  std::vector<KeyframeOutput> keyframes;
  std::vector<ObservabilityOutput> observability;
  std::vector<HealthOutput> health;
};

PipelineSinks collecting(Collected& c) {
  PipelineSinks s;
  s.on_odometry = [&c](const OdometryOutput& o) { c.odometry.push_back(o); };
  s.on_keyframe = [&c](const KeyframeOutput& k) { c.keyframes.push_back(k); };
  s.on_observability = [&c](const ObservabilityOutput& o) { c.observability.push_back(o); };
  s.on_health = [&c](const HealthOutput& h) { c.health.push_back(h); };
  return s;
}

Collected direct(const RecordedRun& rec) {
  Collected c;
  const PipelineSinks s = collecting(c);
  Estimator est(rec.config, EstimatorMethod::kLion,
                {s.on_odometry, s.on_keyframe, s.on_observability, s.on_health, s.on_map_cloud});
  for (const SensorMessage& m : rec.messages) {
    switch (m.kind) {
      case SensorMessage::Kind::kImu: est.addImu(m.imu); break;
      case SensorMessage::Kind::kLidar: est.addLidar(m.lidar); break;
      case SensorMessage::Kind::kWheel: est.addWheel(m.wheel); break;
    }
  }
  est.finish();
  return c;
}

void expectBitEqual(const Collected& a, const Collected& b) {
  ASSERT_EQ(a.odometry.size(), b.odometry.size());
  for (std::size_t i = 0; i < a.odometry.size(); ++i) {
    ASSERT_EQ(a.odometry[i].t, b.odometry[i].t) << i;
    ASSERT_TRUE(a.odometry[i].T_W_B.matrix() == b.odometry[i].T_W_B.matrix()) << i;
    ASSERT_TRUE(a.odometry[i].v_W == b.odometry[i].v_W) << i;
    ASSERT_TRUE(a.odometry[i].covariance == b.odometry[i].covariance) << i;
  }
  ASSERT_EQ(a.keyframes.size(), b.keyframes.size());
  for (std::size_t i = 0; i < a.keyframes.size(); ++i) {
    ASSERT_EQ(a.keyframes[i].t, b.keyframes[i].t) << i;
    ASSERT_TRUE(a.keyframes[i].T_W_B.matrix() == b.keyframes[i].T_W_B.matrix()) << i;
    ASSERT_TRUE(a.keyframes[i].bias.acc == b.keyframes[i].bias.acc) << i;
    ASSERT_TRUE(a.keyframes[i].bias.gyro == b.keyframes[i].bias.gyro) << i;
  }
  ASSERT_EQ(a.observability.size(), b.observability.size());
  for (std::size_t i = 0; i < a.observability.size(); ++i) ASSERT_EQ(a.observability[i].kappa, b.observability[i].kappa) << i;
  ASSERT_EQ(a.health.size(), b.health.size());
  for (std::size_t i = 0; i < a.health.size(); ++i) ASSERT_EQ(a.health[i].state, b.health[i].state) << i;
}

TEST(LionPipeline, FeedGivesWhatTheEstimatorGivesDirectly) {
  const RecordedRun& rec = recordedMine();
  const Collected want = direct(rec);
  ASSERT_GT(want.keyframes.size(), 20u);
  ASSERT_GT(want.odometry.size(), 500u);

  Collected got;
  const auto p = makePipeline(PipelineMethod::kLion, rec.config, collecting(got));
  VectorSource source(rec.messages);
  const FeedResult r = feed(source, *p);
  EXPECT_EQ(r.all.messages, rec.messages.size());
  expectBitEqual(want, got);
  EXPECT_EQ(p->summary().estimator->keyframes, want.keyframes.size());
}

TEST(LionPipeline, TimedPipelineGivesTheSameAndTimesEachScan) {
  const RecordedRun& rec = recordedMine();
  const Collected want = direct(rec);

  Collected got;
  TimedPipeline p(PipelineMethod::kLion, rec.config, collecting(got));
  VectorSource source(rec.messages);
  FeedOptions o;
  o.finish = false;  // scans processed by finish() are not timed
  const FeedResult r = feed(source, p, o);
  const std::size_t keyframes_fed = got.keyframes.size();
  p.finish();
  expectBitEqual(want, got);
  // One timing per scan processed while fed; every other IMU call timed as an output.
  EXPECT_EQ(p.timing().scan_ms.size(), keyframes_fed);
  EXPECT_GT(p.timing().imu_us.size() + p.timing().scan_ms.size(), r.imu.messages - 1);
  EXPECT_LE(p.timing().imu_us.size(), r.imu.messages);
  for (double ms : p.timing().scan_ms) EXPECT_GT(ms, 0.0);
}

}  // namespace
}  // namespace lion::test
