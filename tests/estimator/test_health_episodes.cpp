// HealthEpisodes: a scan-level state is logged where its stretch begins and summarized where
// it ends; a flicker shorter than merge_gap stays one stretch; after logged_per_state
// stretches of one state only the totals are logged.
#include <gtest/gtest.h>

#include "common/log_capture.h"
#include "lion/core/log_time.h"
#include "lion/estimator/health_episodes.h"

namespace lion {
namespace {

constexpr double kT0 = 1000.0;
constexpr double kScan = 0.1;  // 10 Hz

void scan(HealthEpisodes& e, int i, bool degenerate) {
  e.scan(kT0 + kScan * i, degenerate ? HealthState::kWarn : HealthState::kOk,
         degenerate ? HealthEvent::kLowObservability : HealthEvent::kNone, "kappa 12.0 above 10.0");
}

TEST(HealthEpisodes, AFlickeringStretchIsLoggedOnceAtEntryAndOnceAtExit) {
  setLogTimeOrigin(kT0);
  test::LogCapture log;
  HealthEpisodes e;  // merge_gap 1 s
  for (int i = 0; i < 100; ++i) scan(e, i, false);
  // 12.0 s .. 45.0 s: degenerate, except every 4th scan (kappa about the threshold).
  for (int i = 120; i <= 450; ++i) scan(e, i, i % 4 != 1);
  for (int i = 451; i < 600; ++i) scan(e, i, false);
  e.finish();
  const auto lines = log.linesWith("low observability");
  ASSERT_EQ(lines.size(), 2u) << log.lines().size() << " lines";
  EXPECT_NE(lines[0].find("[warning] low observability from 12.00 s (bag 1012.000): kappa 12.0 above 10.0 (health WARN)"),
            std::string::npos)
      << lines[0];
  // Scans 120..450: 331 in the stretch, 83 of them (i % 4 == 1) not degenerate.
  EXPECT_NE(lines[1].find("[info] low observability from 12.00 s to 45.00 s (33.0 s): 248 of 331 scans"),
            std::string::npos)
      << lines[1];
  const auto totals = e.totals();
  ASSERT_EQ(totals.size(), 1u);
  EXPECT_EQ(totals[0].event, HealthEvent::kLowObservability);
  EXPECT_EQ(totals[0].stretches, 1u);
  EXPECT_EQ(totals[0].scans, 248u);
  EXPECT_NEAR(totals[0].seconds, 33.0, 1e-9);
  EXPECT_NEAR(totals[0].longest_begin, kT0 + 12.0, 1e-9);
  EXPECT_NEAR(totals[0].longest_end, kT0 + 45.0, 1e-9);
  clearLogTimeOrigin();
}

TEST(HealthEpisodes, AStretchOpenAtTheEndIsSummarizedByFinish) {
  setLogTimeOrigin(kT0);
  test::LogCapture log;
  HealthEpisodes e;
  for (int i = 0; i < 50; ++i) scan(e, i, i >= 10);
  EXPECT_EQ(log.linesWith("low observability").size(), 1u);  // the entry only, so far
  e.finish();
  const auto lines = log.linesWith("low observability");
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_NE(lines[1].find("from 1.00 s to 4.90 s (3.9 s): 40 of 40 scans"), std::string::npos) << lines[1];
  clearLogTimeOrigin();
}

TEST(HealthEpisodes, SeparateStretchesAreCountedAndTheLoggedOnesCapped) {
  setLogTimeOrigin(kT0);
  test::LogCapture log;
  HealthEpisodeConfig config;
  config.logged_per_state = 2;
  HealthEpisodes e(config);
  // 4 stretches of 10 lidar-gap scans, 3 s apart (beyond merge_gap), and single low-observability scans.
  for (int i = 0; i < 200; ++i) {
    const bool gap = (i % 50) < 10;
    e.scan(kT0 + kScan * i, gap ? HealthState::kWarn : HealthState::kOk, gap ? HealthEvent::kLidarGap : HealthEvent::kNone,
           "");
  }
  e.finish();
  // 2 stretches logged (entry and summary each), then one totals line.
  const auto lines = log.linesWith("lidar gap");
  ASSERT_EQ(lines.size(), 5u) << log.lines().size();
  EXPECT_NE(lines[2].find("later stretches are counted in the summary only"), std::string::npos) << lines[2];
  EXPECT_NE(lines[4].find("lidar gap: 4 stretches in all (2 not logged one by one), 40 scans, 3.6 s"), std::string::npos)
      << lines[4];
  const auto totals = e.totals();
  ASSERT_EQ(totals.size(), 1u);
  EXPECT_EQ(totals[0].stretches, 4u);
  EXPECT_EQ(totals[0].unlogged, 2u);
  clearLogTimeOrigin();
}

TEST(HealthEpisodes, OnlyScanLevelStatesAreStretches) {
  EXPECT_TRUE(isScanEpisodeEvent(HealthEvent::kLowObservability));
  EXPECT_TRUE(isScanEpisodeEvent(HealthEvent::kLidarRejected));
  EXPECT_FALSE(isScanEpisodeEvent(HealthEvent::kImuGap));
  EXPECT_FALSE(isScanEpisodeEvent(HealthEvent::kNone));
  EXPECT_EQ(shortName(HealthEvent::kLowObservability), "low observability");
  EXPECT_EQ(shortName(HealthEvent::kLidarRejected), "lidar rejected");
  EXPECT_EQ(shortName(HealthEvent::kImuGap), "IMU gap");
  test::LogCapture log;
  HealthEpisodes e;
  e.scan(kT0, HealthState::kWarn, HealthEvent::kImuGap, "IMU gap");
  e.finish();
  EXPECT_TRUE(log.lines().empty());
  EXPECT_TRUE(e.totals().empty());
}

}  // namespace
}  // namespace lion
