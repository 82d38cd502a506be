// HeRO end to end on the simulator: LION's lidar input removed for 2 s mid-run hands the
// output over to WIO and back, the IMU-rate output never stops and does not jump.
#include <gtest/gtest.h>

#include <cmath>

#include "lion/hero/supervisor.h"
#include "sim_run.h"

namespace lion::test {
namespace {

struct HeroSimRun {
  Trajectory gt, out;
  std::vector<hero::SupervisedOutput> outputs;
  std::vector<hero::SwitchRecord> switches;
  std::size_t imu_sent = 0;
};

HeroSimRun runHeroOnSimulation(const sim::Scenario& scenario, double duration, const Mutator& mutate,
                               const std::function<void(LionConfig&)>& tweak = {}) {
  sim::SimulatorOptions so;
  so.seed = 1;
  so.duration = duration;
  sim::Simulator simulator(scenario, so);
  LionConfig config = sim::calibrationConfig(simulator);
  if (tweak) tweak(config);
  HeroSimRun run;
  PipelineSinks sinks;
  sinks.on_supervised = [&](const hero::SupervisedOutput& o) {
    run.outputs.push_back(o);
    run.out.push_back({o.odometry.t, o.odometry.T_W_B});
  };
  sinks.on_switch = [&](const hero::SwitchRecord& r) { run.switches.push_back(r); };
  const auto hero = makePipeline(PipelineMethod::kHero, config, sinks);
  run.imu_sent = streamSimulation(simulator, *hero, mutate, run.gt).imu.messages;
  return run;
}

/// Ground-truth position at t (linear interpolation).
Vec3 gtAt(const Trajectory& gt, double t) {
  for (std::size_t k = 1; k < gt.size(); ++k) {
    if (gt[k].t >= t) {
      const double a = (t - gt[k - 1].t) / (gt[k].t - gt[k - 1].t);
      return (1 - a) * gt[k - 1].T.translation() + a * gt[k].T.translation();
    }
  }
  return gt.back().T.translation();
}

TEST(HeroSim, LidarDropoutHandsOverToWioAndBack) {
  // arch-coal-mine: LION is active (kappa below the threshold) for the first ~8 s.
  const sim::Scenario scenario = loadTestScenario("arch-coal-mine");
  const double t_drop = scenario.start_time + 3.5, t_back = scenario.start_time + 5.5;
  const auto drop_lidar = [&](sim::SimMessage& m) {
    return !(m.kind == sim::SimMessage::Kind::kLidar && m.lidar.stamp >= t_drop && m.lidar.stamp < t_back);
  };
  const HeroSimRun run = runHeroOnSimulation(scenario, 12.0, drop_lidar);
  ASSERT_FALSE(run.outputs.empty());

  // Switches: start on LION; to WIO once the lidar timeout passes; back after recover_hold.
  const HeroConfig hc;
  bool to_wio = false, back = false;
  for (const auto& s : run.switches) {
    std::printf("switch t=%.3f %s -> %s: %s\n", s.t, s.from.c_str(), s.to.c_str(), s.reason.c_str());
    if (s.to == "wio" && s.t > t_drop && s.t < t_drop + 0.1 + hc.lidar_timeout + 0.1) {
      to_wio = true;
      EXPECT_NE(s.reason.find("lidar"), std::string::npos) << s.reason;
    }
    if (to_wio && s.to == "lion" && s.t >= t_back + hc.recover_hold - 0.2) back = true;
  }
  EXPECT_EQ(run.switches.front().to, "lion");
  EXPECT_TRUE(to_wio) << "no hand-over to WIO during the lidar dropout";
  EXPECT_TRUE(back) << "no return to LION after the lidar came back";

  // The output never stops (one per IMU sample after the start) and does not jump at a
  // switch: the step across each switch matches the ground-truth step within 1 mm.
  double max_dt = 0.0, max_jump = 0.0;
  for (std::size_t k = 1; k < run.outputs.size(); ++k) {
    const auto& a = run.outputs[k - 1].odometry;
    const auto& b = run.outputs[k].odometry;
    max_dt = std::max(max_dt, b.t - a.t);
    if (run.outputs[k].source == run.outputs[k - 1].source) continue;  // not a switch
    const Vec3 d_out = b.T_W_B.translation() - a.T_W_B.translation();
    const Vec3 d_gt = gtAt(run.gt, b.t) - gtAt(run.gt, a.t);
    max_jump = std::max(max_jump, (d_out - d_gt).norm());
  }
  std::printf("outputs %zu of %zu IMU samples, max interval %.4f s, max step error %.5f m\n", run.outputs.size(),
              run.imu_sent, max_dt, max_jump);
  EXPECT_LT(max_dt, 0.0051);
  EXPECT_LT(max_jump, 1e-3);
  EXPECT_GT(run.outputs.size(), run.imu_sent * 8 / 10);

  // And the supervised output stays accurate through the dropout.
  const EvalResult r = evaluateRun(run.gt, run.out);
  std::printf("hero with a 2 s lidar dropout: t=%.2f%%, final %.3f m\n", r.paper.t_percent,
              r.paper.final_position_error);
  EXPECT_LT(r.paper.final_position_error, 1.5);
}

// Into the shaft (kappa above 10 from ~8 s on): the paper's switch on kappa hands over to
// WIO; with hero.trust_wheel_aided_lion (default) LION's wheel factor covers the shaft and
// LION stays active.
TEST(HeroSim, KappaSwitchUnlessLionIsWheelAided) {
  const sim::Scenario scenario = loadTestScenario("arch-coal-mine");
  auto kappaSwitches = [](const HeroSimRun& run) {
    std::size_t n = 0;
    for (const auto& s : run.switches) {
      std::printf("switch t=%.3f %s -> %s: %s\n", s.t, s.from.c_str(), s.to.c_str(), s.reason.c_str());
      if (s.to == "wio" && s.reason.find("degenerate") != std::string::npos) ++n;
    }
    return n;
  };
  const HeroSimRun trusting = runHeroOnSimulation(scenario, 25.0, {});
  const HeroSimRun paper =
      runHeroOnSimulation(scenario, 25.0, {}, [](LionConfig& c) { c.hero.trust_wheel_aided_lion = false; });
  EXPECT_EQ(kappaSwitches(trusting), 0u);
  EXPECT_GE(kappaSwitches(paper), 1u);
  const EvalResult rt = evaluateRun(trusting.gt, trusting.out), rp = evaluateRun(paper.gt, paper.out);
  std::printf("25 s into the shaft: trusting wheel-aided LION t=%.2f%% final %.3f m | switching on kappa t=%.2f%% final %.3f m\n",
              rt.paper.t_percent, rt.paper.final_position_error, rp.paper.t_percent, rp.paper.final_position_error);
  EXPECT_LT(rt.paper.t_percent, 3.0);
  EXPECT_LT(rp.paper.t_percent, 3.0);
}

}  // namespace
}  // namespace lion::test
