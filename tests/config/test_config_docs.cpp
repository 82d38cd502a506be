// docs/configuration.md is the output of `lion config --markdown` (configMarkdown()): this
// test fails when the file and the generator differ (regenerate the file with
// `lion config --markdown > docs/configuration.md`).
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "lion/config/lion_config.h"

namespace lion {
namespace {

TEST(ConfigDocs, ConfigurationMdIsTheGeneratorsOutput) {
  const std::string path = std::string(LION_SOURCE_DIR) + "/docs/configuration.md";
  std::ifstream in(path);
  ASSERT_TRUE(in) << "cannot read " << path;
  std::stringstream ss;
  ss << in.rdbuf();
  EXPECT_TRUE(ss.str() == configMarkdown())
      << path << " differs from `lion config --markdown`: regenerate it with\n"
      << "  lion config --markdown > docs/configuration.md";
}

TEST(ConfigDocs, ListsEverySectionKeyAndUnit) {
  const std::string md = configMarkdown();
  for (const char* s : {"## `imu`", "## `wheel_factor`", "## `zero_velocity`", "## `hero`", "## Moved keys"}) {
    EXPECT_NE(md.find(s), std::string::npos) << s;
  }
  // key, type, default, allowed, unit, description
  EXPECT_NE(md.find("| `lidar.rate` | float | `10` | [0.1, 1000] | Hz | nominal sweep rate: the sweep of azimuth-derived times"), std::string::npos);
  EXPECT_NE(md.find("| `gicp.robust_kernel` | enum | `huber` | `none`, `huber`, `cauchy` |"), std::string::npos);
  EXPECT_NE(md.find("| `extrinsics.T_B_L.translation` | list of 3 floats | `[0, 0, 0]` |"), std::string::npos);
  EXPECT_NE(md.find("| `odometry.wheel_factor` | `wheel_factor.enabled` |"), std::string::npos);
}

}  // namespace
}  // namespace lion
