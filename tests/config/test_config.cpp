// Config: defaults, YAML overrides, unknown keys and out-of-range values named in errors.
#include <gtest/gtest.h>

#include "lion/config/lion_config.h"

namespace lion {
namespace {

std::string errorOf(const std::string& yaml) {
  try {
    loadConfigString(yaml);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(Config, DefaultsAreValid) {
  LionConfig c;
  EXPECT_NO_THROW(validateConfig(c));
  EXPECT_EQ(c.imu.topic, "/imu/data");
  EXPECT_DOUBLE_EQ(c.imu.gravity, 9.81);
  EXPECT_FALSE(c.extrinsics.estimate_online);  // measured better fixed (sensor_config.h)
}

TEST(Config, ReadsTheDocumentedKeys) {
  const LionConfig c = loadConfigString(R"(
imu:   {topic: /imu/data, accel_noise_density: 0.003, gyro_noise_density: 0.0002, accel_random_walk: 1.0e-4, gyro_random_walk: 1.0e-5, gravity: 9.80}
lidar: {topic: /os_cloud_node/points, min_range: 0.8, max_range: 80.0}
wheel: {topic: /husky/odom}
extrinsics:
  T_B_L: {translation: [0.0, 0.1, 0.0], rotation_xyzw: [0.0, 0.0, 0.0, 1.0]}
  estimate_online: true
)");
  EXPECT_DOUBLE_EQ(c.imu.accel_noise_density, 0.003);
  EXPECT_DOUBLE_EQ(c.imu.gravity, 9.80);
  EXPECT_EQ(c.lidar.topic, "/os_cloud_node/points");
  EXPECT_DOUBLE_EQ(c.lidar.min_range, 0.8);
  EXPECT_EQ(c.wheel.topic, "/husky/odom");
  EXPECT_TRUE(c.extrinsics.estimate_online);
  EXPECT_NEAR(c.extrinsics.T_B_L.toPose().translation().y(), 0.1, 1e-12);
  // Untouched keys keep their defaults.
  EXPECT_DOUBLE_EQ(c.gicp.max_correspondence_distance, GicpConfig{}.max_correspondence_distance);
}

TEST(Config, UnknownKeyIsNamed) {
  EXPECT_NE(errorOf("imu: {acel_noise_density: 0.1}").find("imu.acel_noise_density"), std::string::npos);
  EXPECT_NE(errorOf("imuu: {}").find("imuu"), std::string::npos);
  EXPECT_NE(errorOf("extrinsics: {T_B_L: {translaton: [0,0,0]}}").find("extrinsics.T_B_L.translaton"),
            std::string::npos);
}

TEST(Config, OutOfRangeValueIsNamed) {
  const std::string e = errorOf("imu: {accel_noise_density: -1.0}");
  EXPECT_NE(e.find("imu.accel_noise_density"), std::string::npos) << e;
  EXPECT_NE(e.find("out of range"), std::string::npos) << e;
  EXPECT_NE(errorOf("lidar: {min_range: 10, max_range: 5}").find("lidar"), std::string::npos);
  EXPECT_NE(errorOf("extrinsics: {T_B_L: {rotation_xyzw: [0, 0, 0, 2]}}").find("extrinsics.T_B_L"), std::string::npos);
  EXPECT_NE(errorOf("extrinsics: {T_B_L: {translation: [0, 0]}}").find("expected 3 numbers"), std::string::npos);
  EXPECT_NE(errorOf("observability: {metric: magic}").find("observability.metric"), std::string::npos);
}

TEST(Config, WrongTypeAndBadYaml) {
  EXPECT_NE(errorOf("imu: {gravity: heavy}").find("imu.gravity"), std::string::npos);
  EXPECT_NE(errorOf("imu: [1, 2").find("invalid YAML"), std::string::npos);
  EXPECT_NE(errorOf("imu: 3").find("imu"), std::string::npos);
  EXPECT_THROW(loadConfigFile("/nonexistent/lion.yaml"), ConfigError);
}

TEST(Config, DumpRoundTrips) {
  LionConfig c;
  c.imu.accel_noise_density = 0.0123;
  c.extrinsics.T_B_L.translation = {0.0, 0.1, 0.0};
  c.observability.metric = "schur";
  const LionConfig back = loadConfigString(dumpConfig(c));
  EXPECT_DOUBLE_EQ(back.imu.accel_noise_density, 0.0123);
  EXPECT_DOUBLE_EQ(back.extrinsics.T_B_L.translation[1], 0.1);
  EXPECT_EQ(back.observability.metric, "schur");
  EXPECT_EQ(dumpConfig(back), dumpConfig(c));
}

}  // namespace
}  // namespace lion
