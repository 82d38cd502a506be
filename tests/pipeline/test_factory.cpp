// The method names and the factory: each method builds, runs on a simulated stream and
// reports what it is; an unknown name is a clear error.
#include <gtest/gtest.h>

#include <stdexcept>

#include "lion/pipeline/factory.h"
#include "lion/pipeline/feed.h"
#include "recorded_run.h"

namespace lion::test {
namespace {

TEST(PipelineMethod, NamesRoundTrip) {
  ASSERT_EQ(pipelineMethodNames().size(), 4u);
  for (const std::string& name : pipelineMethodNames()) EXPECT_EQ(toString(parsePipelineMethod(name)), name);
  EXPECT_EQ(parsePipelineMethod("scan-to-scan"), PipelineMethod::kScanToScan);
  EXPECT_EQ(parsePipelineMethod("hero"), PipelineMethod::kHero);
}

TEST(PipelineMethod, UnknownNameNamesItAndTheKnownOnes) {
  try {
    makePipeline("gps", LionConfig{}, {});
    FAIL() << "no error for an unknown method";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("'gps'"), std::string::npos) << what;
    EXPECT_NE(what.find("lion | scan-to-scan | wio | hero"), std::string::npos) << what;
  }
  EXPECT_THROW(parsePipelineMethod("LION"), std::invalid_argument);  // names are exact
  EXPECT_THROW(parsePipelineMethod(""), std::invalid_argument);
}

struct Outputs {
  std::size_t odometry = 0, keyframes = 0, observability = 0, health = 0, switches = 0, supervised = 0;
};

PipelineSinks counting(Outputs& n) {
  PipelineSinks s;
  s.on_odometry = [&n](const OdometryOutput&) { ++n.odometry; };
  s.on_keyframe = [&n](const KeyframeOutput&) { ++n.keyframes; };
  s.on_observability = [&n](const ObservabilityOutput&) { ++n.observability; };
  s.on_health = [&n](const HealthOutput&) { ++n.health; };
  s.on_switch = [&n](const hero::SwitchRecord&) { ++n.switches; };
  s.on_supervised = [&n](const hero::SupervisedOutput&) { ++n.supervised; };
  return s;
}

TEST(PipelineFactory, EachMethodRunsAndSaysWhatItIs) {
  const RecordedRun& rec = recordedMine();
  for (const std::string& name : pipelineMethodNames()) {
    SCOPED_TRACE(name);
    const PipelineMethod m = parsePipelineMethod(name);
    Outputs n;
    const auto p = makePipeline(name, rec.config, counting(n));
    ASSERT_TRUE(p);
    EXPECT_EQ(p->method(), m);
    VectorSource source(rec.messages);
    feed(source, *p);
    const PipelineSummary s = p->summary();
    EXPECT_EQ(s.method, m);
    EXPECT_TRUE(s.failure.empty()) << s.failure;
    EXPECT_GT(n.odometry, 30u);
    EXPECT_EQ(s.odometry_outputs, n.odometry);
    EXPECT_EQ(n.keyframes > 0, emitsKeyframes(m));
    EXPECT_EQ(n.health > 0, emitsKeyframes(m));
    EXPECT_EQ(n.switches > 0, emitsSwitches(m));
    EXPECT_EQ(s.estimator.has_value(), m != PipelineMethod::kWio);
    EXPECT_EQ(s.wio.has_value(), m == PipelineMethod::kWio);
    EXPECT_EQ(s.supervisor.has_value(), m == PipelineMethod::kHero);
    EXPECT_EQ(n.supervised, m == PipelineMethod::kHero ? n.odometry : 0u);
    if (s.estimator) {
      EXPECT_EQ(s.estimator->keyframes, n.keyframes);
    }
    ASSERT_TRUE(p->health().has_value());
    if (m == PipelineMethod::kScanToScan) {
      EXPECT_EQ(n.odometry, n.keyframes);  // scan-to-scan outputs at the scan rate
    } else {
      EXPECT_GT(n.odometry, 5 * n.keyframes);  // the others at the IMU rate
    }
  }
}

TEST(PipelineFactory, NoDataIsAFailureEveryMethodExplains) {
  for (const std::string& name : pipelineMethodNames()) {
    const auto p = makePipeline(name, recordedMine().config, {});
    p->finish();
    EXPECT_FALSE(p->summary().failure.empty()) << name;
    EXPECT_EQ(p->summary().odometry_outputs, 0u) << name;
  }
}

TEST(PipelineFactory, InvalidConfigIsAnErrorForEveryMethod) {
  LionConfig bad = recordedMine().config;
  bad.imu.rate = -1.0;
  for (const std::string& name : pipelineMethodNames()) EXPECT_ANY_THROW(makePipeline(name, bad, {})) << name;
}

}  // namespace
}  // namespace lion::test
