// lion info BAG [--config FILE]: topics, types, counts, rates and durations of a recording
// (ROS 1 bag, rosbag2 directory, MCAP, sqlite3), and for each point-cloud topic the
// detected point layout, time field and unit.
#include <cstdio>
#include <iostream>

#include "command.h"
#include "lion/config/lion_config.h"
#include "lion/io/bag_reader.h"
#include "lion/io/static_tf.h"

namespace {

struct InfoOptions {
  std::string bag;
  std::string config_file;
};

std::string format(const char* fmt, double a) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), fmt, a);
  return buf;
}

void printSummary(const lion::BagSummary& s, const lion::LionConfig& config) {
  std::cout << "path:       " << s.path << "\n";
  std::cout << "format:     " << s.format << "\n";
  std::cout << "duration:   " << format("%.6f", s.duration) << " s\n";
  std::cout << "start:      " << format("%.6f", s.start) << "\n";
  std::cout << "end:        " << format("%.6f", s.end) << "\n";
  std::cout << "messages:   " << s.messages << "\n";
  std::cout << "topics:\n";
  std::size_t wt = 5, wy = 4;
  for (const auto& t : s.topics) {
    wt = std::max(wt, t.topic.size());
    wy = std::max(wy, t.type.size());
  }
  char line[512];
  std::snprintf(line, sizeof(line), "  %-*s  %-*s  %-8s  %8s  %12s  %12s  %10s\n", static_cast<int>(wt), "topic",
                static_cast<int>(wy), "type", "encoding", "count", "rate_rec[Hz]", "rate_stp[Hz]", "duration[s]");
  std::cout << line;
  for (const auto& t : s.topics) {
    const std::string stamp_rate = t.rate_stamp > 0.0 ? format("%.4f", t.rate_stamp) : "-";
    std::snprintf(line, sizeof(line), "  %-*s  %-*s  %-8s  %8zu  %12.4f  %12s  %10.3f\n", static_cast<int>(wt),
                  t.topic.c_str(), static_cast<int>(wy), t.type.c_str(), t.encoding.c_str(), t.count, t.rate_record,
                  stamp_rate.c_str(), t.duration);
    std::cout << line;
  }
  std::cout << "  (rate_rec: 1 / median record-time period, as `rosbag info --freq`; rate_stp: from header stamps)\n";
  for (const auto& t : s.topics) {
    if (t.indexed_count_known && t.indexed_count != t.count) {
      std::cout << "note: " << t.topic << ": the recording's index / metadata says " << t.indexed_count
                << " messages, " << t.count << " were read\n";
    }
    if (!t.decodable) {
      std::cout << "note: " << t.topic << ": serialized as '" << t.encoding
                << "', which LION does not decode (ros1 and cdr only): listed, never read\n";
    }
  }
  for (const auto& t : s.topics) {
    if (t.stamp_reorders > 0) {
      std::cout << "note: " << t.topic << ": header stamps go back in time " << t.stamp_reorders << " times\n";
    }
  }
  for (const auto& t : s.topics) {
    if (!t.is_cloud) continue;
    std::cout << "point cloud " << t.topic << (t.topic == config.lidar.topic ? " (configured lidar topic)" : "")
              << ":\n";
    if (!t.cloud_error.empty()) {
      std::cout << "  first message cannot be decoded: " << t.cloud_error << "\n";
      continue;
    }
    std::cout << "  layout:     " << t.layout.vendor << "\n";
    std::cout << "  time field: " << (t.layout.time_field.empty() ? "(none)" : t.layout.time_field) << "\n";
    std::cout << "  time unit:  " << lion::toString(t.layout.time_unit) << "\n";
    std::cout << "  points:     " << t.first_cloud_points << " in the first message\n";
    std::cout << "  summary:    " << t.layout.describe() << "\n";
    if (t.layout.time_source == lion::PointTimeSource::kNone) {
      std::cout << "  no per-point time: the cloud is used as it is (right if the driver or dataset already "
                   "motion-compensated it); lidar.derive_time_from_azimuth: true derives the times from the "
                   "azimuth of a spinning sweep\n";
    } else if (t.layout.time_source == lion::PointTimeSource::kAzimuth) {
      std::cout << "  no per-point time: times derived from the azimuth (lidar.derive_time_from_azimuth: true); "
                   "set it false if the clouds are already motion-compensated\n";
    }
  }
}

lion::cli::CommandRegistrar reg(20, [](CLI::App& app) {
  auto opts = std::make_shared<InfoOptions>();
  auto* sub = app.add_subcommand(
      "info", "Topics, types, counts, rates of a recording (ROS 1 bag, rosbag2 directory, MCAP, sqlite3), and the "
              "lidar point layout");
  sub->add_option("bag", opts->bag, "ROS 1 .bag, rosbag2 directory, .mcap or .db3 (format told from the content)")
      ->required();
  sub->add_option("--config", opts->config_file, "YAML config (lidar time_field, ranges, topic)")
      ->check(CLI::ExistingFile);
  sub->callback([opts] {
    const lion::LionConfig config =
        opts->config_file.empty() ? lion::LionConfig{} : lion::loadConfigFile(opts->config_file);
    lion::BagSummary summary;
    try {
      summary = lion::summarizeBag(opts->bag, lion::bagReaderOptionsFromConfig(config).cloud);
    } catch (const lion::BagError& e) {
      throw lion::cli::CommandFailure(e.what(), 1);
    }
    printSummary(summary, config);
    try {
      const lion::StaticExtrinsic tf = lion::readStaticExtrinsic(opts->bag, config.imu.topic, config.lidar.topic);
      if (tf.found) {
        std::cout << "extrinsic T_B_L (lidar in the IMU frame) from /tf_static, " << tf.chain << ":\n  "
                  << lion::describeExtrinsic(tf.T_B_L) << "\n";
      } else {
        std::cout << "extrinsic: none in the recording (" << tf.why_not << ")\n";
      }
    } catch (const lion::BagError&) {
      // the damage is reported below
    }
    for (const std::string& w : summary.warnings) std::cout << "note: " << w << "\n";
    if (!summary.damage.empty()) {
      for (const std::string& w : summary.damage) std::cerr << "error: " << w << "\n";
      throw lion::cli::CommandFailure("the recording is damaged; the summary above covers what could be read", 1);
    }
  });
});

}  // namespace
