// The log of a run with a long degenerate stretch (the arch-coal-mine shaft: kappa above
// the threshold from about 12 s on): the low observability is logged once where it begins,
// with kappa and the threshold, and summarized once where it ends, not once per scan; and
// the lines carry the time since the recording's first message beside the bag stamp.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "common/log_capture.h"
#include "lion/core/log_time.h"
#include "sim_run.h"

namespace lion::test {
namespace {

/// "12.38 s (bag 112.381)" at or after `from` in `line`: both numbers, or false.
bool parseTime(const std::string& line, std::size_t from, double& since_start, double& stamp) {
  const std::size_t at = line.find(" s (bag ", from);
  if (at == std::string::npos) return false;
  std::size_t begin = line.rfind(' ', at - 1);
  begin = begin == std::string::npos ? 0 : begin + 1;
  return std::sscanf(line.c_str() + begin, "%lf s (bag %lf)", &since_start, &stamp) == 2;
}

TEST(LogLines, ALongDegenerateStretchIsLoggedAtEntryAndSummarizedAtExit) {
  const sim::Scenario scenario = loadTestScenario("arch-coal-mine");
  LogCapture log;
  const SimRun run = runOnSimulation(scenario, 20.0, PipelineMethod::kLion);
  std::size_t degenerate = 0;
  for (const ObservabilityOutput& o : run.observability) degenerate += o.degenerate ? 1 : 0;
  ASSERT_GT(degenerate, 40u) << "the shaft should be degenerate for several seconds";

  const auto lines = log.linesWith("low observability");
  for (const std::string& l : lines) std::printf("%s\n", l.c_str());
  ASSERT_EQ(lines.size(), 2u) << "entry and summary, not one line per degenerate scan (" << degenerate << ")";
  EXPECT_NE(lines[0].find("[warning] low observability from "), std::string::npos) << lines[0];
  EXPECT_NE(lines[0].find("above observability.kappa_threshold 10.0 (health WARN)"), std::string::npos) << lines[0];
  EXPECT_NE(lines[1].find("[info] low observability from "), std::string::npos) << lines[1];

  // The run's summary holds the same stretch.
  ASSERT_EQ(run.summary.health_episodes.size(), 1u);
  const HealthEpisodeTotals& e = run.summary.health_episodes.front();
  EXPECT_EQ(e.event, HealthEvent::kLowObservability);
  EXPECT_EQ(e.stretches, 1u);
  EXPECT_GE(e.scans, degenerate * 9 / 10);
  EXPECT_LE(e.scans, degenerate);
  char expected[96];
  std::snprintf(expected, sizeof(expected), "): %zu of ", e.scans);
  EXPECT_NE(lines[1].find(expected), std::string::npos) << lines[1];

  // Entry time: since the first message, the bag stamp beside it.
  const std::optional<double> t0 = logTimeOrigin();
  ASSERT_TRUE(t0.has_value());
  EXPECT_NEAR(*t0, scenario.start_time, 0.011);  // the first IMU / wheel / lidar message
  double since = 0.0, stamp = 0.0;
  ASSERT_TRUE(parseTime(lines[0], 0, since, stamp)) << lines[0];
  EXPECT_NEAR(stamp, e.longest_begin, 1e-3);
  EXPECT_NEAR(since, e.longest_begin - *t0, 0.006);
  EXPECT_GT(since, 5.0);
  EXPECT_LT(since, 20.0);
}

TEST(LogLines, TimesAreSinceTheStartWithTheBagStamp) {
  const sim::Scenario scenario = loadTestScenario("arch-coal-mine");
  LogCapture log;
  runOnSimulation(scenario, 4.0, PipelineMethod::kHero);
  const std::optional<double> t0 = logTimeOrigin();
  ASSERT_TRUE(t0.has_value());
  // The initialization of LION and of WIO and the supervisor's start, at least.
  std::size_t with_time = 0;
  for (const std::string& l : log.lines()) {
    EXPECT_EQ(l.find("t="), std::string::npos) << "a bare stamp: " << l;
    double since = 0.0, stamp = 0.0;
    if (!parseTime(l, 0, since, stamp)) continue;
    ++with_time;
    EXPECT_NEAR(since, stamp - *t0, 0.006) << l;
    EXPECT_GE(since, 0.0) << l;
    EXPECT_LT(since, 4.1) << l;
  }
  EXPECT_GE(with_time, 3u);
  EXPECT_EQ(log.linesWith("initialized at 1.00 s (bag ").size(), 1u);       // LION
  EXPECT_EQ(log.linesWith("wio: initialized at 0.50 s (bag ").size(), 1u);  // WIO
  EXPECT_EQ(log.linesWith("supervisor at 1.00 s (bag ").size(), 1u);
}

}  // namespace
}  // namespace lion::test
