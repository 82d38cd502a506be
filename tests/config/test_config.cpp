// Config: defaults, YAML overrides, unknown keys and out-of-range values named in errors.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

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
  EXPECT_FALSE(c.extrinsics.estimate_online);
  EXPECT_EQ(c.gicp.robust_kernel, RobustKernel::kHuber);
  EXPECT_EQ(c.lidar.time_field, LidarTimeField::kAuto);
}

TEST(Config, OnlineExtrinsicNeedsTheScanToScanFrontEnd) {
  EXPECT_EQ(LionConfig{}.frontend.registration, FrontendRegistration::kScanToMap);
  try {
    loadConfigString("extrinsics: {estimate_online: true}\n");
    FAIL() << "accepted estimate_online with scan-to-map";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("frontend.registration: scan-to-scan"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(loadConfigString("extrinsics: {estimate_online: true}\nfrontend: {registration: scan-to-scan}\n"));
}

TEST(Config, TimeOffsetKeys) {
  const LionConfig d;
  EXPECT_FALSE(d.extrinsics.estimate_time_offset);
  EXPECT_EQ(d.extrinsics.time_offset, 0.0);
  const LionConfig c = loadConfigString("extrinsics: {estimate_time_offset: true, time_offset: -0.02, time_offset_sigma: 0.01}\n");
  EXPECT_TRUE(c.extrinsics.estimate_time_offset);
  EXPECT_DOUBLE_EQ(c.extrinsics.time_offset, -0.02);
  EXPECT_DOUBLE_EQ(c.extrinsics.time_offset_sigma, 0.01);
  EXPECT_THROW(loadConfigString("extrinsics: {time_offset: 0.8}\n"), ConfigError);
  EXPECT_THROW(loadConfigString("extrinsics: {time_offset_sigma: 0}\n"), ConfigError);
}

TEST(Config, ReadsTheDocumentedKeys) {
  const LionConfig c = loadConfigString(R"(
imu:   {topic: /imu/data, accel_noise_density: 0.003, gyro_noise_density: 0.0002, accel_random_walk: 1.0e-4, gyro_random_walk: 1.0e-5, gravity: 9.80}
lidar: {topic: /os_cloud_node/points, min_range: 0.8, max_range: 80.0}
wheel: {topic: /husky/odom}
extrinsics:
  T_B_L: {translation: [0.0, 0.1, 0.0], rotation_xyzw: [0.0, 0.0, 0.0, 1.0]}
  estimate_online: true
frontend: {registration: scan-to-scan}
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

TEST(Config, DuplicatedKeyIsNamedWithBothLines) {
  // Two sections of one name: yaml-cpp keeps both, a lookup would take the first silently.
  EXPECT_EQ(errorOf("frontend:\n  registration: scan-to-scan\nimu:\n  gravity: 9.8\nfrontend:\n  registration: scan-to-map\n"),
            "config key 'frontend': appears twice (lines 1 and 5); remove one");
  // A key twice inside a section, block and flow style.
  EXPECT_EQ(errorOf("gicp:\n  max_iterations: 10\n  max_correspondence_distance: 1.0\n  max_iterations: 30\n"),
            "config key 'gicp.max_iterations': appears twice (lines 2 and 4); remove one");
  EXPECT_EQ(errorOf("gicp: {max_iterations: 10, max_iterations: 30}"),
            "config key 'gicp.max_iterations': appears twice (lines 1 and 1); remove one");
  // Deeper, and one key of the same name in two sections is no duplicate.
  EXPECT_NE(errorOf("extrinsics:\n  T_B_L:\n    translation: [0, 0, 0]\n    translation: [1, 0, 0]\n")
                .find("'extrinsics.T_B_L.translation': appears twice (lines 3 and 4)"),
            std::string::npos);
  EXPECT_EQ(errorOf("imu:\n  topic: /imu\nlidar:\n  topic: /points\n"), "");
}

TEST(Config, DuplicatedKeyInAFileNamesTheFile) {
  const std::string path = (std::filesystem::temp_directory_path() / "lion_test_duplicate.yaml").string();
  std::ofstream(path) << "# comment\nimu:\n  gravity: 9.8\n  gravity: 9.81\n";
  try {
    loadConfigFile(path);
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), "config key 'imu.gravity': appears twice (lines 3 and 4); remove one (in " + path + ")");
    EXPECT_EQ(e.key(), "imu.gravity");
  }
  std::filesystem::remove(path);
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
  c.observability.metric = ObservabilityMetric::kSchur;
  c.hero.sources = {HeroSource::kWio};
  c.wheel.T_B_wheel.translation = {0.2, 0.0, -0.1};
  const std::string dump = dumpConfig(c);
  const LionConfig back = loadConfigString(dump);
  EXPECT_DOUBLE_EQ(back.imu.accel_noise_density, 0.0123);
  EXPECT_DOUBLE_EQ(back.extrinsics.T_B_L.translation[1], 0.1);
  EXPECT_EQ(back.observability.metric, ObservabilityMetric::kSchur);
  ASSERT_EQ(back.hero.sources.size(), 1u);
  EXPECT_EQ(back.hero.sources[0], HeroSource::kWio);
  EXPECT_DOUBLE_EQ(back.wheel.T_B_wheel.translation[0], 0.2);
  EXPECT_EQ(dumpConfig(back), dump);
  // Enums by name, descriptions with their units as comments.
  EXPECT_NE(dump.find("metric: schur"), std::string::npos) << dump;
  EXPECT_NE(dump.find("robust_kernel: huber"), std::string::npos);
  EXPECT_NE(dump.find("rate: 10  # nominal sweep rate: the sweep of azimuth-derived times"), std::string::npos) << dump;
}

TEST(Config, EnumsAreReadByName) {
  const LionConfig c = loadConfigString(
      "gicp: {robust_kernel: cauchy}\nsmoother: {lidar_robust_kernel: huber}\nlidar: {time_field: offset_time}\n"
      "hero: {continuity: full, sources: [wio, lion]}");
  EXPECT_EQ(c.gicp.robust_kernel, RobustKernel::kCauchy);
  EXPECT_EQ(c.smoother.lidar_robust_kernel, RobustKernel::kHuber);
  EXPECT_EQ(c.lidar.time_field, LidarTimeField::kOffsetTime);
  EXPECT_EQ(c.hero.continuity, HeroContinuity::kFull);
  EXPECT_EQ(c.hero.sources, (std::vector<HeroSource>{HeroSource::kWio, HeroSource::kLion}));
}

TEST(Config, InvalidEnumNameNamesKeyAndAllowedValues) {
  EXPECT_EQ(errorOf("gicp: {robust_kernel: tukey}"),
            "config key 'gicp.robust_kernel': 'tukey' is not one of {none, huber, cauchy}");
  EXPECT_EQ(errorOf("observability: {metric: magic}"),
            "config key 'observability.metric': 'magic' is not one of {paper, schur}");
  EXPECT_EQ(errorOf("hero: {sources: [lion, gps]}"), "config key 'hero.sources': 'gps' is not one of {lion, wio}");
  EXPECT_NE(errorOf("lidar: {time_field: [time]}").find("lidar.time_field"), std::string::npos);
  LionConfig c;
  c.gicp.robust_kernel = static_cast<RobustKernel>(7);
  EXPECT_THROW(validateConfig(c), ConfigError);
}

TEST(Config, MovedKeyNamesItsNewPlace) {
  EXPECT_EQ(errorOf("odometry: {wheel_factor: false}"),
            "config key 'odometry.wheel_factor' has moved to 'wheel_factor.enabled'");
  EXPECT_EQ(errorOf("odometry: {zupt_max_speed: 0.2}"),
            "config key 'odometry.zupt_max_speed' has moved to 'zero_velocity.max_speed'");
  EXPECT_EQ(errorOf("wio: {T_B_wheel: {translation: [0, 0, 0]}}"), "config key 'wio.T_B_wheel' has moved to 'wheel.T_B_wheel'");
  EXPECT_EQ(errorOf("wio: {init_duration: 1.0, wheel_speed_scale: 1.1}"),
            "config key 'wio.wheel_speed_scale' has moved to 'wheel.speed_scale'");
  // A key of a removed section that is not in the table, and the empty removed section.
  EXPECT_EQ(errorOf("odometry: {no_such_key: 1}"), "config key 'odometry': unknown key (its keys have moved to: "
                                                   "lidar_acceptance, smoother, long_baseline, degeneracy, wheel_factor, "
                                                   "zero_velocity)");
  EXPECT_NE(errorOf("odometry: {}").find("its keys have moved to"), std::string::npos);
}

/// Collects the dotted path of every field and section, and the ones without a description.
class KeyCollector {
 public:
  template <class T>
  void operator()(const char* key, T& value, const cfg::Constraint& = {}, const char* doc = "") {
    const std::string path = prefix_.empty() ? key : prefix_ + "." + key;
    if (!doc || !*doc) undocumented.push_back(path);
    keys.push_back(path);
    if constexpr (cfg::kIsSection<T>) {
      KeyCollector sub;
      sub.prefix_ = path;
      value.visit(sub);
      keys.insert(keys.end(), sub.keys.begin(), sub.keys.end());
      undocumented.insert(undocumented.end(), sub.undocumented.begin(), sub.undocumented.end());
    }
  }
  std::vector<std::string> keys, undocumented;

 private:
  std::string prefix_;
};

TEST(Config, AKeyThatIsNotANameIsAConfigError) {
  // Found by fuzz_config: a mapping used as a key made yaml-cpp throw BadConversion.
  try {
    loadConfigString("gicp:\n  {a: 1}: 2.0\n");
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("line 2"), std::string::npos) << e.what();
  }
}

TEST(Config, EveryKeyHasADescription) {
  LionConfig c;
  KeyCollector k;
  c.visit(k);
  EXPECT_GT(k.keys.size(), 100u);
  EXPECT_TRUE(k.undocumented.empty()) << k.undocumented.front();
}

TEST(Config, MovedKeysPointToKeysThatExist) {
  LionConfig c;
  KeyCollector k;
  c.visit(k);
  const auto has = [&](const std::string& key) { return std::find(k.keys.begin(), k.keys.end(), key) != k.keys.end(); };
  for (const cfg::MovedKey& m : movedConfigKeys()) {
    EXPECT_TRUE(has(m.to)) << m.from << " -> " << m.to;
    EXPECT_FALSE(has(m.from)) << m.from;
    // Reading the old key fails and names the new one.
    const std::string from = m.from;
    const std::string yaml = from.substr(0, from.find('.')) + ": {" + from.substr(from.find('.') + 1) + ": 1}";
    EXPECT_EQ(errorOf(yaml), "config key '" + from + "' has moved to '" + m.to + "'") << yaml;
  }
}

TEST(Config, RobotConfigsLoad) {
  const std::string dir = std::string(LION_SOURCE_DIR) + "/config/robots";
  std::size_t n = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    if (e.path().extension() != ".yaml") continue;
    EXPECT_NO_THROW(loadConfigFile(e.path().string())) << e.path();
    ++n;
  }
  EXPECT_GT(n, 0u);
  const LionConfig husky = loadConfigFile(dir + "/husky-wio.yaml");
  EXPECT_DOUBLE_EQ(husky.wheel.T_B_wheel.translation[1], -0.52);
}

TEST(Config, FileErrorsNameTheFile) {
  const std::string path = (std::filesystem::temp_directory_path() / "lion_test_moved.yaml").string();
  std::ofstream(path) << "odometry:\n  wheel_factor: false\n";
  try {
    loadConfigFile(path);
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()),
              "config key 'odometry.wheel_factor' has moved to 'wheel_factor.enabled' (in " + path + ")");
    EXPECT_EQ(e.key(), "odometry.wheel_factor");
  }
  std::ofstream(path) << "imu: {gravity: 1}\n";
  LionConfig c;
  try {
    overlayConfigFile(c, path);
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("config key 'imu.gravity': value 1 is out of range"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("(in " + path + ")"), std::string::npos);
  }
  EXPECT_DOUBLE_EQ(c.imu.gravity, 9.81);  // unchanged on error
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace lion
